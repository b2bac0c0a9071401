"""GLUT's windows and callbacks over offscreen contexts: glutInit ... glutMainLoop, glutGet.

A window is a shadelab.gl.Context of the requested size. glutSwapBuffers (and, for a window
without GLUT_DOUBLE, glFlush / glFinish) presents a frame, except inside the reshape callback
(GLUT redisplays after it anyway): the frame sink set by `configure` receives it (`shadelab gl`
saves it). A single-buffered window's frame is what its display callback leaves on the screen,
so glFlush / glFinish inside that callback present once, when it returns, everything it drew.
glutMainLoop runs the offscreen event loop (shadelab.gl.glut_loop) until the configured number
of frames is presented, then returns, or the Tk window (shadelab.gl.tk_window) when configured
so.
"""

from __future__ import annotations

import heapq
import time
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable

from ..errors import ShadelabError
from ..image import Image
from . import glut_constants as G
from .context import Context
from .raster_settings import glViewport

FrameSink = Callable[[int, Image], None]
SCREEN = (1920, 1080)


class GlutError(ShadelabError):
    """A GLUT call that freeglut refuses (such as creating a window before glutInit)."""


@dataclass
class Window:
    """A GLUT window: its context and callbacks."""

    number: int
    title: str
    position: tuple[int, int]
    context: Context
    double: bool
    callbacks: dict[str, Callable] = field(default_factory=dict)
    redisplay: bool = True
    shown: bool = False
    in_display: bool = False


@dataclass
class GlutState:
    """Everything GLUT holds: initial window settings, windows, idle and timer callbacks,
    and how the main loop runs (frames to present, size override, sink, driver)."""

    initialized: bool = False
    display_mode: int = G.GLUT_RGBA | G.GLUT_SINGLE
    window_size: tuple[int, int] = (300, 300)
    window_position: tuple[int, int] = (-1, -1)
    windows: dict[int, Window] = field(default_factory=dict)
    current: int = 0
    idle: Callable | None = None
    timers: list = field(default_factory=list)
    timer_count: int = 0
    clock_ms: float = 0.0
    real_start: float = field(default_factory=time.perf_counter)
    modifiers: int = 0
    running: bool = False
    reshaping: bool = False
    frames: int = 1
    presented: int = 0
    size: tuple[int, int] | None = None
    sink: FrameSink | None = None
    driver: str = "offscreen"


state = GlutState()


def configure(frames: int = 1, size: tuple[int, int] | None = None, sink: FrameSink | None = None,
              driver: str = "offscreen") -> None:
    """Start GLUT afresh: glutMainLoop returns after `frames` presented frames (offscreen),
    windows get `size` whatever the program asks, `sink(index, image)` receives each frame."""
    global state
    for window in state.windows.values():
        window.context.release()
    state = GlutState(frames=frames, size=size, sink=sink, driver=driver)


def elapsed_ms() -> int:
    """GLUT_ELAPSED_TIME: virtual milliseconds offscreen (advanced by frames and timers), real
    ones in a Tk window."""
    if state.driver == "tk":
        return int((time.perf_counter() - state.real_start) * 1000.0)
    return int(state.clock_ms)


def current_window() -> Window:
    """The current window (a GlutError if there is none)."""
    if state.current not in state.windows:
        raise GlutError("no current GLUT window: call glutCreateWindow first")
    return state.windows[state.current]


def present(window: Window) -> None:
    """A frame of `window` is complete: hand it to the sink. What a reshape callback presents
    is not a frame: GLUT always redisplays after a reshape."""
    window.context.flush()
    if state.reshaping:
        return
    index = state.presented
    state.presented += 1
    if state.sink is not None:
        state.sink(index, window.context.framebuffer.to_image())


def _presenter(window: Window) -> Callable[[str], None]:
    def on_present(kind: str) -> None:
        if kind == "swap" or not (window.double or window.in_display):
            present(window)
    return on_present


def glutInit(*args: Any) -> list:
    """Initialize GLUT; returns the arguments (PyOpenGL returns argv)."""
    state.initialized = True
    if len(args) == 1 and isinstance(args[0], (list, tuple)):
        return list(args[0])
    return list(args)


def glutInitDisplayMode(mode: int) -> None:
    """GLUT_RGB/RGBA, GLUT_SINGLE/DOUBLE, GLUT_DEPTH...: double buffering decides which call
    presents a frame (the framebuffer is always RGBA8 with depth)."""
    state.display_mode = int(mode)


def glutInitWindowSize(width: int, height: int) -> None:
    """Size of the windows created next."""
    state.window_size = (int(width), int(height))


def glutInitWindowPosition(x: int, y: int) -> None:
    """Position of the windows created next (reported by glutGet only)."""
    state.window_position = (int(x), int(y))


def glutCreateWindow(title: str | bytes) -> int:
    """A window with its own context, made current; returns its number."""
    if not state.initialized:
        raise GlutError("glutCreateWindow called before glutInit (freeglut refuses it)")
    width, height = state.size or state.window_size
    context = Context(width, height)
    number = max(state.windows, default=0) + 1
    name = title.decode() if isinstance(title, bytes) else str(title)
    window = Window(number, name, state.window_position, context,
                    bool(state.display_mode & G.GLUT_DOUBLE))
    context.present = _presenter(window)
    state.windows[number] = window
    state.current = number
    return number


def glutDestroyWindow(window: int) -> None:
    """Close a window."""
    closed = state.windows.pop(int(window), None)
    if closed is not None:
        closed.context.release()
    if state.current == int(window):
        state.current = min(state.windows, default=0)


def glutSetWindow(window: int) -> None:
    """Make a window (and its context) current."""
    if int(window) not in state.windows:
        raise GlutError(f"glutSetWindow: there is no window {window}")
    state.current = int(window)
    state.windows[state.current].context.make_current()


def glutGetWindow() -> int:
    """The current window's number (0 if none)."""
    return state.current if state.current in state.windows else 0


def glutSetWindowTitle(title: str | bytes) -> None:
    """Rename the current window."""
    current_window().title = title.decode() if isinstance(title, bytes) else str(title)


def glutReshapeWindow(width: int, height: int) -> None:
    """Resize the current window: a new framebuffer, then the reshape callback."""
    reshape(current_window(), int(width), int(height))


def reshape(window: Window, width: int, height: int) -> None:
    """Resize a window's framebuffer and call its reshape callback (GLUT's default sets the
    viewport)."""
    if (width, height) != (window.context.width, window.context.height):
        window.context.resize(width, height)
    window.context.make_current()
    callback = window.callbacks.get("reshape")
    state.reshaping = True
    try:
        if callback is None:
            glViewport(0, 0, width, height)
        else:
            callback(width, height)
    finally:
        state.reshaping = False
    window.redisplay = True


def glutPositionWindow(x: int, y: int) -> None:
    """Move the current window (only glutGet sees it)."""
    current_window().position = (int(x), int(y))


def glutFullScreen() -> None:
    """No screen offscreen: nothing to do."""


def glutSetCursor(cursor: int) -> None:
    """No cursor offscreen: nothing to do."""


def glutSetOption(what: int, value: int) -> None:
    """freeglut options are accepted; the main loop always returns when it ends."""


def glutPostRedisplay() -> None:
    """Ask for the display callback to run again."""
    current_window().redisplay = True


def glutSwapBuffers() -> None:
    """Present the current window's frame."""
    present(current_window())


def _register(name: str, gl_name: str) -> Callable[[Callable | None], None]:
    def register(function: Callable | None) -> None:
        callbacks = current_window().callbacks
        if function is None:
            callbacks.pop(name, None)
        else:
            callbacks[name] = function

    register.__name__ = register.__qualname__ = gl_name
    register.__doc__ = f"Set (None: clear) the current window's {name} callback."
    return register


glutDisplayFunc = _register("display", "glutDisplayFunc")
glutReshapeFunc = _register("reshape", "glutReshapeFunc")
glutKeyboardFunc = _register("keyboard", "glutKeyboardFunc")
glutKeyboardUpFunc = _register("keyboard_up", "glutKeyboardUpFunc")
glutSpecialFunc = _register("special", "glutSpecialFunc")
glutSpecialUpFunc = _register("special_up", "glutSpecialUpFunc")
glutMouseFunc = _register("mouse", "glutMouseFunc")
glutMotionFunc = _register("motion", "glutMotionFunc")
glutPassiveMotionFunc = _register("passive_motion", "glutPassiveMotionFunc")
glutVisibilityFunc = _register("visibility", "glutVisibilityFunc")
glutEntryFunc = _register("entry", "glutEntryFunc")


def glutIdleFunc(function: Callable | None) -> None:
    """Call `function` whenever there is nothing else to do (None: stop)."""
    state.idle = function


def glutTimerFunc(milliseconds: int, function: Callable[[int], None], value: int) -> None:
    """Call function(value) once, `milliseconds` from now."""
    state.timer_count += 1
    heapq.heappush(state.timers, (elapsed_ms() + max(int(milliseconds), 0), state.timer_count,
                                  function, value))


def glutGetModifiers() -> int:
    """GLUT_ACTIVE_SHIFT / CTRL / ALT held during the current input callback."""
    return state.modifiers


def glutGet(what: int) -> int:
    """Window, screen, initial settings and GLUT_ELAPSED_TIME queries (-1 if unknown)."""
    if what == G.GLUT_ELAPSED_TIME:
        return elapsed_ms()
    initial = {G.GLUT_INIT_WINDOW_X: state.window_position[0],
               G.GLUT_INIT_WINDOW_Y: state.window_position[1],
               G.GLUT_INIT_WINDOW_WIDTH: state.window_size[0],
               G.GLUT_INIT_WINDOW_HEIGHT: state.window_size[1],
               G.GLUT_INIT_DISPLAY_MODE: state.display_mode,
               G.GLUT_SCREEN_WIDTH: SCREEN[0], G.GLUT_SCREEN_HEIGHT: SCREEN[1],
               G.GLUT_SCREEN_WIDTH_MM: 508, G.GLUT_SCREEN_HEIGHT_MM: 286,
               G.GLUT_DISPLAY_MODE_POSSIBLE: 1, G.GLUT_MENU_NUM_ITEMS: 0}
    if what in initial:
        return initial[what]
    if state.current not in state.windows:
        return 0
    window = state.windows[state.current]
    ctx = window.context
    values = {G.GLUT_WINDOW_X: window.position[0], G.GLUT_WINDOW_Y: window.position[1],
              G.GLUT_WINDOW_WIDTH: ctx.width, G.GLUT_WINDOW_HEIGHT: ctx.height,
              G.GLUT_WINDOW_BUFFER_SIZE: 32, G.GLUT_WINDOW_STENCIL_SIZE: 0,
              G.GLUT_WINDOW_DEPTH_SIZE: 24, G.GLUT_WINDOW_RED_SIZE: 8,
              G.GLUT_WINDOW_GREEN_SIZE: 8, G.GLUT_WINDOW_BLUE_SIZE: 8,
              G.GLUT_WINDOW_ALPHA_SIZE: 8, G.GLUT_WINDOW_DOUBLEBUFFER: int(window.double),
              G.GLUT_WINDOW_RGBA: 1, G.GLUT_WINDOW_PARENT: 0, G.GLUT_WINDOW_NUM_CHILDREN: 0,
              G.GLUT_WINDOW_NUM_SAMPLES: 0, G.GLUT_WINDOW_STEREO: 0, G.GLUT_WINDOW_CURSOR: 0,
              G.GLUT_WINDOW_FORMAT_ID: 0}
    if what not in values:
        warnings.warn(f"glutGet({what}) is not a known GLUT query; returning -1", stacklevel=2)
        return -1
    return values[what]


def glutMainLoop() -> None:
    """Run the event loop: offscreen until the configured frames are presented, or in a Tk
    window until it is closed."""
    if state.driver == "tk":
        from .tk_window import run_tk

        run_tk(state)
    else:
        from .glut_loop import run_offscreen

        run_offscreen(state)


def glutLeaveMainLoop() -> None:
    """Make glutMainLoop return (freeglut)."""
    state.running = False


def glutMainLoopEvent() -> None:
    """One round of the offscreen loop (freeglut)."""
    from .glut_loop import step

    step(state)
