"""Vertex and primitive setup: clip codes, perspective divide, viewport, snapping, facing, culling.

Window coordinates are snapped to 8 bits of sub-pixel precision (fixed point, 256 units per
pixel, int64) as in llvmpipe; pixel centres are at half-integers, i.e. at 256 i + 128. x and y
are not clipped at the frustum sides but against a guard band far outside the viewport (the
pixels outside the viewport are never written, so the image is the same), which keeps the fixed
point edge functions within int64; near and far are always clipped.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .binning import count_box

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2
GUARD_PIXELS = float(1 << 20)   # window coordinates stay within this many pixels of the origin
W_MIN = 1e-30                   # clip plane w >= W_MIN: no division by zero or negative w

# Clip codes: bits 0-5 the frustum planes, then the planes the clipper cuts against.
OC_LEFT, OC_RIGHT, OC_BOTTOM, OC_TOP, OC_NEAR, OC_FAR, OC_GUARD, OC_W = (1 << k for k in range(8))
OC_FRUSTUM = 63
OC_CLIP = OC_NEAR | OC_FAR | OC_GUARD | OC_W

KIND_DROP, KIND_DRAW, KIND_CLIP = 0, 1, 2


def guard_band(viewport: tuple[float, float, float, float]) -> np.ndarray:
    """(gx, gy): |x| <= gx w and |y| <= gy w keep window coordinates within GUARD_PIXELS."""
    vx, vy, vw, vh = viewport
    gx = max((GUARD_PIXELS - abs(vx) - vw / 2) / (vw / 2), 1.0)
    gy = max((GUARD_PIXELS - abs(vy) - vh / 2) / (vh / 2), 1.0)
    return np.array([gx, gy])


@njit(cache=True, inline="always")
def clip_code(x: float, y: float, z: float, w: float, gx: float, gy: float) -> int:
    """Clip code bits of one clip-space vertex."""
    code = 0
    if x < -w:
        code |= OC_LEFT
    if x > w:
        code |= OC_RIGHT
    if y < -w:
        code |= OC_BOTTOM
    if y > w:
        code |= OC_TOP
    if z < -w:
        code |= OC_NEAR
    if z > w:
        code |= OC_FAR
    if not (abs(x) <= gx * w and abs(y) <= gy * w):
        code |= OC_GUARD
    if not w >= W_MIN:
        code |= OC_W
    return code


@njit(cache=True, inline="always")
def to_window(x: float, y: float, z: float, w: float, viewport: np.ndarray,
              depth_range: np.ndarray) -> tuple[int, int, float, float]:
    """Fixed-point window x and y, window z and 1/w of a vertex inside the guard band."""
    q = 1.0 / w
    xw = viewport[0] + (x * q + 1.0) * 0.5 * viewport[2]
    yw = viewport[1] + (y * q + 1.0) * 0.5 * viewport[3]
    zw = 0.5 * (depth_range[1] - depth_range[0]) * z * q + 0.5 * (depth_range[0] + depth_range[1])
    return (int(math.floor(xw * SUBPIXEL + 0.5)), int(math.floor(yw * SUBPIXEL + 0.5)), zw, q)


@njit(cache=True, parallel=True)
def window_vertices(clip: np.ndarray, viewport: np.ndarray, depth_range: np.ndarray,
                    guard: np.ndarray, fx: np.ndarray, fy: np.ndarray, z: np.ndarray,
                    q: np.ndarray, codes: np.ndarray) -> None:
    """Clip codes and window coordinates of every vertex (zero where it must be clipped)."""
    for i in prange(clip.shape[0]):
        x, y, zc, w = clip[i, 0], clip[i, 1], clip[i, 2], clip[i, 3]
        code = clip_code(x, y, zc, w, guard[0], guard[1])
        codes[i] = code
        if code & (OC_GUARD | OC_W):
            fx[i], fy[i], z[i], q[i] = 0, 0, 0.0, 0.0
        else:
            fx[i], fy[i], z[i], q[i] = to_window(x, y, zc, w, viewport, depth_range)


@njit(cache=True, inline="always")
def facing_of(area2: int, front_ccw: bool) -> int:
    """0 front, 1 back, from the sign of twice the window-space area (y up)."""
    return 0 if (area2 > 0) == front_ccw else 1


@njit(cache=True, inline="always")
def pixel_span(lo: int, hi: int) -> tuple[int, int]:
    """The pixels whose centres (256 i + 128) lie in the fixed-point interval [lo, hi]."""
    return (lo - HALF + SUBPIXEL - 1) // SUBPIXEL, (hi - HALF) // SUBPIXEL


@njit(cache=True, inline="always")
def triangle_box(a: int, b: int, c: int, fx: np.ndarray, fy: np.ndarray, bounds: np.ndarray,
                 box: np.ndarray, p: int) -> bool:
    """Store in box[p] the pixels (x0, y0, x1, y1) whose centres the triangle's bounding box
    holds, within `bounds`; False (and x1 < x0) when there are none."""
    x0, x1 = pixel_span(min(fx[a], fx[b], fx[c]), max(fx[a], fx[b], fx[c]))
    y0, y1 = pixel_span(min(fy[a], fy[b], fy[c]), max(fy[a], fy[b], fy[c]))
    box[p, 0], box[p, 1] = max(x0, bounds[0]), max(y0, bounds[1])
    box[p, 2], box[p, 3] = min(x1, bounds[2]), min(y1, bounds[3])
    if box[p, 0] > box[p, 2] or box[p, 1] > box[p, 3]:
        box[p, 2] = box[p, 0] - 1
        return False
    return True


@njit(cache=True, parallel=True)
def classify_triangles(triangles: np.ndarray, fx: np.ndarray, fy: np.ndarray,
                       codes: np.ndarray, cull: int, front_ccw: bool, filled: int,
                       clip_bits: int, bounds: np.ndarray, tiles_x: int, kind: np.ndarray,
                       facing: np.ndarray, box: np.ndarray, counts: np.ndarray) -> None:
    """Per triangle: dropped (outside, culled, no area), drawn as is, or to be clipped (a
    vertex with one of `clip_bits`); the pixel box of those drawn filled (`filled` bit f:
    facing f is filled) and, per chunk of triangles (counts.shape[0] of them), how many boxes
    touch each tile."""
    chunks, n = counts.shape[0], triangles.shape[0]
    for chunk in prange(chunks):
        for t in range(n * chunk // chunks, n * (chunk + 1) // chunks):
            a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            ca, cb, cc = codes[a], codes[b], codes[c]
            kind[t] = KIND_DROP
            facing[t] = 0
            box[t, 0], box[t, 2] = 0, -1
            if ca & cb & cc & OC_FRUSTUM:
                continue
            if (ca | cb | cc) & clip_bits:
                kind[t] = KIND_CLIP
                continue
            area2 = (fx[b] - fx[a]) * (fy[c] - fy[a]) - (fx[c] - fx[a]) * (fy[b] - fy[a])
            if area2 == 0:
                continue
            face = facing_of(area2, front_ccw)
            if cull & (1 << face):
                continue
            facing[t] = face
            if not filled & (1 << face):
                kind[t] = KIND_DRAW
            elif triangle_box(a, b, c, fx, fy, bounds, box, t):
                kind[t] = KIND_DRAW
                count_box(box, t, tiles_x, counts[chunk])
