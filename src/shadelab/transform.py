"""4x4 matrices exactly as OpenGL and GLU build them (column vectors, p' = M p)."""

from __future__ import annotations

import numpy as np


def identity() -> np.ndarray:
    """The 4x4 identity."""
    return np.eye(4)


def translate(x: float, y: float, z: float) -> np.ndarray:
    """glTranslate."""
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x: float, y: float, z: float) -> np.ndarray:
    """glScale."""
    return np.diag([float(x), float(y), float(z), 1.0])


def rotate(angle_degrees: float, x: float, y: float, z: float) -> np.ndarray:
    """glRotate: counter-clockwise by `angle_degrees` about the axis (x, y, z), normalized."""
    axis = np.array([x, y, z], dtype=np.float64)
    length = np.linalg.norm(axis)
    m = np.eye(4)
    if length == 0.0:
        return m
    x, y, z = axis / length
    a = np.radians(angle_degrees)
    c, s = np.cos(a), np.sin(a)
    m[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                 [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                 [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]]
    return m


def look_at(eye: np.ndarray, center: np.ndarray, up: np.ndarray) -> np.ndarray:
    """gluLookAt: the view matrix putting `eye` at the origin looking down -z."""
    eye, center, up = (np.asarray(v, dtype=np.float64) for v in (eye, center, up))
    f = center - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ translate(*(-eye))


def frustum(left: float, right: float, bottom: float, top: float,
            near: float, far: float) -> np.ndarray:
    """glFrustum."""
    m = np.zeros((4, 4))
    m[0, 0] = 2 * near / (right - left)
    m[1, 1] = 2 * near / (top - bottom)
    m[0, 2] = (right + left) / (right - left)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def perspective(fovy_degrees: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective: vertical field of view in degrees."""
    f = 1.0 / np.tan(np.radians(fovy_degrees) / 2)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def ortho(left: float, right: float, bottom: float, top: float,
          near: float, far: float) -> np.ndarray:
    """glOrtho."""
    m = np.eye(4)
    m[0, 0] = 2 / (right - left)
    m[1, 1] = 2 / (top - bottom)
    m[2, 2] = -2 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                -(far + near) / (far - near))
    return m


def normal_matrix(model_view: np.ndarray) -> np.ndarray:
    """The inverse transpose of the upper 3x3, which carries normals as OpenGL does; the
    identity when that 3x3 is singular, as in Mesa."""
    try:
        return np.linalg.inv(np.asarray(model_view, dtype=np.float64)[:3, :3]).T
    except np.linalg.LinAlgError:
        return np.eye(3)
