"""Homogeneous clipping: triangles (Sutherland-Hodgman) and segments (Liang-Barsky) in clip space.

Planes: near (z >= -w), far (z <= w), the guard band (|x| <= gx w, |y| <= gy w) and w >= W_MIN.
A new vertex interpolates its clip coordinates and every attribute column linearly in clip
space, which is linear in eye space, so perspective-correct interpolation is unchanged. Each
intersection is computed from the inside end of the edge, so the two triangles sharing an edge
make the same vertex and the clipped mesh stays watertight. A polygon keeps the edge flags of the
edges it kept; edges made along a clip plane are not polygon edges (flag false).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .setup import W_MIN, facing_of, to_window

PLANES = 7
MAX_POLYGON = 3 + PLANES  # each plane adds at most one vertex to a convex polygon


VIEWPORT = np.ones(2)  # the guard band's factors (x, y) that make it the viewport itself

@njit(cache=True, inline="always")
def plane_distance(plane: int, row: np.ndarray, gx: float, gy: float) -> float:
    """Signed distance (>= 0 inside) of a clip-space vertex row (x, y, z, w, ...) to a plane."""
    x, y, z, w = row[0], row[1], row[2], row[3]
    if plane == 0:
        return z + w
    if plane == 1:
        return w - z
    if plane == 2:
        return gx * w + x
    if plane == 3:
        return gx * w - x
    if plane == 4:
        return gy * w + y
    if plane == 5:
        return gy * w - y
    return w - W_MIN


@njit(cache=True, inline="always")
def _lerp_row(inside: np.ndarray, outside: np.ndarray, d_in: float, d_out: float,
              out: np.ndarray) -> None:
    t = d_in / (d_in - d_out)
    for k in range(out.shape[0]):
        out[k] = inside[k] + t * (outside[k] - inside[k])


@njit(cache=True)
def clip_triangles(candidates: np.ndarray, triangles: np.ndarray, clip: np.ndarray,
                   attrs: np.ndarray, flags: np.ndarray, guard: np.ndarray, viewport: np.ndarray,
                   depth_range: np.ndarray, cull: int, front_ccw: bool, new_rows: np.ndarray,
                   new_fx: np.ndarray, new_fy: np.ndarray, new_z: np.ndarray, new_q: np.ndarray,
                   pieces: np.ndarray, piece_flags: np.ndarray, piece_facing: np.ndarray,
                   first: np.ndarray) -> int:
    """Clip the candidate triangles; return the number of new vertices.

    New vertex k is row k of `new_rows` (clip coordinates, then the attributes) and gets the
    index clip.shape[0] + k; the pieces of candidate m are pieces[first[m]:first[m + 1]].
    """
    n0, width = clip.shape[0], 4 + attrs.shape[1]
    rows = np.empty((2, MAX_POLYGON, width))
    index = np.empty((2, MAX_POLYGON), dtype=np.int64)
    edge = np.empty((2, MAX_POLYGON), dtype=np.bool_)
    dist = np.empty(MAX_POLYGON)
    fx = np.empty(MAX_POLYGON, dtype=np.int64)
    fy = np.empty(MAX_POLYGON, dtype=np.int64)
    vertex = np.empty(MAX_POLYGON, dtype=np.int64)
    added = 0
    count = 0
    for m in range(candidates.shape[0]):
        first[m] = count
        t = candidates[m]
        src, n = 0, 3
        for k in range(3):
            v = triangles[t, k]
            rows[0, k, :4] = clip[v]
            rows[0, k, 4:] = attrs[v]
            index[0, k] = v
            edge[0, k] = flags[t, k]
        for plane in range(PLANES):
            outside = 0
            for i in range(n):
                dist[i] = plane_distance(plane, rows[src, i], guard[0], guard[1])
                if dist[i] < 0.0:
                    outside += 1
            if outside == 0:
                continue
            dst, kept = 1 - src, 0
            for i in range(n):
                j = (i + 1) % n
                if dist[i] >= 0.0:
                    rows[dst, kept] = rows[src, i]
                    index[dst, kept] = index[src, i]
                    edge[dst, kept] = edge[src, i]
                    kept += 1
                    if dist[j] < 0.0:
                        _lerp_row(rows[src, i], rows[src, j], dist[i], dist[j], rows[dst, kept])
                        index[dst, kept] = -1
                        edge[dst, kept] = False
                        kept += 1
                elif dist[j] >= 0.0:
                    _lerp_row(rows[src, j], rows[src, i], dist[j], dist[i], rows[dst, kept])
                    index[dst, kept] = -1
                    edge[dst, kept] = edge[src, i]
                    kept += 1
            src, n = dst, kept
            if n < 3:
                break
        if n < 3:
            continue
        area2 = 0
        for i in range(n):
            r = rows[src, i]
            fx[i], fy[i], _, _ = to_window(r[0], r[1], r[2], r[3], viewport, depth_range)
        for i in range(n):
            j = (i + 1) % n
            area2 += fx[i] * fy[j] - fx[j] * fy[i]
        if area2 == 0:
            continue
        face = facing_of(area2, front_ccw)
        if cull & (1 << face):
            continue
        for i in range(n):
            if index[src, i] >= 0:
                vertex[i] = index[src, i]
                continue
            r = rows[src, i]
            new_rows[added] = r
            new_fx[added], new_fy[added], new_z[added], new_q[added] = to_window(
                r[0], r[1], r[2], r[3], viewport, depth_range)
            vertex[i] = n0 + added
            added += 1
        for i in range(1, n - 1):
            pieces[count, 0], pieces[count, 1] = vertex[0], vertex[i]
            pieces[count, 2] = vertex[i + 1]
            piece_flags[count, 0] = edge[src, 0] if i == 1 else False
            piece_flags[count, 1] = edge[src, i]
            piece_flags[count, 2] = edge[src, n - 1] if i == n - 2 else False
            piece_facing[count] = face
            count += 1
    first[candidates.shape[0]] = count
    return added


@njit(cache=True)
def clip_segments(candidates: np.ndarray, segments: np.ndarray, clip: np.ndarray,
                  attrs: np.ndarray, guard: np.ndarray, viewport: np.ndarray,
                  depth_range: np.ndarray, new_rows: np.ndarray, new_fx: np.ndarray,
                  new_fy: np.ndarray, new_z: np.ndarray, new_q: np.ndarray,
                  out: np.ndarray, keep: np.ndarray) -> int:
    """Clip the candidate segments in place of `out` (their vertex pairs); return new vertices.

    `keep[m]` says whether anything of candidate m is left.
    """
    n0, width = clip.shape[0], 4 + attrs.shape[1]
    a_row = np.empty(width)
    b_row = np.empty(width)
    added = 0
    for m in range(candidates.shape[0]):
        s = candidates[m]
        a, b = segments[s, 0], segments[s, 1]
        a_row[:4], a_row[4:] = clip[a], attrs[a]
        b_row[:4], b_row[4:] = clip[b], attrs[b]
        t0, t1 = 0.0, 1.0
        visible = True
        for plane in range(PLANES):
            da = plane_distance(plane, a_row, guard[0], guard[1])
            db = plane_distance(plane, b_row, guard[0], guard[1])
            if da < 0.0 and db < 0.0:
                visible = False
                break
            if da < 0.0:
                t0 = max(t0, da / (da - db))
            elif db < 0.0:
                t1 = min(t1, da / (da - db))
        keep[m] = visible and t0 < t1
        if not keep[m]:
            continue
        ends = (a, b)
        for e in range(2):
            t = t0 if e == 0 else t1
            if t == float(e):
                out[s, e] = ends[e]
                continue
            r = new_rows[added]
            for k in range(width):
                r[k] = a_row[k] + t * (b_row[k] - a_row[k])
            new_fx[added], new_fy[added], new_z[added], new_q[added] = to_window(
                r[0], r[1], r[2], r[3], viewport, depth_range)
            out[s, e] = n0 + added
            added += 1
    return added
