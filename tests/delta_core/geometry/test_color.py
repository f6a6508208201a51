import numpy as np
import pytest

from delta_core.geometry.camera import Intrinsics, StereoRig, project, to_color_camera
from delta_core.geometry.color import from_srgb8, sample_colors, to_srgb8

pytestmark = pytest.mark.unit

RIG = StereoRig(depth=Intrinsics(100.0, 100.0, 49.5, 39.5),
                color=Intrinsics(200.0, 200.0, 99.5, 79.5, k1=0.05),
                color_size=(200, 160), rotation=np.eye(3), translation_m=np.array([0.05, 0, 0]))


def gradient_image():
    v, u = np.mgrid[0:160, 0:200]
    return np.stack([u, v, np.full_like(u, 7)], -1).astype(np.uint8)


def test_colour_is_sampled_where_the_point_projects():
    points = np.array([[0.0, 0.0, 2.0], [0.3, -0.2, 1.5], [-0.4, 0.3, 3.0]])
    colors, seen = sample_colors(points, gradient_image(), RIG)
    assert seen.all()
    uv = np.rint(project(to_color_camera(points, RIG), RIG.color)).astype(int)
    np.testing.assert_array_equal(colors[:, 0], uv[:, 0])
    np.testing.assert_array_equal(colors[:, 1], uv[:, 1])
    # the 5 cm baseline moves the image point: x_color = x + 0.05
    assert abs(uv[0, 0] - (99.5 + 200 * 0.05 / 2.0)) <= 1


def test_points_outside_the_image_or_hidden_are_flagged():
    points = np.array([[5.0, 0.0, 1.0],  # far right, outside the colour image
                       [0.0, 0.0, 2.0],  # hidden behind the next point in the colour view
                       [-0.025, 0.0, 1.0],  # on the same colour-camera ray, nearer
                       [0.0, 0.0, -1.0]])  # behind the camera
    colors, seen = sample_colors(points, gradient_image(), RIG)
    assert seen.tolist() == [False, False, True, False]
    assert (colors[~seen] == 0).all()
    assert colors.dtype == np.uint8


def test_srgb_round_trip():
    levels = np.arange(256, dtype=np.uint8)
    assert np.array_equal(to_srgb8(from_srgb8(levels)), levels)
