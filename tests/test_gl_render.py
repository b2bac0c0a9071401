"""Pixels drawn through shadelab.gl against values worked out by hand from OpenGL's lighting
equation (OpenGL 2.1 section 2.14.1) and 8-bit conversion."""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import gl


@pytest.fixture
def ctx():
    context = gl.Context(9, 9)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    yield context
    context.release()


def square(z: float = 0.0, clockwise: bool = False) -> None:
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in corners[::-1] if clockwise else corners:
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def centre(ctx) -> np.ndarray:
    return ctx.rgba8()[4, 4].astype(int)


def byte(value: float) -> int:
    return int(np.rint(np.float32(min(max(value, 0.0), 1.0)) * np.float32(255)))


def test_clear_is_quantized_as_an_rgba8_buffer(ctx) -> None:
    gl.glClearColor(0.2, 0.3, 0.1, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    # 0.3 * 255 and 0.1 * 255 are exact halves in float32: nearest even, as llvmpipe
    assert gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == bytes([51, 76, 26, 204])
    pixels = gl.glReadPixels(0, 0, 3, 2, gl.GL_RGB, gl.GL_FLOAT)
    assert pixels.shape == (3, 2, 3) and pixels.dtype == np.float32
    assert np.allclose(pixels[..., 1], 76 / 255)


def test_diffuse_and_ambient_of_a_distant_light(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.25, 1.0, 1.0))
    square()
    # e + a_m a_global + d_m (n . l) d_l, n . l = 1: 0.2 * 0.2 + d
    assert centre(ctx)[:3].tolist() == [byte(0.54), byte(0.29), 255]


def test_specular_uses_the_half_vector_of_an_infinite_viewer(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.6, 0.8, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.0, 0.0, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 4.0)
    square()
    half = np.array([0.0, 0.6, 1.8]) / np.linalg.norm([0.0, 0.6, 1.8])
    assert centre(ctx)[0] == byte(half[2] ** 4)


def test_attenuation_and_spot_cone_of_a_positional_light(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.5)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 20.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in [(-1, -1), (1, -1), (0, 0), (-1, 1), (-1, -1), (0.0, 0.0)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    image = ctx.rgba8()
    # provoking vertex (0, 0, 0): d = 2, 1 / (1 + 0.5 * 2) = 0.5, on the axis of the cone
    assert image[1, 4, 0] == byte(0.5)
    # the second triangle's provoking vertex is the same point
    assert image[4, 1, 0] == byte(0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in [(-1, -1), (1, -1), (1.0, 0.0)]:
        gl.glVertex2f(x, y)
    gl.glEnd()
    # (1, 0, 0) is 26.6 degrees off the axis: outside the 20-degree cone, unlit
    assert ctx.rgba8()[1, 7, 0] == 0


def test_two_sided_lighting_lights_back_faces_with_the_back_material(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, -1.0, 0.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.0, 0.5, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.0, 0.0, 1.0))
    square(clockwise=True)
    # one-sided: the front material, n . l = -1 so ambient only (0.2 * 0.2)
    assert centre(ctx)[:3].tolist() == [byte(0.04), byte(0.04), byte(0.04)]
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    square(clockwise=True)
    assert centre(ctx)[:3].tolist() == [byte(0.04), byte(0.54), byte(0.04)]


def test_flat_shading_takes_the_provoking_vertex_colour(ctx) -> None:
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_POLYGON)
    for color, (x, y) in zip([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)],
                             [(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        gl.glColor3f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()
    assert np.all(ctx.rgba8()[..., :3] == [255, 0, 0])
    gl.glBegin(gl.GL_QUADS)
    for color, (x, y) in zip([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)],
                             [(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        gl.glColor3f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()
    assert np.all(ctx.rgba8()[..., :3] == [255, 255, 255])


def test_phong_win_lights_every_pixel(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 60.0)
    square()
    # Gouraud: each corner sees the light along (-x, -y, 1) / sqrt(3); the centre, on the
    # quads' diagonal, is the corners' mean
    light = np.array([1.0, 1.0, 1.0]) / np.sqrt(3)
    half = (light + [0, 0, 1]) / np.linalg.norm(light + [0, 0, 1])
    assert centre(ctx)[0] == byte(0.5 * light[2] + 0.4 * half[2] ** 60)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    square()
    # per pixel at the centre: n . l = 1 and n . h = 1
    assert centre(ctx)[0] == byte(0.5 + 0.4)


def test_depth_test_and_mask(ctx) -> None:
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glColor3f(1, 0, 0)
    square(z=0.5)
    gl.glColor3f(0, 1, 0)
    square(z=-0.5)  # farther (eye looks down -z): hidden
    assert centre(ctx)[:3].tolist() == [255, 0, 0]
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColor3f(0, 0, 1)
    square(z=1.0)
    gl.glColor3f(1, 1, 0)
    square(z=0.8)  # the blue square did not write depth: yellow passes
    assert centre(ctx)[:3].tolist() == [255, 255, 0]
    depth = gl.glReadPixels(4, 4, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert depth.shape == (1, 1) and depth[0, 0] == pytest.approx(0.5 - 0.5 * 0.5 / 2,
                                                                  abs=1e-6)


def test_scissored_clear_and_colour_mask(ctx) -> None:
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 0, 3, 2)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    image = ctx.rgba8()
    assert image[0, 0, :3].tolist() == [0, 255, 0] and image[2, 0, :3].tolist() == [255] * 3


def test_separate_specular_sums_clamped_colours_per_fragment(ctx) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.3, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    square()
    # primary: red 0.04 + 1.0 clamped to 1, green 0.04 + 0.3; secondary 0.5 each
    assert centre(ctx)[:3].tolist() == [255, byte(0.84), byte(0.54)]


def test_lines_and_points_are_drawn_with_their_widths(ctx) -> None:
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0.0, 0.0)
    gl.glEnd()
    drawn = ctx.rgba8()[..., 0] > 0
    assert drawn.sum() == 9 and drawn[3:6, 3:6].all()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(-1.0, 0.1)
    gl.glVertex2f(1.0, 0.1)
    gl.glEnd()
    assert (ctx.rgba8()[..., 0] > 0).sum(axis=1).tolist() == [0, 0, 0, 0, 9, 0, 0, 0, 0]


def test_buffers_start_as_osmesas_so_depth_testing_before_a_depth_clear_draws_nothing(ctx) -> None:
    assert not ctx.rgba8().any()                     # colour 0, alpha 0
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(1.0, 0.5, 0.25)
    square(z=0.5)                                    # window z 0.375 is not < 0: nothing
    assert not ctx.rgba8()[..., :3].any()
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)               # depth 1 from here on
    square(z=0.5)
    assert centre(ctx).tolist() == [255, byte(0.5), byte(0.25), 255]
