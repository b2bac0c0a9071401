"""Scene files: loading, round trips, and every kind of bad input refused with a clear message."""

import math
from pathlib import Path

import numpy as np
import pytest

from shadelab import SceneError
from shadelab.scene import (AreaLight, Camera, DirectionalLight, Material, PointLight, Scene,
                            SpotLight)
from shadelab import transform

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

FULL = """
[render]
width = 320
height = 200
method = "raytrace"
shading = "phong"
specular = "phong"
local_viewer = true
two_sided = true
ambient = [0.1, 0.2, 0.3]
background = [0.5, 0.5, 0.5]
samples = 4
max_depth = 3
shadows = false
min_weight = 0.01
patch_size = 0.25

[camera]
position = [0.0, 1.0, 4.0]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov = 50.0
near = 0.5
far = 50.0

[[light]]
type = "point"
position = [1.0, 2.0, 3.0]
attenuation = [1.0, 0.1, 0.01]

[[light]]
type = "spot"
position = [0.0, 4.0, 0.0]
direction = [0.0, -1.0, 0.0]
cutoff = 30.0
exponent = 8.0

[[light]]
type = "directional"
direction = [0.0, -1.0, -1.0]
diffuse = [0.5, 0.4, 0.3]

[[light]]
type = "area"
position = [0.0, 3.0, 0.0]
u = [0.5, 0.0, 0.0]
v = [0.0, 0.0, 0.5]
samples = 9

[material.red]
ambient = [0.2, 0.0, 0.0]
diffuse = [0.8, 0.1, 0.1]
specular = [0.5, 0.5, 0.5]
shininess = 500.0
emission = [0.0, 0.1, 0.0]
reflect = 0.25
transmit = 0.5
ior = 1.5
fresnel = true
back = "blue"

[material.blue]
diffuse = [0.1, 0.1, 0.9]

[[object]]
type = "sphere"
center = [0.0, 1.0, 0.0]
radius = 0.5
material = "red"
name = "ball"

[[object]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[[object]]
type = "quad"
corner = [-1.0, 0.0, -1.0]
u = [2.0, 0.0, 0.0]
v = [0.0, 2.0, 0.0]
rotate = [30.0, 0.0, 1.0, 0.0]

[[object]]
type = "box"
min = [-0.5, 0.0, -0.5]
max = [0.5, 1.0, 0.5]
translate = [2.0, 0.0, 0.0]
scale = [1.0, 2.0, 1.0]

[[object]]
type = "mesh"
vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]
faces = [[0, 1, 2, 3]]
normals = "flat"

[[object]]
type = "tetrasphere"
level = 2

[[object]]
type = "uvsphere"
slices = 12
stacks = 6

[[object]]
type = "torus"
major = 1.0
minor = 0.3
segments = [16, 8]
matrix = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]

[[object]]
type = "teapot"
size = 0.5
segments = 4
"""


@pytest.fixture
def full(tmp_path) -> Path:
    p = tmp_path / "full.toml"
    p.write_text(FULL)
    return p


def test_full_scene_loads_every_key(full):
    s = Scene.load(full)
    assert (s.render.width, s.render.height, s.render.method) == (320, 200, "raytrace")
    assert s.render.min_weight == 0.01 and s.render.shadows is False
    assert [type(li) for li in s.lights] == [PointLight, SpotLight, DirectionalLight, AreaLight]
    assert s.lights[1].cutoff == 30.0 and s.lights[0].attenuation == (1.0, 0.1, 0.01)
    red = s.materials["red"]
    assert red.shininess == 500.0 and red.fresnel and red.back is s.materials["blue"]
    assert [o.kind for o in s.objects] == ["sphere", "plane", "quad", "box", "mesh",
                                           "tetrasphere", "uvsphere", "torus", "teapot"]
    assert s.objects[0].name == "ball"


def test_round_trip_keeps_everything(full, tmp_path):
    s = Scene.load(full)
    out = tmp_path / "sub" / "again.toml"
    out.parent.mkdir()
    s.save(out)
    t = Scene.load(out)
    assert t.render == s.render and t.camera == s.camera and t.lights == s.lights
    assert t.materials == s.materials
    for a, b in zip(s.objects, t.objects):
        assert a.parameters() == b.parameters() and a.material == b.material
        assert np.array_equal(a.transform_matrix(), b.transform_matrix())
    assert t.triangle_count() == s.triangle_count()


def test_mesh_file_relative_to_scene_survives_save_elsewhere(tmp_path):
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    scene_file = tmp_path / "s.toml"
    scene_file.write_text('[[object]]\ntype = "mesh"\nfile = "meshes/tri.obj"\n')
    s = Scene.load(scene_file)
    assert s.triangle_count() == 1
    (tmp_path / "elsewhere").mkdir()
    s.save(tmp_path / "elsewhere" / "copy.toml")
    assert "../meshes/tri.obj" in (tmp_path / "elsewhere" / "copy.toml").read_text()
    assert Scene.load(tmp_path / "elsewhere" / "copy.toml").triangle_count() == 1


def test_defaults_follow_opengl():
    m = Material()
    assert m.ambient == (0.2, 0.2, 0.2) and m.diffuse == (0.8, 0.8, 0.8)
    assert m.specular == (0.0, 0.0, 0.0) and m.shininess == 0.0
    s = Scene()
    assert s.render.ambient == (0.2, 0.2, 0.2)
    light = SpotLight()
    assert light.attenuation == (1.0, 0.0, 0.0) and light.cutoff == 180.0


def test_camera_matrices_equal_glu():
    c = Camera(position=(1.0, 2.0, 3.0), look_at=(0.0, 0.0, 0.0), fov=60.0, near=1.0, far=10.0)
    v = c.view_matrix()
    # The eye maps to the origin and look_at onto the -z axis.
    assert np.allclose(v @ [1, 2, 3, 1], [0, 0, 0, 1])
    e = v @ [0, 0, 0, 1]
    assert np.allclose(e[:2], 0) and e[2] == pytest.approx(-math.sqrt(14))
    p = c.projection_matrix(2.0)
    f = 1 / math.tan(math.radians(30))
    assert p[0, 0] == pytest.approx(f / 2) and p[1, 1] == pytest.approx(f)
    assert p[2, 2] == pytest.approx(-11 / 9) and p[2, 3] == pytest.approx(-20 / 9)
    o = Camera(projection="orthographic", height=4.0, near=1.0, far=3.0).projection_matrix(1.5)
    assert np.allclose(o, transform.ortho(-3, 3, -2, 2, 1, 3))


def test_directional_light_position_is_minus_direction():
    row = DirectionalLight(direction=(0.0, -2.0, 0.0)).packed()
    assert np.allclose(row[:4], [0, 1, 0, 0])


def test_area_light_samples_are_deterministic_and_inside():
    light = AreaLight(position=(0, 3, 0), u=(1, 0, 0), v=(0, 0, 2), samples=16)
    pts = light.sample_points()
    assert len(pts) == 16 and np.array_equal(pts, light.sample_points())
    assert np.allclose(pts.mean(axis=0), [0, 3, 0])
    assert np.all(np.abs(pts[:, 0]) < 0.5) and np.all(np.abs(pts[:, 2]) < 1.0)


BAD = [
    ("[render]\nwidht = 3\n", "[render]", "widht", "width"),
    ("[render]\nwidth = 'big'\n", "[render]", "width", "integer"),
    ("[render]\nmethod = 'pathtrace'\n", "[render]", "method", "raster | raytrace | radiosity"),
    ("[camera]\nposition = [0.0, 0.0, 0.0]\nlook_at = [0.0, 0.0, 0.0]\n", "[camera]", "look_at",
     "other than position"),
    ("[camera]\nposition = [0.0, 5.0, 0.0]\nlook_at = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\n",
     "[camera]", "up", "not parallel"),
    ("[camera]\nfov = nan\n", "[camera]", "fov", "< 180"),
    ("[[light]]\ntype = 'spot'\ncutoff = 120.0\n", "[light 1 (spot)]", "cutoff", "or 180"),
    ("[[light]]\ntype = 'spot'\nexponent = 200.0\n", "[light 1 (spot)]", "exponent", "128"),
    ("[[light]]\ntype = 'laser'\n", "[light 1]", "type", "point | spot | directional | area"),
    ("[material.m]\nshininess = -1.0\n", "[material.m]", "shininess", ">= 0"),
    ("[material.m]\ndiffuse = [1.0, 0.0]\n", "[material.m]", "diffuse", "3 finite numbers"),
    ("[material.m]\nback = 'nothing'\n", "[material.m]", "back", "m"),
    ("[[object]]\ntype = 'sphere'\nradius = -1.0\n", "[object 1 (sphere)]", "radius", "> 0"),
    ("[[object]]\ntype = 'sphere'\nmaterial = 'gold'\n", "[object 1 (sphere)]", "material",
     "default"),
    ("[[object]]\ntype = 'mesh'\nfile = 'missing.obj'\n", "[object 1 (mesh)]", "file",
     "does not exist"),
    ("[[object]]\ntype = 'mesh'\nvertices = [[0.0, 0.0, 0.0]]\nfaces = [[0, 1, 2]]\n",
     "[object 1 (mesh)]", "vertices", "three"),
    ("[[object]]\ntype = 'tetrasphere'\nlevel = 2.5\n", "[object 1 (tetrasphere)]", "level",
     "0 to 8"),
    ("[[object]]\ntype = 'box'\nmin = [1.0, 0.0, 0.0]\nmax = [0.0, 1.0, 1.0]\n",
     "[object 1 (box)]", "max", "max > min"),
    ("[[object]]\ntype = 'sphere'\nbase_dir = '/etc'\n", "[object 1 (sphere)]", "base_dir",
     "center"),
    ("[shader]\ncode = 'import os'\n", "", "", "render, camera"),
    ("[render\n", "", "", "TOML"),
]


@pytest.mark.parametrize("text,table,key,allowed", BAD)
def test_bad_input_names_file_table_key_and_allowed(tmp_path, text, table, key, allowed):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(SceneError) as info:
        Scene.load(p)
    msg = str(info.value)
    assert str(p) in msg and table in msg and allowed in msg
    if key:
        assert f"key '{key}'" in msg


def test_missing_scene_file(tmp_path):
    with pytest.raises(SceneError, match="no such file"):
        Scene.load(tmp_path / "nope.toml")


def test_with_settings_validates_overrides():
    s = Scene()
    assert s.with_settings(shading="phong").render.shading == "phong"
    with pytest.raises(SceneError, match="shading"):
        s.with_settings(shading="toon")
    with pytest.raises(SceneError, match="unknown render setting"):
        s.with_settings(colour=1)


def test_with_material_changes_one_material_of_a_copy():
    s = Scene.load(EXAMPLES / "lecture_sphere.toml")
    name = next(iter(s.materials))
    changed = s.with_material(name, shininess=42.0)
    assert changed.materials[name].shininess == 42.0
    assert changed.materials[name].diffuse == s.materials[name].diffuse
    assert s.materials[name].shininess != 42.0          # the original is untouched


def test_example_scene_loads():
    s = Scene.load(EXAMPLES / "lecture_sphere.toml")
    assert s.triangle_count() == 4 * 4 ** 4


def test_inline_mesh_degenerate_faces_warn_and_all_degenerate_is_an_error(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text("[[object]]\ntype = 'mesh'\n"
                 "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [2.0, 0.0, 0.0]]\n"
                 "faces = [[0, 1, 2], [0, 1, 3]]\n")
    with pytest.warns(UserWarning, match="dropped 1 degenerate"):
        assert Scene.load(p).triangle_count() == 1
    p.write_text("[[object]]\ntype = 'mesh'\n"
                 "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]\n"
                 "faces = [[0, 1, 2]]\n")
    with pytest.warns(UserWarning), pytest.raises(SceneError, match="faces"):
        Scene.load(p)
