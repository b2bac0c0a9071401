"""Viewport, depth, culling, polygon mode, shading, widths, clear values, scissor and hints.

`raster_state(ctx)` turns them, with the enables, into the shadelab.raster.RasterState of the
next draw.
"""

from __future__ import annotations

from ..raster import RasterState
from . import constants as C
from .api import STATE, alias, command
from .convert import number
from .errors import invalid_enum, invalid_value

MAX_VIEWPORT = 16384
DEPTH_FUNCS = {C.GL_NEVER: "never", C.GL_LESS: "less", C.GL_EQUAL: "equal",
               C.GL_LEQUAL: "lequal", C.GL_GREATER: "greater", C.GL_NOTEQUAL: "notequal",
               C.GL_GEQUAL: "gequal", C.GL_ALWAYS: "always"}
CULL_MODES = {C.GL_FRONT: "front", C.GL_BACK: "back", C.GL_FRONT_AND_BACK: "front_and_back"}
FRONT_FACES = {C.GL_CCW: "ccw", C.GL_CW: "cw"}
POLYGON_MODES = {C.GL_FILL: "fill", C.GL_LINE: "line", C.GL_POINT: "point"}
SHADE_MODELS = (C.GL_FLAT, C.GL_SMOOTH, C.GL_PHONG_WIN)
HINT_TARGETS = (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT,
                C.GL_LINE_SMOOTH_HINT, C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT,
                C.GL_PHONG_HINT_WIN)
HINT_MODES = (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE)
FACE_NAMES = "GL_FRONT, GL_BACK, GL_FRONT_AND_BACK"


class Settings:
    """OpenGL's initial values for a `width` x `height` window."""

    def __init__(self, width: int, height: int) -> None:
        self.viewport = (0, 0, width, height)
        self.scissor = (0, 0, width, height)
        self.depth_range = (0.0, 1.0)
        self.depth_func = C.GL_LESS
        self.depth_mask = True
        self.color_mask = (True, True, True, True)
        self.cull_face = C.GL_BACK
        self.front_face = C.GL_CCW
        self.polygon_mode = [C.GL_FILL, C.GL_FILL]
        self.shade_model = C.GL_SMOOTH
        self.line_width = 1.0
        self.point_size = 1.0
        self.offset = (0.0, 0.0)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.hints = {target: C.GL_DONT_CARE for target in HINT_TARGETS}


def raster_state(ctx) -> RasterState:
    """The RasterState for drawing under the context's current state."""
    s, caps = ctx.settings, ctx.caps
    return RasterState(
        viewport=s.viewport, depth_range=s.depth_range, depth_test=caps[C.GL_DEPTH_TEST],
        depth_func=DEPTH_FUNCS[s.depth_func], depth_mask=s.depth_mask, color_mask=s.color_mask,
        cull=CULL_MODES[s.cull_face] if caps[C.GL_CULL_FACE] else None,
        front_face=FRONT_FACES[s.front_face],
        polygon_mode=tuple(POLYGON_MODES[m] for m in s.polygon_mode),
        line_width=s.line_width, point_size=s.point_size, offset_factor=s.offset[0],
        offset_units=s.offset[1], offset_fill=caps[C.GL_POLYGON_OFFSET_FILL],
        offset_line=caps[C.GL_POLYGON_OFFSET_LINE], offset_point=caps[C.GL_POLYGON_OFFSET_POINT],
        scissor=s.scissor if caps[C.GL_SCISSOR_TEST] else None)


def _box(name: str, x: int, y: int, width: int, height: int) -> tuple[int, int, int, int]:
    values = [int(number(v, name)) for v in (x, y, width, height)]
    if values[2] < 0 or values[3] < 0:
        raise invalid_value("size", (values[2], values[3]), "width >= 0 and height >= 0")
    return tuple(values)  # type: ignore[return-value]


@command(STATE)
def glViewport(ctx, x: int, y: int, width: int, height: int) -> None:
    """The window rectangle that normalized device coordinates map to."""
    x, y, w, h = _box("glViewport", x, y, width, height)
    ctx.settings.viewport = (x, y, min(w, MAX_VIEWPORT), min(h, MAX_VIEWPORT))


@command(STATE)
def glScissor(ctx, x: int, y: int, width: int, height: int) -> None:
    """The scissor box (used with GL_SCISSOR_TEST)."""
    ctx.settings.scissor = _box("glScissor", x, y, width, height)


@command(STATE)
def glDepthRange(ctx, near: float, far: float) -> None:
    """Map NDC depth [-1, 1] to window depth [near, far], each clamped to [0, 1]."""
    clamp = lambda v: min(max(number(v, "glDepthRange"), 0.0), 1.0)  # noqa: E731
    ctx.settings.depth_range = (clamp(near), clamp(far))


def _choice(value: int, table, what: str, allowed: str) -> int:
    if value not in table:
        raise invalid_enum(what, value, allowed)
    return value


@command(STATE)
def glDepthFunc(ctx, func: int) -> None:
    """The depth comparison."""
    ctx.settings.depth_func = _choice(func, DEPTH_FUNCS, "func",
                                       "GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, "
                                       "GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS")


@command(STATE)
def glDepthMask(ctx, flag: bool) -> None:
    """Whether the depth buffer is written."""
    ctx.settings.depth_mask = bool(flag)


@command(STATE)
def glColorMask(ctx, red: bool, green: bool, blue: bool, alpha: bool) -> None:
    """Which colour channels are written."""
    ctx.settings.color_mask = (bool(red), bool(green), bool(blue), bool(alpha))


@command(STATE)
def glCullFace(ctx, mode: int) -> None:
    """Which faces GL_CULL_FACE discards."""
    ctx.settings.cull_face = _choice(mode, CULL_MODES, "mode", FACE_NAMES)


@command(STATE)
def glFrontFace(ctx, mode: int) -> None:
    """The window-space winding of front faces."""
    ctx.settings.front_face = _choice(mode, FRONT_FACES, "mode", "GL_CCW, GL_CW")


@command(STATE)
def glPolygonMode(ctx, face: int, mode: int) -> None:
    """Fill, outline or vertices only, for front and/or back faces."""
    _choice(face, CULL_MODES, "face", FACE_NAMES)
    _choice(mode, POLYGON_MODES, "mode", "GL_FILL, GL_LINE, GL_POINT")
    if face in (C.GL_FRONT, C.GL_FRONT_AND_BACK):
        ctx.settings.polygon_mode[0] = mode
    if face in (C.GL_BACK, C.GL_FRONT_AND_BACK):
        ctx.settings.polygon_mode[1] = mode


@command(STATE)
def glShadeModel(ctx, mode: int) -> None:
    """GL_FLAT (provoking vertex), GL_SMOOTH (Gouraud) or GL_PHONG_WIN (per-pixel lighting)."""
    ctx.settings.shade_model = _choice(mode, SHADE_MODELS, "mode",
                                         "GL_FLAT, GL_SMOOTH, GL_PHONG_WIN")


def _positive(value: float, call: str, name: str) -> float:
    """A number > 0 for argument `name` of `call`, or GL_INVALID_VALUE."""
    value = number(value, f"{call} {name}")
    if value <= 0:
        raise invalid_value(name, value, "> 0")
    return value


@command(STATE)
def glLineWidth(ctx, width: float) -> None:
    """The width of lines in pixels (> 0)."""
    ctx.settings.line_width = _positive(width, "glLineWidth", "width")


@command(STATE)
def glPointSize(ctx, size: float) -> None:
    """The diameter of points in pixels (> 0)."""
    ctx.settings.point_size = _positive(size, "glPointSize", "size")


@command(STATE)
def glPolygonOffset(ctx, factor: float, units: float) -> None:
    """Depth offset of polygons drawn with GL_POLYGON_OFFSET_* enabled."""
    ctx.settings.offset = (number(factor, "factor"), number(units, "units"))


@command(STATE)
def glHint(ctx, target: int, mode: int) -> None:
    """Record a hint (shadelab renders the same way whatever the hint)."""
    _choice(target, HINT_TARGETS, "target", "GL_PERSPECTIVE_CORRECTION_HINT, "
            "GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, "
            "GL_PHONG_HINT_WIN")
    ctx.settings.hints[target] = _choice(mode, HINT_MODES, "mode",
                                              "GL_FASTEST, GL_NICEST, GL_DONT_CARE")


@command(STATE)
def glClearColor(ctx, red: float, green: float, blue: float, alpha: float) -> None:
    """The colour glClear fills with, clamped to [0, 1]."""
    ctx.settings.clear_color = tuple(min(max(number(c, "glClearColor"), 0.0), 1.0)
                                     for c in (red, green, blue, alpha))


@command(STATE)
def glClearDepth(ctx, depth: float) -> None:
    """The depth glClear fills with, clamped to [0, 1]."""
    ctx.settings.clear_depth = min(max(number(depth, "glClearDepth depth"), 0.0), 1.0)


glClearDepthf = alias(glClearDepth, "glClearDepthf")
