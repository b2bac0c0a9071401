"""The illumination model: OpenGL 2.1 section 2.14.1, written once for every renderer.

For each point with normal n (used as given: callers normalize when OpenGL would),

    c = e_cm + a_cm * a_cs
        + sum_i att_i * spot_i * (a_cm * a_cli + (n . VP_i)+ d_cm * d_cli
                                  + f_i * (n . h_i)+^s_rm * s_cm * s_cli)

with att_i = 1 / (k0 + k1 d + k2 d^2) for positional lights (w != 0) and 1 for directional ones,
spot_i = 1 for cutoff 180, (-VP_i . s_i)+^exponent inside the cone and 0 outside, f_i = 1 only
where n . VP_i > 0, and h_i = VP_i + VP_e (local viewer) or VP_i + (0, 0, 1) (infinite viewer in
eye space), normalized. The lecture's Phong variant replaces (n . h)^s by (r . v)^s with
r = 2 (n . l) n - l. Two-sided lighting is the caller's choice of `side` (1 = back: -n and the back
material). Terms are returned separately (emission + global ambient, ambient, diffuse, specular);
`combine` sums them and clamps like GL (with a separate specular colour, the primary and secondary
colours are clamped apart, then their sum).

The per-point functions are Numba `njit` functions, called from inside the rasterizer's and ray
tracer's kernels; `shade` runs the same functions over NumPy arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

# Columns of a packed light (one row per light), built by shadelab.scene.lights.
L_POSITION = 0          # x, y, z, w: w = 0 is a directional light, (x, y, z) pointing to it
L_SPOT_DIRECTION = 4    # x, y, z
L_SPOT_EXPONENT = 7
L_SPOT_CUTOFF = 8       # degrees, 180 = no cone
L_SPOT_COS_CUTOFF = 9
L_AMBIENT = 10
L_DIFFUSE = 13
L_SPECULAR = 16
L_ATTENUATION = 19      # constant, linear, quadratic
LIGHT_FIELDS = 22

# Columns of a packed material (row 0 front, row 1 back), built by shadelab.scene.material.
M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION = 0, 3, 6, 9
M_SHININESS, M_REFLECT, M_TRANSMIT, M_IOR, M_FRESNEL = 12, 13, 14, 15, 16
MATERIAL_FIELDS = 17

# Rows of a terms array.
T_EMISSION, T_AMBIENT, T_DIFFUSE, T_SPECULAR = 0, 1, 2, 3
TERM_NAMES = ("emission", "ambient", "diffuse", "specular")

LOCAL_VIEWER_EYE = np.array([0.0, 0.0, 0.0, 1.0])
INFINITE_VIEWER_EYE = np.array([0.0, 0.0, 1.0, 0.0])


@njit(cache=True, fastmath=False)
def shade_terms(px: float, py: float, pz: float, nx: float, ny: float, nz: float, side: int,
                viewer: np.ndarray, lights: np.ndarray, visibility: np.ndarray,
                material: np.ndarray, global_ambient: np.ndarray, phong: bool,
                terms: np.ndarray) -> None:
    """Fill `terms` (4, 3) with the four terms of the lighting equation at one point.

    `viewer` is (x, y, z, w): w = 1 a local viewer at (x, y, z), w = 0 the unit direction towards
    an infinite viewer. `visibility[i]` scales light i's diffuse and specular parts (shadow rays);
    `side` 1 lights the back: the normal is negated and material row 1 is used.
    """
    m = material[side]
    if side == 1:
        nx, ny, nz = -nx, -ny, -nz
    for c in range(3):
        terms[0, c] = m[M_EMISSION + c] + m[M_AMBIENT + c] * global_ambient[c]
        terms[1, c] = 0.0
        terms[2, c] = 0.0
        terms[3, c] = 0.0
    sees = True  # a local viewer at the point itself has no direction: no highlight
    if viewer[3] != 0.0:
        vx, vy, vz = viewer[0] - px, viewer[1] - py, viewer[2] - pz
        vl = math.sqrt(vx * vx + vy * vy + vz * vz)
        sees = vl > 0.0
        if sees:
            vx, vy, vz = vx / vl, vy / vl, vz / vl
    else:
        vx, vy, vz = viewer[0], viewer[1], viewer[2]
    shininess = m[M_SHININESS]
    for i in range(lights.shape[0]):
        light = lights[i]
        w = light[L_POSITION + 3]
        if w != 0.0:
            lx = light[L_POSITION] / w - px
            ly = light[L_POSITION + 1] / w - py
            lz = light[L_POSITION + 2] / w - pz
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            denom = (light[L_ATTENUATION] + light[L_ATTENUATION + 1] * d
                     + light[L_ATTENUATION + 2] * d * d)
            att = 1.0 / denom if denom > 0.0 else 0.0
        else:
            lx, ly, lz = light[L_POSITION], light[L_POSITION + 1], light[L_POSITION + 2]
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            att = 1.0
        if d > 0.0:
            lx, ly, lz = lx / d, ly / d, lz / d
        if light[L_SPOT_CUTOFF] != 180.0:
            sx = light[L_SPOT_DIRECTION]
            sy = light[L_SPOT_DIRECTION + 1]
            sz = light[L_SPOT_DIRECTION + 2]
            sl = math.sqrt(sx * sx + sy * sy + sz * sz)
            cos_angle = -(lx * sx + ly * sy + lz * sz) / sl if sl > 0.0 else 0.0
            if cos_angle < light[L_SPOT_COS_CUTOFF]:
                att = 0.0
            elif light[L_SPOT_EXPONENT] != 0.0:
                att *= max(cos_angle, 0.0) ** light[L_SPOT_EXPONENT]
        if att == 0.0:
            continue
        for c in range(3):
            terms[1, c] += att * m[M_AMBIENT + c] * light[L_AMBIENT + c]
        n_dot_l = nx * lx + ny * ly + nz * lz
        if n_dot_l <= 0.0:
            continue
        lit = att * visibility[i]
        if lit == 0.0:
            continue
        for c in range(3):
            terms[2, c] += lit * n_dot_l * m[M_DIFFUSE + c] * light[L_DIFFUSE + c]
        if phong:
            rx = 2.0 * n_dot_l * nx - lx
            ry = 2.0 * n_dot_l * ny - ly
            rz = 2.0 * n_dot_l * nz - lz
            cosine = rx * vx + ry * vy + rz * vz
        else:
            hx, hy, hz = lx + vx, ly + vy, lz + vz
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            cosine = (nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0
        if sees and (cosine > 0.0 or shininess == 0.0):  # max(n.h, 0)^0 = 1, as in GL
            power = max(cosine, 0.0) ** shininess
            for c in range(3):
                terms[3, c] += lit * power * m[M_SPECULAR + c] * light[L_SPECULAR + c]


@njit(cache=True)
def combine(terms: np.ndarray, separate_specular: bool, clamp: bool, out: np.ndarray) -> None:
    """Sum the terms into `out` (3,), clamping like OpenGL's colour sum when `clamp`."""
    for c in range(3):
        primary = terms[0, c] + terms[1, c] + terms[2, c]
        secondary = terms[3, c]
        if not clamp:
            out[c] = primary + secondary
        elif separate_specular:
            out[c] = min(max(min(max(primary, 0.0), 1.0) + min(max(secondary, 0.0), 1.0), 0.0), 1.0)
        else:
            out[c] = min(max(primary + secondary, 0.0), 1.0)


@njit(cache=True, inline="always")
def _at(values: np.ndarray, k: int) -> int:
    """Point k's row of an array given per point, or row 0 of one given once for all."""
    return np.int64(k) if values.shape[0] > 1 else np.int64(0)  # one integer type (prange's
    # index is unsigned, and Numba unifies uint64 with int64 as float64)


@njit(cache=True, parallel=True)
def _shade_many(points: np.ndarray, normals: np.ndarray, sides: np.ndarray, viewer: np.ndarray,
                lights: np.ndarray, visibility: np.ndarray, materials: np.ndarray,
                global_ambient: np.ndarray, phong: bool, separate_specular: bool, clamp: bool,
                colors: np.ndarray, terms: np.ndarray) -> None:
    for k in prange(points.shape[0]):
        shade_terms(points[k, 0], points[k, 1], points[k, 2], normals[k, 0], normals[k, 1],
                    normals[k, 2], sides[_at(sides, k)], viewer, lights,
                    visibility[_at(visibility, k)], materials[_at(materials, k)],
                    global_ambient, phong, terms[k])
        combine(terms[k], separate_specular, clamp, colors[k])


@dataclass(frozen=True)
class Shaded:
    """Result of `shade`: the colour and its four terms (each (N, 3))."""

    color: np.ndarray
    emission: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray


def shade(points: np.ndarray, normals: np.ndarray, lights: np.ndarray, material: np.ndarray, *,
          viewer: np.ndarray = INFINITE_VIEWER_EYE, global_ambient=(0.2, 0.2, 0.2),
          sides: np.ndarray | int = 0, visibility: np.ndarray | None = None,
          specular: str = "blinn", separate_specular: bool = False,
          clamp: bool = True) -> Shaded:
    """Evaluate the lighting equation at N points (NumPy in, NumPy out).

    `lights` is a packed (L, LIGHT_FIELDS) array (see `shadelab.scene.lights.pack_lights`) in the
    same space as `points` and `normals`; `material` a packed (2, MATERIAL_FIELDS) array
    (`Material.packed()`), or (N, 2, MATERIAL_FIELDS), one per point (GL_COLOR_MATERIAL).
    `specular` is "blinn" (OpenGL's half vector) or "phong" (the lecture's reflection vector).
    """
    if specular not in ("blinn", "phong"):
        raise ValueError(f"specular must be 'blinn' or 'phong', not {specular!r}")
    points = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    normals = np.ascontiguousarray(normals, dtype=np.float64).reshape(-1, 3)
    if points.shape != normals.shape:
        raise ValueError(f"points {points.shape} and normals {normals.shape} differ in shape")
    n = len(points)
    lights = np.ascontiguousarray(lights, dtype=np.float64).reshape(-1, LIGHT_FIELDS)
    sides_arr = np.asarray(sides, dtype=np.int64).reshape(-1)
    if len(sides_arr) not in (1, n):
        raise ValueError(f"sides must be one value or one per point ({n}), not {len(sides_arr)}")
    if visibility is None:
        visibility = np.ones((1, len(lights)))
    else:
        visibility = np.ascontiguousarray(np.broadcast_to(visibility, (n, len(lights))),
                                          dtype=np.float64)
    materials = np.ascontiguousarray(material, dtype=np.float64)
    if materials.shape == (2, MATERIAL_FIELDS):
        materials = materials[None]
    elif materials.shape != (n, 2, MATERIAL_FIELDS):
        raise ValueError(f"material must be (2, {MATERIAL_FIELDS}) or ({n}, 2, "
                         f"{MATERIAL_FIELDS}), not {materials.shape}")
    colors, terms = np.empty((n, 3)), np.empty((n, 4, 3))
    _shade_many(points, normals, sides_arr, np.asarray(viewer, dtype=np.float64), lights,
                visibility, materials, np.asarray(global_ambient, dtype=np.float64),
                specular == "phong", separate_specular, clamp, colors, terms)
    return Shaded(colors, terms[:, 0], terms[:, 1], terms[:, 2], terms[:, 3])
