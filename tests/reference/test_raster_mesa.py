"""shadelab's rasterizer against Mesa (OSMesa, llvmpipe): the same meshes, lights, materials and
camera, drawn by Mesa with vertex arrays and glDrawElements and by shadelab's `render_scene`.

Gouraud shading must match at >= 99.5 % of the pixels within 1/255 per channel; flat shading
through the provoking-vertex path of `draw_triangles` likewise. On failure the two images and
their difference are saved under pytest's tmp dir and named in the message.
"""

from __future__ import annotations

import numpy as np
import pytest

from . import oracles
from shadelab.image import Image, compare, diff_image
from shadelab.lighting import shade
from shadelab.raster import Framebuffer, RasterState, draw_lines, draw_triangles, render_scene
from shadelab.scene import (Box, Camera, DirectionalLight, Material, PointLight, Quad,
                            RenderSettings, Scene, SpotLight, TetraSphere, Torus, pack_lights)

WIDTH, HEIGHT = 320, 240
REQUIRED = 0.995

pytestmark = pytest.mark.skipif(oracles.mesa_available() is not None,
                                reason=str(oracles.mesa_available()))


def _scene(two_sided: bool = False, local_viewer: bool = False) -> Scene:
    lights = [PointLight(position=(2.0, 3.0, 4.0), ambient=(0.1, 0.1, 0.1),
                         diffuse=(0.9, 0.8, 0.7), specular=(1.0, 1.0, 1.0)),
              SpotLight(position=(-2.0, 2.5, 2.0), direction=(0.6, -0.8, -0.5), cutoff=35.0,
                        exponent=8.0, attenuation=(1.0, 0.1, 0.02), diffuse=(0.3, 0.5, 1.0),
                        specular=(0.5, 0.5, 0.5)),
              DirectionalLight(direction=(0.3, -1.0, -0.4), diffuse=(0.25, 0.25, 0.2),
                               specular=(0.0, 0.0, 0.0))]
    gold = Material(ambient=(0.25, 0.2, 0.07), diffuse=(0.75, 0.6, 0.23),
                    specular=(0.63, 0.56, 0.37), shininess=51.2, name="gold")
    red = Material(ambient=(0.3, 0.0, 0.0), diffuse=(0.8, 0.1, 0.1), specular=(0.6, 0.6, 0.6),
                   shininess=90.0, emission=(0.05, 0.0, 0.02), name="red")
    blue = Material(ambient=(0.05, 0.05, 0.2), diffuse=(0.2, 0.3, 0.7), specular=(0.2, 0.2, 0.2),
                    shininess=10.0, name="blue", back=Material(diffuse=(0.9, 0.9, 0.1),
                                                               name="inside"))
    objects = [Torus(major=0.9, minor=0.3, segments=(64, 32), material="gold",
                     rotate=(60.0, 1.0, 0.0, 0.0), translate=(-1.0, 0.2, 0.0)),
               TetraSphere(level=3, radius=0.7, center=(1.2, 0.4, -0.3), material="red"),
               Box(min=(-2.5, -1.2, -2.0), max=(2.5, -0.9, 1.5), material="gold",
                   rotate=(10.0, 0.0, 1.0, 0.0)),
               Quad(corner=(-2.5, -0.9, -1.5), u=(0.0, 2.5, 0.0), v=(5.0, 0.0, 0.0),
                    material="blue")]          # a wall turning its back to the camera
    render = RenderSettings(width=WIDTH, height=HEIGHT, shading="gouraud", two_sided=two_sided,
                            local_viewer=local_viewer, ambient=(0.2, 0.2, 0.2))
    return Scene(Camera(position=(0.5, 2.0, 5.0), look_at=(0.0, 0.0, 0.0), fov=45.0, near=0.5,
                        far=20.0), lights, {"gold": gold, "red": red, "blue": blue}, objects,
                 render)


def _gl_material(GL, face, m: Material) -> None:
    GL.glMaterialfv(face, GL.GL_AMBIENT, (*m.ambient, 1.0))
    GL.glMaterialfv(face, GL.GL_DIFFUSE, (*m.diffuse, 1.0))
    GL.glMaterialfv(face, GL.GL_SPECULAR, (*m.specular, 1.0))
    GL.glMaterialfv(face, GL.GL_EMISSION, (*m.emission, 1.0))
    GL.glMaterialf(face, GL.GL_SHININESS, m.shininess)


def _gl_setup(GL, scene: Scene) -> None:
    """Projection, camera, lights and light model of `scene`, as OpenGL state."""
    r = scene.render
    GL.glClearColor(*r.background, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadMatrixd(scene.camera.projection_matrix(r.width / r.height).T)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd(scene.camera.view_matrix().T)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (*r.ambient, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(r.two_sided))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(r.local_viewer))
    for i, row in enumerate(pack_lights(scene.lights)):
        light = GL.GL_LIGHT0 + i
        GL.glEnable(light)
        GL.glLightfv(light, GL.GL_POSITION, row[0:4])
        GL.glLightfv(light, GL.GL_SPOT_DIRECTION, row[4:7])
        GL.glLightf(light, GL.GL_SPOT_EXPONENT, row[7])
        GL.glLightf(light, GL.GL_SPOT_CUTOFF, row[8])
        GL.glLightfv(light, GL.GL_AMBIENT, (*row[10:13], 1.0))
        GL.glLightfv(light, GL.GL_DIFFUSE, (*row[13:16], 1.0))
        GL.glLightfv(light, GL.GL_SPECULAR, (*row[16:19], 1.0))
        GL.glLightf(light, GL.GL_CONSTANT_ATTENUATION, row[19])
        GL.glLightf(light, GL.GL_LINEAR_ATTENUATION, row[20])
        GL.glLightf(light, GL.GL_QUADRATIC_ATTENUATION, row[21])


def _mesa_gouraud(scene: Scene) -> np.ndarray:
    def draw() -> None:
        from OpenGL import GL

        _gl_setup(GL, scene)
        GL.glShadeModel(GL.GL_SMOOTH)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        for mesh, material, _ in scene.parts():
            _gl_material(GL, GL.GL_FRONT, material)
            _gl_material(GL, GL.GL_BACK, material.back_material)
            vertices = np.ascontiguousarray(mesh.vertices, dtype=np.float32)
            normals = np.ascontiguousarray(mesh.normals, dtype=np.float32)
            indices = np.ascontiguousarray(mesh.triangles, dtype=np.uint32)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, vertices)
            GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
            GL.glDrawElements(GL.GL_TRIANGLES, indices.size, GL.GL_UNSIGNED_INT, indices)

    return oracles.mesa_render(scene.render.width, scene.render.height, draw)[..., :3]


def _check(ours: Image, mesa: np.ndarray, name: str, tmp_path) -> None:
    diff = compare(ours.to_uint8(), mesa)
    if diff.within < REQUIRED:
        paths = [tmp_path / f"{name}_{part}.png" for part in ("shadelab", "mesa", "diff")]
        ours.save(paths[0])
        Image.from_uint8(mesa).save(paths[1])
        diff_image(ours.to_uint8(), mesa).save(paths[2])
        pytest.fail(f"{name}: {diff.within:.4%} of pixels within 1/255 (need {REQUIRED:.1%}); "
                    f"images: {', '.join(str(p) for p in paths)}")


@pytest.mark.parametrize("two_sided, local_viewer", [(False, False), (True, True)])
def test_gouraud_matches_mesa(two_sided, local_viewer, tmp_path):
    scene = _scene(two_sided, local_viewer)
    _check(render_scene(scene), _mesa_gouraud(scene), f"gouraud_{two_sided}_{local_viewer}",
           tmp_path)


def test_flat_provoking_vertex_matches_mesa(tmp_path):
    """GL_FLAT with GL_TRIANGLES: each triangle has its last vertex's lit colour."""
    scene = _scene()
    view = scene.camera.view_matrix()
    projection = scene.camera.projection_matrix(WIDTH / HEIGHT)
    lights = pack_lights(scene.lights, view)
    fb = Framebuffer(WIDTH, HEIGHT)
    fb.clear(color=(*scene.render.background, 1.0), depth=1.0)
    for mesh, material, _ in scene.parts():
        eye = mesh.vertices @ view[:3, :3].T + view[:3, 3]
        normals = mesh.normals @ view[:3, :3].T
        colors = shade(eye, normals, lights, material.packed(),
                       global_ambient=scene.render.ambient).color
        clip = eye @ projection[:, :3].T + projection[:, 3]
        draw_triangles(fb, RasterState(), clip, colors, None, mesh.triangles, flat=True,
                       provoking=mesh.triangles[:, 2])

    def draw() -> None:
        from OpenGL import GL

        _gl_setup(GL, scene)
        GL.glShadeModel(GL.GL_FLAT)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        for mesh, material, _ in scene.parts():
            _gl_material(GL, GL.GL_FRONT_AND_BACK, material)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.ascontiguousarray(mesh.vertices, np.float32))
            GL.glNormalPointer(GL.GL_FLOAT, 0, np.ascontiguousarray(mesh.normals, np.float32))
            indices = np.ascontiguousarray(mesh.triangles, dtype=np.uint32)
            GL.glDrawElements(GL.GL_TRIANGLES, indices.size, GL.GL_UNSIGNED_INT, indices)

    _check(fb.to_image(), oracles.mesa_render(WIDTH, HEIGHT, draw)[..., :3], "flat", tmp_path)


def _cells(local: np.ndarray, cell: int = 16) -> np.ndarray:
    """Primitives (count, corners, 2) with coordinates in [0, cell], each moved into its own
    cell of a square grid of cells."""
    side = int(np.sqrt(len(local)))
    origin = np.stack(np.meshgrid(np.arange(side), np.arange(side)), axis=-1).reshape(-1, 1, 2)
    return local + cell * origin


def _window_clip(points: np.ndarray, size: int) -> np.ndarray:
    p = points.reshape(-1, 2)
    return np.column_stack([2 * p / size - 1, np.zeros(len(p)), np.ones(len(p))])


def _mesa_white(size: int, mode, points: np.ndarray) -> np.ndarray:
    def draw() -> None:
        from OpenGL import GL

        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(0, size, 0, size, -1, 1)
        GL.glColor3f(1.0, 1.0, 1.0)
        GL.glBegin(mode(GL))
        for x, y in points.reshape(-1, 2):
            GL.glVertex2d(x, y)
        GL.glEnd()

    return oracles.mesa_render(size, size, draw)[::-1, :, 0] > 127     # row 0 = window y = 0


def test_fill_rule_matches_mesa_exactly():
    """256 random triangles with their corners on pixel centres and pixel edges."""
    size = 256
    # On the half-pixel grid: many corners exactly on pixel centres and edges, ties for the rule.
    corners = _cells(np.random.default_rng(11).integers(1, 32, size=(256, 3, 2)) / 2.0)
    fb = Framebuffer(size, size)
    draw_triangles(fb, RasterState(depth_test=False), _window_clip(corners, size),
                   np.ones((3 * 256, 4)), None, np.arange(3 * 256).reshape(-1, 3))
    mesa = _mesa_white(size, lambda GL: GL.GL_TRIANGLES, corners)
    assert mesa.sum() > 3000
    assert np.array_equal(fb.color[..., 0] > 0, mesa)


def _segment_ends(rng: np.random.Generator, count: int, cell: int) -> np.ndarray:
    """`count` segments (count, 2, 2) inside a cell, 6 pixels from its sides: random ones and
    45-degree diagonals, in every direction, with their ends at random floats, integers or
    half-integers (the pixel corners and centres of gluOrtho2D programs)."""
    kind = rng.integers(0, 3, size=(count, 1, 1))

    def on_grid(values: np.ndarray) -> np.ndarray:
        return np.where(kind == 1, np.round(values),
                        np.where(kind == 2, np.floor(values) + 0.5, values))

    ends = on_grid(rng.uniform(6, cell - 6, size=(count, 2, 2)))
    centre = on_grid(rng.uniform(12, cell - 12, size=(count, 1, 2)))
    half = rng.uniform(1, 6, size=(count, 1, 1)) * rng.choice([-1, 1], size=(count, 1, 2))
    half = np.where(kind > 0, np.round(half), half)
    diagonal = (rng.random(count) < 0.25)[:, None, None]
    return np.where(diagonal, centre + np.array([-1, 1]).reshape(1, 2, 1) * half, ends)


def test_lines_match_mesa_exactly():
    """384 random segments, widths 1 to 5.5, each alone in a 32 x 32 cell: the same pixels as
    Mesa's (llvmpipe's end-pixel rule and parallelogram), colours within 1/255."""
    size, cell, count = 256, 32, 64
    rng = np.random.default_rng(12)
    for width in (1.0, 2.0, 2.5, 3.0, 4.0, 5.5):
        # ends representable in float32: Mesa rounds glVertex2d to float32, ties stay ties
        ends = _cells(_segment_ends(rng, count, cell), cell).astype(np.float32).astype(float)
        colors = rng.uniform(0.1, 1.0, size=(2 * count, 3))
        fb = Framebuffer(size, size)
        draw_lines(fb, RasterState(depth_test=False, line_width=width), _window_clip(ends, size),
                   colors, np.arange(2 * count).reshape(-1, 2))
        ours = np.rint(np.clip(fb.color[..., :3], 0, 1) * 255).astype(int)

        def draw() -> None:
            from OpenGL import GL

            GL.glMatrixMode(GL.GL_PROJECTION)
            GL.glOrtho(0, size, 0, size, -1, 1)
            GL.glLineWidth(width)
            GL.glBegin(GL.GL_LINES)
            for (x, y), color in zip(ends.reshape(-1, 2), colors):
                GL.glColor3d(*color)
                GL.glVertex2d(x, y)
            GL.glEnd()

        mesa = oracles.mesa_render(size, size, draw)[::-1, :, :3].astype(int)
        drawn = mesa.max(axis=-1) > 0
        assert drawn.sum() > 300 * width
        assert np.array_equal(ours.max(axis=-1) > 0, drawn), f"width {width}"
        assert np.abs(ours - mesa)[drawn].max() <= 1, f"width {width}"