"""Screen tiles: primitives binned by their pixel boxes, tiles shared out among the threads.

Each tile is rasterized by one thread only, so no two threads write the same pixel, and a tile's
bin lists its primitives in drawing order, so the depth test resolves ties as OpenGL does
(first drawn wins with "less"). Counting and filling run in parallel over contiguous chunks of
the primitives; chunk c's entries of a tile come after chunk c - 1's. A primitive that clipping
cut into pieces is replaced, in its place in the order, by its pieces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numba import njit, prange

from ..scratch import Scratch

TILE = 64
CHUNKS_PER_THREAD = 4


@dataclass(frozen=True)
class Bins:
    """Primitives per tile and the tiles each worker rasterizes.

    Tile t's primitives are items[start[t]:start[t + 1]]; worker k rasterizes the tiles
    worker_tiles[worker_start[k]:worker_start[k + 1]].
    """

    tiles_x: int
    start: np.ndarray
    items: np.ndarray
    worker_start: np.ndarray
    worker_tiles: np.ndarray


def tile_grid(width: int, height: int) -> tuple[int, int]:
    """Tiles across and down a width x height framebuffer."""
    return -(-width // TILE), -(-height // TILE)


def chunk_count(primitives: int) -> int:
    """How many contiguous chunks the primitives are counted and filled in."""
    return max(1, min(numba.get_num_threads() * CHUNKS_PER_THREAD, primitives))


@njit(cache=True, inline="always")
def count_box(box: np.ndarray, p: int, tiles_x: int, counts: np.ndarray) -> None:
    """Add primitive p's (non-empty) pixel box to the per-tile counts."""
    for ty in range(box[p, 1] // TILE, box[p, 3] // TILE + 1):
        for tx in range(box[p, 0] // TILE, box[p, 2] // TILE + 1):
            counts[ty * tiles_x + tx] += 1


@njit(cache=True, inline="always")
def tile_cut(box: np.ndarray, p: int, tile: int, tiles_x: int) -> tuple[int, int, int, int]:
    """Primitive p's pixel box (x0, y0, x1, y1) cut to tile `tile`; empty (x1 < x0 or
    y1 < y0) where the primitive's box only touches the tile's bin through another tile."""
    tx, ty = (tile % tiles_x) * TILE, (tile // tiles_x) * TILE
    return (max(box[p, 0], tx), max(box[p, 1], ty), min(box[p, 2], tx + TILE - 1),
            min(box[p, 3], ty + TILE - 1))


@njit(cache=True, inline="always")
def _add(box: np.ndarray, p: int, item: int, tiles_x: int, position: np.ndarray,
         items: np.ndarray) -> None:
    for ty in range(box[p, 1] // TILE, box[p, 3] // TILE + 1):
        for tx in range(box[p, 0] // TILE, box[p, 2] // TILE + 1):
            tile = ty * tiles_x + tx
            items[position[tile]] = item
            position[tile] += 1


@njit(cache=True, parallel=True)
def count_bins(box: np.ndarray, tiles_x: int, counts: np.ndarray) -> None:
    """Per chunk of primitives, how many non-empty boxes (x1 >= x0) touch each tile."""
    chunks, n = counts.shape[0], box.shape[0]
    for c in prange(chunks):
        for p in range(n * c // chunks, n * (c + 1) // chunks):
            if box[p, 2] >= box[p, 0]:
                count_box(box, p, tiles_x, counts[c])


@njit(cache=True)
def count_pieces(pieces_of: np.ndarray, first: np.ndarray, piece_box: np.ndarray,
                 tiles_x: int, counts: np.ndarray) -> None:
    """Add the pieces of clipped primitives to the counts of their primitive's chunk."""
    chunks, n = counts.shape[0], pieces_of.shape[0]
    for c in range(chunks):
        for p in range(n * c // chunks, n * (c + 1) // chunks):
            m = pieces_of[p]
            if m >= 0:
                for j in range(first[m], first[m + 1]):
                    if piece_box[j, 2] >= piece_box[j, 0]:
                        count_box(piece_box, j, tiles_x, counts[c])


@njit(cache=True, parallel=True)
def _fill(box: np.ndarray, pieces_of: np.ndarray, first: np.ndarray, piece_box: np.ndarray,
          tiles_x: int, offsets: np.ndarray, items: np.ndarray) -> None:
    chunks, n = offsets.shape[0], box.shape[0]
    has_pieces = pieces_of.shape[0] == n
    for c in prange(chunks):
        position = offsets[c].copy()
        for p in range(n * c // chunks, n * (c + 1) // chunks):
            if has_pieces and pieces_of[p] >= 0:
                m = pieces_of[p]
                for j in range(first[m], first[m + 1]):
                    if piece_box[j, 2] >= piece_box[j, 0]:
                        _add(piece_box, j, n + j, tiles_x, position, items)
            elif box[p, 2] >= box[p, 0]:
                _add(box, p, p, tiles_x, position, items)


@njit(cache=True)
def _schedule(cost: np.ndarray, order: np.ndarray, workers: int) -> tuple[np.ndarray, np.ndarray]:
    """Longest-processing-time-first: tiles in `order` (busiest first), each to the least
    loaded worker; tiles without cost are left out."""
    load = np.zeros(workers)
    owner = np.full(cost.shape[0], -1, dtype=np.int64)
    for t in order:
        if cost[t] <= 0:
            break
        k = 0
        for w in range(1, workers):
            if load[w] < load[k]:
                k = w
        owner[t] = k
        load[k] += cost[t]
    start = np.zeros(workers + 1, dtype=np.int64)
    for t in range(cost.shape[0]):
        if owner[t] >= 0:
            start[owner[t] + 1] += 1
    for k in range(workers):
        start[k + 1] += start[k]
    tiles = np.empty(start[workers], dtype=np.int64)
    fill = start[:workers].copy()
    for t in range(cost.shape[0]):
        if owner[t] >= 0:
            tiles[fill[owner[t]]] = t
            fill[owner[t]] += 1
    return start, tiles


def make_bins(scratch: Scratch, counts: np.ndarray, box: np.ndarray, tiles_x: int,
              pieces_of: np.ndarray | None = None, first: np.ndarray | None = None,
              piece_box: np.ndarray | None = None) -> Bins:
    """Fill the bins from per-chunk tile counts (chunks, tiles) of the boxes (P, 4) and, for
    primitives with pieces_of[p] = m >= 0, of their pieces first[m]:first[m + 1] (item P + j);
    the item list lives in `scratch` (the framebuffer's)."""
    per_tile = counts.sum(axis=0)
    start = np.zeros(len(per_tile) + 1, dtype=np.int64)
    np.cumsum(per_tile, out=start[1:])
    offsets = start[:-1][None, :] + np.cumsum(counts, axis=0) - counts
    items = scratch.array("bins", (int(start[-1]),), np.int64)
    if len(items):
        if pieces_of is None:
            pieces_of, first = np.zeros(0, dtype=np.int64), np.zeros(1, dtype=np.int64)
            piece_box = np.zeros((0, 4), dtype=np.int32)
        _fill(box, pieces_of, first, piece_box, tiles_x, offsets, items)
    cost = per_tile.astype(np.float64)
    worker_start, worker_tiles = _schedule(cost, np.argsort(-cost, kind="stable"),
                                           numba.get_num_threads())
    return Bins(tiles_x, start, items, worker_start, worker_tiles)


def clamped_boxes(x0: np.ndarray, y0: np.ndarray, x1: np.ndarray, y1: np.ndarray,
                  bounds: tuple[int, int, int, int]) -> np.ndarray:
    """Pixel boxes (P, 4) int32 of the inclusive ranges x0..x1, y0..y1 cut to `bounds`
    (x0, y0, x1, y1); a box left without rows is marked empty (x1 < x0) for bin_boxes."""
    box = np.stack([np.maximum(x0, bounds[0]), np.maximum(y0, bounds[1]),
                    np.minimum(x1, bounds[2]), np.minimum(y1, bounds[3])], axis=1)
    box[box[:, 1] > box[:, 3], 2] = box[box[:, 1] > box[:, 3], 0] - 1
    return np.ascontiguousarray(box, dtype=np.int32)


def bin_boxes(scratch: Scratch, box: np.ndarray, width: int, height: int) -> Bins:
    """Bin primitives by their pixel boxes (P, 4) int32 (x0, y0, x1, y1; x1 < x0: empty)."""
    tiles_x, tiles_y = tile_grid(width, height)
    counts = np.zeros((chunk_count(len(box)), tiles_x * tiles_y), dtype=np.int64)
    if len(box):
        count_bins(box, tiles_x, counts)
    return make_bins(scratch, counts, box, tiles_x)
