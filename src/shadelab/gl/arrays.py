"""Client vertex arrays: gl*Pointer, glDrawArrays and glDrawElements with NumPy arrays.

A pointer is converted to its declared GL type as PyOpenGL converts it (an array already of that
type is kept by reference, so later changes to it are seen at draw time, as in C) and read with
the given byte stride. Integer normals and colours are normalized as Mesa fetches them
(unsigned c / (2^b - 1), signed max(c / (2^(b-1) - 1), -1), so that 0 stays 0).
glDrawElements adds each referenced vertex once (the range of indices used, or just the indices
used when that range is sparse) and the indices as elements, so shared vertices are transformed
and lit once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..raster.pipeline import index_bounds
from . import constants as C
from .api import DRAW, QUERY, command
from .assembly import QUADS_13
from .errors import GLArgumentError, invalid_enum, invalid_value
from .immediate import PRIMITIVE_MODES
from .lists import Block
from .vertex import widen

GL_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
            C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
            C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64}
VERTEX_TYPES = (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)
NORMAL_TYPES = (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)
COLOR_TYPES = tuple(GL_TYPES)
TYPE_NAMES = {C.GL_BYTE: "GL_BYTE", C.GL_UNSIGNED_BYTE: "GL_UNSIGNED_BYTE",
              C.GL_SHORT: "GL_SHORT", C.GL_UNSIGNED_SHORT: "GL_UNSIGNED_SHORT",
              C.GL_INT: "GL_INT", C.GL_UNSIGNED_INT: "GL_UNSIGNED_INT", C.GL_FLOAT: "GL_FLOAT",
              C.GL_DOUBLE: "GL_DOUBLE"}
INDEX_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_INT)


@dataclass
class Pointer:
    """One client array: components per vertex, GL type, byte stride and the data."""

    size: int
    type: int
    stride: int
    data: np.ndarray

    def read(self, first: int, count: int, name: str) -> np.ndarray:
        """Vertices first .. first + count - 1 (count, size) of the GL type: a view of the data,
        converted by whoever stores it (one pass instead of two)."""
        dtype = np.dtype(GL_TYPES[self.type])
        step = self.stride or self.size * dtype.itemsize
        raw = np.ascontiguousarray(self.data).reshape(-1).view(np.uint8)
        needed = (first + count - 1) * step + self.size * dtype.itemsize
        if needed > raw.size:
            raise GLArgumentError(f"the {name} array holds {raw.size} bytes, the draw reads "
                                  f"{needed} (vertices {first} .. {first + count - 1})")
        return np.ndarray((count, self.size), dtype=dtype, buffer=raw, offset=first * step,
                          strides=(step, dtype.itemsize))


def _normalized(values: np.ndarray, gl_type: int) -> np.ndarray:
    """Integer components mapped to [0, 1] (unsigned, c / (2^b - 1)) or [-1, 1] (signed,
    max(c / (2^(b-1) - 1), -1), which is how Mesa fetches signed arrays), floating-point ones
    copied as float64: a new array either way."""
    dtype = np.dtype(GL_TYPES[gl_type])
    if dtype.kind == "f":
        return values.astype(np.float64)
    if dtype.kind == "u":
        return values / float(2 ** (8 * dtype.itemsize) - 1)
    return np.maximum(values / float(2 ** (8 * dtype.itemsize - 1) - 1), -1.0)


def _pointer(ctx, which: int, size: int, gl_type: int, stride: int, pointer, sizes: tuple,
             types: tuple, name: str) -> None:
    if size not in sizes:
        raise invalid_value("size", size, " or ".join(map(str, sizes)))
    if gl_type not in types:
        raise invalid_enum("type", gl_type, ", ".join(TYPE_NAMES[t] for t in types))
    if stride < 0:
        raise invalid_value("stride", stride, ">= 0")
    if pointer is None:
        raise GLArgumentError(f"{name}: shadelab has no buffer objects, pass the array itself")
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        data = np.frombuffer(pointer, dtype=np.uint8)
    else:
        try:
            data = np.asarray(pointer, dtype=GL_TYPES[gl_type])
        except (TypeError, ValueError):
            raise GLArgumentError(f"{name} pointer must be an array of numbers") from None
    ctx.arrays[which] = Pointer(size, gl_type, stride, data)


@command(QUERY, listable=False)
def glVertexPointer(ctx, size: int, type: int, stride: int, pointer) -> None:
    """The vertex array: 2, 3 or 4 coordinates of GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE."""
    _pointer(ctx, C.GL_VERTEX_ARRAY, size, type, stride, pointer, (2, 3, 4), VERTEX_TYPES,
             "glVertexPointer")


@command(QUERY, listable=False)
def glNormalPointer(ctx, type: int, stride: int, pointer) -> None:
    """The normal array: 3 components of GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE."""
    _pointer(ctx, C.GL_NORMAL_ARRAY, 3, type, stride, pointer, (3,), NORMAL_TYPES,
             "glNormalPointer")


@command(QUERY, listable=False)
def glColorPointer(ctx, size: int, type: int, stride: int, pointer) -> None:
    """The colour array: 3 or 4 components of any integer type, GL_FLOAT or GL_DOUBLE."""
    _pointer(ctx, C.GL_COLOR_ARRAY, size, type, stride, pointer, (3, 4), COLOR_TYPES,
             "glColorPointer")


def _typed(setter, gl_type: int, name: str, sized: bool = True):
    """PyOpenGL's glVertexPointerf-style helpers: the size is the array's last dimension."""

    def pointer(array) -> None:
        data = np.asarray(array)
        if sized:
            setter(data.shape[-1] if data.ndim > 1 else 3, gl_type, 0, data)
        else:
            setter(gl_type, 0, data)

    pointer.__name__ = pointer.__qualname__ = name
    pointer.__doc__ = f"{setter.__name__} with {TYPE_NAMES[gl_type]} data, stride 0."
    return pointer


SUFFIXES = {C.GL_BYTE: "b", C.GL_UNSIGNED_BYTE: "ub", C.GL_SHORT: "s", C.GL_UNSIGNED_SHORT: "us",
            C.GL_INT: "i", C.GL_UNSIGNED_INT: "ui", C.GL_FLOAT: "f", C.GL_DOUBLE: "d"}


def _typed_helpers() -> dict:
    """PyOpenGL's typed pointer helpers, one per allowed type: glVertexPointers ...
    glColorPointerd."""
    helpers = {}
    for setter, types in ((glVertexPointer, VERTEX_TYPES), (glNormalPointer, NORMAL_TYPES),
                          (glColorPointer, COLOR_TYPES)):
        for gl_type in types:
            name = setter.__name__ + SUFFIXES[gl_type]
            helpers[name] = _typed(setter, gl_type, name, sized=setter is not glNormalPointer)
    return helpers


globals().update(_typed_helpers())


@dataclass
class Vertices:
    """Vertices read from the enabled arrays; normals / colours not read are the current ones
    (`own_normals` / `own_colors` False)."""

    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    own_normals: bool
    own_colors: bool

    def select(self, rows) -> "Vertices":
        """Some of the vertices."""
        return Vertices(self.positions[rows], self.normals[rows], self.colors[rows],
                        self.own_normals, self.own_colors)


def _vertices(ctx, first: int, count: int) -> Vertices | None:
    """Vertices first .. first + count - 1 of the enabled arrays (None without a vertex
    array)."""
    arrays, caps = ctx.arrays, ctx.caps
    if not caps[C.GL_VERTEX_ARRAY] or C.GL_VERTEX_ARRAY not in arrays:
        return None
    vertex = arrays[C.GL_VERTEX_ARRAY]
    positions = widen(vertex.read(first, count, "vertex"), (0.0, 0.0, 0.0, 1.0))
    own_normals = caps[C.GL_NORMAL_ARRAY] and C.GL_NORMAL_ARRAY in arrays
    if own_normals:
        normal = arrays[C.GL_NORMAL_ARRAY]
        normals = _normalized(normal.read(first, count, "normal"), normal.type)
    else:
        normals = _repeated(ctx.batch.current_normal(), count)
    own_colors = caps[C.GL_COLOR_ARRAY] and C.GL_COLOR_ARRAY in arrays
    if own_colors:
        color = arrays[C.GL_COLOR_ARRAY]
        colors = widen(_normalized(color.read(first, count, "color"), color.type),
                       (1.0, 1.0, 1.0, 1.0))
    else:
        colors = _repeated(ctx.batch.current_color(), count)
    return Vertices(positions, normals, colors, own_normals, own_colors)


def _repeated(value: tuple, count: int) -> np.ndarray:
    """`value` for each of `count` vertices, as a read-only broadcast view (no copy)."""
    return np.broadcast_to(np.array(value, dtype=np.float64), (count, len(value)))


def _check_mode(mode: int, count: int) -> None:
    if mode not in PRIMITIVE_MODES:
        raise invalid_enum("mode", mode, ", ".join(PRIMITIVE_MODES.values()))
    if count < 0:
        raise invalid_value("count", count, ">= 0")


def _arrays_draw(ctx, mode: int, first: int, count: int):
    """What glDrawArrays draws: (mode, vertices, elements, primitive sizes), or None."""
    first, count = int(first), int(count)
    _check_mode(mode, count)
    if first < 0:
        raise invalid_value("first", first, ">= 0")
    vertices = _vertices(ctx, first, count) if count else None
    return None if vertices is None else (mode, vertices, np.arange(count), [count])


def _indexed(ctx, mode: int, index: np.ndarray, sizes: list[int]):
    """Each vertex referenced by `index` (integers) once, the indices as int64 elements, in
    primitives of `sizes` elements: (mode, vertices, elements, sizes), or None."""
    if not len(index):
        return None
    mode = QUADS_13 if mode == C.GL_QUADS else mode
    elements = np.empty(len(index), dtype=np.int64)
    low, high = index_bounds(index, elements)
    if high - low < 4 * len(index):
        vertices = _vertices(ctx, low, high - low + 1)
        if low:
            elements -= low
        return None if vertices is None else (mode, vertices, elements, sizes)
    used, elements = np.unique(index, return_inverse=True)
    vertices = _vertices(ctx, 0, high + 1)
    return None if vertices is None else (mode, vertices.select(used),
                                          elements.reshape(-1), sizes)


def _elements_draw(ctx, mode: int, count: int, type: int, indices):
    """What glDrawElements draws."""
    count = int(count)
    _check_mode(mode, count)
    if type not in INDEX_TYPES:
        raise invalid_enum("type", type,
                           "GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT")
    try:
        index = np.asarray(indices, dtype=GL_TYPES[type]).reshape(-1)[:count]
    except (TypeError, ValueError):
        raise GLArgumentError("glDrawElements indices must be an array of integers") from None
    if len(index) < count:
        raise GLArgumentError(f"glDrawElements reads {count} indices, the array has {len(index)}")
    return _indexed(ctx, mode, index, [count])


def _rows_draw(ctx, mode: int, rows: np.ndarray):
    """What a glDrawElements call per row of `rows` draws (glMultiDrawElements)."""
    rows = np.asarray(rows, dtype=np.int64)
    _check_mode(mode, rows.shape[1])
    return _indexed(ctx, mode, rows.reshape(-1), [rows.shape[1]] * rows.shape[0])


def _starts(sizes: list[int]) -> np.ndarray:
    return np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)


def _add(ctx, draw) -> None:
    """Put a draw into the batch."""
    if draw is None:
        return
    mode, v, elements, sizes = draw
    batch = ctx.batch
    first = batch.element_count()
    batch.add_chunk(v.positions, v.normals, v.colors, elements)
    table = np.stack([np.full(len(sizes), mode), first + _starts(sizes), sizes], axis=1)
    batch.prims.extend(table[table[:, 2] > 0].reshape(-1).tolist())


def _block(draw):
    """A draw as a display-list block (read now; current normal / colour taken when called)."""
    if draw is None:
        return None
    mode, v, elements, sizes = draw
    n = len(v.positions)
    events = []
    for start, size in zip(_starts(sizes).tolist(), sizes):
        events += [("begin", start, mode), ("end", start + size, -1)]
    return Block(v.positions, v.normals, 0 if v.own_normals else n, v.colors,
                 0 if v.own_colors else n, elements, events, None, None)


@command(DRAW)
def glDrawArrays(ctx, mode: int, first: int, count: int) -> None:
    """Draw `count` consecutive vertices of the enabled arrays from `first` as `mode`."""
    _add(ctx, _arrays_draw(ctx, mode, first, count))


@command(DRAW)
def glDrawElements(ctx, mode: int, count: int, type: int, indices) -> None:
    """Draw the vertices `indices[:count]` (GL_UNSIGNED_BYTE/SHORT/INT) as `mode`."""
    _add(ctx, _elements_draw(ctx, mode, count, type, indices))


@command(DRAW)
def multi_draw_elements(ctx, mode: int, rows: np.ndarray) -> None:
    """glDrawElements(mode, n, ..., row) for each row of `rows` (P, n), in one call: how GLUT
    shapes draw their strips and loops."""
    _add(ctx, _rows_draw(ctx, mode, rows))


glDrawArrays.gl_compile = lambda ctx, *args: _block(_arrays_draw(ctx, *args))  # type: ignore
glDrawElements.gl_compile = lambda ctx, *args: _block(_elements_draw(ctx, *args))  # type: ignore
multi_draw_elements.gl_compile = lambda ctx, *args: _block(_rows_draw(ctx, *args))  # type: ignore


def _elements_of(gl_type: int, name: str):
    """PyOpenGL's glDrawElementsui-style helpers: (mode, indices)."""

    def draw(mode: int, indices) -> None:
        index = np.asarray(indices).reshape(-1)
        glDrawElements(mode, len(index), gl_type, index)

    draw.__name__ = draw.__qualname__ = name
    draw.__doc__ = f"glDrawElements with {TYPE_NAMES[gl_type]} indices, all of them."
    return draw


glDrawElementsub = _elements_of(C.GL_UNSIGNED_BYTE, "glDrawElementsub")
glDrawElementsus = _elements_of(C.GL_UNSIGNED_SHORT, "glDrawElementsus")
glDrawElementsui = _elements_of(C.GL_UNSIGNED_INT, "glDrawElementsui")
