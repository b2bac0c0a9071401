"""Line segments: clipping, then the diamond-exit rule, tile-parallel.

OpenGL's rule (2.1 spec, section 3.4.1): a segment from a to b produces the fragment of pixel f
when the segment, shifted by (-eps, -eps^2), meets the diamond |x - xf| + |y - yf| < 1/2 around
f's centre, except when its shifted end b lies inside that diamond. In every column (x-major
segments) or row (y-major) there is one candidate diamond, the one the line crosses on the
centre line; the shift decides exact ties, evaluated symbolically on the fixed-point grid.
A wider line (its width rounded to the nearest integer W >= 2) covers, in each column (row) the
rule picks, the W pixels whose centres lie in [v - W/2, v + W/2) about the segment's minor
coordinate v there, as llvmpipe's parallelogram does. Colours and other attributes are
interpolated perspective-correctly along the segment, depth linearly.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from . import fragment as F
from .binning import TILE, bin_boxes, clamped_boxes
from .clip import clip_segments
from .framebuffer import Framebuffer, quantize_depth
from .fragment import blend_color, depth_passes, plain, write_fragment
from .pipeline import (AOVInputs, Targets, Vertices, clip_array, colors_array, fragment_config,
                       index_array, make_vertices, targets)
from .setup import HALF, OC_CLIP, OC_FRUSTUM, SUBPIXEL, pixel_span
from .state import RasterError, RasterState


@njit(cache=True, inline="always")
def in_diamond(dx: int, dy: int) -> bool:
    """Whether a point at fixed-point offset (dx, dy) from a pixel centre, shifted by
    (-eps, -eps^2), lies inside the centre's diamond."""
    s = abs(dx) + abs(dy)
    return s < HALF or (s == HALF and dx > 0)


@njit(cache=True, inline="always")
def _rasterize(s: int, x0: int, y0: int, x1: int, y1: int, segments: np.ndarray,
               facing: np.ndarray, provoking: np.ndarray, z_offset: np.ndarray, width: int,
               fx: np.ndarray, fy: np.ndarray, z: np.ndarray, q: np.ndarray, attrs: np.ndarray,
               cfg: np.ndarray, color: np.ndarray, depth: np.ndarray, ids: np.ndarray,
               normals: np.ndarray, terms: np.ndarray, eye_depth: np.ndarray,
               lights: np.ndarray, material: np.ndarray, ambient: np.ndarray,
               viewer: np.ndarray, visibility: np.ndarray, alpha: float, scratch: np.ndarray,
               rgb: np.ndarray) -> None:
    """Rasterize segment s over the pixels [x0, x1] x [y0, y1]."""
    a, b = segments[s, 0], segments[s, 1]
    ax, ay, bx, by = fx[a], fy[a], fx[b], fy[b]
    dx, dy = bx - ax, by - ay
    if dx == 0 and dy == 0:
        return
    x_major = abs(dx) >= abs(dy)
    if x_major:
        ua, va, ub, vb, lo, hi, minor_lo, minor_hi = ax, ay, bx, by, x0, x1, y0, y1
    else:
        ua, va, ub, vb, lo, hi, minor_lo, minor_hi = ay, ax, by, bx, y0, y1, x0, x1
    if ua <= ub:
        ul, vl, du, dv = ua, va, ub - ua, vb - va
    else:
        ul, vl, du, dv = ub, vb, ua - ub, va - vb
    first, last = pixel_span(min(ua, ub), max(ua, ub))
    first, last = max(first - 1, lo), min(last + 1, hi)
    den = du * SUBPIXEL
    length2 = float(dx) * dx + float(dy) * dy
    func, write_depth, simple = cfg[F.F_DEPTH_FUNC], cfg[F.F_DEPTH_MASK] == 1, plain(cfg)
    for i in range(first, last + 1):
        uc = i * SUBPIXEL + HALF
        num = vl * du + (uc - ul) * dv
        j = num // den
        if num == j * den and not (x_major and dv > 0):
            j -= 1
        vc = j * SUBPIXEL + HALF
        cx, cy = (uc, vc) if x_major else (vc, uc)
        crosses = min(ua, ub) <= uc < max(ua, ub)
        if not (crosses or in_diamond(ax - cx, ay - cy)) or in_diamond(bx - cx, by - cy):
            continue
        t = min(max(((cx - ax) * float(dx) + (cy - ay) * float(dy)) / length2, 0.0), 1.0)
        zq = quantize_depth(z[a] + t * (z[b] - z[a]) + z_offset[s])
        w0, w1 = (1.0 - t) * q[a], t * q[b]
        norm = 1.0 / (w0 + w1)
        w0, w1 = w0 * norm, w1 * norm
        # the lowest pixel with centre >= v - W/2: ceil(num / den - W/2 - 1/2), exactly
        low = j if width == 1 else -(((width + 1) * den - 2 * num) // (2 * den))
        for k in range(width):
            m = low + k
            if m < minor_lo or m > minor_hi:
                continue
            px, py = (i, m) if x_major else (m, i)
            if depth_passes(func, zq, depth[py, px]):
                if write_depth:
                    depth[py, px] = zq
                if simple:
                    blend_color(px, py, a, b, b, w0, w1, 0.0, facing[s], provoking[s], attrs,
                                cfg, color)
                else:
                    write_fragment(px, py, a, b, b, w0, w1, 0.0, facing[s], provoking[s],
                                   attrs, cfg, color, ids, normals, terms, eye_depth, lights,
                                   material, ambient, viewer, visibility, alpha, scratch, rgb)


@njit(cache=True, parallel=True)
def _raster(bin_start: np.ndarray, items: np.ndarray, worker_start: np.ndarray,
            worker_tiles: np.ndarray, tiles_x: int, box: np.ndarray, segments: np.ndarray,
            facing: np.ndarray, provoking: np.ndarray, z_offset: np.ndarray, width: int,
            fx: np.ndarray, fy: np.ndarray, z: np.ndarray, q: np.ndarray, attrs: np.ndarray,
            cfg: np.ndarray, color: np.ndarray, depth: np.ndarray, ids: np.ndarray,
            normals: np.ndarray, terms: np.ndarray, eye_depth: np.ndarray, lights: np.ndarray,
            material: np.ndarray, ambient: np.ndarray, viewer: np.ndarray,
            visibility: np.ndarray, alpha: float) -> None:
    for k in prange(worker_start.shape[0] - 1):
        scratch = np.empty((4, 3))
        rgb = np.empty(3)
        for i in range(worker_start[k], worker_start[k + 1]):
            tile = worker_tiles[i]
            tx, ty = (tile % tiles_x) * TILE, (tile // tiles_x) * TILE
            for j in range(bin_start[tile], bin_start[tile + 1]):
                s = items[j]
                x0, y0 = max(box[s, 0], tx), max(box[s, 1], ty)
                x1, y1 = min(box[s, 2], tx + TILE - 1), min(box[s, 3], ty + TILE - 1)
                if x0 <= x1 and y0 <= y1:
                    _rasterize(s, x0, y0, x1, y1, segments, facing, provoking, z_offset, width,
                               fx, fy, z, q, attrs, cfg, color, depth, ids, normals, terms,
                               eye_depth, lights, material, ambient, viewer, visibility, alpha,
                               scratch, rgb)


def raster_segments(fb: Framebuffer, state: RasterState, vertices: Vertices,
                    segments: np.ndarray, facing: np.ndarray, provoking: np.ndarray,
                    z_offset: np.ndarray, cfg: np.ndarray, out: Targets) -> None:
    """Rasterize clipped segments (S, 2) of vertex rows with the state's line width."""
    bounds = state.pixel_bounds(fb.width, fb.height)
    if bounds[2] < bounds[0] or bounds[3] < bounds[1] or not len(segments):
        return
    width = max(1, int(np.floor(state.line_width + 0.5)))
    x, y = vertices.fx[segments], vertices.fy[segments]
    reach = 2 + width // 2
    box = clamped_boxes(x.min(axis=1) // SUBPIXEL - reach, y.min(axis=1) // SUBPIXEL - reach,
                        x.max(axis=1) // SUBPIXEL + reach, y.max(axis=1) // SUBPIXEL + reach,
                        bounds)
    bins = bin_boxes(fb.scratch, box, fb.width, fb.height)
    _raster(bins.start, bins.items, bins.worker_start, bins.worker_tiles, bins.tiles_x, box,
            np.ascontiguousarray(segments), np.ascontiguousarray(facing, dtype=np.int8),
            np.ascontiguousarray(provoking, dtype=np.int64),
            np.ascontiguousarray(z_offset, dtype=np.float64), width, vertices.fx, vertices.fy,
            vertices.z, vertices.q, vertices.attrs, cfg, *out.arrays())


def draw_lines(fb: Framebuffer, state: RasterState, clip: np.ndarray, colors: np.ndarray,
               segments: np.ndarray, *, flat: bool = False, provoking: np.ndarray | None = None,
               aovs: AOVInputs | None = None) -> None:
    """Draw segments (S, 2) of vertices with clip coordinates (N, 4) and colours (N, 4 or 3).

    Segments are clipped to the view volume and drawn with `state.line_width`, depth-tested.
    With `flat`, a segment takes the colour of vertex `provoking[s]` (default its second vertex,
    as OpenGL's).
    """
    clip = clip_array(clip)
    n = len(clip)
    segs = index_array(segments, "segments", 2, n)
    rgba = colors_array(colors, "colors", n)
    if provoking is None:
        provoking = segs[:, 1].copy()
    else:
        provoking = index_array(np.asarray(provoking).reshape(-1, 1), "provoking", 1, n)[:, 0]
        if len(provoking) != len(segs):
            raise RasterError(f"provoking has {len(provoking)} entries for {len(segs)} segments")
    cfg, columns = fragment_config(state, n, [(F.F_COL_FRONT, rgba)], None, aovs, fb, flat, False)
    vertices = make_vertices(fb, state, clip, columns)
    ca, cb = vertices.codes[segs[:, 0]], vertices.codes[segs[:, 1]]
    keep = (ca & cb & OC_FRUSTUM) == 0
    candidates = np.flatnonzero(keep & (((ca | cb) & OC_CLIP) != 0))
    if len(candidates):
        rows, nfx, nfy, nz, nq = vertices.new_vertex_buffers(2 * len(candidates))
        visible = np.empty(len(candidates), dtype=np.bool_)
        segs = segs.copy()
        added = clip_segments(candidates, segs, vertices.clip, vertices.attrs, vertices.guard,
                              vertices.viewport, vertices.depth_range, rows, nfx, nfy, nz, nq,
                              segs, visible)
        vertices.append(rows[:added], nfx[:added], nfy[:added], nz[:added], nq[:added])
        keep[candidates] = visible
    segs, provoking = segs[keep], provoking[keep]
    raster_segments(fb, state, vertices, segs, np.zeros(len(segs), dtype=np.int8), provoking,
                    np.zeros(len(segs)), cfg, targets(fb, None))
