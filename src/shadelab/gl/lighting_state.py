"""Lights, the light model, materials and colour material: glLight, glLightModel, glMaterial.

Lights are kept in eye space in the row layout of shadelab.lighting (L_* columns), because
OpenGL transforms a light's position and spot direction by the modelview matrix in effect when
glLight is called. Materials are (2 faces, 5 rows, 4) arrays: ambient, diffuse, specular and
emission RGBA, then the shininess. Where PyOpenGL hands Mesa a short array or a scalar for a
vector parameter (glLightf(..., GL_POSITION, x)), Mesa reads the missing values as 0; so do we.
"""

from __future__ import annotations

import numpy as np

from .. import lighting as L
from . import constants as C
from .api import ANYWHERE, QUERY, STATE, alias, command
from .convert import floats, int_colors, to_int32
from .errors import invalid_enum, invalid_value

MAX_LIGHTS = 8
AMBIENT, DIFFUSE, SPECULAR, EMISSION, SHININESS = range(5)

LIGHT_COLORS = {C.GL_AMBIENT: L.L_AMBIENT, C.GL_DIFFUSE: L.L_DIFFUSE,
                C.GL_SPECULAR: L.L_SPECULAR}
LIGHT_SCALARS = {C.GL_SPOT_EXPONENT: L.L_SPOT_EXPONENT, C.GL_SPOT_CUTOFF: L.L_SPOT_CUTOFF,
                 C.GL_CONSTANT_ATTENUATION: L.L_ATTENUATION,
                 C.GL_LINEAR_ATTENUATION: L.L_ATTENUATION + 1,
                 C.GL_QUADRATIC_ATTENUATION: L.L_ATTENUATION + 2}
LIGHT_PNAMES = "GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, " \
               "GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_*_ATTENUATION"
MATERIAL_ROWS = {C.GL_AMBIENT: (AMBIENT,), C.GL_DIFFUSE: (DIFFUSE,), C.GL_SPECULAR: (SPECULAR,),
                 C.GL_EMISSION: (EMISSION,), C.GL_AMBIENT_AND_DIFFUSE: (AMBIENT, DIFFUSE)}
MATERIAL_PNAMES = "GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, " \
                  "GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES"
FACES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}
FACE_NAMES = "GL_FRONT, GL_BACK, GL_FRONT_AND_BACK"
COLOR_CONTROLS = (C.GL_SINGLE_COLOR, C.GL_SEPARATE_SPECULAR_COLOR)


def default_lights() -> tuple[np.ndarray, np.ndarray]:
    """OpenGL's initial lights (8, LIGHT_FIELDS) and the alphas (8, 3) of their colours."""
    lights = np.zeros((MAX_LIGHTS, L.LIGHT_FIELDS))
    lights[:, L.L_POSITION + 2] = 1.0
    lights[:, L.L_SPOT_DIRECTION + 2] = -1.0
    lights[:, L.L_SPOT_CUTOFF] = 180.0
    lights[:, L.L_SPOT_COS_CUTOFF] = -1.0
    lights[:, L.L_ATTENUATION] = 1.0
    lights[0, L.L_DIFFUSE:L.L_DIFFUSE + 3] = 1.0
    lights[0, L.L_SPECULAR:L.L_SPECULAR + 3] = 1.0
    return lights, np.ones((MAX_LIGHTS, 3))


def default_material() -> np.ndarray:
    """OpenGL's initial material for both faces."""
    face = np.array([[0.2, 0.2, 0.2, 1.0], [0.8, 0.8, 0.8, 1.0], [0.0, 0.0, 0.0, 1.0],
                     [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0]])
    return np.stack([face, face])


class Lighting:
    """The lighting state of a context."""

    def __init__(self) -> None:
        self.lights, self.light_alpha = default_lights()
        self.model_ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.local_viewer = False
        self.two_side = False
        self.color_control = C.GL_SINGLE_COLOR
        self.material = default_material()
        self.color_indexes = np.array([[0.0, 1.0, 1.0], [0.0, 1.0, 1.0]])
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_mode = C.GL_AMBIENT_AND_DIFFUSE

    def tracked(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        """The faces and material rows glColor sets while GL_COLOR_MATERIAL is enabled."""
        return FACES[self.color_material_face], MATERIAL_ROWS[self.color_material_mode]

    def packed_lights(self, enabled: list[int]) -> np.ndarray:
        """The enabled lights' rows (eye space) for shadelab.lighting."""
        return self.lights[enabled]


def _light_index(light: int) -> int:
    index = light - C.GL_LIGHT0 if isinstance(light, int) else -1
    if not 0 <= index < MAX_LIGHTS:
        raise invalid_enum("light", light, "GL_LIGHT0 .. GL_LIGHT7")
    return index


def _set_light(ctx, light: int, pname: int, values: np.ndarray) -> None:
    """glLightfv with four values (colours already mapped to floats)."""
    index = _light_index(light)
    row = ctx.lighting.lights[index]
    if pname in LIGHT_COLORS:
        col = LIGHT_COLORS[pname]
        row[col:col + 3] = values[:3]
        ctx.lighting.light_alpha[index, (col - L.L_AMBIENT) // 3] = values[3]
    elif pname == C.GL_POSITION:
        row[L.L_POSITION:L.L_POSITION + 4] = ctx.matrices.modelview() @ values
    elif pname == C.GL_SPOT_DIRECTION:
        row[L.L_SPOT_DIRECTION:L.L_SPOT_DIRECTION + 3] = ctx.matrices.modelview()[:3, :3] @ values[:3]
    elif pname in LIGHT_SCALARS:
        value = values[0]
        if pname == C.GL_SPOT_EXPONENT and not 0.0 <= value <= 128.0:
            raise invalid_value("GL_SPOT_EXPONENT", value, "0 to 128")
        if pname == C.GL_SPOT_CUTOFF and not (0.0 <= value <= 90.0 or value == 180.0):
            raise invalid_value("GL_SPOT_CUTOFF", value, "0 to 90, or 180")
        if pname in (C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION,
                     C.GL_QUADRATIC_ATTENUATION) and value < 0.0:
            raise invalid_value("attenuation", value, ">= 0")
        row[LIGHT_SCALARS[pname]] = value
        if pname == C.GL_SPOT_CUTOFF:
            row[L.L_SPOT_COS_CUTOFF] = np.cos(np.radians(value))
    else:
        raise invalid_enum("pname", pname, LIGHT_PNAMES)


@command(STATE)
def glLightfv(ctx, light: int, pname: int, params) -> None:
    """Set a light parameter; position and spot direction are carried into eye space."""
    _set_light(ctx, light, pname, floats(params, "glLightfv params", 4))


glLight = alias(glLightfv, "glLight")  # PyOpenGL's short name


@command(STATE)
def glLightf(ctx, light: int, pname: int, param: float) -> None:
    """Set a scalar light parameter."""
    _set_light(ctx, light, pname, floats(param, "glLightf param", 4))


@command(STATE)
def glLightiv(ctx, light: int, pname: int, params) -> None:
    """glLightfv with integers; colour components are mapped from the integer range."""
    values = floats(params, "glLightiv params", 4)
    _set_light(ctx, light, pname, int_colors(values) if pname in LIGHT_COLORS else values)


@command(STATE)
def glLighti(ctx, light: int, pname: int, param: int) -> None:
    """glLightf with an integer."""
    _set_light(ctx, light, pname, floats(param, "glLighti param", 4))


def _set_model(ctx, pname: int, values: np.ndarray) -> None:
    model = ctx.lighting
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        model.model_ambient = values.copy()
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        model.local_viewer = bool(values[0])
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        model.two_side = bool(values[0])
    elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
        if values[0] not in COLOR_CONTROLS:
            raise invalid_enum("GL_LIGHT_MODEL_COLOR_CONTROL", int(values[0]),
                               "GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR")
        model.color_control = int(values[0])
    else:
        raise invalid_enum("pname", pname,
                           "GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, "
                           "GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL")


@command(STATE)
def glLightModelfv(ctx, pname: int, params) -> None:
    """Set a light model parameter."""
    _set_model(ctx, pname, floats(params, "glLightModelfv params", 4))


@command(STATE)
def glLightModelf(ctx, pname: int, param: float) -> None:
    """Set a scalar light model parameter."""
    _set_model(ctx, pname, floats(param, "glLightModelf param", 4))


@command(STATE)
def glLightModeliv(ctx, pname: int, params) -> None:
    """glLightModelfv with integers; the ambient colour is mapped from the integer range."""
    values = floats(params, "glLightModeliv params", 4)
    _set_model(ctx, pname, int_colors(values) if pname == C.GL_LIGHT_MODEL_AMBIENT else values)


@command(STATE)
def glLightModeli(ctx, pname: int, param: int) -> None:
    """glLightModelf with an integer."""
    _set_model(ctx, pname, floats(param, "glLightModeli param", 4))


def _set_material(ctx, face: int, pname: int, values: np.ndarray) -> None:
    if face not in FACES:
        raise invalid_enum("face", face, FACE_NAMES)
    faces, state = FACES[face], ctx.lighting
    if pname == C.GL_SHININESS:
        if not 0.0 <= values[0] <= 128.0:
            raise invalid_value("GL_SHININESS", values[0], "0 to 128")
        rows: tuple[int, ...] = (SHININESS,)
        values = np.array([values[0], 0.0, 0.0, 0.0])
    elif pname == C.GL_COLOR_INDEXES:
        for f in faces:
            state.color_indexes[f] = values[:3]
        return
    elif pname in MATERIAL_ROWS:
        rows = MATERIAL_ROWS[pname]
    else:
        raise invalid_enum("pname", pname, MATERIAL_PNAMES)
    if not ctx.in_begin and ctx.batch.prims:
        ctx.flush()
    material = state.material.copy()
    tracked_faces, tracked_rows = state.tracked() if ctx.caps[C.GL_COLOR_MATERIAL] else ((), ())
    for f in faces:
        for r in rows:
            if not (f in tracked_faces and r in tracked_rows):
                material[f, r] = values
    state.material = material
    ctx.batch.set_material(material)


@command(ANYWHERE)
def glMaterialfv(ctx, face: int, pname: int, params) -> None:
    """Set a material parameter of the front, back or both faces (allowed inside glBegin)."""
    _set_material(ctx, face, pname, floats(params, "glMaterialfv params", 4))


@command(ANYWHERE)
def glMaterialf(ctx, face: int, pname: int, param: float) -> None:
    """Set the shininess (0 to 128)."""
    _set_material(ctx, face, pname, floats(param, "glMaterialf param", 4))


def glMaterial(face: int, pname: int, *args) -> None:
    """PyOpenGL's glMaterial: glMaterialfv with one value or sequence, else glMaterialf."""
    (glMaterialfv if len(args) == 1 else glMaterialf)(face, pname, *args)


@command(ANYWHERE)
def glMaterialiv(ctx, face: int, pname: int, params) -> None:
    """glMaterialfv with integers; colour components are mapped from the integer range."""
    values = floats(params, "glMaterialiv params", 4)
    mapped = pname in MATERIAL_ROWS
    _set_material(ctx, face, pname, int_colors(values) if mapped else values)


@command(ANYWHERE)
def glMateriali(ctx, face: int, pname: int, param: int) -> None:
    """glMaterialf with an integer."""
    _set_material(ctx, face, pname, floats(param, "glMateriali param", 4))


@command(STATE)
def glColorMaterial(ctx, face: int, mode: int) -> None:
    """Choose the faces and material parameters that follow glColor with GL_COLOR_MATERIAL."""
    if face not in FACES:
        raise invalid_enum("face", face, FACE_NAMES)
    if mode not in MATERIAL_ROWS:
        raise invalid_enum("mode", mode, "GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, "
                           "GL_EMISSION, GL_AMBIENT_AND_DIFFUSE")
    ctx.lighting.color_material_face, ctx.lighting.color_material_mode = face, mode
    ctx.sync_color_material()


def _light_value(ctx, light: int, pname: int) -> tuple[np.ndarray, bool]:
    """A light parameter's values and whether it is a colour (mapped when read as integers)."""
    index = _light_index(light)
    row = ctx.lighting.lights[index]
    if pname in LIGHT_COLORS:
        col = LIGHT_COLORS[pname]
        alpha = ctx.lighting.light_alpha[index, (col - L.L_AMBIENT) // 3]
        return np.append(row[col:col + 3], alpha), True
    if pname == C.GL_POSITION:
        return row[L.L_POSITION:L.L_POSITION + 4].copy(), False
    if pname == C.GL_SPOT_DIRECTION:
        return row[L.L_SPOT_DIRECTION:L.L_SPOT_DIRECTION + 3].copy(), False
    if pname in LIGHT_SCALARS:
        return np.array(row[LIGHT_SCALARS[pname]]), False
    raise invalid_enum("pname", pname, LIGHT_PNAMES)


def _material_value(ctx, face: int, pname: int) -> tuple[np.ndarray, bool]:
    """A material parameter's values and whether it is a colour."""
    if face not in (C.GL_FRONT, C.GL_BACK):
        raise invalid_enum("face", face, "GL_FRONT, GL_BACK")
    f = FACES[face][0]
    ctx.sync_color_material()
    if pname == C.GL_SHININESS:
        return np.array(ctx.lighting.material[f, SHININESS, 0]), False
    if pname == C.GL_COLOR_INDEXES:
        return ctx.lighting.color_indexes[f].copy(), False
    if pname in MATERIAL_ROWS and pname != C.GL_AMBIENT_AND_DIFFUSE:
        return ctx.lighting.material[f, MATERIAL_ROWS[pname][0]].copy(), True
    raise invalid_enum("pname", pname, "GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, "
                       "GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES")


def _as_int(values: np.ndarray, is_color: bool) -> np.ndarray:
    """Mesa's integer forms: colours scaled to the integer range, the rest truncated."""
    single = values.astype(np.float32).astype(np.float64)
    return to_int32(np.trunc(single * 2147483647.0 if is_color else single))


@command(QUERY, listable=False)
def glGetLightfv(ctx, light: int, pname: int):
    """A light parameter as float32: (4,) colours and position, (3,) spot direction, scalar."""
    return _light_value(ctx, light, pname)[0].astype(np.float32)


@command(QUERY, listable=False)
def glGetLightiv(ctx, light: int, pname: int):
    """A light parameter as int32."""
    return _as_int(*_light_value(ctx, light, pname))


@command(QUERY, listable=False)
def glGetMaterialfv(ctx, face: int, pname: int):
    """A material parameter of GL_FRONT or GL_BACK as float32."""
    return _material_value(ctx, face, pname)[0].astype(np.float32)


@command(QUERY, listable=False)
def glGetMaterialiv(ctx, face: int, pname: int):
    """A material parameter as int32 (Mesa rounds the shininess)."""
    values, is_color = _material_value(ctx, face, pname)
    if pname == C.GL_SHININESS:
        return np.floor(values.astype(np.float32) + np.float32(0.5)).astype(np.int32)
    return _as_int(values, is_color)
