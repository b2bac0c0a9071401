"""Drawing a batch: transform, light, assemble, and hand the runs to shadelab.raster.

Lines and points always use the front colours, as OpenGL lights only polygons two-sidedly.
With glShadeModel(GL_PHONG_WIN) and lighting on, triangles are lit per pixel by the rasterizer
(PhongInputs), one draw per material: a triangle takes the material of its provoking vertex.
"""

from __future__ import annotations

import numpy as np

from .. import raster
from . import constants as C
from .assembly import LINES, POINTS, TRIANGLES, Run, pipeline_quads, runs
from .lighting_state import DIFFUSE
from .raster_settings import raster_state
from .stream import Geometry
from .vertex import (Lit, Materials, enabled_lights, eye_space, lit_colors, packed_material,
                     viewer)


def draw_geometry(ctx, geometry: Geometry) -> None:
    """Draw a batch under the context's current state."""
    if ctx.settings.viewport[2] == 0 or ctx.settings.viewport[3] == 0:
        return
    state = raster_state(ctx)
    lighting = ctx.caps[C.GL_LIGHTING]
    phong = lighting and ctx.settings.shade_model == C.GL_PHONG_WIN
    flat = ctx.settings.shade_model == C.GL_FLAT
    eye, normals, clip = eye_space(ctx, geometry.positions,
                                   geometry.normals if lighting else None)
    materials = None
    if lighting:
        materials = Materials(ctx, geometry)
        lit = lit_colors(ctx, eye, normals, materials)
    else:
        lit = Lit(np.clip(geometry.colors, 0.0, 1.0), None)
    fb = ctx.framebuffer
    for run in runs(_split_quads(ctx, geometry, clip), geometry.elements):
        if run.kind == TRIANGLES and phong:
            _phong_triangles(ctx, fb, state, clip, eye, normals, materials, geometry, run)
        elif run.kind == TRIANGLES:
            raster.draw_triangles(fb, state, clip, lit.front, lit.back, run.items, flat=flat,
                                  provoking=run.provoking, edge_flags=run.edge_flags)
        elif run.kind == LINES:
            raster.draw_lines(fb, state, clip, lit.front, run.items, flat=flat,
                              provoking=run.provoking)
        elif run.kind == POINTS:
            raster.draw_points(fb, state, clip, lit.front, run.items[:, 0])


def _split_quads(ctx, geometry: Geometry, clip: np.ndarray) -> list[int]:
    """The batch's primitives with GL_QUADS split as Mesa would (assembly.pipeline_quads):
    flat shading of colours that vary (lit, or not all the same), an unfilled polygon mode or
    a vertex outside the view volume moves the diagonal."""
    prims = geometry.prims
    if C.GL_QUADS not in prims[0::3]:
        return prims
    flat_varying = ctx.settings.shade_model == C.GL_FLAT and (
        ctx.caps[C.GL_LIGHTING] or bool(np.ptp(geometry.colors, axis=0).any()))
    every = flat_varying or any(mode != C.GL_FILL for mode in ctx.settings.polygon_mode)
    outside = np.any(np.abs(clip[:, :3]) > clip[:, 3:], axis=1)
    return pipeline_quads(prims, outside[geometry.elements], every)


def _phong_triangles(ctx, fb, state, clip: np.ndarray, eye: np.ndarray, normals: np.ndarray,
                     materials: Materials, geometry: Geometry, run: Run) -> None:
    """Triangles lit per pixel, grouped by the material of their provoking vertex."""
    keys = np.ascontiguousarray(materials.of(run.provoking).reshape(len(run.provoking), -1))
    unique, group = np.unique(keys, axis=0, return_inverse=True)
    lights, view = enabled_lights(ctx), viewer(ctx)
    separate = ctx.lighting.color_control == C.GL_SEPARATE_SPECULAR_COLOR
    for g, key in enumerate(unique):
        material = key.reshape(2, 5, 4)
        rows = np.flatnonzero(group.reshape(-1) == g)
        inputs = raster.PhongInputs(
            positions=eye, normals=normals, lights=lights,
            material=packed_material(material),
            global_ambient=tuple(ctx.lighting.model_ambient[:3]), viewer=view,
            separate_specular=separate, two_sided=ctx.lighting.two_side,
            alpha=float(np.clip(material[0, DIFFUSE, 3], 0.0, 1.0)))
        raster.draw_triangles(fb, state, clip, None, None, run.items[rows],
                              edge_flags=run.edge_flags[rows], phong=inputs)
