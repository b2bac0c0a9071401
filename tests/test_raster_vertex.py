"""The rasterizer's vertex stage (shared by render_scene and the OpenGL layer): homogeneous
vertices, normal handling, lighting alpha, and the index checks, against values worked out by
hand."""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import lighting, transform
from shadelab.raster.pipeline import index_bounds
from shadelab.raster.vertex import light_vertices, to_eye
from shadelab.scene import DirectionalLight, Material, pack_lights
from shadelab.scratch import Scratch


def test_homogeneous_vertices_keep_w_through_view_and_projection() -> None:
    view = transform.translate(1.0, 0.0, -5.0)
    projection = transform.perspective(90.0, 1.0, 1.0, 10.0)
    eye, normals, clip = to_eye(np.array([[1.0, 2.0, 3.0, 2.0]]), None, view, projection)
    # M (x, y, z, w) = (1 + 2, 2, 3 - 10, 2): eye points are its x, y, z, not divided by w
    assert normals is None
    assert np.allclose(eye, [[3.0, 2.0, -7.0]])
    assert np.allclose(clip, projection @ np.array([3.0, 2.0, -7.0, 2.0]))
    three = to_eye(np.array([[0.5, 1.0, 1.5]]), None, view, projection)
    four = to_eye(np.array([[0.5, 1.0, 1.5, 1.0]]), None, view, projection)
    assert np.array_equal(three[0], four[0]) and np.array_equal(three[2], four[2])  # w = 1


def test_normals_made_unit_divided_or_left_as_they_come() -> None:
    view = transform.scale(2.0, 2.0, 2.0)  # inverse transpose: halves normals
    normal = np.array([[0.0, 0.0, 1.0]])
    vertex = np.zeros((1, 3))
    projection = transform.identity()
    assert np.allclose(to_eye(vertex, normal, view, projection)[1], [[0, 0, 1.0]])
    assert np.allclose(to_eye(vertex, normal, view, projection, unit=False)[1], [[0, 0, 0.5]])
    assert np.allclose(to_eye(vertex, normal, view, projection, unit=False, divisor=0.5)[1],
                       [[0, 0, 1.0]])
    singular = transform.scale(0.0, 1.0, 1.0)  # identity normal matrix, as Mesa
    tilted = np.array([[3.0, 0.0, 4.0]])
    assert np.allclose(to_eye(vertex, tilted, singular, projection, unit=False)[1], tilted)
    assert np.allclose(transform.normal_matrix(singular), np.eye(3))


def test_scratch_outputs_are_reused_and_match_fresh_ones() -> None:
    rng = np.random.default_rng(3)
    vertices, normals = rng.normal(size=(500, 4)), rng.normal(size=(500, 3))
    view = transform.rotate(30.0, 1.0, 2.0, 3.0) @ transform.translate(0.5, -1.0, -4.0)
    projection = transform.perspective(60.0, 1.5, 0.5, 20.0)
    scratch = Scratch()
    fresh = to_eye(vertices, normals, view, projection)
    first = to_eye(vertices, normals, view, projection, scratch=scratch)
    for a, b in zip(fresh, first):
        assert np.array_equal(a, b)
    second = to_eye(vertices[:100], normals[:100], view, projection, scratch=scratch)
    assert all(np.shares_memory(a, b) for a, b in zip(first, second))
    assert np.array_equal(second[2], fresh[2][:100])


def test_light_vertices_alpha_and_terms() -> None:
    lights = pack_lights([DirectionalLight(direction=(0, 0, -1), specular=(0, 0, 0))])
    material = Material(ambient=(0, 0, 0), diffuse=(0.5, 0.25, 1.0), specular=(0, 0, 0)).packed()
    colors, terms = light_vertices(np.zeros((2, 3)), np.tile([0.0, 0.0, 1.0], (2, 1)), 0,
                                   lighting.INFINITE_VIEWER_EYE, lights, material,
                                   np.zeros(3), "blinn", False, True, alpha=0.4)
    assert np.allclose(colors, [[0.5, 0.25, 1.0, 0.4]] * 2)
    assert np.allclose(terms[:, 2], [[0.5, 0.25, 1.0]] * 2)  # the diffuse term


def test_index_bounds_in_one_pass_with_an_int64_copy() -> None:
    rng = np.random.default_rng(5)
    values = rng.integers(7, 300_000, size=400_000).astype(np.uint32)
    values[123_456], values[321] = 3, 400_000
    copy = np.empty(len(values), dtype=np.int64)
    assert index_bounds(values, copy) == (3, 400_000)
    assert np.array_equal(copy, values.astype(np.int64))
    assert index_bounds(np.array([[5, -2], [9, 1]])) == (-2, 9)


def test_shade_takes_sides_once_for_all_or_per_point() -> None:
    lights = pack_lights([DirectionalLight(direction=(0, 0, -1), specular=(0, 0, 0))])
    front = Material(ambient=(0, 0, 0), diffuse=(1, 0, 0), specular=(0, 0, 0))
    material = front.packed()
    material[1] = Material(ambient=(0, 0, 0), diffuse=(0, 1, 0), specular=(0, 0, 0)).packed()[0]
    points, normals = np.zeros((2, 3)), np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    both = lighting.shade(points, normals, lights, material, sides=[0, 1],
                          global_ambient=(0, 0, 0))
    assert np.allclose(both.color, [[1, 0, 0], [0, 1, 0]])  # the back side lit through -n
    assert np.allclose(lighting.shade(points, normals, lights, material, sides=0,
                                      global_ambient=(0, 0, 0)).color, [[1, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="sides must be one value or one per point"):
        lighting.shade(points, normals, lights, material, sides=[0, 1, 0])


def test_single_precision_clip_coordinates_are_mesas_float32_products() -> None:
    # glOrtho(0, 96, 0, 96, -1, 1): 2/96 is inexact in float32, so x = 47.5 lands a little off
    # the float64 value; the float32 result is x * m00 + y * m01 + z * m02 + w * m03 summed in
    # that order in float32, with the matrix itself rounded to float32.
    projection = transform.ortho(0.0, 96.0, 0.0, 96.0, -1.0, 1.0)
    vertex = np.array([[47.5, 7.25, 0.0, 1.0]])
    f = np.float32
    m00, m03 = f(2.0 / 96.0), f(-1.0)
    expected_x = f(f(f(f(47.5) * m00) + f(f(7.25) * f(0.0))) + f(0.0) * f(0.0)) + f(1.0) * m03
    single = to_eye(vertex, None, transform.identity(), projection, single=True)[2]
    double = to_eye(vertex, None, transform.identity(), projection)[2]
    assert single[0, 0] == float(expected_x) and single[0, 0] != double[0, 0]
    assert np.allclose(single, double, atol=1e-6)
