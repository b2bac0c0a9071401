"""Working arrays kept from one call to the next, by name.

A stage run again and again on data of about the same size (an OpenGL program's draws, frame
after frame) would otherwise take fresh memory for its temporaries every time. glibc gives large
blocks back to the system when they are freed, so each new block is touched page by page again
inside the parallel kernels, and those page faults cost more than the arithmetic (measured in
benchmarks/gl_vs_pyopengl.py: 3,500 faults and twice the time per glDrawElements of a
160k-triangle mesh). A Scratch hands out views of memory it keeps, grown when a call needs more.

An array from a Scratch is valid until the same name is asked for again; it must not outlive
the call that uses it (nothing kept by the caller's caller may refer to it).
"""

from __future__ import annotations

import math

import numpy as np


class Scratch:
    """Named, reusable buffers: `array(name, shape, dtype)` is an uninitialised array."""

    def __init__(self) -> None:
        self._buffers: dict[str, np.ndarray] = {}

    def array(self, name: str, shape: tuple[int, ...], dtype=np.float64) -> np.ndarray:
        """A C-contiguous array of `shape` and `dtype` in the buffer called `name` (its old
        contents are left, as with np.empty)."""
        dtype = np.dtype(dtype)
        nbytes = math.prod(shape) * dtype.itemsize
        buffer = self._buffers.get(name)
        if buffer is None or buffer.size < nbytes:
            buffer = np.empty(max(nbytes, 1), dtype=np.uint8)
            self._buffers[name] = buffer
        return buffer[:nbytes].view(dtype).reshape(shape)


def array_in(scratch: Scratch | None, name: str, shape: tuple[int, ...],
             dtype=np.float64) -> np.ndarray:
    """`scratch.array(name, shape, dtype)`, or a new array when there is no scratch (callers
    whose results outlive the call)."""
    return np.empty(shape, dtype) if scratch is None else scratch.array(name, shape, dtype)
