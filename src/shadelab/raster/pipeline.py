"""What the draw calls share: checked inputs, the vertex table, window coordinates, fragment setup.

A draw call turns its clip-space vertices and attributes into a `Vertices` table (attributes as
columns of one float64 array, so that clipping interpolates every one of them alike), computes
clip codes and snapped window coordinates, and hands the fragment stage a configuration array
(shadelab.raster.fragment) plus the framebuffer planes and lighting inputs in a `Targets`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np
from numba import njit, prange

from ..lighting import INFINITE_VIEWER_EYE, LIGHT_FIELDS, MATERIAL_FIELDS
from . import fragment as F
from .framebuffer import Framebuffer
from .setup import guard_band, window_vertices
from .state import RasterError, RasterState


@dataclass(frozen=True)
class PhongInputs:
    """Per-pixel lighting for draw_triangles: eye-space positions and normals (N, 3) of the
    vertices, interpolated perspective-correctly, the normal renormalized, then lit by
    shadelab.lighting at every pixel.

    `lights` packed (L, LIGHT_FIELDS) in eye space, `material` packed (2, MATERIAL_FIELDS),
    `viewer` (x, y, z, w) as in shade_terms, `phong_specular` the lecture's reflection vector
    instead of Blinn's half vector, `two_sided` lights back faces as the back side.
    """

    positions: np.ndarray
    normals: np.ndarray
    lights: np.ndarray
    material: np.ndarray
    global_ambient: tuple[float, float, float] = (0.2, 0.2, 0.2)
    viewer: np.ndarray = field(default_factory=lambda: INFINITE_VIEWER_EYE.copy())
    phong_specular: bool = False
    separate_specular: bool = False
    two_sided: bool = False
    alpha: float = 1.0


@dataclass(frozen=True)
class AOVInputs:
    """Per-vertex data for the framebuffer's AOV planes (used when it has them).

    `depth` (N,) eye-space distance along the view axis, `normals` (N, 3) eye-space normals,
    `terms` / `back_terms` (N, 4, 3) the lighting terms of the front and back sides. Any may be
    None (Phong computes normals and terms itself); `object_id` fills the id plane.
    """

    object_id: int = 0
    depth: np.ndarray | None = None
    normals: np.ndarray | None = None
    terms: np.ndarray | None = None
    back_terms: np.ndarray | None = None


def float_array(value: object, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """`value` as a C-contiguous float64 array of `shape` (-1 entries free), or a RasterError."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim != len(shape) or any(s >= 0 and a != s for a, s in zip(array.shape, shape)):
        wanted = "(" + ", ".join("N" if s < 0 else str(s) for s in shape) + ")"
        raise RasterError(f"{name} has shape {array.shape}, expected {wanted}")
    return np.ascontiguousarray(array)


@njit(cache=True, parallel=True)
def _bounds(values: np.ndarray, chunks: int, copy: np.ndarray) -> tuple[int, int]:
    n = values.shape[0]
    copying = copy.shape[0] == n
    low, high = np.empty(chunks, dtype=np.int64), np.empty(chunks, dtype=np.int64)
    for c in prange(chunks):
        lo, hi = np.int64(values[n * c // chunks]), np.int64(values[n * c // chunks])
        for i in range(n * c // chunks, n * (c + 1) // chunks):
            v = np.int64(values[i])
            lo, hi = min(lo, v), max(hi, v)
            if copying:
                copy[i] = v
        low[c], high[c] = lo, hi
    return low.min(), high.max()


def index_bounds(values: np.ndarray, copy: np.ndarray | None = None) -> tuple[int, int]:
    """The smallest and largest of integer values (any shape, at least one), in one pass that
    also writes them as int64 into `copy` (same size) if given."""
    flat = values.reshape(-1)
    chunks = max(1, min(len(flat) // 65536, 4 * numba.get_num_threads()))
    low, high = _bounds(flat, chunks, np.zeros(0, np.int64) if copy is None else copy)
    return int(low), int(high)


def index_array(value: object, name: str, width: int, count: int) -> np.ndarray:
    """Vertex indices (M, width) as int64, each in [0, count), or a RasterError."""
    array = np.asarray(value)
    if array.dtype.kind not in "iu" or array.ndim != 2 or array.shape[1] != width:
        raise RasterError(f"{name} must be integer indices of shape (M, {width}), "
                          f"got {array.dtype} {array.shape}")
    array = np.ascontiguousarray(array, dtype=np.int64)
    if array.size:
        low, high = index_bounds(array)
        if low < 0 or high >= count:
            raise RasterError(f"{name} refers to vertex {high if high >= count else low}, "
                              f"outside 0..{count - 1}")
    return array


@njit(cache=True, parallel=True)
def _non_finite(values: np.ndarray) -> int:
    count = 0
    for i in prange(values.shape[0]):
        if not np.isfinite(values[i]):
            count += 1
    return count


def clip_array(value: object) -> np.ndarray:
    """Clip coordinates (N, 4), finite, or a RasterError."""
    clip = float_array(value, "clip", (-1, 4))
    if _non_finite(clip.reshape(-1)):
        raise RasterError("clip coordinates must be finite (got NaN or infinity)")
    return clip


def colors_array(value: object, name: str, n: int) -> np.ndarray:
    """RGBA colours (N, 4); RGB (N, 3) gets alpha 1."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim == 2 and array.shape == (n, 3):
        array = np.concatenate([array, np.ones((n, 1))], axis=1)
    return float_array(array, name, (n, 4))


@dataclass
class Vertices:
    """The vertex table of one draw call: clip coordinates, attribute columns, window values."""

    clip: np.ndarray
    attrs: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    z: np.ndarray
    q: np.ndarray
    codes: np.ndarray
    viewport: np.ndarray
    depth_range: np.ndarray
    guard: np.ndarray

    def append(self, rows: np.ndarray, fx: np.ndarray, fy: np.ndarray, z: np.ndarray,
               q: np.ndarray) -> None:
        """Add vertices made by clipping (rows: clip coordinates then attributes)."""
        if not len(rows):
            return
        self.clip = np.concatenate([self.clip, rows[:, :4]])
        self.attrs = np.concatenate([self.attrs, rows[:, 4:]])
        self.fx, self.fy = np.concatenate([self.fx, fx]), np.concatenate([self.fy, fy])
        self.z, self.q = np.concatenate([self.z, z]), np.concatenate([self.q, q])
        self.codes = np.concatenate([self.codes, np.zeros(len(rows), dtype=self.codes.dtype)])

    def new_vertex_buffers(self, count: int) -> tuple[np.ndarray, ...]:
        """Room for `count` clipped vertices: rows, fx, fy, z, q."""
        return (np.empty((count, 4 + self.attrs.shape[1])), np.empty(count, dtype=np.int64),
                np.empty(count, dtype=np.int64), np.empty(count), np.empty(count))


def make_vertices(fb: Framebuffer, state: RasterState, clip: np.ndarray,
                  columns: list[np.ndarray]) -> Vertices:
    """Clip codes and window coordinates of the vertices, with their attribute columns."""
    n = len(clip)
    viewport = np.array(state.effective_viewport(fb.width, fb.height), dtype=np.float64)
    depth_range = np.array(state.depth_range, dtype=np.float64)
    guard = guard_band(tuple(viewport))
    attrs = columns[0] if len(columns) == 1 else \
        np.concatenate(columns, axis=1) if columns else np.zeros((n, 0))
    scratch = fb.scratch
    fx, fy = scratch.array("fx", (n,), np.int64), scratch.array("fy", (n,), np.int64)
    z, q = scratch.array("z", (n,)), scratch.array("q", (n,))
    codes = scratch.array("codes", (n,), np.int32)
    if n:
        window_vertices(clip, viewport, depth_range, guard, fx, fy, z, q, codes)
    return Vertices(clip, np.ascontiguousarray(attrs), fx, fy, z, q, codes, viewport,
                    depth_range, guard)


def fragment_config(state: RasterState, n: int, colors: list[tuple[int, np.ndarray | None]],
                    phong: PhongInputs | None, aovs: AOVInputs | None, fb: Framebuffer,
                    flat: bool, two_sided: bool) -> tuple[np.ndarray, list[np.ndarray]]:
    """The fragment configuration and the attribute columns it refers to.

    `colors` are (F_COL_FRONT or F_COL_BACK, array or None) pairs, already checked.
    """
    cfg = np.full(F.CFG_FIELDS, -1, dtype=np.int64)
    cfg[F.F_DEPTH_FUNC] = state.depth_code()
    cfg[F.F_DEPTH_MASK] = int(state.depth_mask and state.depth_test)
    cfg[F.F_COLOR_MASK] = state.color_mask_bits()
    cfg[F.F_FLAT] = int(flat)
    cfg[F.F_PHONG] = int(phong is not None)
    cfg[F.F_PHONG_SPECULAR] = int(phong is not None and phong.phong_specular)
    cfg[F.F_SEPARATE_SPECULAR] = int(phong is not None and phong.separate_specular)
    cfg[F.F_TWO_SIDED] = int(two_sided)
    write_aovs = aovs is not None and fb.has_aovs
    cfg[F.F_AOV] = int(write_aovs)
    cfg[F.F_OBJECT_ID] = aovs.object_id if aovs is not None else -1
    columns: list[np.ndarray] = []
    width = 0

    def add(slot: int, array: np.ndarray | None, size: int, name: str) -> None:
        nonlocal width
        if array is None:
            return
        columns.append(float_array(array, name, (n, size) if size > 1 else (n,)).reshape(n, size))
        cfg[slot] = width
        width += size

    for slot, array in colors:
        add(slot, array, 4, "colors")
    if phong is not None:
        add(F.F_COL_POS, phong.positions, 3, "phong.positions")
        add(F.F_COL_NORMAL, phong.normals, 3, "phong.normals")
    if write_aovs:
        add(F.F_COL_DEPTH, aovs.depth, 1, "aovs.depth")
        if phong is None:
            add(F.F_COL_NORMAL, aovs.normals, 3, "aovs.normals")
            for slot, terms, name in ((F.F_COL_TERMS, aovs.terms, "aovs.terms"),
                                      (F.F_COL_BACK_TERMS, aovs.back_terms, "aovs.back_terms")):
                if terms is not None:
                    add(slot, float_array(terms, name, (n, 4, 3)).reshape(n, 12), 12, name)
    return cfg, columns


@dataclass
class Targets:
    """Framebuffer planes and per-pixel lighting inputs, as the kernels take them."""

    color: np.ndarray
    depth: np.ndarray
    ids: np.ndarray
    normals: np.ndarray
    terms: np.ndarray
    eye_depth: np.ndarray
    lights: np.ndarray
    material: np.ndarray
    ambient: np.ndarray
    viewer: np.ndarray
    visibility: np.ndarray
    alpha: float

    def arrays(self) -> tuple:
        """The arguments every primitive kernel ends with, in its order."""
        return (self.color, self.depth, self.ids, self.normals, self.terms, self.eye_depth,
                self.lights, self.material, self.ambient, self.viewer, self.visibility,
                self.alpha)


def targets(fb: Framebuffer, phong: PhongInputs | None) -> Targets:
    """The planes of `fb` (placeholders for absent AOV planes) and the Phong inputs."""
    if fb.has_aovs:
        planes = (fb.object_id, fb.normal, fb.terms.reshape(fb.height, fb.width, 4, 3),
                  fb.eye_depth)
    else:
        planes = (np.zeros((1, 1), np.int32), np.zeros((1, 1, 3), np.float32),
                  np.zeros((1, 1, 4, 3), np.float32), np.zeros((1, 1), np.float32))
    if phong is None:
        lights, material = np.zeros((0, LIGHT_FIELDS)), np.zeros((2, MATERIAL_FIELDS))
        ambient, viewer, alpha = np.zeros(3), np.zeros(4), 1.0
    else:
        lights = float_array(phong.lights, "phong.lights", (-1, LIGHT_FIELDS))
        material = float_array(phong.material, "phong.material", (2, MATERIAL_FIELDS))
        ambient = float_array(phong.global_ambient, "phong.global_ambient", (3,))
        viewer = float_array(phong.viewer, "phong.viewer", (4,))
        alpha = float(phong.alpha)
    return Targets(fb.color, fb.depth, *planes, lights, material, ambient, viewer,
                   np.ones(len(lights)), alpha)
