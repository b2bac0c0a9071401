"""Points: OpenGL's non-antialiased square points, tile-parallel.

A point whose vertex lies outside the view volume is discarded (OpenGL clips points by their
position). Size s = round(point_size) (at least 1) covers the s x s pixels starting at
floor(x + 1/2 - s/2), floor(y + 1/2 - s/2): centred on the pixel holding the point for odd s,
on the nearest pixel corner for even s.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from . import fragment as F
from .binning import bin_boxes, clamped_boxes, tile_cut
from .framebuffer import Framebuffer, quantize_depth
from .fragment import blend_color, depth_passes, plain, write_fragment
from .pipeline import (AOVInputs, Targets, Vertices, clip_array, colors_array, fragment_config,
                       index_array, make_vertices, targets)
from .setup import HALF, OC_CLIP, OC_FRUSTUM, SUBPIXEL
from .state import RasterState


@njit(cache=True, parallel=True)
def _raster(bin_start: np.ndarray, items: np.ndarray, worker_start: np.ndarray,
            worker_tiles: np.ndarray, tiles_x: int, box: np.ndarray, points: np.ndarray,
            facing: np.ndarray, provoking: np.ndarray, z_offset: np.ndarray, z: np.ndarray,
            attrs: np.ndarray, cfg: np.ndarray, color: np.ndarray, depth: np.ndarray,
            ids: np.ndarray, normals: np.ndarray, terms: np.ndarray, eye_depth: np.ndarray,
            lights: np.ndarray, material: np.ndarray, ambient: np.ndarray,
            viewer: np.ndarray, visibility: np.ndarray, alpha: float) -> None:
    func, write_depth, simple = cfg[F.F_DEPTH_FUNC], cfg[F.F_DEPTH_MASK] == 1, plain(cfg)
    for k in prange(worker_start.shape[0] - 1):
        scratch = np.empty((4, 3))
        rgb = np.empty(3)
        for i in range(worker_start[k], worker_start[k + 1]):
            tile = worker_tiles[i]
            for j in range(bin_start[tile], bin_start[tile + 1]):
                p = items[j]
                v = points[p]
                zq = quantize_depth(z[v] + z_offset[p])
                x0, y0, x1, y1 = tile_cut(box, p, tile, tiles_x)
                for y in range(y0, y1 + 1):
                    for x in range(x0, x1 + 1):
                        if depth_passes(func, zq, depth[y, x]):
                            if write_depth:
                                depth[y, x] = zq
                            if simple:
                                blend_color(x, y, v, v, v, 1.0, 0.0, 0.0, facing[p],
                                            provoking[p], attrs, cfg, color)
                            else:
                                write_fragment(x, y, v, v, v, 1.0, 0.0, 0.0, facing[p],
                                               provoking[p], attrs, cfg, color, ids, normals,
                                               terms, eye_depth, lights, material, ambient,
                                               viewer, visibility, alpha, scratch, rgb)


def raster_points(fb: Framebuffer, state: RasterState, vertices: Vertices, points: np.ndarray,
                  facing: np.ndarray, provoking: np.ndarray, z_offset: np.ndarray,
                  cfg: np.ndarray, out: Targets) -> None:
    """Rasterize points at vertex rows `points` (P,) inside the view volume."""
    bounds = state.pixel_bounds(fb.width, fb.height)
    inside = (vertices.codes[points] & (OC_FRUSTUM | OC_CLIP)) == 0
    points, facing, provoking = points[inside], facing[inside], provoking[inside]
    z_offset = z_offset[inside]
    if bounds[2] < bounds[0] or bounds[3] < bounds[1] or not len(points):
        return
    size = max(1, int(np.ceil(state.point_size - 0.5)))  # halves round down, as in llvmpipe
    x0 = (vertices.fx[points] + HALF - size * HALF) // SUBPIXEL
    y0 = (vertices.fy[points] + HALF - size * HALF) // SUBPIXEL
    box = clamped_boxes(x0, y0, x0 + size - 1, y0 + size - 1, bounds)
    bins = bin_boxes(fb.scratch, box, fb.width, fb.height)
    _raster(bins.start, bins.items, bins.worker_start, bins.worker_tiles, bins.tiles_x, box,
            np.ascontiguousarray(points, dtype=np.int64),
            np.ascontiguousarray(facing, dtype=np.int8),
            np.ascontiguousarray(provoking, dtype=np.int64),
            np.ascontiguousarray(z_offset, dtype=np.float64), vertices.z, vertices.attrs, cfg,
            *out.arrays())


def draw_points(fb: Framebuffer, state: RasterState, clip: np.ndarray, colors: np.ndarray,
                indices: np.ndarray | None = None, *, aovs: AOVInputs | None = None) -> None:
    """Draw the vertices `indices` (default all) of clip coordinates (N, 4) as points of
    `state.point_size`, with colours (N, 4 or 3)."""
    clip = clip_array(clip)
    n = len(clip)
    idx = np.arange(n) if indices is None else \
        index_array(np.asarray(indices).reshape(-1, 1), "indices", 1, n)[:, 0]
    rgba = colors_array(colors, "colors", n)
    cfg, columns = fragment_config(state, n, [(F.F_COL_FRONT, rgba)], None, aovs, fb, True, False)
    vertices = make_vertices(fb, state, clip, columns)
    raster_points(fb, state, vertices, idx, np.zeros(len(idx), dtype=np.int8), idx,
                  np.zeros(len(idx)), cfg, targets(fb, None))
