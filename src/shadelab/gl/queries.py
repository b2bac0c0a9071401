"""glGet{Boolean,Integer,Float,Double}v, glGetString and glGetError, answered as Mesa answers.

Each query has a kind that fixes its conversions, as in Mesa's get.c: state held as floats goes
through float32 first (Mesa stores it so); "floatn" values (colours, normals, depth values and,
in Mesa, matrices) become integers scaled to the integer range, trunc(2147483647 x), other
floats round to the nearest integer (out of range: INT_MIN, as the C cast gives on x86);
booleans are value != 0. Results have PyOpenGL's forms:
NumPy scalars for one value, arrays for several, (4, 4) column-major matrices.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .. import __version__
from . import constants as C
from .api import QUERY, alias, command
from .arrays import Pointer
from .convert import to_int32
from .errors import invalid_enum
from .lighting_state import MAX_LIGHTS
from .lists import MAX_NESTING
from .matrices import STACK_DEPTHS
from .raster_settings import HINT_TARGETS, MAX_VIEWPORT

BOOL, INT, ENUM, FLOAT, FLOATN = "bool", "int", "enum", "float", "floatn"
EXTENSIONS = b"GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_WIN_phong_shading"
STRINGS = {C.GL_VENDOR: b"shadelab", C.GL_RENDERER: b"shadelab CPU rasterizer",
           C.GL_VERSION: f"1.5 shadelab {__version__}".encode(), C.GL_EXTENSIONS: EXTENSIONS}


def _array_query(array: int, what: str) -> Callable:
    """Size, type or stride of a client array (OpenGL's initial values when never set)."""
    initial = {"size": 3 if array == C.GL_NORMAL_ARRAY else 4, "type": C.GL_FLOAT, "stride": 0}

    def get(ctx) -> int:
        pointer: Pointer | None = ctx.arrays.get(array)
        return initial[what] if pointer is None else getattr(pointer, what)

    return get


def _table() -> dict[int, tuple[str, Callable]]:
    """Every answered query: pname -> (kind, getter of the values)."""
    s = lambda name: lambda ctx: getattr(ctx.settings, name)  # noqa: E731
    m = lambda mode: lambda ctx: ctx.matrices.top(mode).T  # noqa: E731
    depth = lambda mode: lambda ctx: ctx.matrices.depth(mode)  # noqa: E731
    const = lambda value: lambda ctx: value  # noqa: E731
    lighting = lambda name: lambda ctx: getattr(ctx.lighting, name)  # noqa: E731
    table: dict[int, tuple[str, Callable]] = {
        C.GL_MODELVIEW_MATRIX: (FLOATN, m(C.GL_MODELVIEW)),
        C.GL_PROJECTION_MATRIX: (FLOATN, m(C.GL_PROJECTION)),
        C.GL_TEXTURE_MATRIX: (FLOATN, m(C.GL_TEXTURE)),
        C.GL_MATRIX_MODE: (ENUM, lambda ctx: ctx.matrices.mode),
        C.GL_MODELVIEW_STACK_DEPTH: (INT, depth(C.GL_MODELVIEW)),
        C.GL_PROJECTION_STACK_DEPTH: (INT, depth(C.GL_PROJECTION)),
        C.GL_TEXTURE_STACK_DEPTH: (INT, depth(C.GL_TEXTURE)),
        C.GL_MAX_MODELVIEW_STACK_DEPTH: (INT, const(STACK_DEPTHS[C.GL_MODELVIEW])),
        C.GL_MAX_PROJECTION_STACK_DEPTH: (INT, const(STACK_DEPTHS[C.GL_PROJECTION])),
        C.GL_MAX_TEXTURE_STACK_DEPTH: (INT, const(STACK_DEPTHS[C.GL_TEXTURE])),
        C.GL_VIEWPORT: (INT, s("viewport")),
        C.GL_MAX_VIEWPORT_DIMS: (INT, const((MAX_VIEWPORT, MAX_VIEWPORT))),
        C.GL_SCISSOR_BOX: (INT, s("scissor")),
        C.GL_DEPTH_RANGE: (FLOATN, s("depth_range")),
        C.GL_COLOR_CLEAR_VALUE: (FLOATN, s("clear_color")),
        C.GL_DEPTH_CLEAR_VALUE: (FLOATN, s("clear_depth")),
        C.GL_DEPTH_FUNC: (ENUM, s("depth_func")),
        C.GL_DEPTH_WRITEMASK: (BOOL, s("depth_mask")),
        C.GL_COLOR_WRITEMASK: (BOOL, s("color_mask")),
        C.GL_CULL_FACE_MODE: (ENUM, s("cull_face")),
        C.GL_FRONT_FACE: (ENUM, s("front_face")),
        C.GL_POLYGON_MODE: (ENUM, s("polygon_mode")),
        C.GL_SHADE_MODEL: (ENUM, s("shade_model")),
        C.GL_LINE_WIDTH: (FLOAT, s("line_width")),
        C.GL_POINT_SIZE: (FLOAT, s("point_size")),
        C.GL_POLYGON_OFFSET_FACTOR: (FLOAT, lambda ctx: ctx.settings.offset[0]),
        C.GL_POLYGON_OFFSET_UNITS: (FLOAT, lambda ctx: ctx.settings.offset[1]),
        C.GL_CURRENT_COLOR: (FLOATN, lambda ctx: ctx.batch.current_color()),
        C.GL_CURRENT_NORMAL: (FLOATN, lambda ctx: ctx.batch.current_normal()),
        C.GL_LIGHT_MODEL_AMBIENT: (FLOATN, lighting("model_ambient")),
        C.GL_LIGHT_MODEL_LOCAL_VIEWER: (BOOL, lighting("local_viewer")),
        C.GL_LIGHT_MODEL_TWO_SIDE: (BOOL, lighting("two_side")),
        C.GL_LIGHT_MODEL_COLOR_CONTROL: (ENUM, lighting("color_control")),
        C.GL_COLOR_MATERIAL_FACE: (ENUM, lighting("color_material_face")),
        C.GL_COLOR_MATERIAL_PARAMETER: (ENUM, lighting("color_material_mode")),
        C.GL_MAX_LIGHTS: (INT, const(MAX_LIGHTS)),
        C.GL_MAX_LIST_NESTING: (INT, const(MAX_NESTING)),
        C.GL_LIST_BASE: (INT, lambda ctx: ctx.list_base),
        C.GL_LIST_INDEX: (INT, lambda ctx: ctx.recorder.number if ctx.recorder else 0),
        C.GL_LIST_MODE: (ENUM, lambda ctx: ctx.recorder.mode if ctx.recorder else 0),
        C.GL_MAX_CLIP_PLANES: (INT, const(8)),
        C.GL_SUBPIXEL_BITS: (INT, const(8)),
        C.GL_RED_BITS: (INT, const(8)), C.GL_GREEN_BITS: (INT, const(8)),
        C.GL_BLUE_BITS: (INT, const(8)), C.GL_ALPHA_BITS: (INT, const(8)),
        C.GL_DEPTH_BITS: (INT, const(24)), C.GL_STENCIL_BITS: (INT, const(0)),
        C.GL_DOUBLEBUFFER: (BOOL, const(False)), C.GL_STEREO: (BOOL, const(False)),
        C.GL_RGBA_MODE: (BOOL, const(True)),
        C.GL_LINE_WIDTH_RANGE: (FLOAT, const((1.0, 255.0))),
        C.GL_POINT_SIZE_RANGE: (FLOAT, const((1.0, 255.0))),
        C.GL_ALIASED_LINE_WIDTH_RANGE: (FLOAT, const((1.0, 255.0))),
        C.GL_ALIASED_POINT_SIZE_RANGE: (FLOAT, const((1.0, 255.0))),
        C.GL_LINE_WIDTH_GRANULARITY: (FLOAT, const(0.1)),
        C.GL_POINT_SIZE_GRANULARITY: (FLOAT, const(0.1)),
    }
    for target in HINT_TARGETS[:-1]:
        table[target] = (ENUM, lambda ctx, t=target: ctx.settings.hints[t])
    for array, prefix in ((C.GL_VERTEX_ARRAY, "VERTEX"), (C.GL_NORMAL_ARRAY, "NORMAL"),
                          (C.GL_COLOR_ARRAY, "COLOR")):
        for what, kind in (("size", INT), ("type", ENUM), ("stride", INT)):
            pname = getattr(C, f"GL_{prefix}_ARRAY_{what.upper()}", None)
            if pname is not None and not (array == C.GL_NORMAL_ARRAY and what == "size"):
                table[pname] = (kind, _array_query(array, what))
    return table


QUERIES = _table()


def _values(ctx, pname: int) -> tuple[str, np.ndarray]:
    if pname in QUERIES:
        kind, get = QUERIES[pname]
        return kind, np.asarray(get(ctx))
    if pname in ctx.caps:
        return BOOL, np.asarray(ctx.caps[pname])
    raise invalid_enum("pname", pname, "an OpenGL 1.x state variable")


def as_float(values: np.ndarray, dtype: type) -> np.ndarray:
    """Query values as float32 / float64, through float32 like Mesa's stored state."""
    return values.astype(np.float32).astype(dtype)


def as_int(kind: str, values: np.ndarray) -> np.ndarray:
    """Query values as int32 with Mesa's conversions."""
    if kind in (BOOL, INT, ENUM):
        return values.astype(np.int64).astype(np.int32)
    single = values.astype(np.float32).astype(np.float64)
    if kind == FLOATN:
        scaled = np.trunc(single * 2147483647.0)
    else:
        scaled = np.where(single >= 0, np.floor(single + 0.5), np.ceil(single - 0.5))
    return to_int32(scaled)



@command(QUERY, listable=False)
def glGetFloatv(ctx, pname: int):
    """A state variable as float32."""
    return _scalar(as_float(_values(ctx, pname)[1], np.float32))


@command(QUERY, listable=False)
def glGetDoublev(ctx, pname: int):
    """A state variable as float64."""
    return _scalar(as_float(_values(ctx, pname)[1], np.float64))


@command(QUERY, listable=False)
def glGetIntegerv(ctx, pname: int):
    """A state variable as int32."""
    kind, values = _values(ctx, pname)
    return _scalar(as_int(kind, values))


@command(QUERY, listable=False)
def glGetBooleanv(ctx, pname: int):
    """A state variable as uint8 0/1 (PyOpenGL's GLboolean)."""
    _, values = _values(ctx, pname)
    return _scalar((values.astype(np.float32) != 0).astype(np.uint8))


def _scalar(values: np.ndarray):
    """One value as a NumPy scalar (as PyOpenGL returns it), several as the array."""
    return values[()] if values.ndim == 0 else values


glGetFloat = alias(glGetFloatv, "glGetFloat")  # PyOpenGL's short names
glGetDouble = alias(glGetDoublev, "glGetDouble")
glGetInteger = alias(glGetIntegerv, "glGetInteger")
glGetBoolean = alias(glGetBooleanv, "glGetBoolean")


@command(QUERY, listable=False)
def glGetString(ctx, name: int) -> bytes:
    """GL_VENDOR, GL_RENDERER, GL_VERSION or GL_EXTENSIONS, as bytes."""
    if name not in STRINGS:
        raise invalid_enum("name", name,
                           "GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS")
    return STRINGS[name]


@command(QUERY, listable=False)
def glGetError(ctx) -> int:
    """The first error recorded since the last call (with error checking off), then cleared."""
    return ctx.take_error()
