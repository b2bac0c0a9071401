"""Triangles: clipping, facing and culling, then tile-parallel rasterization with a fill rule.

Coverage uses exact int64 edge functions on the 8-bit sub-pixel grid, sampled at pixel centres.
A centre exactly on an edge belongs to the triangle when the edge is a left edge or a bottom edge
(window y up), which is llvmpipe's rule on an OSMesa buffer: it is the top-left rule applied in
framebuffer row order (row 0 = window y = 0 first). Every pixel centre of a shared edge thus goes
to exactly one of the two triangles. Barycentric weights are the edge functions over the area
(the same integers). Depth is interpolated linearly in window space, from the first vertex so
that a constant depth stays exactly constant (as llvmpipe's plane equation), and tested before
anything else; the other attributes are interpolated perspective-correctly (weights
lambda_i / w_i).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from . import fragment as F
from .binning import chunk_count, count_pieces, make_bins, tile_cut, tile_grid
from .clip import MAX_POLYGON, VIEWPORT, clip_triangles
from .framebuffer import DEPTH_MAX, Framebuffer, quantize_depth
from .fragment import blend_color, depth_passes, plain, write_fragment
from .lines import clip_to_view, raster_segments
from .pipeline import (AOVInputs, PhongInputs, Targets, Vertices, clip_array, colors_array,
                       fragment_config, index_array, make_vertices, targets)
from .points import raster_points
from .setup import (HALF, KIND_CLIP, KIND_DRAW, OC_CLIP, OC_FRUSTUM, SUBPIXEL,
                    classify_triangles, triangle_box)
from .state import MODE_FILL, MODE_LINE, MODE_POINT, RasterError, RasterState


@dataclass(frozen=True)
class Primitives:
    """The triangles of a draw call after classification and clipping.

    Rows 0..T-1 of `triangles`, `facing`, `box` are the input triangles (kind says whether each
    is drawn as is, dropped, or was clipped); rows T.. are the pieces clipping made, piece j
    coming from input triangle `source[j]`. `pieces_of[t]` is the clipped triangle's index m
    (-1 if none) and its pieces are j in first[m]:first[m + 1]. `box` holds the pixel boxes of
    the filled ones (x1 < x0 otherwise).
    """

    count: int
    kind: np.ndarray
    triangles: np.ndarray
    facing: np.ndarray
    box: np.ndarray
    flags: np.ndarray | None
    source: np.ndarray
    pieces_of: np.ndarray | None
    first: np.ndarray | None


@njit(cache=True, inline="always")
def _rasterize(p: int, x0: int, y0: int, x1: int, y1: int, tris: np.ndarray, facing: np.ndarray,
               provoking: np.ndarray, fx: np.ndarray, fy: np.ndarray, z: np.ndarray,
               q: np.ndarray, attrs: np.ndarray, cfg: np.ndarray, z_offset: np.ndarray,
               color: np.ndarray, depth: np.ndarray, ids: np.ndarray, normals: np.ndarray,
               terms: np.ndarray, eye_depth: np.ndarray, lights: np.ndarray,
               material: np.ndarray, ambient: np.ndarray, viewer: np.ndarray,
               visibility: np.ndarray, alpha: float, scratch: np.ndarray,
               rgb: np.ndarray) -> None:
    """Rasterize triangle p over the pixels [x0, x1] x [y0, y1]."""
    a, b, c = tris[p, 0], tris[p, 1], tris[p, 2]
    ax, ay, bx, by, cx, cy = fx[a], fy[a], fx[b], fy[b], fx[c], fy[c]
    area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    if area < 0:
        b, c = c, b
        bx, by, cx, cy = cx, cy, bx, by
        area = -area
    d0x, d0y = cx - bx, cy - by      # edge 0: b -> c, opposite a
    d1x, d1y = ax - cx, ay - cy      # edge 1: c -> a, opposite b
    d2x, d2y = bx - ax, by - ay      # edge 2: a -> b, opposite c
    px, py = x0 * SUBPIXEL + HALF, y0 * SUBPIXEL + HALF
    row0 = d0x * (py - by) - d0y * (px - bx)
    row1 = d1x * (py - cy) - d1y * (px - cx)
    row2 = d2x * (py - ay) - d2y * (px - ax)
    # Left edges (going down) and bottom edges (going right) own their pixel centres.
    bias0 = 0 if d0y < 0 or (d0y == 0 and d0x > 0) else -1
    bias1 = 0 if d1y < 0 or (d1y == 0 and d1x > 0) else -1
    bias2 = 0 if d2y < 0 or (d2y == 0 and d2x > 0) else -1
    inv = 1.0 / area
    za, dzb, dzc = z[a], z[b] - z[a], z[c] - z[a]
    qa, qb, qc = q[a], q[b], q[c]
    shift = z_offset[p] if z_offset.shape[0] > 0 else 0.0
    back = facing[p]
    prov = provoking[p] if cfg[F.F_FLAT] == 1 else a
    func, write_depth, simple = cfg[F.F_DEPTH_FUNC], cfg[F.F_DEPTH_MASK] == 1, plain(cfg)
    step0, step1, step2 = d0y * SUBPIXEL, d1y * SUBPIXEL, d2y * SUBPIXEL
    for y in range(y0, y1 + 1):
        e0, e1, e2 = row0, row1, row2
        for x in range(x0, x1 + 1):
            if (e0 + bias0) | (e1 + bias1) | (e2 + bias2) >= 0:
                l0, l1, l2 = e0 * inv, e1 * inv, e2 * inv
                zq = quantize_depth(za + l1 * dzb + l2 * dzc + shift)
                if depth_passes(func, zq, depth[y, x]):
                    if write_depth:
                        depth[y, x] = zq
                    w0, w1, w2 = l0 * qa, l1 * qb, l2 * qc
                    s = 1.0 / (w0 + w1 + w2)
                    if simple:
                        blend_color(x, y, a, b, c, w0 * s, w1 * s, w2 * s, back, prov, attrs,
                                    cfg, color)
                    else:
                        write_fragment(x, y, a, b, c, w0 * s, w1 * s, w2 * s, back, prov,
                                       attrs, cfg, color, ids, normals, terms, eye_depth,
                                       lights, material, ambient, viewer, visibility, alpha,
                                       scratch, rgb)
            e0 -= step0
            e1 -= step1
            e2 -= step2
        row0 += d0x * SUBPIXEL
        row1 += d1x * SUBPIXEL
        row2 += d2x * SUBPIXEL


@njit(cache=True, parallel=True)
def raster_triangles(bin_start: np.ndarray, items: np.ndarray, worker_start: np.ndarray,
                     worker_tiles: np.ndarray, tiles_x: int, box: np.ndarray, tris: np.ndarray,
                     facing: np.ndarray, provoking: np.ndarray, fx: np.ndarray, fy: np.ndarray,
                     z: np.ndarray, q: np.ndarray, attrs: np.ndarray, cfg: np.ndarray,
                     z_offset: np.ndarray, color: np.ndarray, depth: np.ndarray, ids: np.ndarray,
                     normals: np.ndarray, terms: np.ndarray, eye_depth: np.ndarray,
                     lights: np.ndarray, material: np.ndarray, ambient: np.ndarray,
                     viewer: np.ndarray, visibility: np.ndarray, alpha: float) -> None:
    """Each worker rasterizes its tiles, each tile's triangles in drawing order."""
    for k in prange(worker_start.shape[0] - 1):
        scratch = np.empty((4, 3))
        rgb = np.empty(3)
        for i in range(worker_start[k], worker_start[k + 1]):
            tile = worker_tiles[i]
            for j in range(bin_start[tile], bin_start[tile + 1]):
                p = items[j]
                x0, y0, x1, y1 = tile_cut(box, p, tile, tiles_x)
                if x0 <= x1 and y0 <= y1:
                    _rasterize(p, x0, y0, x1, y1, tris, facing, provoking, fx, fy, z, q, attrs,
                               cfg, z_offset, color, depth, ids, normals, terms, eye_depth, lights,
                               material, ambient, viewer, visibility, alpha, scratch, rgb)


@njit(cache=True)
def _piece_boxes(pieces: np.ndarray, facing: np.ndarray, filled: int, fx: np.ndarray,
                 fy: np.ndarray, bounds: np.ndarray, box: np.ndarray) -> None:
    for j in range(pieces.shape[0]):
        box[j, 0], box[j, 2] = 0, -1
        if filled & (1 << facing[j]):
            triangle_box(pieces[j, 0], pieces[j, 1], pieces[j, 2], fx, fy, bounds, box, j)


def _classify(fb: Framebuffer, state: RasterState, vertices: Vertices, tris: np.ndarray,
              edge_flags: np.ndarray | None) -> tuple[Primitives, np.ndarray, int]:
    """Classify, clip (near, far, guard band), cull, and count the filled triangles' tiles.

    With a polygon mode other than "fill" the triangles are clipped at the viewport's sides
    instead of the guard band, as llvmpipe's draw pipeline clips them then: the points of mode
    "point" at clip-made vertices on the window's edge and where "line" edges end depend on it.
    Returns the primitives, the per-chunk tile counts and the tiles across.
    """
    n = len(tris)
    tiles_x, tiles_y = tile_grid(fb.width, fb.height)
    counts = np.zeros((chunk_count(n), tiles_x * tiles_y), dtype=np.int64)
    kind = fb.scratch.array("kind", (n,), np.int8)
    facing = fb.scratch.array("facing", (n,), np.int8)
    box = fb.scratch.array("box", (n, 4), np.int32)
    front_ccw, cull = state.front_face == "ccw", state.cull_code()
    filled = sum(1 << f for f, mode in enumerate(state.mode_codes()) if mode == MODE_FILL)
    bounds = np.array(state.pixel_bounds(fb.width, fb.height), dtype=np.int64)
    unfilled = filled != 0b11
    clip_bits, guard = (OC_CLIP | OC_FRUSTUM, VIEWPORT) if unfilled else (OC_CLIP, vertices.guard)
    if n:
        classify_triangles(tris, vertices.fx, vertices.fy, vertices.codes, cull, front_ccw,
                           filled, clip_bits, bounds, tiles_x, kind, facing, box, counts)
    candidates = np.flatnonzero(kind == KIND_CLIP)
    flags = edge_flags
    if not len(candidates):
        return (Primitives(n, kind, tris, facing, box, flags, np.arange(0), None, None), counts,
                tiles_x)
    if flags is None:
        flags = np.ones((n, 3), dtype=np.bool_)
    m = len(candidates)
    rows, nfx, nfy, nz, nq = vertices.new_vertex_buffers(m * MAX_POLYGON)
    pieces = np.empty((m * (MAX_POLYGON - 2), 3), dtype=np.int64)
    piece_flags = np.empty((len(pieces), 3), dtype=np.bool_)
    piece_facing = np.empty(len(pieces), dtype=np.int8)
    first = np.empty(m + 1, dtype=np.int64)
    added = clip_triangles(candidates, tris, vertices.clip, vertices.attrs, flags, guard,
                           vertices.viewport, vertices.depth_range, cull, front_ccw, rows, nfx,
                           nfy, nz, nq, pieces, piece_flags, piece_facing, first)
    vertices.append(rows[:added], nfx[:added], nfy[:added], nz[:added], nq[:added])
    count = int(first[-1])
    pieces, piece_flags, piece_facing = pieces[:count], piece_flags[:count], piece_facing[:count]
    piece_box = np.empty((count, 4), dtype=np.int32)
    _piece_boxes(pieces, piece_facing, filled, vertices.fx, vertices.fy, bounds, piece_box)
    pieces_of = np.full(n, -1, dtype=np.int64)
    pieces_of[candidates] = np.arange(m)
    count_pieces(pieces_of, first, piece_box, tiles_x, counts)
    return (Primitives(n, kind, np.concatenate([tris, pieces]),
                       np.concatenate([facing, piece_facing]), np.concatenate([box, piece_box]),
                       np.concatenate([flags, piece_flags]),
                       np.repeat(candidates, np.diff(first)), pieces_of, first), counts, tiles_x)


def _offsets_of(vertices: Vertices, tris: np.ndarray, state: RasterState,
                enabled: bool) -> np.ndarray:
    """glPolygonOffset's factor * max(|dz/dx|, |dz/dy|) + units * r (r = 1 / (2^24 - 1), the
    depth buffer's resolution) for each triangle (P,); zeros unless `enabled`."""
    if not enabled or not len(tris):
        return np.zeros(len(tris))
    x = vertices.fx[tris] / SUBPIXEL
    y = vertices.fy[tris] / SUBPIXEL
    z = vertices.z[tris]
    e1x, e1y, e1z = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    e2x, e2y, e2z = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    area = e1x * e2y - e2x * e1y
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx = np.where(area != 0, (e1z * e2y - e2z * e1y) / area, 0.0)
        dzdy = np.where(area != 0, (e2z * e1x - e1z * e2x) / area, 0.0)
    return state.offset_factor * np.maximum(np.abs(dzdx), np.abs(dzdy)) + \
        state.offset_units / DEPTH_MAX


def _in_order(prims: Primitives, modes: np.ndarray, mode: int, source: np.ndarray
              ) -> np.ndarray:
    """Rows of the triangles drawn in polygon `mode`, in drawing order (pieces in place of the
    triangle they were cut from, `source` the input triangle of each row)."""
    drawn = np.concatenate([prims.kind == KIND_DRAW, np.ones(len(prims.source), dtype=np.bool_)])
    rows = np.flatnonzero(drawn & (modes[prims.facing] == mode))
    if not len(prims.source):
        return rows
    return rows[np.argsort(source[rows], kind="stable")]


def _outlines(fb: Framebuffer, state: RasterState, vertices: Vertices, prims: Primitives,
              provoking: np.ndarray, cfg: np.ndarray, out: Targets) -> None:
    """The triangles in polygon mode "line" (their flagged edges) and "point" (the vertices
    starting a flagged edge), after the filled ones."""
    modes = np.array(state.mode_codes(), dtype=np.int8)
    flags = prims.flags if prims.flags is not None else \
        np.ones((len(prims.triangles), 3), dtype=np.bool_)
    source = np.concatenate([np.arange(prims.count), prims.source])
    for mode, enabled in ((MODE_LINE, state.offset_line), (MODE_POINT, state.offset_point)):
        if not np.any(modes == mode):
            continue
        rows = _in_order(prims, modes, mode, source)
        k, e = np.nonzero(flags[rows])
        k = rows[k]
        z_offset = _offsets_of(vertices, prims.triangles[k], state, enabled)
        colour_of = provoking[source[k]] if len(provoking) else source[k]
        if mode == MODE_LINE:
            segments = np.stack([prims.triangles[k, e], prims.triangles[k, (e + 1) % 3]], axis=1)
            segments, kept = clip_to_view(vertices, segments)
            raster_segments(fb, state, vertices, segments, prims.facing[k][kept],
                            colour_of[kept], z_offset[kept], cfg, out)
        else:
            raster_points(fb, state, vertices, prims.triangles[k, e], prims.facing[k], colour_of,
                          z_offset, cfg, out)


def draw_triangles(fb: Framebuffer, state: RasterState, clip: np.ndarray,
                   front_colors: np.ndarray | None, back_colors: np.ndarray | None,
                   triangles: np.ndarray, *, flat: bool = False,
                   provoking: np.ndarray | None = None, edge_flags: np.ndarray | None = None,
                   phong: PhongInputs | None = None, aovs: AOVInputs | None = None) -> None:
    """Draw triangles (T, 3) of vertices with clip coordinates (N, 4) into `fb`.

    Colours are RGBA (or RGB) per vertex, `back_colors` those of back faces (two-sided
    lighting; None: back faces use the front colours). With `flat`, a triangle takes the colour
    of its vertex `provoking[t]` (default its last vertex, as OpenGL's GL_TRIANGLES). With
    `phong`, colours are computed per pixel instead and the colour arguments may be None.
    `edge_flags` (T, 3) says which edges (v0-v1, v1-v2, v2-v0) polygon mode "line" draws and
    which vertices mode "point" draws (default all). Filled polygons are drawn before those in
    line and point mode.
    """
    clip = clip_array(clip)
    n = len(clip)
    tris = index_array(triangles, "triangles", 3, n)
    if front_colors is None and phong is None:
        raise RasterError("draw_triangles needs front_colors unless phong inputs are given")
    front = colors_array(front_colors, "front_colors", n) if front_colors is not None else None
    back = colors_array(back_colors, "back_colors", n) if back_colors is not None else None
    if flat:
        provoking = tris[:, 2] if provoking is None else \
            index_array(np.asarray(provoking).reshape(-1, 1), "provoking", 1, n)[:, 0]
        if len(provoking) != len(tris):
            raise RasterError(f"provoking has {len(provoking)} entries for {len(tris)} triangles")
    else:
        provoking = np.zeros(0, dtype=np.int64)
    if edge_flags is not None:
        edge_flags = np.ascontiguousarray(edge_flags, dtype=np.bool_)
        if edge_flags.shape != tris.shape:
            raise RasterError(f"edge_flags has shape {edge_flags.shape}, expected {tris.shape}")
    two_sided = back is not None or (phong is not None and phong.two_sided)
    cfg, columns = fragment_config(state, n, [(F.F_COL_FRONT, front), (F.F_COL_BACK, back)],
                                   phong, aovs, fb, flat, two_sided)
    vertices = make_vertices(fb, state, clip, columns)
    prims, counts, tiles_x = _classify(fb, state, vertices, tris, edge_flags)
    bins = make_bins(fb.scratch, counts, prims.box[:prims.count], tiles_x, prims.pieces_of,
                     prims.first, prims.box[prims.count:])
    prims_provoking = provoking
    if flat and len(prims.source):
        prims_provoking = np.concatenate([provoking, provoking[prims.source]])
    out = targets(fb, phong)
    shift = _offsets_of(vertices, prims.triangles, state, True) if state.offset_fill else \
        np.zeros(0)
    if len(bins.items):
        raster_triangles(bins.start, bins.items, bins.worker_start, bins.worker_tiles,
                         bins.tiles_x, prims.box, prims.triangles, prims.facing, prims_provoking,
                         vertices.fx, vertices.fy, vertices.z, vertices.q, vertices.attrs, cfg,
                         shift, *out.arrays())
    if any(mode != "fill" for mode in state.polygon_mode):
        _outlines(fb, state, vertices, prims, provoking, cfg, out)
