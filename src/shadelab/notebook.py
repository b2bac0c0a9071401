"""Notebook helpers: images side by side with titles, and sliders that re-render a scene.

`compare` is plain NumPy and Pillow (the gallery builds its figures and contact sheet with it);
`explore` needs ipywidgets (the `notebook` extra) and is imported only when called.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from PIL import Image as PILImage
from PIL import ImageDraw, ImageFont

from .errors import ShadelabError
from .image import Image
from .render import render
from .scene import Scene
from .scene.settings import SHADINGS

GAP = 8                       # pixels between cells and around the sheet
FONT_SIZE = 13
TITLE_HEIGHT = 20             # pixels above each image for its title
BACKGROUND = (1.0, 1.0, 1.0)  # the sheet, in linear RGB
INK = (0, 0, 0)


def font(size: int = FONT_SIZE) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's default font (FreeType's Aileron when available), so text needs no font files."""
    return ImageFont.load_default(size=size)


def compare(images: Sequence[Image | np.ndarray], titles: Sequence[str] | None = None,
            columns: int | None = None) -> Image:
    """Lay `images` out side by side (`columns` per row, all in one row by default), each with
    its title above it, on a white sheet; returns one Image.

    Images may be `Image`s or (H, W, 3) float arrays in linear [0, 1]. Each column is as wide as
    its widest image or title and each row as tall as its tallest image; smaller images are
    centred in their cells.
    """
    pictures = [_rgb(image, i) for i, image in enumerate(images)]
    if not pictures:
        raise ShadelabError("compare: no images given")
    titles = [""] * len(pictures) if titles is None else [str(t) for t in titles]
    if len(titles) != len(pictures):
        raise ShadelabError(f"compare: {len(pictures)} images but {len(titles)} titles")
    columns = len(pictures) if columns is None else columns
    if not isinstance(columns, int) or columns < 1:
        raise ShadelabError(f"compare: columns must be a positive integer, got {columns!r}")
    columns = min(columns, len(pictures))
    rows = -(-len(pictures) // columns)
    widths = [max(max(p.shape[1], _text_width(t)) for p, t in
                  zip(pictures[c::columns], titles[c::columns])) for c in range(columns)]
    heights = [max(p.shape[0] for p in pictures[r * columns:(r + 1) * columns])
               for r in range(rows)]
    title_h = TITLE_HEIGHT if any(titles) else 0
    lefts = GAP + np.concatenate([[0], np.cumsum(np.add(widths, GAP))]).astype(int)
    tops = GAP + np.concatenate([[0], np.cumsum(np.add(heights, title_h + GAP))]).astype(int)
    sheet = np.empty((tops[-1], lefts[-1], 3), np.float32)
    sheet[:] = BACKGROUND
    cells = []
    for i, picture in enumerate(pictures):
        row, column = divmod(i, columns)
        left, top = lefts[column], tops[row]
        y = top + title_h + (heights[row] - picture.shape[0]) // 2
        x = left + (widths[column] - picture.shape[1]) // 2
        sheet[y:y + picture.shape[0], x:x + picture.shape[1]] = picture
        cells.append((left + widths[column] / 2, top))
    return Image(_draw_titles(sheet, titles, cells) if title_h else sheet)


def _rgb(image: Image | np.ndarray, index: int) -> np.ndarray:
    """The picture as (H, W, 3) float32 in [0, 1] (clamped, as it would be saved)."""
    array = image.rgb if isinstance(image, Image) else np.asarray(image)
    if array.ndim != 3 or array.shape[2] != 3 or array.dtype.kind != "f":
        raise ShadelabError(f"compare: image {index} must be an Image or an (H, W, 3) float "
                            f"array, got {getattr(array, 'dtype', type(array))} "
                            f"{getattr(array, 'shape', '')}")
    return np.clip(np.nan_to_num(array.astype(np.float32)), 0.0, 1.0)


def _text_width(text: str) -> int:
    return int(np.ceil(font().getlength(text))) if text else 0


def _draw_titles(sheet: np.ndarray, titles: list[str],
                 cells: list[tuple[float, int]]) -> np.ndarray:
    """The sheet with each title centred at its cell's (centre x, top y), drawn in 8 bits."""
    canvas = PILImage.fromarray(np.rint(sheet * 255).astype(np.uint8))
    draw = ImageDraw.Draw(canvas)
    for title, (centre, top) in zip(titles, cells):
        draw.text((centre - _text_width(title) / 2, top + 2), title, fill=INK, font=font())
    return np.asarray(canvas, dtype=np.float32) / 255


def explore(scene: Scene, width: int = 256, height: int = 256, light: int = 0,
            material: str | None = None):
    """Sliders for one material and one light of `scene` and the shading mode; every change
    re-renders it with the rasterizer at `width` x `height`. Returns the ipywidgets box.

    `material` names the material to edit (the first object's by default), `light` is the index
    of the light. Colour sliders scale a colour as a whole (its largest component); shininess
    runs from 1 to 500 on a log scale, so a material with shininess 0 starts at 1. Needs
    ipywidgets (pip install shadelab[notebook]).
    """
    try:
        import ipywidgets as widgets
    except ImportError:
        raise ShadelabError("explore needs ipywidgets: pip install shadelab[notebook]") from None
    name = material or (scene.objects[0].material if scene.objects else "") or "default"
    if name not in scene.materials:
        raise ShadelabError(f"explore: material {name!r} is not defined "
                            f"(allowed: {', '.join(scene.materials)})")
    if scene.lights and not 0 <= light < len(scene.lights):
        raise ShadelabError(f"explore: light {light} does not exist "
                            f"(allowed: 0..{len(scene.lights) - 1})")
    controls = _controls(widgets, scene, name, light)
    picture = widgets.Image(format="png", width=width, height=height)

    def update(change: object = None) -> None:
        picture.value = _render_with(scene, controls, name, light, width, height)._repr_png_()

    for control in controls.values():
        control.observe(update, names="value")
    update()
    return widgets.HBox([picture, widgets.VBox(list(controls.values()))])


def _controls(widgets, scene: Scene, name: str, light: int) -> dict:
    """One widget per editable parameter, starting at the scene's values."""
    m = scene.materials[name]
    controls = {
        "shading": widgets.Dropdown(options=list(SHADINGS), value=scene.render.shading,
                                    description="shading"),
        "ambient": widgets.FloatSlider(value=_level(m.ambient), min=0, max=1, step=0.01,
                                       description="k_a"),
        "diffuse": widgets.FloatSlider(value=_level(m.diffuse), min=0, max=1, step=0.01,
                                       description="k_d"),
        "specular": widgets.FloatSlider(value=_level(m.specular), min=0, max=1, step=0.01,
                                        description="k_s"),
        "shininess": widgets.FloatLogSlider(value=max(m.shininess, 1.0), base=10, min=0, max=2.7,
                                            step=0.05, description="alpha"),
    }
    if scene.lights:
        lit = scene.lights[light]
        controls["intensity"] = widgets.FloatSlider(value=_level(lit.diffuse), min=0, max=2,
                                                    step=0.01, description="L_d, L_s")
        for axis, value in zip("abc", lit.attenuation):
            controls[f"attenuation_{axis}"] = widgets.FloatSlider(
                value=value, min=0, max=2, step=0.01, description=f"att. {axis}")
    return controls


def _level(rgb: tuple[float, float, float]) -> float:
    """A colour's largest component: the slider scales the colour as a whole."""
    return float(max(rgb))


def _scaled(rgb: tuple[float, float, float], value: float) -> tuple[float, float, float]:
    """`rgb` with its largest component set to `value`, keeping its hue (grey if it was black)."""
    peak = max(rgb)
    return tuple(value * c / peak for c in rgb) if peak > 0 else (value,) * 3


def _render_with(scene: Scene, controls: dict, name: str, light: int, width: int,
                 height: int) -> Image:
    """The scene with the controls' values, rendered by the rasterizer."""
    value = {key: control.value for key, control in controls.items()}
    m = scene.materials[name]
    edited = scene.with_material(name, ambient=_scaled(m.ambient, value["ambient"]),
                                 diffuse=_scaled(m.diffuse, value["diffuse"]),
                                 specular=_scaled(m.specular, value["specular"]),
                                 shininess=value["shininess"])
    lights = list(scene.lights)
    if lights:
        lit = lights[light]
        attenuation = tuple(value[f"attenuation_{axis}"] for axis in "abc")
        if max(attenuation) <= 0:
            attenuation = lit.attenuation
        lights[light] = dataclasses.replace(
            lit, diffuse=_scaled(lit.diffuse, value["intensity"]),
            specular=_scaled(lit.specular, value["intensity"]), attenuation=attenuation)
    return render(dataclasses.replace(edited, lights=lights), method="raster", shading=value["shading"], width=width,
                  height=height)
