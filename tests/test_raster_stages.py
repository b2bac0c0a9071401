"""The rasterizer's stages: fill rule, watertightness, clipping, interpolation, depth, lines,
points.

Expected coverage and values are worked out by hand or from closed forms (ray-plane
intersections, the diamond-exit rule), never from the code under test.
"""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import transform
from shadelab.raster import (Framebuffer, RasterError, RasterState, draw_lines, draw_points,
                             draw_triangles)

WHITE = np.ones((3, 4))


def window_clip(points: np.ndarray, width: int, height: int, z: float = 0.0) -> np.ndarray:
    """Clip coordinates that land exactly on window positions (x, y) with the full viewport."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return np.column_stack([2 * p[:, 0] / width - 1, 2 * p[:, 1] / height - 1,
                            np.full(len(p), z), np.ones(len(p))])


def coverage(corners, width: int = 8, height: int = 8, **state) -> set[tuple[int, int]]:
    """Pixels (x, y) that one triangle with these window corners covers."""
    fb = Framebuffer(width, height)
    draw_triangles(fb, RasterState(depth_test=False, **state), window_clip(corners, width, height),
                   WHITE, None, [[0, 1, 2]])
    ys, xs = np.nonzero(fb.color[..., 0] > 0)
    return set(zip(xs.tolist(), ys.tolist()))


def test_top_left_rule_on_hand_placed_triangles():
    # Left and bottom edges (window y up) own the pixel centres on them, as llvmpipe on OSMesa.
    lower = coverage([(1.5, 1.5), (5.5, 1.5), (1.5, 5.5)])
    assert lower == {(i, j) for i in range(1, 5) for j in range(1, 5) if i + j <= 5}
    upper = coverage([(5.5, 5.5), (1.5, 5.5), (5.5, 1.5)])
    assert upper == {(i, j) for i in range(1, 5) for j in range(1, 5) if i + j >= 6}
    # Winding does not change coverage; clockwise order draws the same pixels.
    assert coverage([(1.5, 1.5), (1.5, 5.5), (5.5, 1.5)]) == lower


def test_tessellated_square_is_covered_exactly_once():
    rng = np.random.default_rng(7)
    n = 7
    g = np.linspace(2.0, 30.0, n)                            # the square [2, 30]^2
    points = np.stack(np.meshgrid(g, g), axis=-1)
    jitter = rng.uniform(-1.5, 1.5, size=(n - 2, n - 2, 2))
    on_centres = rng.random((n - 2, n - 2)) < 0.5             # many vertices on pixel centres
    jitter[on_centres] = np.round(jitter[on_centres] * 2) / 2 + 0.5
    points[1:-1, 1:-1] += jitter
    index = np.arange(n * n).reshape(n, n)
    triangles = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = index[i, j], index[i, j + 1], index[i + 1, j + 1], index[i + 1, j]
            triangles += [[a, b, c], [a, c, d]] if (i + j) % 2 else [[a, b, d], [b, c, d]]
    clip = window_clip(points.reshape(-1, 2), 32, 32)
    count = np.zeros((32, 32), dtype=int)
    for tri in triangles:
        fb = Framebuffer(32, 32)
        draw_triangles(fb, RasterState(depth_test=False), clip, np.ones((len(clip), 4)), None,
                       [tri])
        count += fb.color[..., 0] > 0
    expected = np.zeros((32, 32), dtype=int)
    expected[2:30, 2:30] = 1  # the square [2, 30]^2: centres 2.5 .. 29.5
    assert np.array_equal(count, expected)


def perspective_setup(width: int = 48, height: int = 32, fov: float = 60.0, near: float = 0.5,
                      far: float = 50.0):
    projection = transform.perspective(fov, width / height, near, far)
    return projection, width, height


def rays(width: int, height: int, fov: float) -> np.ndarray:
    """Eye-space directions (H, W, 3) through the pixel centres (z = -1)."""
    t = np.tan(np.radians(fov) / 2)
    x = ((np.arange(width) + 0.5) / width * 2 - 1) * t * width / height
    y = ((np.arange(height) + 0.5) / height * 2 - 1) * t
    xx, yy = np.meshgrid(x, y)
    return np.stack([xx, yy, -np.ones_like(xx)], axis=-1)


def test_clipping_at_the_near_plane_and_perspective_correct_interpolation():
    """A floor quad y = -1 reaching behind the eye; colours carry world (u, v) = (x, z)."""
    projection, width, height = perspective_setup()
    x0, x1, z0, z1 = -3.3, 2.7, 4.0, -20.0     # z0 > 0: behind the eye, crossing near
    eye = np.array([[x0, -1, z0], [x1, -1, z0], [x1, -1, z1], [x0, -1, z1]])
    clip = eye @ projection[:, :3].T + projection[:, 3]
    u = (eye[:, 0] - x0) / (x1 - x0)
    v = (eye[:, 2] - z0) / (z1 - z0)
    colors = np.column_stack([u, v, np.zeros(4), np.ones(4)])
    fb = Framebuffer(width, height)
    fb.clear(color=(0, 0, 1, 1), depth=1.0)
    draw_triangles(fb, RasterState(), clip, colors, None, [[0, 1, 2], [0, 2, 3]])
    d = rays(width, height, 60.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -1.0 / d[..., 1]          # the ray meets y = -1 at t d
    hit = (d[..., 1] < 0) & (t * d[..., 0] > x0) & (t * d[..., 0] < x1) & (-t > z1) & (t > 0.5)
    drawn = fb.color[..., 2] == 0
    assert np.array_equal(drawn, hit)
    expected_u = (t * d[..., 0] - x0) / (x1 - x0)
    expected_v = (-t - z0) / (z1 - z0)
    # Vertices snap to 1/256 pixel; where v and depth change fast (near the horizon) that moves
    # them by a few 1e-4 and 1e-5.
    assert np.abs(fb.color[..., 0][hit] - expected_u[hit]).max() < 1e-3
    assert np.abs(fb.color[..., 1][hit] - expected_v[hit]).max() < 1e-3
    # An analytic checker of 8 x 8 squares agrees wherever it is not within 1e-3 of a line.
    checker = (np.floor(8 * fb.color[..., 0]) + np.floor(8 * fb.color[..., 1])) % 2
    truth = (np.floor(8 * expected_u) + np.floor(8 * expected_v)) % 2
    safe = hit & (np.abs(8 * expected_u - np.round(8 * expected_u)) > 8e-3) & \
        (np.abs(8 * expected_v - np.round(8 * expected_v)) > 8e-3)
    assert np.array_equal(checker[safe], truth[safe])
    # Interpolating linearly in the window instead would be far off: the test can tell.
    assert np.abs(expected_v[hit] - np.interp(np.nonzero(hit)[0], [0, height], [0, 1])).max() > 0.1
    # Depth is window z of the hit point: z_ndc = (f + n) / (f - n) + 2 f n / ((f - n) z_eye).
    n, f = 0.5, 50.0
    z_ndc = (f + n) / (f - n) + 2 * f * n / ((f - n) * (-t[hit]))
    assert np.abs(fb.depth[hit] - (z_ndc + 1) / 2).max() < 1e-4


def test_clipping_at_the_frustum_sides_and_behind_the_eye():
    """A triangle far wider than the view, one vertex behind the eye: the covered pixels are
    those whose ray meets it in front of the near plane."""
    projection, width, height = perspective_setup()
    eye = np.array([[-1e6, -5e5 + 0.3, -5.0], [1e6, 5e5 + 0.3, -5.0], [-0.5, 3e6, 10.0]])
    clip = eye @ projection[:, :3].T + projection[:, 3]
    fb = Framebuffer(width, height)
    fb.clear(color=(0, 0, 0, 1), depth=1.0)
    draw_triangles(fb, RasterState(), clip, WHITE, None, [[0, 1, 2]])
    d = rays(width, height, 60.0).reshape(-1, 3)
    normal = np.cross(eye[1] - eye[0], eye[2] - eye[0])
    t = (eye[0] @ normal) / (d @ normal)
    p = t[:, None] * d
    inside = np.ones(len(d), dtype=bool)
    for k in range(3):
        a, b = eye[k], eye[(k + 1) % 3]
        inside &= np.sign(np.cross(b - a, p - a) @ normal) == np.sign(normal @ normal)
    expected = (inside & (t > 0.5) & (t < 50.0)).reshape(height, width)
    assert 0 < expected.sum() < expected.size
    assert np.array_equal(fb.color[..., 0] > 0, expected)


def test_depth_orders_intersecting_triangles():
    width = height = 32
    red = window_clip([(2, 2), (30, 2), (16, 30)], width, height) * [1, 1, 0, 1] + \
        [0, 0, 0, 0]
    green = window_clip([(2, 30), (30, 30), (16, 2)], width, height)
    red[:, 2] = [-0.8, 0.6, 0.2]
    green[:, 2] = [0.7, -0.5, 0.1]
    clip = np.concatenate([red, green])
    colors = np.array([[1, 0, 0, 1]] * 3 + [[0, 1, 0, 1]] * 3, dtype=float)
    for order in ([[0, 1, 2], [3, 4, 5]], [[3, 4, 5], [0, 1, 2]]):
        fb = Framebuffer(width, height)
        draw_triangles(fb, RasterState(), clip, colors, None, order)
        x, y = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)

        def plane(c):  # window z of the plane through the three vertices, at pixel centres
            p = np.column_stack([(c[:, 0] + 1) * width / 2, (c[:, 1] + 1) * height / 2,
                                 (c[:, 2] + 1) / 2])
            nrm = np.cross(p[1] - p[0], p[2] - p[0])
            return p[0, 2] - (nrm[0] * (x - p[0, 0]) + nrm[1] * (y - p[0, 1])) / nrm[2]

        zr, zg = plane(red), plane(green)
        both = (fb.color[..., 0] + fb.color[..., 1] > 0) & (np.abs(zr - zg) > 1e-4)
        red_wins = fb.color[..., 0] > 0
        covered_by_both = both & (coverage_mask(red, width, height) &
                                  coverage_mask(green, width, height))
        assert covered_by_both.sum() > 50
        assert np.array_equal(red_wins[covered_by_both], (zr < zg)[covered_by_both])


def coverage_mask(clip: np.ndarray, width: int, height: int) -> np.ndarray:
    fb = Framebuffer(width, height)
    draw_triangles(fb, RasterState(depth_test=False), clip, WHITE, None, [[0, 1, 2]])
    return fb.color[..., 0] > 0


def test_depth_functions_and_mask():
    clip = window_clip([(0, 0), (8, 0), (0, 8)], 8, 8, z=0.0)   # window z 0.5
    for func, first_depth, passes in [("less", 0.75, True), ("less", 0.5, False),
                                      ("lequal", 0.5, True), ("equal", 0.5, True),
                                      ("greater", 0.25, True), ("greater", 0.75, False),
                                      ("notequal", 0.5, False), ("gequal", 0.5, True),
                                      ("never", 1.0, False), ("always", 0.0, True)]:
        fb = Framebuffer(8, 8)
        fb.clear(color=(0, 0, 0), depth=first_depth)
        draw_triangles(fb, RasterState(depth_func=func), clip, WHITE, None, [[0, 1, 2]])
        assert (fb.color[1, 1, 0] == 1.0) == passes, func
        assert fb.depth[1, 1] == pytest.approx(0.5 if passes else first_depth, abs=1e-7)
    fb = Framebuffer(8, 8)
    draw_triangles(fb, RasterState(depth_mask=False), clip, WHITE, None, [[0, 1, 2]])
    assert fb.color[1, 1, 0] == 1.0 and fb.depth[1, 1] == 1.0
    draw_triangles(fb, RasterState(depth_test=False), clip, WHITE, None, [[0, 1, 2]])
    assert fb.depth[1, 1] == 1.0        # no depth test: no depth writes either, as OpenGL


def test_a_constant_depth_equals_the_cleared_depth_at_every_pixel():
    # Window z = 0.5 at all three corners, the buffer cleared to 0.5: GL_EQUAL passes wherever
    # the triangle covers (z must not come out a rounding below 0.5 anywhere inside).
    fb = Framebuffer(32, 32)
    fb.clear((0, 0, 0, 0), 0.5)
    corners = [(1.0, 1.0), (31.0, 3.0), (13.0, 30.0)]
    draw_triangles(fb, RasterState(depth_func="equal"), window_clip(corners, 32, 32, z=0.0),
                   WHITE, None, [[0, 1, 2]])
    reference = Framebuffer(32, 32)
    draw_triangles(reference, RasterState(depth_test=False), window_clip(corners, 32, 32), WHITE,
                   None, [[0, 1, 2]])
    assert (reference.color[..., 0] > 0).sum() > 300
    assert np.array_equal(fb.color[..., 0] > 0, reference.color[..., 0] > 0)


def test_depth_is_held_at_24_bit_levels():
    fb = Framebuffer(4, 4)
    z = 0.2718281828                     # 4560519.87 levels: stored as level 4560520
    draw_triangles(fb, RasterState(), window_clip([(0, 0), (8, 0), (0, 8)], 4, 4, 2 * z - 1),
                   WHITE, None, [[0, 1, 2]])
    assert fb.depth[0, 0] == np.float32(4560520 / (2 ** 24 - 1)) != np.float32(z)


def test_culling_front_face_and_two_sided_colours():
    ccw = window_clip([(1, 1), (7, 1), (1, 7)], 8, 8)
    cw = ccw[[0, 2, 1]]
    front, back = np.tile([1.0, 0, 0, 1], (3, 1)), np.tile([0, 0, 1.0, 1], (3, 1))
    cases = [(ccw, {}, (1, 0, 0)), (cw, {}, (0, 0, 1)), (cw, {"front_face": "cw"}, (1, 0, 0)),
             (ccw, {"cull": "back"}, (1, 0, 0)), (cw, {"cull": "back"}, (0, 0, 0)),
             (ccw, {"cull": "front"}, (0, 0, 0)), (ccw, {"cull": "front_and_back"}, (0, 0, 0))]
    for clip, state, expected in cases:
        fb = Framebuffer(8, 8)
        draw_triangles(fb, RasterState(**state), clip, front, back, [[0, 1, 2]])
        assert tuple(fb.color[2, 2, :3]) == expected, state


def test_flat_shading_takes_the_provoking_vertex():
    clip = window_clip([(0, 0), (8, 0), (0, 8)], 8, 8)
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], dtype=float)
    for provoking, expected in ((None, (0, 0, 1)), ([0], (1, 0, 0)), ([1], (0, 1, 0))):
        fb = Framebuffer(8, 8)
        draw_triangles(fb, RasterState(), clip, colors, None, [[0, 1, 2]], flat=True,
                       provoking=provoking)
        covered = fb.color[..., 3] > 0
        assert np.all(fb.color[covered][:, :3] == expected)


def test_gouraud_interpolates_linearly_under_an_orthographic_projection():
    clip = window_clip([(0, 0), (16, 0), (0, 16)], 16, 16)
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], dtype=float)
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(), clip, colors, None, [[0, 1, 2]])
    # At pixel (3, 5) the centre (3.5, 5.5) has barycentrics (1 - x/16 - y/16, x/16, y/16).
    assert np.allclose(fb.color[5, 3, :3], [1 - 9 / 16, 3.5 / 16, 5.5 / 16], atol=1e-6)


def test_polygon_modes_draw_flagged_edges_and_vertices():
    clip = window_clip([(1.5, 1.5), (13.5, 1.5), (13.5, 13.5), (1.5, 13.5)], 16, 16)
    quad = [[0, 1, 2], [0, 2, 3]]
    flags = [[True, True, False], [False, True, True]]      # no diagonal
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(polygon_mode=("line", "line")), clip, np.ones((4, 4)), None,
                   quad, edge_flags=flags)
    drawn = fb.color[..., 0] > 0
    border = np.zeros((16, 16), dtype=bool)
    border[1, 1:13] = border[13, 2:14] = border[1:13, 13] = border[2:14, 1] = True
    assert np.array_equal(drawn, border)
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(polygon_mode=("point", "fill")), clip, np.ones((4, 4)), None,
                   quad, edge_flags=flags)
    ys, xs = np.nonzero(fb.color[..., 0] > 0)
    assert set(zip(xs.tolist(), ys.tolist())) == {(1, 1), (13, 1), (13, 13), (1, 13)}


def line_pixels(a, b, width: int = 16, height: int = 16, **state) -> set[tuple[int, int]]:
    fb = Framebuffer(width, height)
    draw_lines(fb, RasterState(depth_test=False, **state), window_clip([a, b], width, height),
               np.ones((2, 4)), [[0, 1]])
    ys, xs = np.nonzero(fb.color[..., 0] > 0)
    return set(zip(xs.tolist(), ys.tolist()))


def test_lines_draw_llvmpipes_end_pixels():
    # llvmpipe's rule, worked in its frame y' = 16 - y (framebuffer rows, top first); a, b are
    # an end's offsets from its pixel centre along the major and minor axis.
    # Horizontal through centres: the start lies inside its diamond (a = b = 0), which draws
    # its pixel; the end too, which leaves its pixel out: it moves back to x = 6. Columns 1 .. 5.
    assert line_pixels((1.5, 3.5), (6.5, 3.5)) == {(x, 3) for x in range(1, 6)}
    # Between two rows (y = 3): the parallelogram y in [2.5, 3.5] owns its bottom edge: row 2.
    assert line_pixels((1.0, 3.0), (6.0, 3.0)) == {(x, 2) for x in range(1, 6)}
    # An end on its diamond's edge (a = b = 1/4, |a| + |b| = 1/2) is outside for llvmpipe,
    # and the segment reaches the centre column (height frac(y') = 3/4 there, within the
    # pixel): the end pixel (4, 4) is drawn. OpenGL's rule (shifted by -eps) leaves it out.
    assert line_pixels((2.25, 4.25), (4.75, 4.25)) == {(2, 4), (3, 4), (4, 4)}
    # y-major, the start on its diamond's edge (a = b = 1/4) and past its centre row in the
    # direction of travel: not drawn, row 5 stays empty (OpenGL's rule draws (4, 5)). The end
    # (1.75, 1.5) lies inside its diamond, so it moves back to y = 2 (x = 1.75 + 0.4, snapped
    # to 2 + 38/256): rows 2 .. 4, at x = 2.55, 3.35, 4.15 -> columns 2, 3, 4.
    assert line_pixels((4.75, 5.25), (1.75, 1.5)) == {(2, 2), (3, 3), (4, 4)}
    # The moved end nudges the slope: the end (7.75, 4.375) lies inside its diamond, moves
    # back to x = 7, its y' 11.85 snapped to 11 + 218/256 (y = 4 + 38/256). At x = 6.5 the
    # snapped segment passes y = 3.9989, not 4: row 3 (OpenGL's rule takes row 4).
    assert line_pixels((5.25, 3.625), (7.75, 4.375)) == {(5, 3), (6, 3)}
    # Width 3 repeats the pixels across the minor axis, the end column excluded as above.
    assert line_pixels((1.5, 5.5), (4.5, 5.5), line_width=3) == \
        {(x, y) for x in range(1, 4) for y in (4, 5, 6)}


def test_wide_lines_cover_the_pixel_centres_within_half_the_width():
    # Width W (rounded to an integer) covers the centres within W/2 of the line's height v,
    # as llvmpipe's parallelogram: v = 5.25, W = 2 -> [4.25, 6.25): rows 4 and 5.
    assert line_pixels((1.5, 5.25), (4.5, 5.25), line_width=2) == \
        {(x, y) for x in range(1, 4) for y in (4, 5)}
    # v = 5.75, W = 4 (from 3.5, rounded): [3.75, 7.75): rows 4 .. 7.
    assert line_pixels((1.5, 5.75), (4.5, 5.75), line_width=3.5) == \
        {(x, y) for x in range(1, 4) for y in range(4, 8)}
    # At an exact centre v = 5.5 and W = 2: the bottom edge y = 4.5 owns its centres, the top
    # edge y = 6.5 not: rows 4 and 5.
    assert line_pixels((1.5, 5.5), (4.5, 5.5), line_width=2) == \
        {(x, y) for x in range(1, 4) for y in (4, 5)}
    # A y-major line at x = 3.25, W = 2: columns 2 and 3; the end (y = 4.5, inside its
    # diamond) moves back to y = 4.
    assert line_pixels((3.25, 1.5), (3.25, 4.5), line_width=2) == \
        {(x, y) for x in (2, 3) for y in range(1, 4)}
    # Sloped long edges own centres by the triangles' rule. Slope 1/2, W = 3, v = 2 + i / 2 in
    # column i: where v - 3/2 and v + 3/2 are both centres (even i), the rising line's upper
    # edge owns its centre and the lower one not, (v - 3/2, v + 3/2]; the falling line
    # (v = 6 - i / 2) the other way round, [v - 3/2, v + 3/2). Both ends lie inside their
    # diamonds: the start column 1 is drawn, the end's column 7 (centre 7.5 > 7.25) is not.
    rising = {1: 1, 2: 2, 3: 2, 4: 3, 5: 3, 6: 4}                 # column: lowest row
    falling = {1: 4, 2: 3, 3: 3, 4: 2, 5: 2, 6: 1}
    assert line_pixels((1.25, 2.375), (7.25, 5.375), line_width=3) == \
        {(x, y) for x, low in rising.items() for y in range(low, low + 3)}
    assert line_pixels((1.25, 5.625), (7.25, 2.625), line_width=3) == \
        {(x, y) for x, low in falling.items() for y in range(low, low + 3)}


def test_lines_interpolate_colour_and_are_clipped():
    fb = Framebuffer(16, 16)
    clip = window_clip([(0.5, 8.5), (16.5, 8.5)], 16, 16)
    clip[1] *= 4.0                                            # same point, w = 4
    clip[1, 0] = 3.0 * clip[1, 3]                             # far outside: clipped at x = w
    colors = np.array([[0, 0, 0, 1], [1, 1, 1, 1]], dtype=float)
    draw_lines(fb, RasterState(depth_test=False), clip, colors, [[0, 1]])
    assert np.all(fb.color[8, :, 3] == 1.0)                  # every column of the row drawn
    assert not fb.color[np.arange(16) != 8].any()
    # Window x runs from 0.5 (w = 1) to 32 (w = 4, x_ndc = 3): at screen fraction s the colour
    # is perspective-correct, (s / 4) / ((1 - s) / 1 + s / 4).
    s = (np.arange(16) + 0.5 - 0.5) / (32.0 - 0.5)
    assert np.allclose(fb.color[8, :, 0], (s / 4) / ((1 - s) + s / 4), atol=1e-6)
    # Along the major axis only (llvmpipe's wide-line formula): a whole column takes one colour,
    # t = (x_c - 2.75) / 8 at its centre x_c. The start (2.75, 4.5) lies inside its diamond, to
    # the right of the centre: it moves back to x = 2, and column 2 gets the colour extrapolated
    # to t = -1/32. The end (10.75, 8.5) moves back to x = 10: columns 2 .. 9.
    fb = Framebuffer(16, 16)
    colors = np.array([[0.5, 0, 0, 1], [1, 0, 0, 1]])
    draw_lines(fb, RasterState(depth_test=False, line_width=3),
               window_clip([(2.75, 4.5), (10.75, 8.5)], 16, 16), colors, [[0, 1]])
    ys, xs = np.nonzero(fb.color[..., 3] > 0)
    assert sorted(set(xs.tolist())) == list(range(2, 10)) and len(xs) == 3 * 8
    assert np.allclose(fb.color[ys, xs, 0], 0.5 + 0.5 * (xs + 0.5 - 2.75) / 8, atol=1e-6)
    assert np.isclose(fb.color[4, 2, 0], 0.5 - 0.5 / 32, atol=1e-6)


def test_points_are_squares_of_the_point_size():
    def points(x, y, size):
        fb = Framebuffer(16, 16)
        draw_points(fb, RasterState(point_size=size), window_clip([(x, y)], 16, 16),
                    np.ones((1, 4)))
        ys, xs = np.nonzero(fb.color[..., 0] > 0)
        return set(zip(xs.tolist(), ys.tolist()))

    assert points(5.3, 7.9, 1) == {(5, 7)}
    assert points(5.3, 7.9, 3) == {(x, y) for x in (4, 5, 6) for y in (6, 7, 8)}
    assert points(5.3, 7.9, 2) == {(x, y) for x in (4, 5) for y in (7, 8)}
    # Sizes halfway between integers round down (as llvmpipe): 2.5 draws 2 x 2, 3.6 draws 4 x 4.
    assert points(5.3, 7.9, 2.5) == points(5.3, 7.9, 2)
    assert len(points(8.0, 8.0, 3.6)) == 16 and len(points(8.0, 8.0, 1.5)) == 1
    outside = window_clip([(5, 5)], 16, 16)
    outside[0, 2] = 2.0                                       # beyond the far plane
    fb = Framebuffer(16, 16)
    draw_points(fb, RasterState(), outside, np.ones((1, 4)))
    assert not fb.color.any()


def test_viewport_scissor_and_colour_mask():
    clip = window_clip([(-4, -4), (20, -4), (-4, 20)], 8, 8)
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(viewport=(4, 4, 8, 8)), clip, WHITE, None, [[0, 1, 2]])
    drawn = fb.color[..., 0] > 0
    assert drawn[4:12, 4:12].all() and drawn.sum() == 64
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(viewport=(4, 4, 8, 8), scissor=(6, 0, 3, 16),
                                   color_mask=(False, True, True, True)),
                   clip, WHITE, None, [[0, 1, 2]])
    assert fb.color[..., 1].sum() == 24 and not fb.color[..., 0].any()


def test_framebuffer_rows_and_image():
    fb = Framebuffer(3, 2)
    fb.clear(color=(0.25, 0.5, 0.75), depth=0.5)
    fb.color[0, 0] = (1, 0, 0, 1)                              # window y = 0: the bottom row
    image = fb.to_image()
    assert image.rgb.shape == (2, 3, 3)
    assert tuple(image.rgb[1, 0]) == (1, 0, 0) and tuple(image.rgb[0, 0]) == (0.25, 0.5, 0.75)
    assert np.all(fb.depth == np.float32(round(0.5 * (2 ** 24 - 1)) / (2 ** 24 - 1)))


def test_bad_state_and_arrays_are_clear_errors():
    with pytest.raises(RasterError, match="depth_func.*allowed: never"):
        RasterState(depth_func="lessequal")
    with pytest.raises(RasterError, match="cull"):
        RasterState(cull="both")
    with pytest.raises(RasterError, match="polygon_mode"):
        RasterState(polygon_mode=("fill", "wire"))
    with pytest.raises(RasterError, match="viewport"):
        RasterState(viewport=(0, 0, 0, 4))
    fb = Framebuffer(4, 4)
    with pytest.raises(RasterError, match="clip has shape"):
        draw_triangles(fb, RasterState(), np.zeros((3, 3)), WHITE, None, [[0, 1, 2]])
    with pytest.raises(RasterError, match="triangles refers to vertex 3"):
        draw_triangles(fb, RasterState(), np.zeros((3, 4)), WHITE, None, [[0, 1, 3]])
    with pytest.raises(RasterError, match="front_colors"):
        draw_triangles(fb, RasterState(), np.zeros((3, 4)), np.ones((2, 4)), None, [[0, 1, 2]])
    with pytest.raises(RasterError, match="finite"):
        draw_lines(fb, RasterState(), np.full((2, 4), np.nan), np.ones((2, 4)), [[0, 1]])
    with pytest.raises(RasterError, match="size"):
        Framebuffer(0, 4)


def test_polygon_offset_pushes_depth_by_the_slope_and_units():
    # Window z = 0.25 + 0.01 x: max(|dz/dx|, |dz/dy|) = 0.01 per pixel.
    clip = window_clip([(0, 0), (16, 0), (0, 16)], 16, 16)
    clip[:, 2] = 2 * np.array([0.25, 0.25 + 0.16, 0.25]) - 1
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(offset_fill=True, offset_factor=2.0, offset_units=3.0), clip,
                   WHITE, None, [[0, 1, 2]])
    z = 0.25 + 0.01 * 3.5 + 2 * 0.01 + 3 / (2 ** 24 - 1)          # pixel (3, 5)
    assert fb.depth[5, 3] == np.float32(round(z * (2 ** 24 - 1)) / (2 ** 24 - 1))
    fb = Framebuffer(16, 16)
    draw_triangles(fb, RasterState(offset_line=True, offset_factor=2.0), clip, WHITE, None,
                   [[0, 1, 2]])                                      # fill: no offset
    assert fb.depth[5, 3] == np.float32(round((0.25 + 0.035) * (2 ** 24 - 1)) / (2 ** 24 - 1))


def test_a_wide_line_leaving_the_window_ends_where_its_centre_line_leaves():
    # y = 10 + (x - 2) / 4 leaves the 32 x 16 window through its top edge at x = 26: clipped at
    # the viewport (as llvmpipe clips lines), the 5-pixel-wide line stops there, although its
    # lower half would still cover rows 14 and 15 of columns 27 to 31.
    pixels = line_pixels((2.0, 10.0), (30.0, 17.0), width=32, height=16, line_width=5)
    columns = {x for x, _ in pixels}
    assert max(columns) <= 26 and {20, 24} <= columns
    assert {(24, y) for y in (13, 14, 15)} <= pixels


def test_unfilled_polygons_are_clipped_at_the_viewport_and_show_its_new_vertices():
    # Mode "point", size 3, triangle (-8, 4), (12, 4), (12, 12) in a 16 x 16 window: clipped at
    # x = 0 (as llvmpipe's draw pipeline clips unfilled polygons), it gains B = (0, 4), which
    # starts what is left of the flagged edge v0 -> v1 and so is drawn, and A = (0, 7.2), which
    # starts the clip-made edge A -> B and is not. Points are 3 x 3 around the pixel holding
    # the vertex: B's is (-1..1, 3..5), visible in columns 0 and 1.
    fb = Framebuffer(16, 16)
    corners = [(-8.0, 4.0), (12.0, 4.0), (12.0, 12.0)]
    draw_triangles(fb, RasterState(depth_test=False, polygon_mode=("point", "point"),
                                   point_size=3), window_clip(corners, 16, 16), WHITE, None,
                   [[0, 1, 2]])
    ys, xs = np.nonzero(fb.color[..., 0] > 0)
    pixels = set(zip(xs.tolist(), ys.tolist()))
    around = lambda x, y: {(x + i, y + j) for i in (-1, 0, 1) for j in (-1, 0, 1)}  # noqa: E731
    assert pixels == (around(0, 4) | around(12, 4) | around(12, 12)) & \
        {(x, y) for x in range(16) for y in range(16)}
