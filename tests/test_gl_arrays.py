"""Client vertex arrays draw what the same immediate-mode calls draw."""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import gl

VERTICES = np.array([[-0.9, -0.9, 0.0], [0.8, -0.7, 0.1], [0.7, 0.9, -0.2],
                     [-0.6, 0.6, 0.0], [0.0, 0.2, 0.3]])
NORMALS = np.array([[0, 0, 1], [0.3, 0, 0.95], [0, 0.4, 0.9], [-0.2, 0.2, 0.95], [0, 0, 1]])
COLORS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1]])
INDICES = [0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]


@pytest.fixture
def ctx():
    context = gl.Context(24, 24)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    yield context
    context.release()


def immediate(mode: int, order) -> np.ndarray:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(mode)
    for k in order:
        gl.glColor3f(*COLORS[k])
        gl.glNormal3f(*NORMALS[k])
        gl.glVertex3f(*VERTICES[k])
    gl.glEnd()
    return gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def test_draw_arrays_matches_immediate_mode(ctx) -> None:
    expected = immediate(gl.GL_TRIANGLE_FAN, range(5))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glEnableClientState(array)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, VERTICES)
    gl.glNormalPointer(gl.GL_FLOAT, 0, NORMALS)
    gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, (COLORS * 255).astype(np.uint8))
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 5)
    assert gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == expected


def test_draw_elements_with_each_index_type_and_a_stride(ctx) -> None:
    expected = immediate(gl.GL_TRIANGLES, INDICES)
    interleaved = np.hstack([VERTICES, NORMALS, COLORS]).astype(np.float32)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glEnableClientState(array)
    gl.glVertexPointer(3, gl.GL_FLOAT, 36, interleaved)
    gl.glNormalPointer(gl.GL_FLOAT, 0, NORMALS.astype(np.float32))
    gl.glColorPointerf(COLORS.astype(np.float32))
    for gl_type, dtype in ((gl.GL_UNSIGNED_BYTE, np.uint8), (gl.GL_UNSIGNED_SHORT, np.uint16),
                           (gl.GL_UNSIGNED_INT, np.uint32)):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawElements(gl.GL_TRIANGLES, len(INDICES), gl_type, np.array(INDICES, dtype))
        assert gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == expected
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDrawElementsui(gl.GL_TRIANGLES, INDICES)
    assert gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == expected


def test_disabled_arrays_use_the_current_normal_and_colour(ctx) -> None:
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glNormal3f(0, 0, 1)
    expected = None
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for v in VERTICES:
        gl.glVertex3f(*v)
    gl.glEnd()
    expected = gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointerd(VERTICES)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 5)
    assert gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == expected


def test_integer_normals_and_colours_are_normalized(ctx) -> None:
    pointer = gl.arrays.Pointer(3, gl.GL_SHORT, 0, np.array([32767, -32768, 0], np.int16))
    values = gl.arrays._normalized(pointer.read(0, 1, "normal"), gl.GL_SHORT)
    assert np.allclose(values, [[1.0, -1.0, 0.0]])  # max(c / 32767, -1): 0 stays 0, as Mesa
    ubyte = gl.arrays._normalized(np.array([[255.0, 0.0, 51.0]]), gl.GL_UNSIGNED_BYTE)
    assert np.allclose(ubyte, [[1.0, 0.0, 0.2]])


def test_short_arrays_and_missing_vertex_array(ctx) -> None:
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # no vertex array enabled: nothing drawn
    assert not ctx.rgba8()[..., :3].any()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros(6, np.float32))
    with pytest.raises(gl.GLArgumentError, match="holds 24 bytes"):
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)


def test_draws_after_a_bigger_one_reuse_its_buffers_without_its_leftovers(ctx) -> None:
    """The per-draw arrays live in reused scratch buffers (the context's and the
    framebuffer's); a small draw after a big one gives the pixels it gives on a fresh
    context."""
    expected = immediate(gl.GL_TRIANGLES, INDICES)
    rng = np.random.default_rng(11)
    big = rng.uniform(-1.0, 1.0, size=(3000, 3)).astype(np.float32)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glEnableClientState(array)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, big)
    gl.glNormalPointer(gl.GL_FLOAT, 0, big)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, np.abs(big))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(big))
    assert ctx.rgba8()[..., :3].any()
    clip = ctx.scratch.array("clip", (1, 4))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, VERTICES)
    gl.glNormalPointer(gl.GL_DOUBLE, 0, NORMALS)
    gl.glColorPointer(3, gl.GL_DOUBLE, 0, COLORS)
    gl.glDrawElementsui(gl.GL_TRIANGLES, np.array(INDICES, dtype=np.uint32))
    assert gl.glReadPixels(0, 0, 24, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == expected
    assert np.shares_memory(clip, ctx.scratch.array("clip", (1, 4)))
