"""Context: an offscreen RGBA8 framebuffer with a depth buffer and all OpenGL 1.x state.

Creating a Context makes it current; the GL functions act on the current context. Its buffers
start as OSMesa's do, colour and depth all zero. Colours are
held as floats and read back as round(255 * clamp(c, 0, 1)), which is what an RGBA8 buffer
stores, since nothing in OpenGL 1.x fixed function without blending reads the buffer back.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from ..raster import Framebuffer
from ..scratch import Scratch
from . import api, immediate
from . import constants as C
from .capabilities import initial_caps
from .draw import draw_geometry
from .errors import GLError, GLFault, error_checking, invalid_operation
from .lighting_state import Lighting
from .matrices import Matrices
from .raster_settings import Settings
from .stream import Batch


class Context:
    """OpenGL state and an offscreen `width` x `height` RGBA8 + 24-bit depth framebuffer."""

    def __init__(self, width: int, height: int) -> None:
        self.framebuffer = offscreen_buffer(width, height)
        self.error = C.GL_NO_ERROR
        self.in_begin = False
        self.begin_mode = C.GL_POINTS
        self.begin_first = 0
        self.matrices = Matrices()
        self.lighting = Lighting()
        self.caps = initial_caps()
        self.settings = Settings(width, height)
        self.batch = Batch((0.0, 0.0, 1.0), (1.0, 1.0, 1.0, 1.0), self.lighting.material)
        self.recorder: Any = None
        self.lists: dict[int, list] = {}
        self.list_base = 0
        self.list_depth = 0
        self.arrays: dict[int, Any] = {}
        self.list_errors: list[tuple[GLFault, Callable, tuple]] = []
        self.present: Callable[[str], None] | None = None
        self.scratch = Scratch()  # a draw's eye-space vertices and colours, reused (see draw)
        self.make_current()

    @property
    def width(self) -> int:
        """Framebuffer width in pixels."""
        return self.framebuffer.width

    @property
    def height(self) -> int:
        """Framebuffer height in pixels."""
        return self.framebuffer.height

    def resize(self, width: int, height: int) -> None:
        """A new, cleared framebuffer of another size (the window was resized); the viewport
        is left as it is, as in OpenGL."""
        self.flush()
        self.framebuffer = offscreen_buffer(width, height)

    def make_current(self) -> None:
        """Make the GL functions act on this context."""
        api.current.ctx = self
        immediate.bind(self.recorder.record_target() if self.recorder is not None
                       else self.batch.record)

    def release(self) -> None:
        """Leave no context current (if this one is)."""
        if api.current.ctx is self:
            api.current.ctx = api.NO_CONTEXT
            immediate.bind(None)

    def execute(self, function: Callable, args: tuple, keywords: dict | None = None) -> Any:
        """Run a GL command here: the checks of its kind, then its implementation."""
        kind = function.gl_kind
        try:
            if kind != api.ANYWHERE:
                if self.in_begin:
                    raise invalid_operation(f"{function.__name__} is not allowed between "
                                            "glBegin and glEnd")
                if kind == api.STATE and self.batch.prims:
                    self.flush()
            return function.gl_impl(self, *args, **(keywords or {}))
        except GLFault as fault:
            return self.fail(fault, function, args)

    def fail(self, fault: GLFault, function: Callable, args: tuple) -> None:
        """A command failed: raise GLError, or record the code (first error wins)."""
        if self.list_depth:
            self.list_errors.append((fault, function, args))
            return None
        if error_checking():
            raise GLError(fault.err, function, args, fault.reason)
        if self.error == C.GL_NO_ERROR:
            self.error = fault.err
        return None

    def take_error(self) -> int:
        """glGetError: the recorded code, which is then cleared."""
        code, self.error = self.error, C.GL_NO_ERROR
        return code

    def flush(self) -> None:
        """Draw the pending batch."""
        geometry = self.batch.take()
        if geometry is not None:
            draw_geometry(self, geometry)
        self.sync_color_material()

    def sync_color_material(self) -> None:
        """With GL_COLOR_MATERIAL on, the tracked material parameters are the current colour."""
        if not self.caps[C.GL_COLOR_MATERIAL]:
            return
        faces, rows = self.lighting.tracked()
        material = self.lighting.material.copy()
        color = np.array(self.batch.current_color(), dtype=np.float64)
        for f in faces:
            for r in rows:
                material[f, r] = color
        if not np.array_equal(material, self.lighting.material):
            self.lighting.material = material
            self.batch.set_material(material)

    def rgba8(self) -> np.ndarray:
        """The colour buffer as (H, W, 4) uint8, row 0 = window y = 0 (bottom), after drawing
        everything pending."""
        self.flush()
        return quantize(self.framebuffer.color)


def offscreen_buffer(width: int, height: int) -> Framebuffer:
    """A new colour and depth buffer as OSMesa makes one: all zeros, depth too (OpenGL leaves
    the initial contents undefined; a program that depth-tests without clearing depth then
    draws nothing, on Mesa and here alike)."""
    framebuffer = Framebuffer(width, height)
    framebuffer.depth.fill(0.0)
    return framebuffer


def quantize(color: np.ndarray) -> np.ndarray:
    """round(255 * clamp(c, 0, 1)) as uint8, what an RGBA8 buffer holds: computed in float32
    and rounded to nearest even, as llvmpipe converts (0.3 is stored as 76, not 77)."""
    scaled = color.astype(np.float32)  # one temporary, worked on in place
    np.clip(scaled, 0.0, 1.0, out=scaled)
    scaled *= np.float32(255.0)
    return np.rint(scaled, out=scaled).astype(np.uint8)
