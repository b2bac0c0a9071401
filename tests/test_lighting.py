"""The lighting equation against values computed by hand from OpenGL 2.1 section 2.14.1."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab import lighting
from shadelab.scene import DirectionalLight, Material, PointLight, SpotLight, pack_lights

UP = np.array([[0.0, 0.0, 1.0]])
ORIGIN = np.zeros((1, 3))


def mat(**kw) -> np.ndarray:
    base = dict(ambient=(0.0, 0.0, 0.0), diffuse=(0.0, 0.0, 0.0), specular=(0.0, 0.0, 0.0))
    return Material(**{**base, **kw}).packed()


def shade(lights, material, points=ORIGIN, normals=UP, **kw):
    return lighting.shade(points, normals, pack_lights(lights), material,
                          global_ambient=kw.pop("global_ambient", (0.0, 0.0, 0.0)), **kw)


def test_global_ambient_and_emission():
    r = shade([], mat(ambient=(0.5, 0.25, 1.0), emission=(0.1, 0.2, 0.3)),
              global_ambient=(0.2, 0.4, 0.6))
    assert np.allclose(r.color, [[0.1 + 0.1, 0.2 + 0.1, 0.3 + 0.6]])
    assert np.allclose(r.emission, [[0.2, 0.3, 0.9]])


def test_diffuse_cosine_law():
    # Light at 60 degrees from the normal: n.l = cos 60 = 0.5.
    light = DirectionalLight(direction=(-math.sin(math.radians(60)), 0, -0.5),
                             diffuse=(1.0, 0.5, 0.25), specular=(0, 0, 0))
    r = shade([light], mat(diffuse=(0.8, 0.8, 0.8)))
    assert np.allclose(r.diffuse, [[0.4, 0.2, 0.1]])


def test_point_light_attenuation():
    # Distance 2: 1 / (a + b d + c d^2) = 1 / (1 + 0.5*2 + 0.25*4) = 1/3.
    light = PointLight(position=(0, 0, 2), attenuation=(1.0, 0.5, 0.25), specular=(0, 0, 0),
                       ambient=(0.3, 0.3, 0.3))
    r = shade([light], mat(diffuse=(0.9, 0.9, 0.9), ambient=(1, 1, 1)))
    assert np.allclose(r.diffuse, 0.9 / 3)
    assert np.allclose(r.ambient, 0.3 / 3)  # the light's ambient part is attenuated too


def test_directional_light_is_not_attenuated():
    light = DirectionalLight(direction=(0, 0, -1), attenuation=(4.0, 1.0, 1.0))
    r = shade([light], mat(diffuse=(0.5, 0.5, 0.5)))
    assert np.allclose(r.diffuse, 0.5)


def _spot(cutoff, exponent, angle):
    """A spot 1 unit above the origin, tilted by `angle` degrees from pointing at it."""
    a = math.radians(angle)
    return SpotLight(position=(0, 0, 1), direction=(math.sin(a), 0, -math.cos(a)),
                     cutoff=cutoff, exponent=exponent, specular=(0, 0, 0))


def test_spot_inside_cone_uses_exponent():
    # The point is 20 degrees off the spot axis: spot = cos(20)^4.
    r = shade([_spot(30.0, 4.0, 20.0)], mat(diffuse=(1, 1, 1)))
    assert np.allclose(r.diffuse, math.cos(math.radians(20)) ** 4)


def test_spot_outside_cone_is_dark_including_ambient():
    light = _spot(15.0, 0.0, 20.0)
    light.ambient = (1.0, 1.0, 1.0)
    r = shade([light], mat(diffuse=(1, 1, 1), ambient=(1, 1, 1)))
    assert np.allclose(r.color, 0.0)


def test_spot_cutoff_180_is_no_cone():
    r = shade([_spot(180.0, 50.0, 170.0)], mat(diffuse=(1, 1, 1)))
    assert np.allclose(r.diffuse, 1.0)


def test_specular_half_vector_infinite_viewer():
    # Light along (sin 30, 0, cos 30) (towards it), viewer (0, 0, 1): h at 15 degrees from n.
    a = math.radians(30)
    light = DirectionalLight(direction=(-math.sin(a), 0, -math.cos(a)), diffuse=(0, 0, 0))
    r = shade([light], mat(specular=(1, 1, 1), shininess=10.0))
    assert np.allclose(r.specular, math.cos(math.radians(15)) ** 10)


def test_specular_local_viewer():
    # Viewer at (1, 0, 1) sees the origin along (1, 0, 1)/sqrt2; light straight above:
    # h bisects 0 and 45 degrees: n.h = cos(22.5).
    light = DirectionalLight(direction=(0, 0, -1), diffuse=(0, 0, 0))
    r = shade([light], mat(specular=(1, 1, 1), shininess=8.0),
              viewer=np.array([1.0, 0.0, 1.0, 1.0]))
    assert np.allclose(r.specular, math.cos(math.radians(22.5)) ** 8)
    r_inf = shade([light], mat(specular=(1, 1, 1), shininess=8.0))
    assert np.allclose(r_inf.specular, 1.0)


def test_phong_reflection_variant():
    # Light 30 degrees one side, viewer 30 degrees other side: r is exactly towards the viewer.
    a = math.radians(30)
    light = DirectionalLight(direction=(-math.sin(a), 0, -math.cos(a)), diffuse=(0, 0, 0))
    view = np.array([-math.sin(a), 0.0, math.cos(a), 0.0])
    r = shade([light], mat(specular=(1, 1, 1), shininess=50.0), viewer=view, specular="phong")
    assert np.allclose(r.specular, 1.0)
    # Viewer along the normal: r is 30 degrees off it, r.v = cos 30; Blinn's n.h = cos 15.
    r2 = shade([light], mat(specular=(1, 1, 1), shininess=3.0), specular="phong")
    assert np.allclose(r2.specular, math.cos(a) ** 3)
    blinn = shade([light], mat(specular=(1, 1, 1), shininess=3.0))
    assert np.allclose(blinn.specular, math.cos(a / 2) ** 3)


def test_no_specular_when_light_is_behind_the_surface():
    # f_i = 0 for n.l <= 0 even though n.h > 0 with a grazing light.
    light = DirectionalLight(direction=(-1.0, 0.0, 0.0001), diffuse=(1, 1, 1))
    r = shade([light], mat(specular=(1, 1, 1), diffuse=(1, 1, 1), shininess=1.0))
    assert np.allclose(r.specular, 0.0) and np.allclose(r.diffuse, 0.0)
    grazing = DirectionalLight(direction=(-1.0, 0.0, 0.0), diffuse=(1, 1, 1))
    r = shade([grazing], mat(specular=(1, 1, 1), shininess=1.0))
    assert np.allclose(r.specular, 0.0)


def test_shininess_zero_gives_the_full_specular_wherever_the_light_reaches():
    # max(n.h, 0)^0 = 1 (GL 2.1 section 2.14.1, as Mesa): with the light at 80 degrees and the
    # viewer at -120 degrees from the normal (behind the surface), n.h < 0, yet n.l > 0 and the
    # term is the full specular product.
    a, b = math.radians(80), math.radians(-120)
    light = DirectionalLight(direction=(-math.sin(a), 0, -math.cos(a)), diffuse=(0, 0, 0))
    view = np.array([math.sin(b), 0.0, math.cos(b), 0.0])
    r = shade([light], mat(specular=(0.5, 0.25, 1.0), shininess=0.0), viewer=view)
    assert np.allclose(r.specular, [[0.5, 0.25, 1.0]])
    r = shade([light], mat(specular=(0.5, 0.25, 1.0), shininess=1.0), viewer=view)
    assert np.allclose(r.specular, 0.0)


def test_a_local_viewer_at_the_point_sees_no_highlight():
    light = DirectionalLight(direction=(0, 0, -1), diffuse=(1, 1, 1))
    r = shade([light], mat(specular=(1, 1, 1), diffuse=(0.5, 0.5, 0.5), shininess=0.0),
              viewer=np.array([0.0, 0.0, 0.0, 1.0]))
    assert np.allclose(r.specular, 0.0) and np.allclose(r.diffuse, 0.5)


def test_two_sided_uses_back_material_and_flipped_normal():
    back = Material(ambient=(0, 0, 0), diffuse=(0.0, 1.0, 0.0), specular=(0, 0, 0))
    front = Material(ambient=(0, 0, 0), diffuse=(1.0, 0.0, 0.0), specular=(0, 0, 0), back=back)
    light = DirectionalLight(direction=(0, 0, 1), specular=(0, 0, 0))  # shines on the back
    one_sided = shade([light], front.packed())
    assert np.allclose(one_sided.color, 0.0)
    two = shade([light], front.packed(), sides=1)
    assert np.allclose(two.color, [[0.0, 1.0, 0.0]])


def test_separate_specular_and_clamping():
    light = DirectionalLight(direction=(0, 0, -1))
    m = mat(diffuse=(1.5, 0.2, 0.0), specular=(0.5, 0.5, 0.5), shininess=1.0)
    together = shade([light], m)
    assert np.allclose(together.color, [[1.0, 0.7, 0.5]])
    apart = shade([light], m, separate_specular=True)
    assert np.allclose(apart.color, [[1.0, 0.7, 0.5]])
    neg = mat(diffuse=(-1.0, 0.0, 0.0), specular=(0.5, 0, 0), shininess=1.0)
    # Primary -1 clamps to 0 before the secondary 0.5 is added; summed first it would be 0.
    assert np.allclose(shade([light], neg, separate_specular=True).color[0, 0], 0.5)
    assert np.allclose(shade([light], neg).color[0, 0], 0.0)
    unclamped = shade([light], m, clamp=False)
    assert np.allclose(unclamped.color, [[2.0, 0.7, 0.5]])


def test_visibility_scales_diffuse_and_specular_not_ambient():
    light = PointLight(position=(0, 0, 1), ambient=(0.5, 0.5, 0.5))
    m = mat(ambient=(1, 1, 1), diffuse=(1, 1, 1), specular=(1, 1, 1), shininess=1.0)
    r = shade([light], m, visibility=np.array([[0.25]]), clamp=False)
    assert np.allclose(r.ambient, 0.5) and np.allclose(r.diffuse, 0.25)
    assert np.allclose(r.specular, 0.25)


def test_several_lights_sum():
    lights = [DirectionalLight(direction=(0, 0, -1), diffuse=(0.3, 0, 0), specular=(0, 0, 0)),
              PointLight(position=(0, 0, 3), diffuse=(0, 0.4, 0), specular=(0, 0, 0),
                         attenuation=(0, 0, 1))]
    r = shade(lights, mat(diffuse=(1, 1, 1)))
    assert np.allclose(r.color, [[0.3, 0.4 / 9, 0.0]])


def test_rejects_unknown_specular_model():
    with pytest.raises(ValueError, match="blinn"):
        shade([], mat(), specular="cook-torrance")


@settings(max_examples=40, deadline=None)
@given(st.floats(0.0, 500.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_terms_are_nonnegative_and_color_clamped(shininess, x, y):
    light = PointLight(position=(x, y, 1.0))
    r = shade([light], mat(ambient=(0.2,) * 3, diffuse=(0.9,) * 3, specular=(1,) * 3,
                           shininess=shininess), global_ambient=(0.2,) * 3)
    assert np.all(r.diffuse >= 0) and np.all(r.specular >= 0)
    assert np.all((0 <= r.color) & (r.color <= 1))


def test_per_point_materials_for_color_material():
    light = DirectionalLight(direction=(0, 0, -1), specular=(0, 0, 0))
    per_point = np.stack([mat(diffuse=(1, 0, 0)), mat(diffuse=(0, 0.5, 0))])
    r = shade([light], per_point, points=np.zeros((2, 3)), normals=np.tile(UP, (2, 1)))
    assert np.allclose(r.color, [[1, 0, 0], [0, 0.5, 0]])
    with pytest.raises(ValueError, match="material must be"):
        shade([light], per_point[:, :1])
