"""shadelab.gl against Mesa: the same unchanged PyOpenGL programs rendered by both.

Each program in gl_programs/ (and the lecture's sphere in examples/gl/) is a complete GLUT
program. shadelab runs it with `shadelab gl`'s runner; Mesa (OSMesa through PyOpenGL) runs it
with GLUT's window calls replaced by a shim that calls reshape and display once in an OSMesa
context, while freeglut's own shape functions draw (freeglut is told it is initialized; it
draws through the fixed-function arrays of the current context). The issue's bar: at least
99.5 % of all pixels within 1/255 per channel, and wire-frame lines at most one pixel off
(every pixel a line program draws is within one pixel of a pixel the other renderer draws).
"""

from __future__ import annotations

import ctypes
import re
import runpy
import sys
import types
from pathlib import Path

import numpy as np
import pytest

from .oracles import mesa_available, mesa_render

HERE = Path(__file__).parent
EXAMPLES = HERE.parent.parent / "examples" / "gl"
PROGRAMS = sorted(p for p in (HERE / "gl_programs").glob("*.py") if not p.name.startswith("_"))
PROGRAMS.append(EXAMPLES / "sphere.py")
LINE_PROGRAMS = {"primitives", "flat_provoking", "clipped_quads_wide_lines", "quadric_styles", "glut_wires",
                 "polygon_modes", "vertex_arrays", "display_lists", "teapot_scene",
                 "matrices_viewports", "sphere"}
SIZE = re.compile(r"glutInitWindowSize\((\d+), (\d+)\)")
RESULTS: dict[str, tuple[int, int]] = {}


def window_size(program: Path) -> tuple[int, int]:
    """The size the program asks glutInitWindowSize for."""
    found = SIZE.search(program.read_text())
    assert found, f"{program.name} has no glutInitWindowSize(W, H)"
    return int(found[1]), int(found[2])


def _freeglut():
    """PyOpenGL's freeglut, marked initialized so that its shapes draw without a window."""
    import OpenGL.platform
    from OpenGL import GLUT

    library = OpenGL.platform.PLATFORM.GLUT
    if library is None:
        pytest.skip("freeglut (libglut) is not installed")
    state = (ctypes.c_ubyte * 32).in_dll(library, "fgState")
    state[28] = 1  # SFG_State.Initialised, after Position, Size and DisplayMode
    return GLUT


def mesa_program(program: Path) -> np.ndarray:
    """The program's first frame on Mesa, RGB uint8, top row first."""
    from OpenGL import GL

    glut = _freeglut()
    width, height = window_size(program)
    callbacks: dict[str, object] = {}

    def main_loop() -> None:
        if "reshape" in callbacks:
            callbacks["reshape"](width, height)
        else:
            GL.glViewport(0, 0, width, height)
        callbacks["display"]()

    shim = types.ModuleType("OpenGL.GLUT")
    shim.__dict__.update({k: v for k, v in vars(glut).items() if not k.startswith("__")})
    ignore = lambda *args: None  # noqa: E731
    shim.__dict__.update(
        glutInit=lambda *args: list(args[0]) if args else [], glutInitDisplayMode=ignore,
        glutInitWindowSize=ignore, glutInitWindowPosition=ignore, glutCreateWindow=lambda t: 1,
        glutDisplayFunc=lambda f: callbacks.__setitem__("display", f),
        glutReshapeFunc=lambda f: callbacks.__setitem__("reshape", f),
        glutKeyboardFunc=ignore, glutSpecialFunc=ignore, glutMouseFunc=ignore,
        glutMotionFunc=ignore, glutIdleFunc=ignore, glutTimerFunc=ignore,
        glutPostRedisplay=ignore, glutSwapBuffers=GL.glFlush, glutMainLoop=main_loop)
    saved = sys.modules.get("OpenGL.GLUT")
    sys.modules["OpenGL.GLUT"] = shim
    try:
        rgba = mesa_render(width, height,
                           lambda: runpy.run_path(str(program), run_name="__main__"))
    finally:
        sys.modules["OpenGL.GLUT"] = saved
    return rgba[..., :3]


def shadelab_program(program: Path, tmp_path: Path) -> np.ndarray:
    """The program's first frame on shadelab (through `shadelab gl`'s runner)."""
    from shadelab.gl.runner import run_program
    from shadelab.image import Image

    written = run_program(program, tmp_path / "frame.png")
    return np.rint(np.clip(Image.load(written[0]).rgb, 0, 1) * 255).astype(np.uint8)


def within(ours: np.ndarray, mesa: np.ndarray) -> np.ndarray:
    """Pixels within 1/255 per channel."""
    return np.abs(ours.astype(np.int64) - mesa.astype(np.int64)).max(axis=2) <= 1


def drawn(image: np.ndarray) -> np.ndarray:
    """Pixels that differ from the background (the colour of the top-left corner)."""
    return np.abs(image.astype(np.int64) - image[0, 0].astype(np.int64)).max(axis=2) > 1


def near(mask: np.ndarray, other: np.ndarray) -> np.ndarray:
    """Pixels of `mask` with a pixel of `other` at most one pixel away (3 x 3)."""
    padded = np.pad(other, 1)
    h, w = mask.shape
    found = np.zeros_like(mask)
    for dy in range(3):
        for dx in range(3):
            found |= padded[dy:dy + h, dx:dx + w]
    return ~mask | found


@pytest.fixture(scope="module", autouse=True)
def _mesa():
    reason = mesa_available()
    if reason:
        pytest.skip(reason)
    yield
    if RESULTS:
        good = sum(g for g, _ in RESULTS.values())
        total = sum(t for _, t in RESULTS.values())
        print(f"\nshadelab.gl vs Mesa: {good}/{total} pixels match ({100 * good / total:.3f} %)")


@pytest.mark.parametrize("program", PROGRAMS, ids=lambda p: p.stem)
def test_program_matches_mesa(program: Path, tmp_path: Path) -> None:
    mesa = mesa_program(program)
    ours = shadelab_program(program, tmp_path)
    assert ours.shape == mesa.shape
    assert drawn(mesa).mean() > 0.02, "the program drew nothing on Mesa"
    ok = within(ours, mesa)
    RESULTS[program.stem] = (int(ok.sum()), ok.size)
    print(f"{program.stem}: {ok.mean():.4%} of pixels within 1/255")
    assert ok.mean() >= (0.985 if program.stem in LINE_PROGRAMS else 0.999)
    if program.stem in LINE_PROGRAMS:
        ours_drawn, mesa_drawn = drawn(ours), drawn(mesa)
        assert near(ours_drawn, mesa_drawn).all() and near(mesa_drawn, ours_drawn).all(), \
            "a line pixel is more than one pixel away from the other renderer's lines"


def test_all_programs_together_match_at_least_99_5_percent() -> None:
    if len(RESULTS) < len(PROGRAMS):
        pytest.skip("needs every program's result (run the whole module)")
    good = sum(g for g, _ in RESULTS.values())
    total = sum(t for _, t in RESULTS.values())
    assert good / total >= 0.995


def test_the_suite_has_at_least_15_programs_of_its_own() -> None:
    assert len([p for p in PROGRAMS if p.parent.name == "gl_programs"]) >= 15


# ------------------------------------------------------------------ errors and queries vs Mesa

def _begin(call):
    """`call` between glBegin and glEnd."""
    def run(GL, GLU):
        GL.glBegin(GL.GL_TRIANGLES)
        try:
            call(GL, GLU)
        finally:
            GL.glEnd()
    return run


def _push(times):
    def run(GL, GLU):
        for _ in range(times):
            GL.glPushMatrix()
    return run


ERROR_CASES = {
    "glMatrixMode bad enum": lambda GL, GLU: GL.glMatrixMode(0x1234),
    "glBegin bad mode": lambda GL, GLU: (GL.glBegin(0x1234), GL.glEnd()),
    "glBegin inside glBegin": _begin(lambda GL, GLU: GL.glBegin(GL.GL_POINTS)),
    "glEnd without glBegin": lambda GL, GLU: GL.glEnd(),
    "modelview stack overflow": _push(40),
    "projection stack overflow": lambda GL, GLU: (GL.glMatrixMode(GL.GL_PROJECTION),
                                                  _push(40)(GL, GLU)),
    "texture stack overflow": lambda GL, GLU: (GL.glMatrixMode(GL.GL_TEXTURE), _push(12)(GL, GLU)),
    "stack underflow": lambda GL, GLU: GL.glPopMatrix(),
    "shininess 200": lambda GL, GLU: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 200.0),
    "shininess -1": lambda GL, GLU: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, -1.0),
    "cutoff 120": lambda GL, GLU: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 120.0),
    "cutoff -1": lambda GL, GLU: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, -1.0),
    "spot exponent 129": lambda GL, GLU: GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_EXPONENT, 129.0),
    "negative attenuation": lambda GL, GLU: GL.glLightf(GL.GL_LIGHT0,
                                                        GL.GL_QUADRATIC_ATTENUATION, -0.5),
    "GL_LIGHT8": lambda GL, GLU: GL.glLightfv(GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE, (1, 1, 1, 1)),
    "glLight bad pname": lambda GL, GLU: GL.glLightf(GL.GL_LIGHT0, 0x1234, 1.0),
    "glMaterial bad face": lambda GL, GLU: GL.glMaterialfv(0x1234, GL.GL_DIFFUSE, (1, 0, 0, 1)),
    "glMaterial bad pname": lambda GL, GLU: GL.glMaterialfv(GL.GL_FRONT, GL.GL_POSITION,
                                                            (1, 0, 0, 1)),
    "glGetMaterial GL_FRONT_AND_BACK": lambda GL, GLU: GL.glGetMaterialfv(GL.GL_FRONT_AND_BACK,
                                                                         GL.GL_DIFFUSE),
    "color control bad": lambda GL, GLU: GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, 7),
    "glLightModel bad pname": lambda GL, GLU: GL.glLightModelf(0x1234, 1.0),
    "glColorMaterial bad face": lambda GL, GLU: GL.glColorMaterial(0x1234, GL.GL_DIFFUSE),
    "glColorMaterial bad mode": lambda GL, GLU: GL.glColorMaterial(GL.GL_FRONT,
                                                                    GL.GL_SHININESS),
    "glEnable bad cap": lambda GL, GLU: GL.glEnable(0x1234),
    "glDisable bad cap": lambda GL, GLU: GL.glDisable(0x1234),
    "glIsEnabled bad cap": lambda GL, GLU: GL.glIsEnabled(0x1234),
    "glViewport negative": lambda GL, GLU: GL.glViewport(0, 0, -4, 4),
    "glDepthFunc bad": lambda GL, GLU: GL.glDepthFunc(0x1234),
    "glCullFace bad": lambda GL, GLU: GL.glCullFace(0x1234),
    "glFrontFace bad": lambda GL, GLU: GL.glFrontFace(0x1234),
    "glPolygonMode bad face": lambda GL, GLU: GL.glPolygonMode(0x1234, GL.GL_LINE),
    "glPolygonMode bad mode": lambda GL, GLU: GL.glPolygonMode(GL.GL_FRONT, 0x1234),
    "glShadeModel bad": lambda GL, GLU: GL.glShadeModel(0x1234),
    "glLineWidth 0": lambda GL, GLU: GL.glLineWidth(0.0),
    "glPointSize -1": lambda GL, GLU: GL.glPointSize(-1.0),
    "glHint bad target": lambda GL, GLU: GL.glHint(0x1234, GL.GL_NICEST),
    "glHint bad mode": lambda GL, GLU: GL.glHint(GL.GL_PERSPECTIVE_CORRECTION_HINT, 0x1234),
    "glClear bad bits": lambda GL, GLU: GL.glClear(0x1),
    "glOrtho degenerate": lambda GL, GLU: GL.glOrtho(0, 0, -1, 1, -1, 1),
    "glFrustum near 0": lambda GL, GLU: GL.glFrustum(-1, 1, -1, 1, 0, 10),
    "glFrustum near = far": lambda GL, GLU: GL.glFrustum(-1, 1, -1, 1, 2, 2),
    "glGetString bad": lambda GL, GLU: GL.glGetString(0x1234),
    "glNewList 0": lambda GL, GLU: GL.glNewList(0, GL.GL_COMPILE),
    "glNewList bad mode": lambda GL, GLU: GL.glNewList(1, 0x1234),
    "glNewList inside glNewList": lambda GL, GLU: _nested_lists(GL),
    "glEndList without glNewList": lambda GL, GLU: GL.glEndList(),
    "glGenLists negative": lambda GL, GLU: GL.glGenLists(-1),
    "glDeleteLists negative": lambda GL, GLU: GL.glDeleteLists(1, -1),
    "glDrawArrays bad mode": lambda GL, GLU: GL.glDrawArrays(0x1234, 0, 3),
    "glDrawArrays negative count": lambda GL, GLU: GL.glDrawArrays(GL.GL_TRIANGLES, 0, -1),
    "glDrawElements bad type": lambda GL, GLU: GL.glDrawElements(
        GL.GL_TRIANGLES, 3, GL.GL_FLOAT, np.zeros(3, np.float32)),
    "glVertexPointer size 1": lambda GL, GLU: GL.glVertexPointer(1, GL.GL_FLOAT, 0,
                                                                 np.zeros(3, np.float32)),
    "glVertexPointer bad type": lambda GL, GLU: GL.glVertexPointer(3, GL.GL_UNSIGNED_BYTE, 0,
                                                                   np.zeros(3, np.uint8)),
    "glVertexPointer negative stride": lambda GL, GLU: GL.glVertexPointer(
        3, GL.GL_FLOAT, -4, np.zeros(3, np.float32)),
    "glColorPointer size 2": lambda GL, GLU: GL.glColorPointer(2, GL.GL_FLOAT, 0,
                                                               np.zeros(4, np.float32)),
    "glNormalPointer bad type": lambda GL, GLU: GL.glNormalPointer(GL.GL_UNSIGNED_BYTE, 0,
                                                                   np.zeros(3, np.uint8)),
    "glEnableClientState bad": lambda GL, GLU: GL.glEnableClientState(GL.GL_LIGHTING),
    "glDisableClientState bad": lambda GL, GLU: GL.glDisableClientState(0x1234),
    "glEnable inside glBegin": _begin(lambda GL, GLU: GL.glEnable(GL.GL_LIGHTING)),
    "glLightfv inside glBegin": _begin(lambda GL, GLU: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE,
                                                                    (0.5, 0.5, 0.5, 1.0))),
    "glTranslatef inside glBegin": _begin(lambda GL, GLU: GL.glTranslatef(1.0, 2.0, 3.0)),
    "glGetFloatv inside glBegin": _begin(lambda GL, GLU: GL.glGetFloatv(GL.GL_LINE_WIDTH)),
    "glNewList inside glBegin": _begin(lambda GL, GLU: GL.glNewList(3, GL.GL_COMPILE)),
    "glDrawArrays inside glBegin": _begin(lambda GL, GLU: GL.glDrawArrays(GL.GL_POINTS, 0, 0)),
    "glFlush inside glBegin": _begin(lambda GL, GLU: GL.glFlush()),
    "glClear inside glBegin": _begin(lambda GL, GLU: GL.glClear(GL.GL_COLOR_BUFFER_BIT)),
    "glMaterial inside glBegin is allowed": _begin(
        lambda GL, GLU: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 5.0)),
    "glCallList inside glBegin is allowed": _begin(lambda GL, GLU: GL.glCallList(77)),
    "gluPerspective inside glBegin": _begin(lambda GL, GLU: GLU.gluPerspective(45, 1, 1, 10)),
}


def _nested_lists(GL) -> None:
    GL.glNewList(7, GL.GL_COMPILE)
    try:
        GL.glNewList(8, GL.GL_COMPILE)
    finally:
        GL.glEndList()


def state_after(GL) -> dict:
    """State the error cases must leave as it was: queried the same way on both."""
    mat = GL.glGetMaterialfv
    return {
        "matrix mode": GL.glGetIntegerv(GL.GL_MATRIX_MODE),
        "depths": [GL.glGetIntegerv(p) for p in (GL.GL_MODELVIEW_STACK_DEPTH,
                                                 GL.GL_PROJECTION_STACK_DEPTH,
                                                 GL.GL_TEXTURE_STACK_DEPTH)],
        "modelview": GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX),
        "projection": GL.glGetFloatv(GL.GL_PROJECTION_MATRIX),
        "shininess": mat(GL.GL_FRONT, GL.GL_SHININESS),
        "diffuse": mat(GL.GL_FRONT, GL.GL_DIFFUSE),
        "cutoff": GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF),
        "exponent": GL.glGetLightfv(GL.GL_LIGHT1, GL.GL_SPOT_EXPONENT),
        "attenuation": GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION),
        "light0 diffuse": GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE),
        "viewport": GL.glGetIntegerv(GL.GL_VIEWPORT),
        "lighting": GL.glIsEnabled(GL.GL_LIGHTING),
        "line width": GL.glGetFloatv(GL.GL_LINE_WIDTH),
        "color control": GL.glGetIntegerv(GL.GL_LIGHT_MODEL_COLOR_CONTROL),
        "color material": [GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_FACE),
                           GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_PARAMETER)],
        "depth func": GL.glGetIntegerv(GL.GL_DEPTH_FUNC),
        "polygon mode": GL.glGetIntegerv(GL.GL_POLYGON_MODE),
        "shade model": GL.glGetIntegerv(GL.GL_SHADE_MODEL),
    }


def _run_case(GL, GLU, case, error_type) -> tuple[int, dict]:
    """The first GL error the case raises (0 if none) and the state after it."""
    try:
        case(GL, GLU)
        code = GL.glGetError()
    except error_type as exc:
        code = exc.err
    return int(code), state_after(GL)


def _mesa_cases() -> dict[str, tuple[int, dict]]:
    from OpenGL import GL, GLU
    from OpenGL.error import GLError

    results = {}
    for name, case in ERROR_CASES.items():
        mesa_render(8, 8, lambda: results.__setitem__(name, _run_case(GL, GLU, case, GLError)))
    return results


def _same(a, b) -> bool:
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.allclose(a, b, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("checking", [True, False], ids=["checking on", "checking off"])
def test_error_cases_match_mesa_and_have_no_effect(checking: bool) -> None:
    from shadelab import gl, glu

    mesa = _mesa_cases()
    gl.set_error_checking(checking)
    try:
        for name, case in ERROR_CASES.items():
            ctx = gl.Context(8, 8)
            code, after = _run_case(gl, glu, case, gl.GLError)
            assert not ctx.in_begin
            assert code == mesa[name][0], f"{name}: error {code:#x}, Mesa {mesa[name][0]:#x}"
            for key, value in mesa[name][1].items():
                assert _same(after[key], value), f"{name}: {key} {after[key]} != Mesa {value}"
            ctx.release()
    finally:
        gl.set_error_checking(True)


def _set_state(GL, GLU) -> None:
    """A state far from the defaults, for the queries."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(50.0, 1.3, 0.5, 40.0)
    GL.glPushMatrix()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GLU.gluLookAt(1.0, 2.0, 5.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.2)
    GL.glRotatef(33.0, 0.3, 1.0, 0.2)
    GL.glTranslatef(0.5, -1.0, 0.25)
    GL.glPushMatrix()
    GL.glScalef(2.0, 0.5, 1.5)
    GL.glViewport(3, 4, 50, 40)
    GL.glDepthRange(0.1, 0.9)
    GL.glClearColor(0.2, 0.4, 0.6, 0.8)
    GL.glClearDepth(0.75)
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glCullFace(GL.GL_FRONT)
    GL.glFrontFace(GL.GL_CW)
    GL.glPolygonMode(GL.GL_BACK, GL.GL_LINE)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glLineWidth(2.5)
    GL.glPointSize(3.5)
    GL.glHint(GL.GL_LINE_SMOOTH_HINT, GL.GL_NICEST)
    for cap in (GL.GL_LIGHTING, GL.GL_LIGHT3, GL.GL_DEPTH_TEST, GL.GL_CULL_FACE,
                GL.GL_NORMALIZE, GL.GL_COLOR_MATERIAL):
        GL.glEnable(cap)
    GL.glDisable(GL.GL_DITHER)
    GL.glColorMaterial(GL.GL_BACK, GL.GL_SPECULAR)
    GL.glColor4f(0.3, 0.5, 0.7, 0.9)
    GL.glNormal3f(0.1, 0.2, 0.9)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.15, 0.2, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_SPOT_DIRECTION, (0.0, -1.0, -0.5))
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_DIFFUSE, (0.9, 0.8, 0.7, 0.6))
    GL.glLightiv(GL.GL_LIGHT3, GL.GL_SPECULAR, (2 ** 30, 2 ** 29, 0, 2 ** 31 - 1))
    GL.glLightf(GL.GL_LIGHT3, GL.GL_SPOT_CUTOFF, 40.0)
    GL.glLighti(GL.GL_LIGHT3, GL.GL_SPOT_EXPONENT, 12)
    GL.glLightf(GL.GL_LIGHT3, GL.GL_LINEAR_ATTENUATION, 0.25)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (0.3, 0.2, 0.1, 1.0))
    GL.glMaterialfv(GL.GL_BACK, GL.GL_EMISSION, (0.05, 0.1, 0.15, 1.0))
    GL.glMaterialiv(GL.GL_FRONT, GL.GL_DIFFUSE, (2 ** 30, 2 ** 31 - 1, 2 ** 28, 2 ** 31 - 1))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 42.5)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(2, GL.GL_DOUBLE, 24, np.zeros(12))
    GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 0, np.zeros(9, np.uint8))
    GL.glListBase(5)


def _queries(GL) -> dict:
    """Every glGet* pname shadelab answers, through all four getters, and glGetLight/Material."""
    from shadelab.gl import capabilities, queries

    out = {}
    for pname in list(queries.QUERIES) + list(capabilities.SERVER_CAPS + capabilities.CLIENT_ARRAYS):
        for getter in ("glGetFloatv", "glGetDoublev", "glGetIntegerv", "glGetBooleanv"):
            out[(getter, pname)] = getattr(GL, getter)(pname)
    for pname in (GL.GL_AMBIENT, GL.GL_DIFFUSE, GL.GL_SPECULAR, GL.GL_POSITION,
                  GL.GL_SPOT_DIRECTION, GL.GL_SPOT_EXPONENT, GL.GL_SPOT_CUTOFF,
                  GL.GL_CONSTANT_ATTENUATION, GL.GL_LINEAR_ATTENUATION,
                  GL.GL_QUADRATIC_ATTENUATION):
        for light in (GL.GL_LIGHT0, GL.GL_LIGHT3, GL.GL_LIGHT7):
            out[("light f", light, pname)] = GL.glGetLightfv(light, pname)
            out[("light i", light, pname)] = GL.glGetLightiv(light, pname)
    for pname in (GL.GL_AMBIENT, GL.GL_DIFFUSE, GL.GL_SPECULAR, GL.GL_EMISSION, GL.GL_SHININESS,
                  GL.GL_COLOR_INDEXES):
        for face in (GL.GL_FRONT, GL.GL_BACK):
            out[("material f", face, pname)] = GL.glGetMaterialfv(face, pname)
            out[("material i", face, pname)] = GL.glGetMaterialiv(face, pname)
    for cap in capabilities.SERVER_CAPS + capabilities.CLIENT_ARRAYS:
        out[("enabled", cap)] = GL.glIsEnabled(cap)
    return out


def test_queries_match_mesa_in_value_type_and_shape() -> None:
    from OpenGL import GL, GLU

    from shadelab import gl, glu

    mesa: dict = {}
    mesa_render(64, 64, lambda: (_set_state(GL, GLU), mesa.update(_queries(GL))))
    ctx = gl.Context(64, 64)
    _set_state(gl, glu)
    ours = _queries(gl)
    ctx.release()
    differing = []
    for key, value in mesa.items():
        mine = ours[key]
        mine_a, value_a = np.asarray(mine), np.asarray(value)
        same_kind = mine_a.dtype == value_a.dtype and mine_a.shape == value_a.shape
        # Mesa composes matrices in float32: allow its rounding (1e-6 relative, which is up to
        # 2^31 * 1e-6 in the integer forms of normalized values).
        close = np.allclose(mine_a.astype(np.float64), value_a.astype(np.float64),
                            rtol=2e-6, atol=1e-6 if mine_a.dtype.kind == "f" else 4096)
        if not same_kind or not close:
            differing.append((key, mine, value))
    assert not differing, "\n".join(f"{k}: {m!r} != Mesa {v!r}" for k, m, v in differing[:20])


def test_read_pixels_match_mesa_in_every_format_and_type() -> None:
    from OpenGL import GL

    from shadelab import gl

    def draw(G) -> None:
        G.glClearColor(0.2, 0.4, 0.6, 0.8)
        G.glClearDepth(0.5)
        G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
        G.glEnable(G.GL_DEPTH_TEST)
        G.glBegin(G.GL_TRIANGLES)
        G.glColor4f(1.0, 0.5, 0.25, 0.75)
        G.glVertex3f(-1.0, -1.0, -0.5)
        G.glColor4f(0.0, 1.0, 0.5, 1.0)
        G.glVertex3f(1.0, -1.0, 0.0)
        G.glVertex3f(-1.0, 1.0, 0.5)
        G.glEnd()

    def read(G) -> dict:
        out = {}
        for fmt in (G.GL_RGBA, G.GL_RGB, G.GL_BGRA, G.GL_BGR, G.GL_RED, G.GL_GREEN, G.GL_BLUE,
                    G.GL_ALPHA, G.GL_LUMINANCE, G.GL_LUMINANCE_ALPHA, G.GL_DEPTH_COMPONENT):
            for typ in (G.GL_UNSIGNED_BYTE, G.GL_BYTE, G.GL_UNSIGNED_SHORT, G.GL_SHORT,
                        G.GL_UNSIGNED_INT, G.GL_INT, G.GL_FLOAT):
                if fmt not in (G.GL_LUMINANCE, G.GL_LUMINANCE_ALPHA) or typ not in (
                        G.GL_UNSIGNED_INT, G.GL_INT):  # Mesa overflows a saturated sum there
                    out[(fmt, typ)] = G.glReadPixels(1, 2, 5, 3, fmt, typ)
        out["outside"] = G.glReadPixels(6, 6, 4, 3, G.GL_RGBA, G.GL_UNSIGNED_BYTE)
        out["array"] = G.glReadPixels(0, 0, 8, 8, G.GL_RGB, G.GL_UNSIGNED_BYTE, outputType=None)
        return out

    mesa: dict = {}
    mesa_render(8, 8, lambda: (draw(GL), mesa.update(read(GL))))
    ctx = gl.Context(8, 8)
    draw(gl)
    ours = read(gl)
    ctx.release()
    for key, value in mesa.items():
        mine = ours[key]
        assert type(mine) is type(value), key
        if isinstance(value, bytes):
            assert mine == value, key
        else:
            assert mine.dtype == value.dtype and mine.shape == value.shape, key
            tolerance = 1 if mine.dtype.itemsize == 1 else 0x01010101 if mine.dtype.kind in "iu" \
                and mine.dtype.itemsize == 4 else 257 if mine.dtype.kind in "iu" else 1.5 / 255
            assert np.abs(mine.astype(np.float64) - value.astype(np.float64)).max() <= tolerance, key


def _integer_forms(GL) -> dict:
    """The current colour and normal after each integer call form and PyOpenGL short name."""
    out = {}
    calls = [("glColor3b", (127, 0, -128)), ("glColor4s", (-32768, 1, 32767, 100)),
             ("glColor3i", (2 ** 31 - 1, 0, -(2 ** 31))), ("glColor4us", (65535, 0, 32768, 1)),
             ("glColor3ui", (2 ** 32 - 1, 0, 2 ** 31)), ("glColor3bv", ((1, -1, 64),)),
             ("glColor4uiv", ((0, 1, 2 ** 32 - 1, 7),)), ("glColor", (0.25, 0.5, 0.75)),
             ("glColor", ((0.1, 0.2, 0.3, 0.4),)), ("glNormal3b", (127, 0, -128)),
             ("glNormal3s", (-32768, 1, 32767)), ("glNormal3iv", ((5, -5, 2 ** 30),)),
             ("glNormal", (0.5, -0.25, 2.0))]
    for name, args in calls:
        getattr(GL, name)(*args)
        out[name, args] = (GL.glGetFloatv(GL.GL_CURRENT_COLOR),
                           GL.glGetFloatv(GL.GL_CURRENT_NORMAL))
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslate(1.0, 2.0, 3.0)
    GL.glRotate(30.0, 0.0, 0.0, 1.0)
    GL.glScale(2.0, 1.0, 0.5)
    out["matrix"] = GL.glGetFloat(GL.GL_MODELVIEW_MATRIX)
    GL.glLight(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.5, 0.25, 1.0, 1.0))
    out["light"] = GL.glGetLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE)
    GL.glMaterial(GL.GL_FRONT, GL.GL_SHININESS, 12.0)
    GL.glMaterial(GL.GL_BACK, GL.GL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
    out["material"] = (GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_SHININESS),
                       GL.glGetMaterialfv(GL.GL_BACK, GL.GL_AMBIENT))
    out["integer"] = GL.glGetInteger(GL.GL_MATRIX_MODE)
    return out


def test_integer_call_forms_and_short_names_match_mesa() -> None:
    from OpenGL import GL

    from shadelab import gl

    mesa: dict = {}
    mesa_render(8, 8, lambda: mesa.update(_integer_forms(GL)))
    ctx = gl.Context(8, 8)
    ours = _integer_forms(gl)
    ctx.release()
    flat = lambda x: np.concatenate([np.ravel(np.asarray(part, dtype=float))  # noqa: E731
                                     for part in (x if isinstance(x, tuple) else (x,))])
    for key, value in mesa.items():
        assert np.allclose(flat(ours[key]), flat(value), atol=1e-6), \
            f"{key}: {ours[key]!r} != Mesa {value!r}"


def _teapot_primitives(GL, glut, wire: bool, size: int) -> np.ndarray:
    """The window coordinates (P, 3 or 2, 3) of what glut*Teapot(1) draws, in drawing order,
    from GL_FEEDBACK mode (through PyOpenGL's raw calls: its glRenderMode wrapper is broken)."""
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer, glRenderMode

    GL.glViewport(0, 0, size, size)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-2, 2, -2, 2, -2, 2)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    buffer = (ctypes.c_float * 200_000)()
    glFeedbackBuffer(len(buffer), GL.GL_3D, buffer)
    glRenderMode(GL.GL_FEEDBACK)
    (glut.glutWireTeapot if wire else glut.glutSolidTeapot)(1.0)
    values = np.ctypeslib.as_array(buffer)[:glRenderMode(GL.GL_RENDER)].astype(np.float64)
    width = 2 if wire else 3  # records: line token + 2 vertices, or polygon token, 3, 3 vertices
    records = values.reshape(-1, (1 if wire else 2) + 3 * width)
    kinds = {GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN} if wire else {GL.GL_POLYGON_TOKEN}
    assert set(records[:, 0].astype(int)) <= kinds
    return records[:, -3 * width:].reshape(-1, width, 3)


@pytest.mark.parametrize("wire", [False, True], ids=["solid", "wire"])
def test_glut_teapot_draws_freeglut_primitives_in_freeglut_order(wire: bool) -> None:
    """Same vertices in the same order as freeglut's: what decides the pixels where depth ties
    or the depth test is off (the lid's top row differs by 0.0004 * size in freeglut's data)."""
    from OpenGL import GL

    from shadelab.gl import glut_shapes

    glut = _freeglut()
    size = 512
    mesa: list = []
    mesa_render(size, size, lambda: mesa.append(_teapot_primitives(GL, glut, wire, size)))
    grid = 10 if wire else 8
    vertices, _ = glut_shapes.teapot_geometry(1.0, grid)
    cells = (np.arange(32)[:, None, None] * grid * grid
             + np.arange(grid * grid).reshape(grid, grid))
    if wire:
        strips = np.vstack([cells.transpose(0, 2, 1).reshape(-1, grid), cells.reshape(-1, grid)])
        items = np.stack([strips[:, :-1], strips[:, 1:]], axis=2).reshape(-1, 2)
    else:
        row1 = cells[:, :-1, :-1].reshape(-1)
        row2 = row1 + grid
        items = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1).reshape(-1, 3)
    v = vertices.astype(np.float64)
    window = np.column_stack([(v[:, 0] / 2 + 1) * size / 2, (v[:, 1] / 2 + 1) * size / 2,
                              (1 - v[:, 2] / 2) / 2])
    ours = window[items]
    assert ours.shape == mesa[0].shape
    assert np.abs(ours - mesa[0]).max() < 0.06  # pixels (depth: a fraction of the range)


def _random_segments(GL, size: int, seed: int) -> None:
    """Lines of widths 1 to 5.5 with ends on pixel centres, corners and edges and in between, in
    pixel coordinates of a window whose size is not a power of two (the ortho matrix is then
    inexact in float32, and ends on ties fall where float32 puts them)."""
    rng = np.random.default_rng(seed)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, size, 0, size, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    cells = size // 20
    for k in range(cells * cells):
        ox, oy = 20 * (k % cells), 20 * (k // cells)
        ends = np.round(rng.uniform(4, 16, size=(2, 2)) * 2) / 2
        if rng.integers(0, 3) == 0:
            ends = ends + rng.uniform(-0.3, 0.3, size=(2, 2))
        GL.glLineWidth(float(rng.choice([1.0, 2.0, 2.5, 3.0, 4.0])))
        GL.glBegin(GL.GL_LINES)
        for (x, y), shade in zip(ends, (0.3, 1.0)):
            GL.glColor3f(shade, 1.0 - shade, 0.5)
            GL.glVertex2f(ox + x, oy + y)
        GL.glEnd()
    GL.glFlush()


def test_lines_in_pixel_coordinates_of_an_odd_sized_window_match_mesa() -> None:
    from OpenGL import GL

    from shadelab import gl

    size = 160
    mesa = mesa_render(size, size, lambda: _random_segments(GL, size, 5))[..., :3]
    ctx = gl.Context(size, size)
    _random_segments(gl, size, 5)
    ours = ctx.rgba8()[::-1, :, :3]
    ctx.release()
    mesa_drawn, ours_drawn = drawn(mesa), drawn(ours)
    differing = (mesa_drawn != ours_drawn).sum()
    print(f"\nlines, {size} x {size}: {differing} of {mesa_drawn.sum()} drawn pixels differ")
    assert differing <= 0.02 * mesa_drawn.sum()  # ends on exact ties (was 2.9 % in float64)
    assert near(ours_drawn, mesa_drawn).all() and near(mesa_drawn, ours_drawn).all()
