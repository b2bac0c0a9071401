"""Immediate mode: glBegin/glEnd, glVertex*, glNormal*, glColor* and glRect*.

glVertex, glNormal and glColor are the per-vertex hot path, so they skip the command wrapper:
each appends to the flat lists of the VertexRecord that `bind` points them at (the current
context's batch, or the display list being compiled). Like Mesa, a glVertex outside
glBegin/glEnd is ignored: it lands in the record but no primitive uses it.
"""

from __future__ import annotations

import numpy as np

from . import constants as C
from .api import ANYWHERE, DRAW, alias, command
from .errors import GLArgumentError, NoContextError, invalid_enum, invalid_operation
from .stream import VertexRecord

PRIMITIVE_MODES = {C.GL_POINTS: "GL_POINTS", C.GL_LINES: "GL_LINES",
                   C.GL_LINE_LOOP: "GL_LINE_LOOP", C.GL_LINE_STRIP: "GL_LINE_STRIP",
                   C.GL_TRIANGLES: "GL_TRIANGLES", C.GL_TRIANGLE_STRIP: "GL_TRIANGLE_STRIP",
                   C.GL_TRIANGLE_FAN: "GL_TRIANGLE_FAN", C.GL_QUADS: "GL_QUADS",
                   C.GL_QUAD_STRIP: "GL_QUAD_STRIP", C.GL_POLYGON: "GL_POLYGON"}
FLUSH_VERTICES = 1 << 17  # draw a batch this large at the next glEnd


def _no_context(*args: object) -> None:
    raise NoContextError("no current OpenGL context: create one with "
                         "shadelab.gl.Context(width, height) or glutCreateWindow")


_pos: list = []
_put = _put_normal = _put_color = _at_normal = _at_color = _at_normals = _no_context


def bind(record: VertexRecord | None) -> None:
    """Point glVertex/glNormal/glColor at `record` (None: no current context)."""
    global _pos, _put, _put_normal, _put_color, _at_normal, _at_color, _at_normals
    if record is None:
        _pos = []
        _put = _put_normal = _put_color = _at_normal = _at_color = _at_normals = _no_context
        return
    _pos = record.pos
    _put, _put_normal, _put_color = record.pos.extend, record.normals.extend, record.colors.extend
    _at_normal, _at_color = record.normal_at.append, record.color_at.append
    _at_normals = record.normal_at.extend


def put_vertices(positions: np.ndarray, normal_at: np.ndarray | None = None,
                 normals: np.ndarray | None = None) -> None:
    """What glVertex3f for each row of `positions` (N, 3) does, with glNormal3f(normals[k])
    called just before vertex normal_at[k] (increasing): the bulk form for GLU and GLUT."""
    base = len(_pos)
    if normal_at is not None and len(normal_at):
        _at_normals((base + 4 * np.asarray(normal_at, dtype=np.int64)).tolist())
        _put_normal(np.asarray(normals, dtype=np.float64).reshape(-1).tolist())
    rows = np.ones((len(positions), 4))
    rows[:, :3] = positions
    _put(rows.reshape(-1).tolist())


def _values(v: object, count: int, name: str) -> tuple:
    """The `count` components of a vector argument (a sequence or NumPy array)."""
    try:
        values = tuple(v)  # type: ignore[call-overload]
    except TypeError:
        raise GLArgumentError(f"{name} takes a sequence of {count} numbers, got {v!r}") from None
    if len(values) != count:
        raise GLArgumentError(f"{name} takes {count} values, got {len(values)}: {v!r}")
    return values


def glVertex2f(x: float, y: float) -> None:
    """A vertex (x, y, 0, 1)."""
    _put((x, y, 0.0, 1.0))


def glVertex3f(x: float, y: float, z: float) -> None:
    """A vertex (x, y, z, 1)."""
    _put((x, y, z, 1.0))


def glVertex4f(x: float, y: float, z: float, w: float) -> None:
    """A vertex in homogeneous coordinates."""
    _put((x, y, z, w))


def glVertex2fv(v) -> None:
    """A vertex from 2 values."""
    _put(_values(v, 2, "glVertex2v") + (0.0, 1.0))


def glVertex3fv(v) -> None:
    """A vertex from 3 values."""
    _put(_values(v, 3, "glVertex3v") + (1.0,))


def glVertex4fv(v) -> None:
    """A vertex from 4 values."""
    _put(_values(v, 4, "glVertex4v"))


def glNormal3f(nx: float, ny: float, nz: float) -> None:
    """The current normal."""
    _at_normal(len(_pos))
    _put_normal((nx, ny, nz))


def glNormal3fv(v) -> None:
    """The current normal from 3 values."""
    values = _values(v, 3, "glNormal3v")
    _at_normal(len(_pos))
    _put_normal(values)


def glColor3f(red: float, green: float, blue: float) -> None:
    """The current colour, alpha 1."""
    _at_color(len(_pos))
    _put_color((red, green, blue, 1.0))


def glColor4f(red: float, green: float, blue: float, alpha: float) -> None:
    """The current colour."""
    _at_color(len(_pos))
    _put_color((red, green, blue, alpha))


def glColor3fv(v) -> None:
    """The current colour from 3 values, alpha 1."""
    values = _values(v, 3, "glColor3v")
    _at_color(len(_pos))
    _put_color(values + (1.0,))


def glColor4fv(v) -> None:
    """The current colour from 4 values."""
    values = _values(v, 4, "glColor4v")
    _at_color(len(_pos))
    _put_color(values)


def glColor3ub(red: int, green: int, blue: int) -> None:
    """The current colour from bytes 0..255, alpha 1."""
    _at_color(len(_pos))
    _put_color((red / 255.0, green / 255.0, blue / 255.0, 1.0))


def glColor4ub(red: int, green: int, blue: int, alpha: int) -> None:
    """The current colour from bytes 0..255."""
    _at_color(len(_pos))
    _put_color((red / 255.0, green / 255.0, blue / 255.0, alpha / 255.0))


def glColor3ubv(v) -> None:
    """The current colour from 3 bytes."""
    glColor3ub(*_values(v, 3, "glColor3ubv"))


def glColor4ubv(v) -> None:
    """The current colour from 4 bytes."""
    glColor4ub(*_values(v, 4, "glColor4ubv"))


INTEGER_FORMS = {"b": (8, True), "s": (16, True), "i": (32, True), "us": (16, False),
                 "ui": (32, False)}


def _integer_form(target, name: str, width: int, bits: int, signed: bool, vector: bool):
    """`name` (glColor3b, glNormal3sv, ...): integer components mapped to floats as OpenGL 1.x
    does for these calls (unsigned c / (2^n - 1), signed (2c + 1) / (2^n - 1)), then `target`."""
    top = float(2 ** bits - 1)

    def call(*args) -> None:
        values = _values(args[0], width, name) if vector else args
        target(*((2.0 * v + 1.0) / top if signed else v / top for v in values))

    call.__name__ = call.__qualname__ = name
    call.__doc__ = (f"The current {'normal' if target is glNormal3f else 'colour'} from "
                    f"{width} {'signed' if signed else 'unsigned'} {bits}-bit integers"
                    f"{' (a sequence)' if vector else ''}.")
    return call


def _integer_forms() -> dict:
    forms = {}
    for suffix, (bits, signed) in INTEGER_FORMS.items():
        for vector in (False, True):
            v = "v" if vector else ""
            for target, base, width in ((glColor3f, "glColor3", 3), (glColor4f, "glColor4", 4),
                                        (glNormal3f, "glNormal3", 3)):
                if signed or target is not glNormal3f:
                    name = f"{base}{suffix}{v}"
                    forms[name] = _integer_form(target, name, width, bits, signed, vector)
    return forms


globals().update(_integer_forms())


def glVertex(*args) -> None:
    """PyOpenGL's glVertex: glVertex2d, 3d or 4d by the number of values (or one sequence)."""
    values = tuple(args[0]) if len(args) == 1 else args
    if len(values) not in (2, 3, 4):
        raise GLArgumentError(f"glVertex takes 2, 3 or 4 values, not {len(values)}")
    (glVertex2f, glVertex3f, glVertex4f)[len(values) - 2](*values)


def glColor(*args) -> None:
    """PyOpenGL's glColor: glColor3d or 4d by the number of values (or one sequence)."""
    values = tuple(args[0]) if len(args) == 1 else args
    if len(values) not in (3, 4):
        raise GLArgumentError(f"glColor takes 3 or 4 values, not {len(values)}")
    (glColor3f if len(values) == 3 else glColor4f)(*values)


def begin_primitive(ctx, mode: int, first: int) -> None:
    """glBegin with the primitive's first element given (display lists replay with it)."""
    if ctx.in_begin:
        raise invalid_operation("glBegin inside glBegin/glEnd")
    if mode not in PRIMITIVE_MODES:
        raise invalid_enum("mode", mode, ", ".join(PRIMITIVE_MODES.values()))
    ctx.in_begin = True
    ctx.begin_mode = mode
    ctx.begin_first = first


def end_primitive(ctx, end: int) -> None:
    """glEnd with the element after the primitive's last one given."""
    if not ctx.in_begin:
        raise invalid_operation("glEnd without glBegin")
    ctx.in_begin = False
    if end > ctx.begin_first:
        ctx.batch.prims.extend((ctx.begin_mode, ctx.begin_first, end - ctx.begin_first))


@command(ANYWHERE)
def glBegin(ctx, mode: int) -> None:
    """Start a primitive of `mode` (GL_POINTS ... GL_POLYGON)."""
    begin_primitive(ctx, mode, ctx.batch.element_count())


@command(ANYWHERE)
def glEnd(ctx) -> None:
    """End the primitive begun by glBegin."""
    end_primitive(ctx, ctx.batch.element_count())
    if ctx.batch.element_count() >= FLUSH_VERTICES:
        ctx.flush()


glBegin.gl_block_event = "begin"  # type: ignore[attr-defined]
glEnd.gl_block_event = "end"  # type: ignore[attr-defined]


@command(DRAW)
def glRectf(ctx, x1: float, y1: float, x2: float, y2: float) -> None:
    """The rectangle (x1, y1)-(x2, y2) as a GL_POLYGON with the current normal and colour."""
    batch = ctx.batch
    first = batch.element_count()
    batch.record.pos.extend((x1, y1, 0.0, 1.0, x2, y1, 0.0, 1.0, x2, y2, 0.0, 1.0,
                             x1, y2, 0.0, 1.0))
    batch.prims.extend((C.GL_POLYGON, first, 4))


@command(DRAW)
def glRectfv(ctx, v1, v2) -> None:
    """glRectf from two corner points."""
    (x1, y1), (x2, y2) = _values(v1, 2, "glRectfv v1"), _values(v2, 2, "glRectfv v2")
    glRectf.gl_impl(ctx, x1, y1, x2, y2)


glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv
glNormal3d = glNormal = glNormal3f
glNormal3dv = glNormal3fv
glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv
glRectd = alias(glRectf, "glRectd")
glRecti = alias(glRectf, "glRecti")
glRects = alias(glRectf, "glRects")
glRectdv = alias(glRectfv, "glRectdv")
glRectiv = alias(glRectfv, "glRectiv")
glRectsv = alias(glRectfv, "glRectsv")
