"""GLUT over offscreen contexts: freeglut's shapes, the event loop and its frames, glutGet,
and the Tk window's event translation."""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import gl, glut
from shadelab.gl import glut_window, tk_window
from shadelab.gl.glut_shapes import circle_table, polyhedron, teapot_geometry


@pytest.fixture
def frames():
    collected = []
    glut_window.configure(frames=3, sink=lambda index, image: collected.append((index, image)))
    yield collected
    glut_window.configure()


def window(mode: int = glut.GLUT_DOUBLE, size=(32, 24)) -> int:
    glut.glutInit([])
    glut.glutInitDisplayMode(mode | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(*size)
    return glut.glutCreateWindow(b"test")


def test_the_loop_presents_swapped_frames_and_returns(frames) -> None:
    window()
    shown = []

    def display() -> None:
        shown.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
        gl.glClearColor(len(shown) / 4, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()

    glut.glutDisplayFunc(display)
    glut.glutIdleFunc(glut.glutPostRedisplay)
    glut.glutMainLoop()
    assert [i for i, _ in frames] == [0, 1, 2]
    assert [round(img.rgb[0, 0, 0] * 4) for _, img in frames] == [1, 2, 3]
    assert shown == [0, 16, 33]


def test_single_buffered_frames_come_from_glflush_not_from_reshape(frames) -> None:
    window(glut.GLUT_SINGLE)
    calls = []

    def reshape(w: int, h: int) -> None:
        calls.append(("reshape", w, h))
        gl.glViewport(0, 0, w, h)
        gl.glFlush()

    def display() -> None:
        calls.append("display")
        gl.glFlush()

    glut.glutReshapeFunc(reshape)
    glut.glutDisplayFunc(display)
    glut.glutMainLoop()
    assert calls == [("reshape", 32, 24), "display"] and len(frames) == 1


def test_a_single_buffered_display_is_one_frame_whatever_it_flushes_on_the_way(frames) -> None:
    window(glut.GLUT_SINGLE)

    def display() -> None:
        gl.glClearColor(0.0, 0.0, 1.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glFlush()
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glRectf(-1.0, -1.0, 0.0, 1.0)   # the left half, after the first glFlush
        gl.glFinish()

    glut.glutDisplayFunc(display)
    glut.glutMainLoop()
    assert len(frames) == 1
    rgb = frames[0][1].rgb
    assert np.allclose(rgb[:, :16], [1, 0, 0]) and np.allclose(rgb[:, 16:], [0, 0, 1])


def test_timers_run_in_virtual_time_and_a_display_without_present_makes_a_frame(frames) -> None:
    window()
    fired = []

    def timer(value: int) -> None:
        fired.append((value, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        glut.glutPostRedisplay()
        if value < 2:
            glut.glutTimerFunc(100, timer, value + 1)

    glut.glutDisplayFunc(lambda: None)
    glut.glutTimerFunc(250, timer, 0)
    glut.glutMainLoop()
    assert fired == [(0, 250), (1, 350)] and len(frames) == 3


def test_default_reshape_sets_the_viewport_and_glutGet_reports_the_window(frames) -> None:
    window(size=(40, 30))
    glut.glutDisplayFunc(lambda: None)
    glut.glutMainLoop()
    assert gl.glGetIntegerv(gl.GL_VIEWPORT).tolist() == [0, 0, 40, 30]
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 40
    assert glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER) == 1
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_HEIGHT) == 30
    with pytest.warns(UserWarning):
        assert glut.glutGet(9999) == -1


def test_size_override_and_errors() -> None:
    glut_window.configure(size=(10, 6))
    window(size=(300, 300))
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 10
    glut_window.configure()
    with pytest.raises(glut_window.GlutError, match="glutInit"):
        glut.glutCreateWindow(b"too early")
    glut.glutInit()
    glut.glutCreateWindow(b"no display callback")
    with pytest.raises(glut_window.GlutError, match="glutDisplayFunc"):
        glut.glutMainLoop()
    glut_window.configure()


def test_circle_tables_and_sphere_geometry() -> None:
    sin, cos = circle_table(-4, False)
    assert np.allclose(sin, [0, -1, 0, 1, 0], atol=1e-7) and np.allclose(cos, [1, 0, -1, 0, 1],
                                                                          atol=1e-7)
    sin, cos = circle_table(2, True)
    assert sin.tolist() == [0.0, 1.0, 0.0] and cos[-1] == -1.0
    context = gl.Context(8, 8)
    glut.glutSolidSphere(1.5, 6, 4)
    (positions,) = [c[0] for c in context.batch.chunks]
    assert len(positions) == 6 * 3 + 2
    assert np.allclose(np.linalg.norm(positions[:, :3], axis=1), 1.5, atol=1e-6)
    table = np.array(context.batch.prims).reshape(-1, 3)
    assert (table[:, 0] == gl.GL_TRIANGLE_STRIP).all() and (table[:, 2] == 14).all()
    assert gl.glIsEnabled(gl.GL_VERTEX_ARRAY) == 0  # freeglut turns its arrays off again
    context.release()


def test_polyhedra_have_freeglut_faces_and_normals() -> None:
    for name, faces, per, length in (("tetrahedron", 4, 3, 1.0), ("octahedron", 8, 3, 1.0),
                                     ("cube", 6, 4, 1.0), ("dodecahedron", 12, 5, 1.0),
                                     ("icosahedron", 20, 3, 0.9574541)):
        vertices, normals, triangles = polyhedron(name)
        assert len(vertices) == faces * per
        # freeglut's icosahedron normals are cross products of its edges, not unit vectors
        assert np.allclose(np.linalg.norm(normals, axis=1), length, atol=1e-6)
        # each face lies in the plane its normal gives
        offsets = np.einsum("ij,ij->i", vertices, normals).reshape(faces, per)
        assert np.allclose(offsets, offsets[:, :1], atol=1e-5)
        assert (triangles is None) == (per == 3)


def test_teapot_is_freeglut_sized_with_unit_normals() -> None:
    vertices, normals = teapot_geometry(1.0, 8)
    assert vertices.shape == (32 * 64, 3)
    assert np.allclose(vertices.min(axis=0), [-1.5, -0.7875, -1.0], atol=2e-3)
    assert np.allclose(vertices.max(axis=0), [1.717, 0.7875, 1.0], atol=2e-3)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)


def test_tk_key_and_modifier_translation() -> None:
    assert tk_window.key_event("a", "a") == ("keyboard", b"a")
    assert tk_window.key_event("Escape", "\x1b") == ("keyboard", b"\x1b")
    assert tk_window.key_event("Up", "") == ("special", glut.GLUT_KEY_UP)
    assert tk_window.key_event("F5", "") == ("special", glut.GLUT_KEY_F5)
    assert tk_window.key_event("Shift_L", "") is None
    assert tk_window.modifiers(0x0001 | 0x0004) == glut.GLUT_ACTIVE_SHIFT | glut.GLUT_ACTIVE_CTRL
    ppm = tk_window.ppm(np.full((2, 3, 3), 0.5, np.float32))
    assert ppm.startswith(b"P6 3 2 255\n") and len(ppm) == len(b"P6 3 2 255\n") + 18
