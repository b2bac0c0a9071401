"""The vertex stage of render_scene and the OpenGL layer: eye and clip coordinates, lighting at
the vertices.

Both are single parallel passes over the vertices; lighting calls shadelab.lighting's
`shade_terms` and `combine` (the one lighting equation) and writes RGBA colours (alpha 1) and,
when asked, the four terms for the AOVs.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import njit, prange

from .. import transform
from ..lighting import combine, shade_terms
from ..scratch import Scratch, array_in


@njit(cache=True, parallel=True)
def _to_eye(vertices: np.ndarray, normals: np.ndarray, view: np.ndarray,
            normal_matrix: np.ndarray, projection: np.ndarray, mvp32: np.ndarray, unit: bool,
            divisor: float, points: np.ndarray, eye_normals: np.ndarray,
            clip: np.ndarray) -> None:
    with_normals = normals.shape[0] == vertices.shape[0]
    single = mvp32.shape[0] == 4
    for i in prange(vertices.shape[0]):
        x, y, z = vertices[i, 0], vertices[i, 1], vertices[i, 2]
        w = vertices[i, 3] if vertices.shape[1] == 4 else 1.0
        for r in range(3):
            points[i, r] = view[r, 0] * x + view[r, 1] * y + view[r, 2] * z + view[r, 3] * w
        if single:
            xs, ys, zs, ws = np.float32(x), np.float32(y), np.float32(z), np.float32(w)
            for r in range(4):
                clip[i, r] = (((xs * mvp32[r, 0] + ys * mvp32[r, 1]) + zs * mvp32[r, 2])
                              + ws * mvp32[r, 3])
        else:
            ex, ey, ez = points[i, 0], points[i, 1], points[i, 2]
            ew = view[3, 0] * x + view[3, 1] * y + view[3, 2] * z + view[3, 3] * w
            for r in range(4):
                clip[i, r] = (projection[r, 0] * ex + projection[r, 1] * ey
                              + projection[r, 2] * ez + projection[r, 3] * ew)
        if with_normals:
            nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
            length = 0.0
            for r in range(3):
                eye_normals[i, r] = (normal_matrix[r, 0] * nx + normal_matrix[r, 1] * ny
                                     + normal_matrix[r, 2] * nz)
                length += eye_normals[i, r] ** 2
            by = math.sqrt(length) if unit else divisor
            if by > 0.0:
                for r in range(3):
                    eye_normals[i, r] /= by


def single_precision_mvp(projection: np.ndarray, view: np.ndarray) -> np.ndarray:
    """projection @ view composed in float32, each entry summed in order, as Mesa composes
    its modelview-projection matrix."""
    p, m = projection.astype(np.float32), view.astype(np.float32)
    mvp = p[:, 0, None] * m[None, 0, :]
    for k in range(1, 4):
        mvp = mvp + p[:, k, None] * m[None, k, :]
    return np.ascontiguousarray(mvp)


def to_eye(vertices: np.ndarray, normals: np.ndarray | None, view: np.ndarray,
           projection: np.ndarray, *, unit: bool = True, divisor: float = 1.0,
           single: bool = False, scratch: Scratch | None = None
           ) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Eye-space points (V, 3), eye-space normals (V, 3) (by the inverse transpose of the view
    matrix; None without normals) and clip coordinates (V, 4) of vertices (V, 3) or, with w,
    (V, 4), in one pass.

    The normals are made unit length (`unit`) or divided by `divisor` (1: left as they come
    out, as OpenGL without GL_NORMALIZE). Eye points are (x, y, z) of the eye-space vertex,
    not divided by its w, as Mesa's fixed-function program uses them. With `single` the clip
    coordinates are Mesa's: the vertex, in float32, times the float32 modelview-projection
    matrix (`single_precision_mvp`), so that vertices on pixel centres and edges fall on the
    same side of them as on Mesa. With `scratch` the arrays are its buffers "eye",
    "eye_normals" and "clip" (reused by the next call).
    """
    n = len(vertices)
    points, clip = array_in(scratch, "eye", (n, 3)), array_in(scratch, "clip", (n, 4))
    eye_normals = array_in(scratch, "eye_normals", (n if normals is not None else 0, 3))
    _to_eye(np.ascontiguousarray(vertices, dtype=np.float64),
            np.zeros((0, 3)) if normals is None else np.ascontiguousarray(normals, np.float64),
            np.ascontiguousarray(view, dtype=np.float64),
            np.ascontiguousarray(transform.normal_matrix(view)),
            np.ascontiguousarray(projection, dtype=np.float64),
            single_precision_mvp(projection, view) if single else np.zeros((0, 4), np.float32),
            unit, float(divisor), points, eye_normals, clip)
    return points, (eye_normals if normals is not None else None), clip


@njit(cache=True, parallel=True)
def _light(points: np.ndarray, normals: np.ndarray, side: int, viewer: np.ndarray,
           lights: np.ndarray, material: np.ndarray, ambient: np.ndarray, phong: bool,
           separate_specular: bool, alpha: float, chunks: int, colors: np.ndarray,
           terms: np.ndarray) -> None:
    n = points.shape[0]
    with_terms = terms.shape[0] == n
    for chunk in prange(chunks):
        scratch = np.empty((4, 3))
        rgb = np.empty(3)
        visibility = np.ones(lights.shape[0])
        for i in range(n * chunk // chunks, n * (chunk + 1) // chunks):
            shade_terms(points[i, 0], points[i, 1], points[i, 2], normals[i, 0], normals[i, 1],
                        normals[i, 2], side, viewer, lights, visibility, material, ambient,
                        phong, scratch)
            combine(scratch, separate_specular, True, rgb)
            colors[i, 0], colors[i, 1], colors[i, 2], colors[i, 3] = rgb[0], rgb[1], rgb[2], alpha
            if with_terms:
                for t in range(4):
                    for c in range(3):
                        terms[i, t, c] = scratch[t, c]


def light_vertices(points: np.ndarray, normals: np.ndarray, side: int, viewer: np.ndarray,
                   lights: np.ndarray, material: np.ndarray, ambient: np.ndarray,
                   specular: str, separate_specular: bool, with_terms: bool, *,
                   alpha: float = 1.0, scratch: Scratch | None = None
                   ) -> tuple[np.ndarray, np.ndarray | None]:
    """Clamped RGBA colours (V, 4) of one side (0 front, 1 back) lit at eye-space points with
    unit normals, alpha `alpha`, and the terms (V, 4, 3) when `with_terms`. With `scratch` the
    arrays are its buffers "lit<side>" and "terms<side>" (reused by the next call)."""
    n = len(points)
    colors = array_in(scratch, f"lit{side}", (n, 4))
    terms = array_in(scratch, f"terms{side}", (n if with_terms else 0, 4, 3))
    if n:
        _light(points, normals, side, np.asarray(viewer, dtype=np.float64), lights, material,
               np.asarray(ambient, dtype=np.float64), specular == "phong", separate_specular,
               float(alpha), min(n, 4 * numba.get_num_threads()), colors, terms)
    return colors, (terms if with_terms else None)
