"""Primitive assembly: every glBegin mode split into triangles, segments and points with
OpenGL's provoking vertices and the polygons' edge flags, in the order given."""

from __future__ import annotations

import numpy as np

from shadelab.gl import constants as C
from shadelab.gl.assembly import LINES, POINTS, QUADS_13, TRIANGLES, pipeline_quads, runs


def one(mode: int, count: int, first: int = 0):
    (run,) = runs([mode, first, count], np.arange(first + count))
    return run


def test_triangles_strips_and_fans() -> None:
    tris = one(C.GL_TRIANGLES, 7)
    assert tris.items.tolist() == [[0, 1, 2], [3, 4, 5]] and tris.provoking.tolist() == [2, 5]
    strip = one(C.GL_TRIANGLE_STRIP, 5)
    assert strip.items.tolist() == [[0, 1, 2], [2, 1, 3], [2, 3, 4]]
    assert strip.provoking.tolist() == [2, 3, 4] and strip.edge_flags.all()
    fan = one(C.GL_TRIANGLE_FAN, 5, first=10)
    assert fan.items.tolist() == [[10, 11, 12], [10, 12, 13], [10, 13, 14]]
    assert fan.provoking.tolist() == [12, 13, 14]


def test_quads_split_from_the_first_vertex_and_flag_their_outline() -> None:
    quads = one(C.GL_QUADS, 9)
    assert quads.items.tolist() == [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
    assert quads.provoking.tolist() == [3, 3, 7, 7]
    assert quads.edge_flags[:2].tolist() == [[True, True, False], [False, True, True]]
    strip = one(C.GL_QUAD_STRIP, 6)
    assert strip.items.tolist() == [[0, 1, 3], [0, 3, 2], [2, 3, 5], [2, 5, 4]]
    assert strip.provoking.tolist() == [3, 3, 5, 5]


def test_indexed_quads_split_along_the_other_diagonal() -> None:
    quads = one(QUADS_13, 4)
    assert quads.items.tolist() == [[0, 1, 3], [1, 2, 3]]
    assert quads.edge_flags.tolist() == [[True, False, True], [True, True, False]]


def test_quads_take_the_other_diagonal_where_mesa_clips_them_or_shades_them_flat() -> None:
    # Two back-to-back glBegin(GL_QUADS) (Mesa merges them), a triangle, then a separate quad.
    prims = [C.GL_QUADS, 0, 4, C.GL_QUADS, 4, 4, C.GL_TRIANGLES, 8, 3, C.GL_QUADS, 11, 4]
    inside = np.zeros(15, dtype=bool)
    assert pipeline_quads(prims, inside, every=False) == prims
    second_out = inside.copy()
    second_out[6] = True               # a vertex of the second quad outside: both quads move
    assert pipeline_quads(prims, second_out, every=False)[0::3] == \
        [QUADS_13, QUADS_13, C.GL_TRIANGLES, C.GL_QUADS]
    triangle_out = inside.copy()
    triangle_out[9] = True             # only the triangle outside: no quad moves
    assert pipeline_quads(prims, triangle_out, every=False) == prims
    assert pipeline_quads(prims, inside, every=True)[0::3] == \
        [QUADS_13, QUADS_13, C.GL_TRIANGLES, QUADS_13]


def test_polygons_fan_from_and_are_flat_shaded_by_their_first_vertex() -> None:
    polygon = one(C.GL_POLYGON, 5)
    assert polygon.items.tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    assert polygon.provoking.tolist() == [0, 0, 0]
    assert polygon.edge_flags.tolist() == [[True, True, False], [False, True, False],
                                           [False, True, True]]
    assert runs([C.GL_POLYGON, 0, 2], np.arange(2)) == []


def test_lines_strips_and_loops() -> None:
    lines = one(C.GL_LINES, 5)
    assert lines.kind == LINES and lines.items.tolist() == [[0, 1], [2, 3]]
    assert lines.provoking.tolist() == [1, 3]
    strip = one(C.GL_LINE_STRIP, 3)
    assert strip.items.tolist() == [[0, 1], [1, 2]] and strip.provoking.tolist() == [1, 2]
    loop = one(C.GL_LINE_LOOP, 3)
    assert loop.items.tolist() == [[0, 1], [1, 2], [2, 0]] and loop.provoking.tolist() == [1, 2, 0]


def test_runs_keep_the_order_of_mixed_modes_and_map_elements() -> None:
    prims = [C.GL_TRIANGLES, 0, 3, C.GL_QUADS, 3, 4, C.GL_TRIANGLES, 7, 3, C.GL_LINES, 10, 2,
             C.GL_POINTS, 12, 2, C.GL_POLYGON, 14, 3]
    elements = np.arange(17)[::-1]
    out = runs(prims, elements)
    assert [r.kind for r in out] == [TRIANGLES, LINES, POINTS, TRIANGLES]
    first = out[0]
    assert (16 - first.items).tolist() == [[0, 1, 2], [3, 4, 5], [3, 5, 6], [7, 8, 9]]
    assert (16 - out[2].items[:, 0]).tolist() == [12, 13]
