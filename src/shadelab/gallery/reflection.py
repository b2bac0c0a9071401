"""The Phong reflection model: its terms apart and summed, shininess up to a mirror, Blinn's half
vector against the reflection vector, local against infinite viewer, two-sided lighting, and
the lecture's OpenGL light and material with emission."""

from __future__ import annotations

from dataclasses import replace

from ..image import Image
from .figure import Figure, Panel, load, timed

TERMS = ("ambient", "diffuse", "specular")
SHININESS = (1.0, 10.0, 50.0, 100.0, 500.0)
BLINN_SHININESS = 50.0
BLINN_PANELS = (("phong", 1), ("blinn", 1), ("blinn", 4))   # model, factor of the shininess
LECTURE_LIGHT = dict(ambient=(1.0, 0.0, 0.0), diffuse=(1.0, 0.0, 0.0), specular=(1.0, 1.0, 1.0))
LECTURE_EMISSION = (0.0, 0.3, 0.3)


def phong_terms(size: int) -> Figure:
    """One render's ambient, diffuse and specular terms (its AOVs) and their sum, the image."""
    whole = timed("I = I_a + I_d + I_s", load("phong_sphere.toml", size), aovs=True)
    terms = [Panel(f"I_{term[0]}", Image(whole.image.aovs[term])) for term in TERMS]
    return Figure(terms + [whole])


def shininess(size: int) -> Figure:
    """Shininess alpha from 1 to the metals' 500, and the mirror it tends to, ray traced."""
    scene = load("phong_sphere.toml", size)
    panels = [timed(f"alpha = {alpha:g}", scene.with_material("plastic", shininess=alpha),
                    aovs=True) for alpha in SHININESS]
    return Figure(panels + [timed("mirror (ray traced)", load("mirror_sphere.toml", size),
                                  aovs=True)])


def blinn_phong(size: int) -> Figure:
    """The lecture's (r . v)^alpha against OpenGL's (n . h)^alpha, and Blinn at 4 alpha."""
    scene = load("phong_sphere.toml", size)
    panels = []
    for model, factor in BLINN_PANELS:
        alpha = factor * BLINN_SHININESS
        vectors = "r.v" if model == "phong" else "n.h"
        panels.append(timed(f"{model.capitalize()} ({vectors})^{alpha:g}",
                            scene.with_material("plastic", shininess=alpha), specular=model,
                            aovs=True))
    return Figure(panels)


def local_viewer(size: int) -> Figure:
    """The glossy floor with an infinite viewer and with a local one."""
    scene = load("local_viewer.toml", size)
    return Figure([timed("infinite viewer", scene, local_viewer=False, aovs=True),
                   timed("local viewer", scene, local_viewer=True, aovs=True)])


def two_sided(size: int) -> Figure:
    """The open box lit one-sided and two-sided."""
    scene = load("two_sided.toml", size)
    return Figure([timed("one-sided", scene, two_sided=False),
                   timed("two-sided", scene, two_sided=True)])


def opengl(size: int) -> Figure:
    """The lecture's sphere as the lead scene has it, with the lecture's red GL_LIGHT0, and with
    the emission (0, 0.3, 0.3) added."""
    scene = load("lecture_sphere.toml", size)
    red = replace(scene, lights=[replace(scene.lights[0], **LECTURE_LIGHT)])
    name = scene.objects[0].material
    return Figure([
        timed("white light", scene),
        timed("red light0", red),
        timed("red light0 + emission", red.with_material(name, emission=LECTURE_EMISSION)),
    ])
