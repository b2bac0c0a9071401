"""Primitive assembly: glBegin modes to triangles, segments and points, as Mesa splits them.

Triangles keep the primitive's winding. Quads and quad-strip quads are split along the diagonal
from their first vertex ((0, 1, 2), (0, 2, 3) and (2i, 2i+1, 2i+3), (2i, 2i+3, 2i+2)) and polygons
fan from vertex 0, which is where llvmpipe puts the diagonals. The provoking vertex (flat
shading) is OpenGL's: the last vertex of each triangle, quad and strip element, the first of a
GL_POLYGON, the second of a segment (the first for a line loop's closing segment). Edge flags
mark the edges of the original polygons, which polygon mode GL_LINE draws.

Mesa splits GL_QUADS along the other diagonal, (0, 1, 3), (1, 2, 3): quads drawn by
glDrawElements (its index translation), every quad under GL_FLAT when the colours vary (each
triangle then ends at the quad's provoking vertex) or under an unfilled polygon mode, and the
quads of a primitive that needs clipping (`pipeline_quads`). Their mode is then QUADS_13.

Primitives are decomposed per mode with NumPy, then put back in the order they were given, and
consecutive primitives of one kind (points, lines, triangles) form one run, drawn in order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import constants as C

POINTS, LINES, TRIANGLES = "points", "lines", "triangles"
QUADS_13 = 0x107  # not a GL enum: GL_QUADS split along the diagonal from vertex 1 to vertex 3
KIND = {QUADS_13: TRIANGLES, C.GL_POINTS: POINTS, C.GL_LINES: LINES, C.GL_LINE_STRIP: LINES,
        C.GL_LINE_LOOP: LINES, C.GL_TRIANGLES: TRIANGLES, C.GL_TRIANGLE_STRIP: TRIANGLES,
        C.GL_TRIANGLE_FAN: TRIANGLES, C.GL_QUADS: TRIANGLES, C.GL_QUAD_STRIP: TRIANGLES,
        C.GL_POLYGON: TRIANGLES}
KINDS = (POINTS, LINES, TRIANGLES)
KIND_CODE = np.zeros(max(KIND) + 1, dtype=np.int64)
for _mode, _kind in KIND.items():
    KIND_CODE[_mode] = KINDS.index(_kind)


@dataclass
class Run:
    """Consecutive primitives of one kind: `items` are vertex indices (T, 3), (S, 2) or (P, 1);
    `provoking` (M,) and, for triangles, `edge_flags` (T, 3)."""

    kind: str
    items: np.ndarray
    provoking: np.ndarray
    edge_flags: np.ndarray | None


def runs(prims: list[int], elements: np.ndarray) -> list[Run]:
    """The draw runs of primitives given flat as mode, first, count, ... over `elements`
    (element k is vertex elements[k]); in order, with vertex indices."""
    table = np.array(prims, dtype=np.int64).reshape(-1, 3)
    if len(table) == 1 and table[0, 0] == C.GL_TRIANGLES:
        return [_triangle_list(elements, int(table[0, 1]), int(table[0, 2]))]
    kinds = KIND_CODE[table[:, 0]]
    bounds = np.concatenate([[0], np.flatnonzero(np.diff(kinds)) + 1, [len(table)]])
    out = []
    for a, b in zip(bounds[:-1], bounds[1:]):
        run = _assemble(table[a:b], KINDS[kinds[a]])
        if len(run.items):
            run.items, run.provoking = elements[run.items], elements[run.provoking]
            out.append(run)
    return out


def pipeline_quads(prims: list[int], outside: np.ndarray, every: bool) -> list[int]:
    """The primitives (mode, first, count, ... flat) with GL_QUADS turned into QUADS_13 where
    Mesa splits them so: all of them with `every` (flat shading of varying colours, where each
    triangle must end at the quad's provoking vertex, or a polygon mode other than GL_FILL,
    which runs Mesa's draw pipeline), else those of a merged primitive with an element outside
    the view volume (`outside`, per element): Mesa merges back-to-back GL_QUADS primitives into
    one and sends it through the clipping pipeline when any of its vertices lies outside."""
    table = np.array(prims, dtype=np.int64).reshape(-1, 3)
    quads = table[:, 0] == C.GL_QUADS
    if not quads.any():
        return prims
    if not every:
        ends = table[:, 1] + table[:, 2]
        joined = quads & np.concatenate([[False], quads[:-1] & (ends[:-1] == table[1:, 1])])
        group = np.cumsum(~joined)  # one number per merged primitive
        outside_before = np.concatenate([[0], np.cumsum(outside)])
        hits = outside_before[ends] - outside_before[table[:, 1]]
        per_group = np.bincount(group, weights=hits * quads)
        quads &= per_group[group] > 0
    table[quads, 0] = QUADS_13
    return table.reshape(-1).tolist()


def _triangle_list(elements: np.ndarray, first: int, count: int) -> Run:
    """One GL_TRIANGLES primitive (a glDrawElements mesh): its elements taken three by three."""
    items = elements[first:first + count - count % 3].reshape(-1, 3)
    return Run(TRIANGLES, items, items[:, 2], np.ones(items.shape, bool))


def _elements(first: np.ndarray, count: np.ndarray, per: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For primitives making `per` elements each: primitive of each element, its index j in
    the primitive, the primitive's first vertex and its element count."""
    prim = np.repeat(np.arange(len(first)), per)
    j = np.arange(len(prim)) - np.repeat(np.cumsum(per) - per, per)
    return prim, j, first[prim], per[prim]


def _triangles(mode: int, first: np.ndarray, count: np.ndarray):
    """Triangles, provoking vertices, edge flags and primitive of each, for one mode."""
    if mode == C.GL_TRIANGLES:
        prim, j, f, _ = _elements(first, count, count // 3)
        base = f + 3 * j
        tris = base[:, None] + np.array([0, 1, 2])
        return tris, base + 2, np.ones(tris.shape, bool), prim
    if mode == C.GL_TRIANGLE_STRIP:
        prim, j, f, _ = _elements(first, count, np.maximum(count - 2, 0))
        base, odd = f + j, j & 1
        tris = np.stack([base + odd, base + 1 - odd, base + 2], axis=1)
        return tris, base + 2, np.ones(tris.shape, bool), prim
    if mode == C.GL_TRIANGLE_FAN:
        prim, j, f, _ = _elements(first, count, np.maximum(count - 2, 0))
        tris = np.stack([f, f + j + 1, f + j + 2], axis=1)
        return tris, f + j + 2, np.ones(tris.shape, bool), prim
    if mode == C.GL_POLYGON:
        prim, j, f, n = _elements(first, count, np.maximum(count - 2, 0))
        tris = np.stack([f, f + j + 1, f + j + 2], axis=1)
        flags = np.stack([j == 0, np.ones(len(j), bool), j == n - 1], axis=1)
        return tris, f, flags, prim
    quads = np.maximum((count - 2) // 2, 0) if mode == C.GL_QUAD_STRIP else count // 4
    prim, j, f, _ = _elements(first, count, quads)
    if mode == C.GL_QUAD_STRIP:
        corners = (f + 2 * j)[:, None] + np.array([0, 1, 3, 2])
    else:
        corners = (f + 4 * j)[:, None] + np.array([0, 1, 2, 3])
    split = ([0, 1, 3], [1, 2, 3]) if mode == QUADS_13 else ([0, 1, 2], [0, 2, 3])
    tris = np.empty((2 * len(j), 3), dtype=np.int64)
    tris[0::2] = corners[:, split[0]]
    tris[1::2] = corners[:, split[1]]
    pattern = [[True, False, True], [True, True, False]] if mode == QUADS_13 else \
        [[True, True, False], [False, True, True]]
    flags = np.tile(np.array(pattern), (len(j), 1))
    provoking = np.repeat(corners[:, 2] if mode == C.GL_QUAD_STRIP else corners[:, 3], 2)
    return tris, provoking, flags, np.repeat(prim, 2)


def _segments(mode: int, first: np.ndarray, count: np.ndarray):
    """Segments, provoking vertices and primitive of each, for one mode."""
    if mode == C.GL_LINES:
        prim, j, f, _ = _elements(first, count, count // 2)
        segs = (f + 2 * j)[:, None] + np.array([0, 1])
        return segs, segs[:, 1], prim
    loop = mode == C.GL_LINE_LOOP
    drawn = np.where(count >= 2, count - 1 + loop, 0)
    prim, j, f, n = _elements(first, count, drawn)
    closing = loop & (j == n - 1)
    a = f + j
    b = np.where(closing, f, a + 1)
    return np.stack([a, b], axis=1), b, prim


def _assemble(table: np.ndarray, kind: str) -> Run:
    """One run (rows mode, first, count of one kind): every primitive decomposed, in order."""
    if kind == POINTS:
        prim, j, f, _ = _elements(table[:, 1], table[:, 2], table[:, 2])
        points = (f + j)[:, None]
        return Run(POINTS, points, points[:, 0], None)
    parts = []
    for mode in np.unique(table[:, 0]):
        rows = np.flatnonzero(table[:, 0] == mode)
        first, count = table[rows, 1], table[rows, 2]
        if kind == TRIANGLES:
            items, provoking, flags, prim = _triangles(int(mode), first, count)
        else:
            (items, provoking, prim), flags = _segments(int(mode), first, count), None
        parts.append((items, provoking, flags, rows[prim]))
    if len(parts) == 1:
        items, provoking, flags, _ = parts[0]
        return Run(kind, items, provoking, flags)
    order = np.argsort(np.concatenate([p[3] for p in parts]), kind="stable")
    items = np.concatenate([p[0] for p in parts])[order]
    provoking = np.concatenate([p[1] for p in parts])[order]
    flags = np.concatenate([p[2] for p in parts])[order] if kind == TRIANGLES else None
    return Run(kind, items, provoking, flags)
