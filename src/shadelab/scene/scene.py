"""The scene model and its TOML files: everything a renderer needs, validated on the way in."""

from __future__ import annotations

import dataclasses
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import atomic_write_text
from ..errors import SceneError
from .camera import Camera
from .lights import LIGHT_TYPES, Light, light_type_name
from .material import Material
from .mesh import Mesh
from .settings import RenderSettings
from .shapes import SHAPE_TYPES, MeshShape, Shape
from .tomlwrite import key as toml_key
from .tomlwrite import table

TABLES = ("render", "camera", "light", "material", "object")


@dataclass
class Scene:
    """Camera, lights, named materials, objects and render settings."""

    camera: Camera = field(default_factory=Camera)
    lights: list[Light] = field(default_factory=list)
    materials: dict[str, Material] = field(default_factory=dict)
    objects: list[Shape] = field(default_factory=list)
    render: RenderSettings = field(default_factory=RenderSettings)
    source: Path | None = None

    def __post_init__(self) -> None:
        self.materials = {"default": Material(name="default"), **self.materials}
        for obj in self.objects:
            if (obj.material or "default") not in self.materials:
                raise SceneError(f"material {obj.material!r} is not defined", key="material",
                                 allowed=" | ".join(self.materials))

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Scene":
        """Read and validate a scene file; any problem is a SceneError naming file, table, key."""
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise SceneError("no such file", file=str(path)) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise SceneError(f"cannot be read: {exc}", file=str(path)) from None
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise SceneError(f"is not valid TOML: {exc}", file=str(path)) from None
        return cls.from_dict(data, source=path)

    @classmethod
    def from_dict(cls, data: dict, source: Path | None = None) -> "Scene":
        """Build a scene from the parsed TOML tables (mesh files relative to `source`)."""
        file = str(source) if source else None
        base = source.parent if source else Path(".")
        unknown = set(data) - set(TABLES)
        if unknown:
            raise SceneError(f"unknown table {sorted(unknown)[0]!r}", file=file,
                             allowed=", ".join(TABLES))
        render = _build(RenderSettings, _table(data, "render", file), file, "render")
        camera = _build(Camera, _table(data, "camera", file), file, "camera")
        lights = [_build_typed(LIGHT_TYPES, entry, file, f"light {i + 1}", "point")
                  for i, entry in enumerate(_array(data, "light", file))]
        materials, backs = {}, {}
        for name, entry in _table(data, "material", file).items():
            where = f"material.{name}"
            if not isinstance(entry, dict):
                raise SceneError("must be a table", file=file, table=where)
            entry = dict(entry)
            backs[name] = entry.pop("back", None)
            materials[name] = _build(Material, entry, file, where, name=name)
        for name, back in backs.items():
            if back is None:
                continue
            if not isinstance(back, str) or (back not in materials and back != "default"):
                raise SceneError(f"material {back!r} is not defined", file=file,
                                 table=f"material.{name}", key="back",
                                 allowed=" | ".join(materials) or "a defined material")
            materials[name].back = materials.get(back) or Material(name="default")
        objects = []
        for i, entry in enumerate(_array(data, "object", file)):
            hidden = {"base_dir": base} if entry.get("type") == "mesh" else {}
            obj = _build_typed(SHAPE_TYPES, entry, file, f"object {i + 1}", None, **hidden)
            if obj.material and obj.material not in materials and obj.material != "default":
                raise SceneError(f"material {obj.material!r} is not defined", file=file,
                                 table=f"object {i + 1} ({obj.kind})", key="material",
                                 allowed=" | ".join(["default", *materials]))
            objects.append(obj)
        return cls(camera, lights, materials, objects, render, source)

    def to_dict(self, relative_to: Path | None = None) -> dict:
        """The scene as TOML tables (mesh file paths relative to `relative_to`)."""
        out: dict = {"render": _fields(self.render), "camera": _fields(self.camera)}
        out["light"] = [{"type": light_type_name(li), **_fields(li)} for li in self.lights]
        out["material"] = {}
        for name, mat in self.materials.items():
            entry = _fields(mat, skip=("name", "back"))
            if mat.back is not None:
                entry["back"] = mat.back.name
            if name != "default" or mat != Material(name="default"):
                out["material"][name] = entry
        out["object"] = []
        for obj in self.objects:
            params = obj.parameters()
            if isinstance(obj, MeshShape) and obj.file is not None:
                absolute = (obj.base_dir / obj.file).resolve()
                params["file"] = os.path.relpath(absolute, relative_to) if relative_to \
                    else str(absolute)
            common = {f.name: getattr(obj, f.name) for f in dataclasses.fields(Shape)}
            out["object"].append({"type": obj.kind, **_plain(params), **_plain(common)})
        return out

    def save(self, path: str | os.PathLike) -> None:
        """Write the scene as TOML (atomically); loading it again gives an equal scene."""
        path = Path(path)
        data = self.to_dict(relative_to=path.parent.resolve())
        parts = [table("[render]", data["render"]), table("[camera]", data["camera"])]
        parts += [table("[[light]]", entry) for entry in data["light"]]
        parts += [table(f"[material.{toml_key(name)}]", entry)
                  for name, entry in data["material"].items()]
        parts += [table("[[object]]", entry) for entry in data["object"]]
        atomic_write_text(path, "\n".join(parts))

    def with_material(self, name: str, **changes: object) -> "Scene":
        """A copy whose material `name` has the given fields replaced."""
        material = dataclasses.replace(self.materials[name], **changes)
        return dataclasses.replace(self, materials={**self.materials, name: material})

    def with_settings(self, **overrides: object) -> "Scene":
        """A copy whose [render] settings have the given keys replaced (validated)."""
        unknown = set(overrides) - {f.name for f in dataclasses.fields(RenderSettings)}
        if unknown:
            raise SceneError(f"unknown render setting {sorted(unknown)[0]!r}", table="render",
                             allowed=", ".join(f.name for f in dataclasses.fields(RenderSettings)))
        try:
            settings = dataclasses.replace(self.render, **overrides)
        except SceneError as exc:
            raise exc.located(table="render") from None
        return dataclasses.replace(self, render=settings)

    def parts(self) -> list[tuple[Mesh, Material, int]]:
        """Every object as world-space meshes with its material and object index."""
        return [(mesh, mat, i) for i, obj in enumerate(self.objects)
                for mesh, mat in obj.parts(self.materials)]

    def triangle_count(self) -> int:
        """Triangles the rasterizer draws for this scene."""
        return sum(len(mesh.triangles) for mesh, _, _ in self.parts())


def _table(data: dict, name: str, file: str | None) -> dict:
    value = data.get(name, {})
    if not isinstance(value, dict):
        raise SceneError(f"[{name}] must be a table", file=file, table=name)
    return value


def _array(data: dict, name: str, file: str | None) -> list[dict]:
    value = data.get(name, [])
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise SceneError(f"must be an array of tables: [[{name}]]", file=file, table=name)
    return value


HIDDEN_KEYS = ("base_dir",)


def _build(cls: type, entry: dict, file: str | None, where: str, **hidden: object):
    """Construct `cls` from a table's keys; `hidden` are arguments a file cannot set."""
    names = [f.name for f in dataclasses.fields(cls)
             if f.init and not f.name.startswith("_") and f.name not in HIDDEN_KEYS]
    for k in entry:
        if k not in names or (k == "name" and cls is Material):
            raise SceneError(f"unknown key {k!r}", file=file, table=where, key=k,
                             allowed=", ".join(n for n in names
                                               if not (n == "name" and cls is Material)))
    try:
        return cls(**entry, **hidden)
    except SceneError as exc:
        raise exc.located(file=file, table=where) from None
    except (TypeError, ValueError) as exc:
        raise SceneError(str(exc), file=file, table=where) from None


def _build_typed(types: dict[str, type], entry: dict, file: str | None, where: str,
                 default: str | None, **hidden: object):
    entry = dict(entry)
    kind = entry.pop("type", default)
    if kind not in types:
        raise SceneError(f"{kind!r} is not a known type" if kind else "type is missing",
                         file=file, table=where, key="type", allowed=" | ".join(types))
    return _build(types[kind], entry, file, f"{where} ({kind})", **hidden)


def _fields(obj: object, skip: tuple[str, ...] = ()) -> dict:
    return _plain({f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)
                   if f.name not in skip and not f.name.startswith("_")})


def _plain(entries: dict) -> dict:
    """Tuples become lists and None values are dropped, as TOML has no null."""
    def conv(v):
        if isinstance(v, (tuple, list, np.ndarray)):
            return [conv(x) for x in v]
        if isinstance(v, np.generic):
            return v.item()
        return v
    return {k: conv(v) for k, v in entries.items() if v is not None}
