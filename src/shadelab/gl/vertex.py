"""Per-vertex processing of a batch: eye space, normals and lighting, by the rasterizer's
vertex stage (shadelab.raster.vertex) and shadelab.lighting.

Normals go to eye space by the inverse transpose of the modelview's upper 3x3 (identity when it
is singular, as in Mesa), then GL_NORMALIZE makes them unit length or GL_RESCALE_NORMAL divides
them by the length of the inverse's third row, as OpenGL specifies. When all vertices share one
material, the vertex stage's `light_vertices` gives their colours; when they do not (glColor
under GL_COLOR_MATERIAL, glMaterial between glBegin and glEnd), shadelab.lighting's `shade`
evaluates the terms with a unit material (each term is linear in its material coefficient) and
they are multiplied by each vertex's own material. Eye positions use (x, y, z) without dividing
by w, as Mesa's fixed-function program does. A draw's per-vertex arrays live in the context's
scratch buffers (shadelab.scratch): they are used up by the draw that makes them.

With GL_SEPARATE_SPECULAR_COLOR the clamped primary and secondary colours are interpolated
apart and summed per fragment; their per-vertex sum is passed unclamped (up to 2), which the
rasterizer interpolates linearly and the RGBA8 read-back clamps: the same values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from .. import lighting as L
from .. import transform
from ..raster.vertex import light_vertices, to_eye
from . import constants as C
from .lighting_state import AMBIENT, DIFFUSE, EMISSION, SHININESS, SPECULAR
from .stream import Geometry


@dataclass
class Lit:
    """Vertex colours (N, 4) of the front and (two-sided lighting) back faces."""

    front: np.ndarray
    back: np.ndarray | None


@njit(cache=True, parallel=True)
def _widen(values: np.ndarray, tail: np.ndarray, out: np.ndarray) -> None:
    for i in prange(values.shape[0]):
        for c in range(values.shape[1]):
            out[i, c] = values[i, c]
        for c in range(values.shape[1], 4):
            out[i, c] = tail[c]


def widen(values: np.ndarray, tail: tuple[float, float, float, float]) -> np.ndarray:
    """Rows (N, k <= 4) of any numeric type, possibly strided, as float64 (N, 4) with columns
    k.. from `tail`: one pass, where NumPy's copy into a column slice crawls on short rows."""
    out = np.empty((len(values), 4))
    _widen(values, np.array(tail, dtype=np.float64), out)
    return out


def eye_space(ctx, positions: np.ndarray, normals: np.ndarray | None
              ) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Eye-space points (N, 3), normals (N, 3; None when not given) with GL_NORMALIZE /
    GL_RESCALE_NORMAL applied, and clip coordinates (N, 4) of positions (N, 4), these in
    float32 as Mesa computes them: the rasterizer's vertex stage, into the context's scratch
    buffers."""
    modelview = ctx.matrices.modelview()
    unit, divisor = bool(ctx.caps[C.GL_NORMALIZE]), 1.0
    if not unit and ctx.caps[C.GL_RESCALE_NORMAL]:
        scale = float(np.linalg.norm(transform.normal_matrix(modelview)[:, 2]))
        divisor = scale if scale > 1e-6 else 1.0
    return to_eye(positions, normals, modelview, ctx.matrices.projection(), unit=unit,
                  divisor=divisor, single=True, scratch=ctx.scratch)


class Materials:
    """Each vertex's material, read from the batch's snapshots, with the current colour where
    GL_COLOR_MATERIAL tracks it; no per-vertex copy when all vertices share one snapshot."""

    def __init__(self, ctx, geometry: Geometry) -> None:
        self.table = np.stack(geometry.materials)
        self.ids = geometry.material_ids
        self.single = self.table[self.ids[0]] if self.ids.min() == self.ids.max() else None
        self.tracked = ctx.lighting.tracked() if ctx.caps[C.GL_COLOR_MATERIAL] else ((), ())
        self.colors = geometry.colors

    def row(self, side: int, row: int) -> np.ndarray:
        """RGBA (4,) shared by all vertices, or (N, 4) per vertex."""
        if side in self.tracked[0] and row in self.tracked[1]:
            return self.colors
        if self.single is not None:
            return self.single[side, row]
        return self.table[self.ids, side, row]

    def of(self, vertices: np.ndarray) -> np.ndarray:
        """The full materials (M, 2, 5, 4) of some vertices."""
        out = self.table[self.ids[vertices]]
        for f in self.tracked[0]:
            for r in self.tracked[1]:
                out[:, f, r] = self.colors[vertices]
        return out


def viewer(ctx) -> np.ndarray:
    """The viewer for shadelab.lighting: the eye at the origin or infinitely far along +z."""
    return L.LOCAL_VIEWER_EYE if ctx.lighting.local_viewer else L.INFINITE_VIEWER_EYE


def enabled_lights(ctx) -> np.ndarray:
    """Rows of the enabled lights in eye space."""
    return ctx.lighting.packed_lights([i for i in range(8) if ctx.caps[C.GL_LIGHT0 + i]])


def lit_colors(ctx, points: np.ndarray, normals: np.ndarray, materials: Materials) -> Lit:
    """The lit colours of the vertices (eye-space points (N, 3), eye normals (N, 3))."""
    lights, view = enabled_lights(ctx), viewer(ctx)
    front = _side(ctx, points, normals, materials, lights, view, 0)
    back = _side(ctx, points, normals, materials, lights, view, 1) \
        if ctx.lighting.two_side else None
    return Lit(front, back)


def _side(ctx, points: np.ndarray, normals: np.ndarray, materials: Materials,
          lights: np.ndarray, view: np.ndarray, side: int) -> np.ndarray:
    """Colours of one side: with one material for all vertices, the vertex stage's colours;
    otherwise the terms per unit material times each vertex's material."""
    n = len(points)
    ambient_rgb = ctx.lighting.model_ambient[:3]
    separate = ctx.lighting.color_control == C.GL_SEPARATE_SPECULAR_COLOR
    if materials.single is not None and not materials.tracked[0]:
        colors, terms = light_vertices(
            points, normals, side, view, lights, packed_material(materials.single), ambient_rgb,
            "blinn", False, separate, alpha=np.clip(materials.single[side, DIFFUSE, 3], 0.0, 1.0),
            scratch=ctx.scratch)
        if separate:  # clamped apart, summed unclamped: see the module notes
            colors[:, :3] = np.clip(terms[:, :3].sum(axis=1), 0.0, 1.0) + \
                np.clip(terms[:, 3], 0.0, 1.0)
        return colors
    terms = np.zeros((3, n, 3))
    shininess = materials.row(side, SHININESS)[..., 0]
    if shininess.ndim:
        values, group = np.unique(shininess, return_inverse=True)
    else:
        values, group = shininess.reshape(1), None
    for g, value in enumerate(values):
        rows = np.flatnonzero(group == g) if len(values) > 1 else slice(None)
        unit = np.zeros((2, L.MATERIAL_FIELDS))
        unit[:, L.M_AMBIENT:L.M_SPECULAR + 3] = 1.0
        unit[:, L.M_SHININESS] = value
        shaded = L.shade(points[rows], normals[rows], lights, unit, viewer=view,
                         global_ambient=ambient_rgb, sides=side, clamp=False)
        terms[0, rows], terms[1, rows], terms[2, rows] = shaded.ambient, shaded.diffuse, \
            shaded.specular
    rgb = lambda row: materials.row(side, row)[..., :3]  # noqa: E731
    primary = rgb(EMISSION) + rgb(AMBIENT) * (ambient_rgb + terms[0]) + rgb(DIFFUSE) * terms[1]
    secondary = rgb(SPECULAR) * terms[2]
    if separate:
        out = widen(np.clip(primary, 0.0, 1.0) + np.clip(secondary, 0.0, 1.0), (0.0,) * 4)
    else:
        out = widen(np.clip(primary + secondary, 0.0, 1.0), (0.0,) * 4)
    out[:, 3] = np.clip(materials.row(side, DIFFUSE)[..., 3], 0.0, 1.0)
    return out


def packed_material(material: np.ndarray) -> np.ndarray:
    """A (2, 5, 4) GL material in shadelab.lighting's (2, MATERIAL_FIELDS) layout."""
    out = np.zeros((2, L.MATERIAL_FIELDS))
    for column, row in ((L.M_AMBIENT, AMBIENT), (L.M_DIFFUSE, DIFFUSE),
                        (L.M_SPECULAR, SPECULAR), (L.M_EMISSION, EMISSION)):
        out[:, column:column + 3] = material[:, row, :3]
    out[:, L.M_SHININESS] = material[:, SHININESS, 0]
    out[:, L.M_IOR] = 1.0
    return out
