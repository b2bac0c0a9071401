"""The framebuffer the rasterizer writes: RGBA colour, a depth buffer with 24-bit levels, AOVs.

Row 0 is window y = 0, the bottom row, as in OpenGL (glReadPixels reads the arrays directly);
`to_image` flips to an Image (top row first). Depth values are window z in [0, 1] held at the
2^24 levels k / (2^24 - 1) of a 24-bit depth buffer (as float32, which keeps them all distinct),
so that depth ties resolve as in Mesa's 24-bit buffer.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..image import Image
from ..lighting import TERM_NAMES
from ..scratch import Scratch
from .state import RasterError

DEPTH_BITS = 24
DEPTH_MAX = float((1 << DEPTH_BITS) - 1)


@njit(cache=True, inline="always")
def quantize_depth(z: float) -> np.float32:
    """Window z clamped to [0, 1] and rounded to the nearest 24-bit depth level."""
    z = min(max(z, 0.0), 1.0)
    return np.float32(np.floor(z * DEPTH_MAX + 0.5) / DEPTH_MAX)


@njit(cache=True, parallel=True)
def _flipped_rgb(color: np.ndarray) -> np.ndarray:
    """The first three channels of `color` (H, W, 4) with the rows reversed."""
    height, width = color.shape[0], color.shape[1]
    out = np.empty((height, width, 3), dtype=np.float32)
    for y in prange(height):
        for x in range(width):
            for c in range(3):
                out[height - 1 - y, x, c] = color[y, x, c]
    return out


class Framebuffer:
    """Colour (H, W, 4) float32, depth (H, W) float32, and with `aovs` the extra planes.

    AOV planes: `object_id` (H, W) int32 (-1 where nothing was drawn), `normal` (H, W, 3) the
    eye-space normal lit, `terms` (H, W, 4, 3) the emission, ambient, diffuse and specular terms,
    `eye_depth` (H, W) the distance along the view axis (-z in eye space; inf where empty).
    `scratch` holds the draw calls' per-vertex and per-triangle working arrays between draws.
    """

    def __init__(self, width: int, height: int, aovs: bool = False) -> None:
        if isinstance(width, bool) or isinstance(height, bool) or not (
                isinstance(width, (int, np.integer)) and isinstance(height, (int, np.integer))
                and width >= 1 and height >= 1):
            raise RasterError(f"Framebuffer size {width!r} x {height!r} is not allowed "
                              "(allowed: integers >= 1)")
        self.width, self.height = int(width), int(height)
        self.color = np.zeros((self.height, self.width, 4), dtype=np.float32)
        self.depth = np.ones((self.height, self.width), dtype=np.float32)
        self.object_id: np.ndarray | None = None
        self.normal: np.ndarray | None = None
        self.terms: np.ndarray | None = None
        self.eye_depth: np.ndarray | None = None
        self.scratch = Scratch()
        if aovs:
            self.object_id = np.full((self.height, self.width), -1, dtype=np.int32)
            self.normal = np.zeros((self.height, self.width, 3), dtype=np.float32)
            self.terms = np.zeros((self.height, self.width, 4, 3), dtype=np.float32)
            self.eye_depth = np.full((self.height, self.width), np.inf, dtype=np.float32)

    @property
    def has_aovs(self) -> bool:
        """Whether the AOV planes exist."""
        return self.object_id is not None

    def clear(self, color: tuple[float, ...] | None = None, depth: float | None = None) -> None:
        """glClear: fill colour (r, g, b[, a]; the AOV planes with it) and/or depth."""
        if color is not None:
            rgba = np.asarray(tuple(color) + (1.0,) * (4 - len(tuple(color))), dtype=np.float32)
            if rgba.shape != (4,):
                raise RasterError(f"clear color {color!r} is not allowed (allowed: r, g, b[, a])")
            self.color.view(np.complex128).fill(rgba.view(np.complex128)[0])  # a pixel at a time
            if self.has_aovs:
                self.object_id[...] = -1
                self.normal[...] = 0.0
                self.terms[...] = 0.0
                self.eye_depth[...] = np.inf
        if depth is not None:
            self.depth.fill(quantize_depth(float(depth)))

    def to_image(self, alpha: bool = False) -> Image:
        """The colour as an Image (top row first), with depth and the AOVs when present."""
        rgb = _flipped_rgb(self.color)
        opacity = self.color[::-1, :, 3] if alpha else None
        if not self.has_aovs:
            return Image(rgb, alpha=opacity)
        aovs = {"normal": self.normal[::-1], "object_id": self.object_id[::-1]}
        for k, name in enumerate(TERM_NAMES):
            aovs[name] = self.terms[::-1, :, k]
        return Image(rgb, alpha=opacity, depth=self.eye_depth[::-1], aovs=aovs)
