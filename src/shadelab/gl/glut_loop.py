"""The offscreen GLUT event loop: reshape, display, timers and idle on a virtual clock.

Each round does the first of: reshape a window shown for the first time, redisplay a window
that asked for it, fire the earliest timer (the clock jumps to its time), call the idle
callback. A display callback that presents nothing still makes a frame (what it drew). The clock
advances one 60 Hz frame per display, so programs animating by GLUT_ELAPSED_TIME or by timers
are deterministic. The loop ends when the configured frames are presented, glutLeaveMainLoop
is called, nothing is left to do, or the idle callback has run many times without a redisplay.
"""

from __future__ import annotations

import heapq
import warnings

from .glut_window import GlutError, GlutState, Window, present, reshape

FRAME_MS = 1000.0 / 60.0
IDLE_LIMIT = 100_000


def display(state: GlutState, window: Window) -> None:
    """Run a window's display callback; it makes a frame even if it presents none."""
    callback = window.callbacks.get("display")
    if callback is None:
        raise GlutError(f"window {window.number} has no display callback (glutDisplayFunc)")
    window.redisplay = False
    state.current = window.number
    window.context.make_current()
    before = state.presented
    window.in_display = True
    try:
        callback()
    finally:
        window.in_display = False
    if state.presented == before:
        present(window)
    state.clock_ms += FRAME_MS


def step(state: GlutState) -> bool:
    """One round of the loop; False when there was nothing to do."""
    for window in list(state.windows.values()):
        if not window.shown:
            window.shown = True
            reshape(window, window.context.width, window.context.height)
            return True
    for window in list(state.windows.values()):
        if window.redisplay:
            display(state, window)
            return True
    if state.timers:
        due, _, function, value = heapq.heappop(state.timers)
        state.clock_ms = max(state.clock_ms, float(due))
        function(value)
        return True
    if state.idle is not None:
        state.idle()
        return True
    return False


def run_offscreen(state: GlutState) -> None:
    """Run rounds until `state.frames` frames are presented or the program has nothing left."""
    state.running = True
    quiet = 0
    while state.running and state.windows and state.presented < state.frames:
        presented = state.presented
        if not step(state):
            break
        quiet = 0 if state.presented > presented else quiet + 1
        if quiet > IDLE_LIMIT:
            warnings.warn(f"glutMainLoop: {IDLE_LIMIT} rounds without a new frame; stopping",
                          stacklevel=2)
            break
    state.running = False
