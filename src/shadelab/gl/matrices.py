"""The matrix stacks and the commands that change them (glMatrixMode ... glFrustum).

Matrices are float64 (p' = M p); glLoadMatrix and glMultMatrix read 16 column-major values as
OpenGL does. Stack depths are Mesa's: 32 modelview and projection matrices, 10 texture matrices.
"""

from __future__ import annotations

import numpy as np

from .. import transform
from . import constants as C
from .api import STATE, alias, command
from .convert import matrix, number
from .errors import GLFault, invalid_enum, invalid_value

STACK_DEPTHS = {C.GL_MODELVIEW: 32, C.GL_PROJECTION: 32, C.GL_TEXTURE: 10}


class Matrices:
    """The three matrix stacks and the current matrix mode."""

    def __init__(self) -> None:
        self.mode = C.GL_MODELVIEW
        self.stacks = {mode: [np.eye(4)] for mode in STACK_DEPTHS}

    def modelview(self) -> np.ndarray:
        """The current modelview matrix."""
        return self.stacks[C.GL_MODELVIEW][-1]

    def projection(self) -> np.ndarray:
        """The current projection matrix."""
        return self.stacks[C.GL_PROJECTION][-1]

    def top(self, mode: int) -> np.ndarray:
        """The top of a stack."""
        return self.stacks[mode][-1]

    def depth(self, mode: int) -> int:
        """How many matrices a stack holds."""
        return len(self.stacks[mode])

    def load(self, m: np.ndarray) -> None:
        """Replace the current matrix."""
        self.stacks[self.mode][-1] = m

    def multiply(self, m: np.ndarray) -> None:
        """Post-multiply the current matrix, C = C M."""
        stack = self.stacks[self.mode]
        stack[-1] = stack[-1] @ m


@command(STATE)
def glMatrixMode(ctx, mode: int) -> None:
    """Choose the stack the matrix commands act on."""
    if mode not in STACK_DEPTHS:
        raise invalid_enum("mode", mode, "GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE")
    ctx.matrices.mode = mode


@command(STATE)
def glLoadIdentity(ctx) -> None:
    """Replace the current matrix by the identity."""
    ctx.matrices.load(np.eye(4))


@command(STATE)
def glLoadMatrixf(ctx, m) -> None:
    """Replace the current matrix by 16 column-major values."""
    ctx.matrices.load(matrix(m, "glLoadMatrix m"))


@command(STATE)
def glMultMatrixf(ctx, m) -> None:
    """Multiply the current matrix by 16 column-major values."""
    ctx.matrices.multiply(matrix(m, "glMultMatrix m"))


@command(STATE)
def glPushMatrix(ctx) -> None:
    """Duplicate the top of the current stack (GL_STACK_OVERFLOW when full)."""
    stack = ctx.matrices.stacks[ctx.matrices.mode]
    if len(stack) >= STACK_DEPTHS[ctx.matrices.mode]:
        raise GLFault(C.GL_STACK_OVERFLOW, f"the matrix stack is full "
                      f"({STACK_DEPTHS[ctx.matrices.mode]} matrices)")
    stack.append(stack[-1].copy())


@command(STATE)
def glPopMatrix(ctx) -> None:
    """Remove the top of the current stack (GL_STACK_UNDERFLOW when it holds one matrix)."""
    stack = ctx.matrices.stacks[ctx.matrices.mode]
    if len(stack) <= 1:
        raise GLFault(C.GL_STACK_UNDERFLOW, "the matrix stack holds a single matrix")
    stack.pop()


@command(STATE)
def glTranslatef(ctx, x: float, y: float, z: float) -> None:
    """Multiply by a translation."""
    ctx.matrices.multiply(transform.translate(number(x, "x"), number(y, "y"), number(z, "z")))


@command(STATE)
def glRotatef(ctx, angle: float, x: float, y: float, z: float) -> None:
    """Multiply by a rotation of `angle` degrees counter-clockwise about (x, y, z)."""
    ctx.matrices.multiply(transform.rotate(number(angle, "angle"), number(x, "x"),
                                           number(y, "y"), number(z, "z")))


@command(STATE)
def glScalef(ctx, x: float, y: float, z: float) -> None:
    """Multiply by a scaling."""
    ctx.matrices.multiply(transform.scale(number(x, "x"), number(y, "y"), number(z, "z")))


def _bounds(*values: float) -> list[float]:
    return [number(v, "glOrtho/glFrustum bound") for v in values]


@command(STATE)
def glOrtho(ctx, left: float, right: float, bottom: float, top: float, near: float,
            far: float) -> None:
    """Multiply by a parallel projection."""
    l, r, b, t, n, f = _bounds(left, right, bottom, top, near, far)
    if l == r or b == t or n == f:
        raise invalid_value("bounds", (l, r, b, t, n, f),
                            "left != right, bottom != top, near != far")
    ctx.matrices.multiply(transform.ortho(l, r, b, t, n, f))


@command(STATE)
def glFrustum(ctx, left: float, right: float, bottom: float, top: float, near: float,
              far: float) -> None:
    """Multiply by a perspective projection."""
    l, r, b, t, n, f = _bounds(left, right, bottom, top, near, far)
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        raise invalid_value("bounds", (l, r, b, t, n, f),
                            "near > 0, far > 0, near != far, left != right, bottom != top")
    ctx.matrices.multiply(transform.frustum(l, r, b, t, n, f))


glLoadMatrixd = alias(glLoadMatrixf, "glLoadMatrixd")
glMultMatrixd = alias(glMultMatrixf, "glMultMatrixd")
glTranslated = alias(glTranslatef, "glTranslated")
glRotated = alias(glRotatef, "glRotated")
glScaled = alias(glScalef, "glScaled")
glTranslate = alias(glTranslatef, "glTranslate")  # PyOpenGL's short names
glRotate = alias(glRotatef, "glRotate")
glScale = alias(glScalef, "glScale")
