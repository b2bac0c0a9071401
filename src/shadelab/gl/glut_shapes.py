"""GLUT's solids and wire frames with freeglut 3's geometry (fg_geometry.c, fg_teapot.c).

Vertices, normals, index orders and primitives are freeglut's, in its float32 arithmetic, and
they are drawn as freeglut draws them: through client arrays (GL_VERTEX_ARRAY and
GL_NORMAL_ARRAY are enabled, pointed at the shape and disabled afterwards), one glDrawArrays /
glDrawElements per strip, loop or face, which a display list records like any other draw.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..scene.teapot import evaluate_patches, teapot_patches
from . import constants as C
from .arrays import (glDrawArrays, glDrawElements, glNormalPointer, glVertexPointer,
                     multi_draw_elements)
from .capabilities import glDisableClientState, glEnableClientState

f32 = np.float32
GOLDEN_X, GOLDEN_Z = 0.61803398875, 1.61803398875


def _draw(vertices: np.ndarray, normals: np.ndarray, parts: list[tuple[int, np.ndarray | None]]
          ) -> None:
    """freeglut's fghDrawGeometry*11: arrays on, each part (mode, rows of indices, or None
    for the vertices in order as one glDrawArrays), arrays off."""
    glEnableClientState(C.GL_VERTEX_ARRAY)
    glEnableClientState(C.GL_NORMAL_ARRAY)
    glVertexPointer(3, C.GL_FLOAT, 0, np.ascontiguousarray(vertices, dtype=f32))
    glNormalPointer(C.GL_FLOAT, 0, np.ascontiguousarray(normals, dtype=f32))
    for mode, rows in parts:
        if rows is None:
            glDrawArrays(mode, 0, len(vertices))
        elif len(rows) == 1:
            glDrawElements(mode, rows.shape[1], C.GL_UNSIGNED_INT, rows[0].astype(np.uint32))
        elif len(rows):
            multi_draw_elements(mode, rows)
    glDisableClientState(C.GL_VERTEX_ARRAY)
    glDisableClientState(C.GL_NORMAL_ARRAY)


def circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """fghCircleTable: sin and cos of |n| + 1 angles, a full (or half) turn, float32; the sign
    of n gives the direction."""
    size = abs(n)
    angle = f32(f32(1 if half else 2) * f32(np.pi) / f32(n if n else 1))
    i = np.arange(size + 1)
    a = (angle * i.astype(f32)).astype(np.float64)
    sin, cos = np.sin(a).astype(f32), np.cos(a).astype(f32)
    sin[0], cos[0] = 0.0, 1.0
    if half:
        sin[size], cos[size] = 0.0, -1.0
    else:
        sin[size], cos[size] = sin[0], cos[0]
    return sin, cos


def _strip_rows(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """Triangle strips (P, 2 (n + 1)) alternating first and second, closed by repeating the
    first pair: the index pattern of freeglut's round shapes."""
    pairs = np.stack([first, second], axis=2)
    closed = np.concatenate([pairs, pairs[:, :1]], axis=1)
    return closed.reshape(len(first), -1)


def _sphere(radius: float, slices: int, stacks: int, wire: bool) -> None:
    if slices == 0 or stacks < 2:
        return
    radius = f32(radius)
    sin1, cos1 = circle_table(-slices, False)
    sin2, cos2 = circle_table(stacks, True)
    count = slices * (stacks - 1) + 2
    x = cos1[None, :slices] * sin2[1:stacks, None]
    y = sin1[None, :slices] * sin2[1:stacks, None]
    z = np.broadcast_to(cos2[1:stacks, None], x.shape)
    ring = np.stack([x, y, z], axis=2).reshape(-1, 3)
    normals = np.vstack([[0, 0, 1], ring, [0, 0, -1]]).astype(f32)
    vertices = np.vstack([[0, 0, radius], ring * radius, [0, 0, -radius]]).astype(f32)
    grid = 1 + np.arange((stacks - 1) * slices).reshape(stacks - 1, slices)
    if wire:
        slice_rows = np.column_stack([np.zeros(slices, int), grid.T, np.full(slices, count - 1)])
        _draw(vertices, normals, [(C.GL_LINE_STRIP, slice_rows), (C.GL_LINE_LOOP, grid)])
        return
    top = _strip_rows(grid[:1], np.zeros((1, slices), int))
    middle = _strip_rows(grid[1:], grid[:-1])
    bottom = _strip_rows(np.full((1, slices), count - 1), grid[-1:])
    _draw(vertices, normals, [(C.GL_TRIANGLE_STRIP, np.vstack([top, middle, bottom]))])


def _cone(base: float, height: float, slices: int, stacks: int, wire: bool) -> None:
    if slices == 0 or stacks < 1:
        return
    base, height = f32(base), f32(height)
    z_step, r_step = f32(height / f32(stacks)), f32(base / f32(stacks))
    hyp = np.sqrt(np.float64(f32(height * height) + f32(base * base)))
    cos_n, sin_n = f32(np.float64(height) / hyp), f32(np.float64(base) / hyp)
    sin, cos = circle_table(-slices, False)
    sin, cos = sin[:slices], cos[:slices]
    z = np.cumsum(np.concatenate([[f32(0)], np.full(stacks, z_step)]), dtype=f32)
    r = np.cumsum(np.concatenate([[base], np.full(stacks, -r_step)]), dtype=f32)
    rings = np.stack([cos[None] * r[:, None], sin[None] * r[:, None],
                      np.broadcast_to(z[:, None], (stacks + 1, slices))], axis=2)
    side = np.broadcast_to(np.stack([cos * cos_n, sin * cos_n, np.full(slices, sin_n)], axis=1),
                           (stacks + 1, slices, 3))
    down = [0.0, 0.0, -1.0]
    vertices = np.vstack([[0, 0, 0], rings[0], rings.reshape(-1, 3)]).astype(f32)
    normals = np.vstack([down, np.tile(down, (slices, 1)), side.reshape(-1, 3)]).astype(f32)
    grid = 1 + slices + np.arange((stacks + 1) * slices).reshape(stacks + 1, slices)
    if wire:
        lines = np.stack([grid[0], grid[-1]], axis=1).reshape(1, -1)
        _draw(vertices, normals, [(C.GL_LINES, lines), (C.GL_LINE_LOOP, grid[:-1])])
        return
    bottom = _strip_rows(np.zeros((1, slices), int), 1 + np.arange(slices)[None])
    sides = _strip_rows(grid[:-1], grid[1:])
    _draw(vertices, normals, [(C.GL_TRIANGLE_STRIP, np.vstack([bottom, sides]))])


def _cylinder(radius: float, height: float, slices: int, stacks: int, wire: bool) -> None:
    if slices == 0 or stacks < 1:
        return
    radius, height = f32(radius), f32(height)
    z_step = f32(height / f32(stacks))
    sin, cos = circle_table(-slices, False)
    sin, cos = sin[:slices], cos[:slices]
    z = np.cumsum(np.concatenate([[f32(0)], np.full(stacks, z_step)]), dtype=f32)
    ring = np.stack([cos * radius, sin * radius], axis=1)
    rings = np.concatenate([np.broadcast_to(ring, (stacks + 1, slices, 2)),
                            np.broadcast_to(z[:, None, None], (stacks + 1, slices, 1))], axis=2)
    side = np.tile(np.stack([cos, sin, np.zeros(slices)], axis=1), (stacks + 1, 1))
    top_ring = np.column_stack([ring, np.full(slices, f32(f32(z[-1] + z_step) - z_step))])
    vertices = np.vstack([[0, 0, 0], rings[0], rings.reshape(-1, 3), top_ring,
                          [0, 0, height]]).astype(f32)
    normals = np.vstack([[0, 0, -1], np.tile([0, 0, -1], (slices, 1)), side,
                         np.tile([0, 0, 1], (slices, 1)), [0, 0, 1]]).astype(f32)
    count = len(vertices)
    grid = 1 + slices + np.arange((stacks + 1) * slices).reshape(stacks + 1, slices)
    if wire:
        lines = np.stack([grid[0], grid[-1]], axis=1).reshape(1, -1)
        _draw(vertices, normals, [(C.GL_LINES, lines), (C.GL_LINE_LOOP, grid)])
        return
    bottom = _strip_rows(np.zeros((1, slices), int), 1 + np.arange(slices)[None])
    sides = _strip_rows(grid[:-1], grid[1:])
    top = _strip_rows(grid[-1:] + slices, np.full((1, slices), count - 1))
    _draw(vertices, normals, [(C.GL_TRIANGLE_STRIP, np.vstack([bottom, sides, top]))])


def _torus(inner: float, outer: float, sides: int, rings: int, wire: bool) -> None:
    if sides < 2 or rings < 2:
        return
    inner, outer = f32(inner), f32(outer)
    spsi, cpsi = circle_table(rings, False)
    sphi, cphi = circle_table(-sides, False)
    spsi, cpsi, sphi, cphi = spsi[:rings, None], cpsi[:rings, None], sphi[None, :sides], \
        cphi[None, :sides]
    reach = outer + cphi * inner
    shape = (rings, sides)
    vertices = np.stack([cpsi * reach, spsi * reach, np.broadcast_to(sphi * inner, shape)],
                        axis=2).reshape(-1, 3)
    normals = np.stack([cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, shape)],
                       axis=2).reshape(-1, 3)
    grid = np.arange(rings * sides).reshape(rings, sides)
    if wire:
        _draw(vertices, normals, [(C.GL_LINE_LOOP, grid), (C.GL_LINE_LOOP, grid.T)])
        return
    following = np.roll(grid, -1, axis=1)
    _draw(vertices, normals, [(C.GL_TRIANGLE_STRIP, _strip_rows(grid.T, following.T))])


POLYHEDRA = {
    "cube": (
        [[.5, .5, .5], [-.5, .5, .5], [-.5, -.5, .5], [.5, -.5, .5], [.5, -.5, -.5],
         [.5, .5, -.5], [-.5, .5, -.5], [-.5, -.5, -.5]],
        [[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]],
        [[0, 1, 2, 3], [0, 3, 4, 5], [0, 5, 6, 1], [1, 6, 7, 2], [7, 4, 3, 2], [4, 7, 6, 5]]),
    "dodecahedron": (
        [[0, GOLDEN_Z, GOLDEN_X], [-1, 1, 1], [-GOLDEN_X, 0, GOLDEN_Z], [GOLDEN_X, 0, GOLDEN_Z],
         [1, 1, 1], [0, GOLDEN_Z, -GOLDEN_X], [1, 1, -1], [GOLDEN_X, 0, -GOLDEN_Z],
         [-GOLDEN_X, 0, -GOLDEN_Z], [-1, 1, -1], [0, -GOLDEN_Z, GOLDEN_X], [1, -1, 1],
         [-1, -1, 1], [0, -GOLDEN_Z, -GOLDEN_X], [-1, -1, -1], [1, -1, -1],
         [GOLDEN_Z, -GOLDEN_X, 0], [GOLDEN_Z, GOLDEN_X, 0], [-GOLDEN_Z, GOLDEN_X, 0],
         [-GOLDEN_Z, -GOLDEN_X, 0]],
        [[0, .525731112119, .850650808354], [0, .525731112119, -.850650808354],
         [0, -.525731112119, .850650808354], [0, -.525731112119, -.850650808354],
         [.850650808354, 0, .525731112119], [-.850650808354, 0, .525731112119],
         [.850650808354, 0, -.525731112119], [-.850650808354, 0, -.525731112119],
         [.525731112119, .850650808354, 0], [.525731112119, -.850650808354, 0],
         [-.525731112119, .850650808354, 0], [-.525731112119, -.850650808354, 0]],
        [[0, 1, 2, 3, 4], [5, 6, 7, 8, 9], [10, 11, 3, 2, 12], [13, 14, 8, 7, 15],
         [3, 11, 16, 17, 4], [2, 1, 18, 19, 12], [7, 6, 17, 16, 15], [8, 14, 19, 18, 9],
         [17, 6, 5, 0, 4], [16, 11, 10, 13, 15], [18, 1, 0, 5, 9], [19, 14, 13, 10, 12]]),
    "icosahedron": (
        [[1, 0, 0], [.447213595500, .894427191000, 0], [.447213595500, .276393202252, .850650808354],
         [.447213595500, -.723606797748, .525731112119],
         [.447213595500, -.723606797748, -.525731112119],
         [.447213595500, .276393202252, -.850650808354], [-.447213595500, -.894427191000, 0],
         [-.447213595500, -.276393202252, .850650808354],
         [-.447213595500, .723606797748, .525731112119],
         [-.447213595500, .723606797748, -.525731112119],
         [-.447213595500, -.276393202252, -.850650808354], [-1, 0, 0]],
        [[.760845213037948, .470228201835026, .341640786498800],
         [.760845213036861, -.179611190632978, .552786404500000],
         [.760845213033849, -.581234022404097, 0],
         [.760845213036861, -.179611190632978, -.552786404500000],
         [.760845213037948, .470228201835026, -.341640786498800],
         [.179611190628666, .760845213037948, .552786404498399],
         [.179611190634277, -.290617011204044, .894427191000000],
         [.179611190633958, -.940456403667806, 0],
         [.179611190634278, -.290617011204044, -.894427191000000],
         [.179611190628666, .760845213037948, -.552786404498399],
         [-.179611190633958, .940456403667806, 0],
         [-.179611190634277, .290617011204044, .894427191000000],
         [-.179611190628666, -.760845213037948, .552786404498399],
         [-.179611190628666, -.760845213037948, -.552786404498399],
         [-.179611190634277, .290617011204044, -.894427191000000],
         [-.760845213036861, .179611190632978, -.552786404500000],
         [-.760845213033849, .581234022404097, 0],
         [-.760845213036861, .179611190632978, .552786404500000],
         [-.760845213037948, -.470228201835026, .341640786498800],
         [-.760845213037948, -.470228201835026, -.341640786498800]],
        [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1], [1, 8, 2], [2, 7, 3], [3, 6, 4],
         [4, 10, 5], [5, 9, 1], [1, 9, 8], [2, 8, 7], [3, 7, 6], [4, 6, 10], [5, 10, 9],
         [11, 9, 10], [11, 8, 9], [11, 7, 8], [11, 6, 7], [11, 10, 6]]),
    "octahedron": (
        [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]],
        [[s1 * .577350269189, s2 * .577350269189, s3 * .577350269189]
         for s1 in (1, -1) for s2 in (1, -1) for s3 in (1, -1)],
        [[0, 1, 2], [0, 5, 1], [0, 2, 4], [0, 4, 5], [3, 2, 1], [3, 1, 5], [3, 4, 2],
         [3, 5, 4]]),
    "tetrahedron": (
        [[1, 0, 0], [-.333333333333, .942809041582, 0],
         [-.333333333333, -.471404520791, .816496580928],
         [-.333333333333, -.471404520791, -.816496580928]],
        [[-1, 0, 0], [.333333333333, -.942809041582, 0],
         [.333333333333, .471404520791, -.816496580928],
         [.333333333333, .471404520791, .816496580928]],
        [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]]),
}
DECOMPOSITION = {3: None, 4: [0, 1, 2, 0, 2, 3], 5: [0, 1, 2, 0, 2, 4, 4, 2, 3]}


@lru_cache(maxsize=None)
def polyhedron(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """A polyhedron as freeglut generates it: per-face vertices and normals (float32) and,
    for non-triangular faces, the triangle indices."""
    v, n, faces = (np.array(a) for a in POLYHEDRA[name])
    per = faces.shape[1]
    vertices = v[faces].reshape(-1, 3).astype(f32)
    normals = np.repeat(n, per, axis=0).astype(f32)
    pattern = DECOMPOSITION[per]
    triangles = None if pattern is None else \
        (np.arange(len(faces))[:, None] * per + np.array(pattern)).reshape(1, -1)
    for array in (vertices, normals) + (() if triangles is None else (triangles,)):
        array.flags.writeable = False
    return vertices, normals, triangles


def _polyhedron(name: str, wire: bool, size: float = 1.0) -> None:
    vertices, normals, triangles = polyhedron(name)
    if size != 1.0:
        vertices = vertices * f32(size)
    per = len(POLYHEDRA[name][2][0])
    if wire:
        _draw(vertices, normals, [(C.GL_LINE_LOOP, np.arange(len(vertices)).reshape(-1, per))])
    else:
        _draw(vertices, normals, [(C.GL_TRIANGLES, triangles)])


# freeglut 3 draws the rim, the upper and lower body, the lid's top and rest and the bottom as
# one input patch followed by its rotations by 90, 180 and 270 degrees about y: in Newell's
# numbering (shadelab.scene.teapot) these patches; then each handle and spout input patch
# followed by its mirror image in z with the rows reversed (FREEGLUT_MIRRORED). Checked against
# freeglut's own triangles through Mesa's feedback mode (tests/reference/test_gl_mesa.py).
FREEGLUT_ROTATED = (0, 3, 2, 1, 4, 7, 6, 5, 8, 11, 10, 9, 20, 23, 22, 21, 24, 27, 26, 25,
                    31, 28, 29, 30)
FREEGLUT_MIRRORED = (12, 14, 16, 18)


def _freeglut_order(values: np.ndarray) -> np.ndarray:
    """Per-patch grids (32, n, n, 3) in Newell's order, rearranged as freeglut draws them."""
    mirrored = values[list(FREEGLUT_MIRRORED)]
    flipped = mirrored[:, ::-1] * np.array([1.0, 1.0, -1.0])
    pairs = np.stack([mirrored, flipped], axis=1).reshape(-1, *values.shape[1:])
    return np.concatenate([values[list(FREEGLUT_ROTATED)], pairs])


@lru_cache(maxsize=8)
def teapot_geometry(size: float, grid: int) -> tuple[np.ndarray, np.ndarray]:
    """freeglut's teapot: each of the 32 patches on its own grid x grid points (float32), in
    freeglut's order, with normals dP/dv x dP/du, the collapsed rows of the lid top and the
    bottom pointing along y."""
    t = np.linspace(0.0, 1.0, grid)
    points, d_u, d_v, _ = evaluate_patches(teapot_patches(size), t, t)
    normals = np.cross(d_v, d_u)
    length = np.linalg.norm(normals, axis=-1, keepdims=True)
    normals = np.divide(normals, length, out=np.zeros_like(normals), where=length > 0)
    normals[20:24, 0] = (0.0, 1.0, 0.0)
    normals[28:32, 0] = (0.0, -1.0, 0.0)
    points, normals = _freeglut_order(points), _freeglut_order(normals)
    vertices = points.reshape(-1, 3).astype(f32)
    normals = normals.reshape(-1, 3).astype(f32)
    vertices.flags.writeable = normals.flags.writeable = False
    return vertices, normals


def _teapot(size: float, wire: bool) -> None:
    grid = 10 if wire else 8
    vertices, normals = teapot_geometry(float(f32(size)), grid)
    patch = np.arange(32)[:, None, None] * grid * grid
    cells = patch + np.arange(grid * grid).reshape(grid, grid)
    if wire:
        columns = cells.transpose(0, 2, 1).reshape(-1, grid)
        rows = cells.reshape(-1, grid)
        _draw(vertices, normals, [(C.GL_LINE_STRIP, np.vstack([columns, rows]))])
        return
    row1 = cells[:, :-1, :-1].reshape(-1)
    row2 = row1 + grid
    triangles = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1)
    _draw(vertices, normals, [(C.GL_TRIANGLES, triangles.reshape(1, -1))])


def glutSolidSphere(radius: float, slices: int, stacks: int) -> None:
    """A sphere of triangle strips, freeglut's."""
    _sphere(radius, int(slices), int(stacks), False)


def glutWireSphere(radius: float, slices: int, stacks: int) -> None:
    """A sphere of line strips (slices) and loops (stacks)."""
    _sphere(radius, int(slices), int(stacks), True)


def glutSolidCone(base: float, height: float, slices: int, stacks: int) -> None:
    """A cone along +z with a closed base."""
    _cone(base, height, int(slices), int(stacks), False)


def glutWireCone(base: float, height: float, slices: int, stacks: int) -> None:
    """A cone's slant lines and rings."""
    _cone(base, height, int(slices), int(stacks), True)


def glutSolidCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    """A closed cylinder along +z (freeglut)."""
    _cylinder(radius, height, int(slices), int(stacks), False)


def glutWireCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    """A cylinder's lines and rings (freeglut)."""
    _cylinder(radius, height, int(slices), int(stacks), True)


def glutSolidTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    """A torus about the z axis: tube radius `innerRadius`, centre radius `outerRadius`."""
    _torus(innerRadius, outerRadius, int(nsides), int(rings), False)


def glutWireTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    """A torus's rings and sides as line loops."""
    _torus(innerRadius, outerRadius, int(nsides), int(rings), True)


def glutSolidCube(size: float) -> None:
    """A cube of edge `size` centred at the origin."""
    _polyhedron("cube", False, float(f32(size)))


def glutWireCube(size: float) -> None:
    """A cube's faces as line loops."""
    _polyhedron("cube", True, float(f32(size)))


def glutSolidTeapot(size: float) -> None:
    """Newell's teapot, freeglut's placement and tessellation (its triangles are clockwise)."""
    _teapot(size, False)


def glutWireTeapot(size: float) -> None:
    """The teapot's patch grid lines."""
    _teapot(size, True)


def _platonic(name: str):
    solid = lambda: _polyhedron(name, False)  # noqa: E731
    wire = lambda: _polyhedron(name, True)  # noqa: E731
    title = name.capitalize()
    solid.__name__, wire.__name__ = f"glutSolid{title}", f"glutWire{title}"
    solid.__doc__, wire.__doc__ = f"The {name} (unit circumradius), filled.", \
        f"The {name}'s faces as line loops."
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _platonic("tetrahedron")
glutSolidOctahedron, glutWireOctahedron = _platonic("octahedron")
glutSolidDodecahedron, glutWireDodecahedron = _platonic("dodecahedron")
glutSolidIcosahedron, glutWireIcosahedron = _platonic("icosahedron")
