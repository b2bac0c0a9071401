"""Line segments: clipping, then llvmpipe's end-pixel rule and parallelogram, tile-parallel.

llvmpipe (Mesa 22.3, lp_setup_line.c) approximates OpenGL's diamond-exit rule, and lines here
follow llvmpipe pixel for pixel. For each end, from its unsnapped window position, it decides
whether the pixel holding the end is drawn. With (a, b) the end's offsets from that pixel's
centre along the major and minor axis, the start pixel is drawn when |a| + |b| < 1/2; else not
when the segment moves away from the pixel's centre line (the sign of a); else when it heads
towards the centre (the sign of b); else when the height at which it is estimated to cross the
centre line, frac(v) + a dv/du, lies within the pixel (`draws_start`). The end pixel follows the
mirror image of those tests (`draws_end`). Where a decision differs from what the plain
segment covers, the end moves along the segment to the pixel's edge (`end_shift`). llvmpipe
takes a last end exactly on its pixel's centre line, approached from the left (x-major) or from
below (y-major), to cover the pixel, which the parallelogram's right or top edge does not own:
that pixel is never drawn, and the end may move half a pixel back with no change of pixels. The
moved ends, snapped to the 8-bit sub-pixel grid, nudge the slope a little.

The segment between the moved ends, widened along the minor axis by W/2 on each side (W the
width rounded to the nearest integer >= 1), is a parallelogram. It is drawn with the triangles'
fill rule: a centre on an edge belongs to it when the edge is a left or bottom edge. In each
column (row, for y-major segments) it covers the W pixels whose centres lie within W/2 of the
segment's minor coordinate v there: [v - W/2, v + W/2), except for rising x-major segments,
where it is (v - W/2, v + W/2]. Moved ends that cross over (a segment shorter than a pixel) cover
nothing. llvmpipe works in framebuffer rows, top row first, so the rule sees window y flipped
(it is evaluated on (x, -y)). It sees the float32 window coordinates of its vertex stage
(`window_ends` computes them so), and ties such as ends on pixel centres and edges or
45-degree diagonals resolve as in Mesa.

Colours and other attributes are interpolated perspective-correctly along the major axis only
(llvmpipe's wide-line formula). An end pixel whose centre lies beyond the segment gets the
extrapolated value, and the colour is then clamped to [0, 1] as the colour buffer does. Depth is
interpolated linearly in the same way.

Against Mesa, 4800 of 4800 random segments (widths 1 to 5.5, in a 128 x 128 window) cover the
same pixels with colours within 1/255. When the viewport is not a power of two, Mesa's float32
vertex transform (matrices and all) moves an end that sits on a tie slightly off it; shadelab.gl
computes its clip coordinates in float32 as Mesa does, which resolves most such ends alike
(97-98 % of random segments at 96 x 96 and 160 x 160), not all.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from . import fragment as F
from .binning import bin_boxes, clamped_boxes, tile_cut
from .clip import VIEWPORT, clip_segments
from .framebuffer import Framebuffer, quantize_depth
from .fragment import blend_color, depth_passes, plain, write_fragment
from .pipeline import (AOVInputs, Targets, Vertices, clip_array, colors_array, fragment_config,
                       index_array, make_vertices, targets)
from .setup import HALF, OC_CLIP, OC_FRUSTUM, SUBPIXEL, pixel_span
from .state import RasterError, RasterState


@njit(cache=True, inline="always")
def draws_start(a: float, b: float, frac_v: float, du: float, dv: float, sigma: float) -> bool:
    """Whether llvmpipe draws the pixel a segment starts in: (a, b) the start's offsets from the
    pixel centre along the major and minor axis, frac_v the fraction of its minor coordinate,
    (du, dv) the segment's direction; sigma 1 for x-major, -1 for y-major segments, whose sign
    tests llvmpipe mirrors (in its y-down frame)."""
    if abs(a) + abs(b) < 0.5:
        return True
    if (sigma * a >= 0) == (sigma * du >= 0):
        return False
    if (sigma * b <= 0) != (sigma * dv <= 0):
        return True
    crossing = frac_v + a * (dv / du)
    return 0.0 < crossing < 1.0


@njit(cache=True, inline="always")
def draws_end(a: float, b: float, frac_v: float, du: float, dv: float, sigma: float) -> bool:
    """Whether llvmpipe draws the pixel a segment ends in, the counterpart of draws_start; for
    y-major segments the crossing test includes 0."""
    if abs(a) + abs(b) < 0.5:
        return False
    if (sigma * a >= 0) != (sigma * du >= 0):
        return False
    if (sigma * b <= 0) == (sigma * dv <= 0):
        return True
    crossing = frac_v + a * (dv / du)
    return (crossing >= 0.0 if sigma < 0 else crossing > 0.0) and crossing < 1.0


@njit(cache=True, inline="always")
def end_shift(a: float, du: float) -> float:
    """How far along the major axis llvmpipe moves an end at offset a from its pixel centre to
    change whether that pixel is drawn: to the pixel's edge facing against the direction du."""
    return -a - 0.5 if du > 0 else -a + 0.5


@njit(cache=True, inline="always")
def snap(v: float) -> int:
    """A window coordinate on the fixed-point grid, rounded to nearest (halves up)."""
    return int(math.floor(v * SUBPIXEL + 0.5))


@njit(cache=True, inline="always")
def parallelogram(ax: float, ay: float, bx: float, by: float
                  ) -> tuple[bool, bool, int, int, int, int]:
    """The axis of llvmpipe's parallelogram for the segment (ax, ay) -> (bx, by) in window
    coordinates: whether it covers anything, whether it is x-major, and the fixed-point major
    and minor coordinates (u, v along GL's window axes) of its moved ends, lower u first."""
    ay, by = -ay, -by            # llvmpipe's frame: framebuffer rows, y down
    x_major = abs(bx - ax) >= abs(by - ay)
    if x_major:
        u1, v1, u2, v2, sigma = ax, ay, bx, by, 1.0
    else:
        u1, v1, u2, v2, sigma = ay, ax, by, bx, -1.0
    du, dv = u2 - u1, v2 - v1
    a1, b1 = u1 - math.floor(u1) - 0.5, v1 - math.floor(v1) - 0.5
    a2, b2 = u2 - math.floor(u2) - 0.5, v2 - math.floor(v2) - 0.5
    if b2 == -0.5 and dv > 0:    # llvmpipe: on a pixel boundary reached with growing v, the
        b2 = 0.5                 # end counts as at the top of the pixel before
    start = draws_start(a1, b1, v1 - math.floor(v1), du, dv, sigma)
    end = draws_end(a2, b2, v2 - math.floor(v2), du, dv, sigma)
    # what the unmoved segment covers, as llvmpipe judges it (see the module docstring)
    covers_start = (sigma * a1 <= 0) != (sigma * du <= 0)
    covers_end = ((sigma * a2 >= 0) == (sigma * du >= 0)) or a2 == 0
    s1 = end_shift(a1, du) if start != covers_start else 0.0
    s2 = end_shift(a2, du) if end != covers_end else 0.0
    slope = dv / du
    su, sv = (1, -1) if x_major else (-1, 1)      # back to GL's axes
    p1u, p1v = su * snap(u1 + s1), sv * snap(v1 + s1 * slope)
    p2u, p2v = su * snap(u2 + s2), sv * snap(v2 + s2 * slope)
    if su * du < 0:
        p1u, p1v, p2u, p2v = p2u, p2v, p1u, p1v
    return p1u < p2u, x_major, p1u, p1v, p2u, p2v


@njit(cache=True, inline="always")
def owns(pu: int, pv: int, qu: int, qv: int, cu: int, cv: int, x_major: bool) -> bool:
    """Whether the centre (cu, cv) lies inside the edge p -> q of a counter-clockwise polygon
    (in GL window axes), or on it and the edge is a left or bottom edge (the triangles' rule);
    points are (major, minor) coordinates."""
    px, py, qx, qy, cx, cy = (pu, pv, qu, qv, cu, cv) if x_major else (pv, pu, qv, qu, cv, cu)
    dx, dy = qx - px, qy - py
    e = dx * (cy - py) - dy * (cx - px)
    return e > 0 or (e == 0 and (dy < 0 or (dy == 0 and dx > 0)))


@njit(cache=True, inline="always")
def covers(cu: int, cv: int, ul: int, vl: int, uh: int, vh: int, half: int,
           x_major: bool) -> bool:
    """Whether the parallelogram with major ends ul < uh, minor centres vl, vh and half-width
    `half` (negated for y-major, which keeps the corners counter-clockwise) holds a centre."""
    return (owns(uh, vh + half, ul, vl + half, cu, cv, x_major)
            and owns(ul, vl + half, ul, vl - half, cu, cv, x_major)
            and owns(ul, vl - half, uh, vh - half, cu, cv, x_major)
            and owns(uh, vh - half, uh, vh + half, cu, cv, x_major))


@njit(cache=True, inline="always")
def clamp_color(color: np.ndarray, x: int, y: int) -> None:
    """Clamp a pixel's colour to [0, 1], as the colour buffer does with extrapolated colours."""
    for k in range(4):
        color[y, x, k] = min(max(color[y, x, k], 0.0), 1.0)


@njit(cache=True, inline="always")
def _rasterize(s: int, x0: int, y0: int, x1: int, y1: int, segments: np.ndarray,
               ends: np.ndarray, facing: np.ndarray, provoking: np.ndarray,
               z_offset: np.ndarray, width: int, z: np.ndarray, q: np.ndarray,
               attrs: np.ndarray, cfg: np.ndarray, color: np.ndarray, depth: np.ndarray,
               ids: np.ndarray, normals: np.ndarray, terms: np.ndarray, eye_depth: np.ndarray,
               lights: np.ndarray, material: np.ndarray, ambient: np.ndarray,
               viewer: np.ndarray, visibility: np.ndarray, alpha: float, scratch: np.ndarray,
               rgb: np.ndarray) -> None:
    """Rasterize segment s over the pixels [x0, x1] x [y0, y1]."""
    a, b = segments[s, 0], segments[s, 1]
    ax, ay, bx, by = ends[s, 0], ends[s, 1], ends[s, 2], ends[s, 3]
    if ax == bx and ay == by:
        return
    drawn, x_major, ul, vl, uh, vh = parallelogram(ax, ay, bx, by)
    if not drawn:
        return
    if x_major:
        lo, hi, minor_lo, minor_hi, ua, ub, half = x0, x1, y0, y1, ax, bx, width * HALF
    else:
        lo, hi, minor_lo, minor_hi, ua, ub, half = y0, y1, x0, x1, ay, by, -width * HALF
    first, last = pixel_span(ul, uh)
    du, dv = uh - ul, vh - vl
    func, write_depth, simple = cfg[F.F_DEPTH_FUNC], cfg[F.F_DEPTH_MASK] == 1, plain(cfg)
    for i in range(max(first, lo), min(last, hi) + 1):
        uc = i * SUBPIXEL + HALF
        # the lowest pixel whose centre may lie above the lower long edge
        low = ((vl - width * HALF - HALF) * du + (uc - ul) * dv) // (SUBPIXEL * du)
        t = ((i + 0.5) - ua) / (ub - ua)
        zq = quantize_depth(z[a] + t * (z[b] - z[a]) + z_offset[s])
        w0, w1 = (1.0 - t) * q[a], t * q[b]
        norm = 1.0 / (w0 + w1)
        w0, w1 = w0 * norm, w1 * norm
        for m in range(max(low, minor_lo), min(low + width + 1, minor_hi) + 1):
            if not covers(uc, m * SUBPIXEL + HALF, ul, vl, uh, vh, half, x_major):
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
                if t < 0.0 or t > 1.0:
                    clamp_color(color, px, py)


@njit(cache=True, parallel=True)
def _raster(bin_start: np.ndarray, items: np.ndarray, worker_start: np.ndarray,
            worker_tiles: np.ndarray, tiles_x: int, box: np.ndarray, segments: np.ndarray,
            ends: np.ndarray, facing: np.ndarray, provoking: np.ndarray, z_offset: np.ndarray,
            width: int, z: np.ndarray, q: np.ndarray, attrs: np.ndarray, cfg: np.ndarray,
            color: np.ndarray, depth: np.ndarray, ids: np.ndarray, normals: np.ndarray,
            terms: np.ndarray, eye_depth: np.ndarray, lights: np.ndarray,
            material: np.ndarray, ambient: np.ndarray, viewer: np.ndarray,
            visibility: np.ndarray, alpha: float) -> None:
    for k in prange(worker_start.shape[0] - 1):
        scratch = np.empty((4, 3))
        rgb = np.empty(3)
        for i in range(worker_start[k], worker_start[k + 1]):
            tile = worker_tiles[i]
            for j in range(bin_start[tile], bin_start[tile + 1]):
                s = items[j]
                x0, y0, x1, y1 = tile_cut(box, s, tile, tiles_x)
                if x0 <= x1 and y0 <= y1:
                    _rasterize(s, x0, y0, x1, y1, segments, ends, facing, provoking, z_offset,
                               width, z, q, attrs, cfg, color, depth, ids, normals, terms,
                               eye_depth, lights, material, ambient, viewer, visibility, alpha,
                               scratch, rgb)


def window_ends(vertices: Vertices, segments: np.ndarray, height: int) -> np.ndarray:
    """Unsnapped window coordinates (S, 4: ax, ay, bx, by) of the segments' ends, for the
    end-pixel decisions. Computed in float32 as llvmpipe's vertex stage does, x / w times the
    viewport's scale plus its offset, y into framebuffer rows (top first) of a buffer `height`
    high, since the decisions and the major axis of a diagonal depend on the last bits."""
    clip = vertices.clip[segments].astype(np.float32)
    inv_w = np.float32(1.0) / clip[..., 3]
    vx, vy, vw, vh = vertices.viewport
    scale = np.array([vw / 2, -vh / 2], dtype=np.float32)
    offset = np.array([vx + vw / 2, height - vy - vh / 2], dtype=np.float32)
    window = (clip[..., :2] * inv_w[..., None] * scale + offset).astype(np.float64)
    window[..., 1] = height - window[..., 1]
    return np.ascontiguousarray(window.reshape(-1, 4))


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
            np.ascontiguousarray(segments), window_ends(vertices, segments, fb.height),
            np.ascontiguousarray(facing, dtype=np.int8),
            np.ascontiguousarray(provoking, dtype=np.int64),
            np.ascontiguousarray(z_offset, dtype=np.float64), width, vertices.z, vertices.q,
            vertices.attrs, cfg, *out.arrays())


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
    segs, keep = clip_to_view(vertices, segs)
    raster_segments(fb, state, vertices, segs, np.zeros(len(segs), dtype=np.int8),
                    provoking[keep], np.zeros(len(segs)), cfg, targets(fb, None))


def clip_to_view(vertices: Vertices, segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The segments (S, 2) cut to the view volume, the viewport's sides included (not the
    guard band, unlike triangles: llvmpipe clips lines there, which decides where a wide line
    leaving the window ends), with the vertices clipping makes appended to `vertices`; and the
    mask (S,) of the segments kept, for their other per-segment arrays."""
    ca, cb = vertices.codes[segments[:, 0]], vertices.codes[segments[:, 1]]
    keep = (ca & cb & OC_FRUSTUM) == 0
    candidates = np.flatnonzero(keep & (((ca | cb) & (OC_CLIP | OC_FRUSTUM)) != 0))
    if len(candidates):
        rows, nfx, nfy, nz, nq = vertices.new_vertex_buffers(2 * len(candidates))
        visible = np.empty(len(candidates), dtype=np.bool_)
        segments = segments.copy()
        added = clip_segments(candidates, segments, vertices.clip, vertices.attrs, VIEWPORT,
                              vertices.viewport, vertices.depth_range, rows, nfx, nfy, nz, nq,
                              segments, visible)
        vertices.append(rows[:added], nfx[:added], nfy[:added], nz[:added], nq[:added])
        keep[candidates] = visible
    return segments[keep], keep
