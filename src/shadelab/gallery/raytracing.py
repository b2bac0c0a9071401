"""Global rendering by ray tracing: ray casting, mirrors, shadow rays, transmission, the ray tree
of one pixel, and the umbra and penumbra of a finite light against a point light's shadow."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..image import Image
from ..scene import PointLight
from ..trace import ray_tree as trace_ray_tree
from .figure import Figure, Panel, load, timed

TREE_OBJECT = "glass ball"
MARK = (1.0, 0.9, 0.0)   # the traced pixel's cross hair


def ray_tracing(size: int) -> Figure:
    """Ray casting, + mirrors, + shadow rays, + transmission: one scene, four depths of it."""
    scene = load("whitted.toml", size).with_settings(aovs=True)
    opaque = scene.with_material("glass", transmit=0.0)
    return Figure([
        timed("ray casting", opaque, max_depth=0, shadows=False),
        timed("with mirrors", opaque, shadows=False),
        timed("with shadow rays", opaque, shadows=True),
        timed("with transmission", scene, shadows=True),
    ])


def tree_pixel(scene, name: str) -> tuple[int, int]:
    """The pixel (column, row) at which the centre of the sphere named `name` is seen."""
    sphere = next(o for o in scene.objects if o.name == name)
    camera = scene.camera
    eye = camera.view_matrix() @ np.array([*sphere.center, 1.0])
    clip = camera.projection_matrix(scene.render.width / scene.render.height) @ eye
    x, y = clip[:2] / clip[3]
    return (int((x + 1) / 2 * scene.render.width), int((1 - y) / 2 * scene.render.height))


def ray_tree(size: int) -> Figure:
    """Every ray of the pixel at the glass ball's centre, drawn over the image and from the side
    (ray_tree.svg), and the image with that pixel marked."""
    scene = load("whitted.toml", size)
    picture = timed("the traced pixel", scene)
    x, y = tree_pixel(scene, TREE_OBJECT)
    tree = trace_ray_tree(scene, x, y)
    marked = picture.image.rgb.copy()
    marked[y, max(x - 6, 0):x + 7] = MARK
    marked[max(y - 6, 0):y + 7, x] = MARK
    return Figure([Panel(f"pixel ({x}, {y})", Image(marked), picture.seconds)],
                  data={"tree": tree, "pixel": (x, y), "image": picture.image},
                  files={"ray_tree.svg": tree.to_svg(picture.image)})


def soft_shadows(size: int) -> Figure:
    """A point light's hard shadow of the wall, and the area light's umbra and penumbra."""
    scene = load("soft_shadows.toml", size)
    area = scene.lights[0]
    point = PointLight(position=area.position, diffuse=area.diffuse, specular=area.specular,
                       attenuation=area.attenuation)
    return Figure([timed("point light: hard shadow", replace(scene, lights=[point])),
                   timed("area light: umbra and penumbra", scene)])
