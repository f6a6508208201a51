import numpy as np
import pytest

from delta_core.geometry.background import background_model
from delta_core.geometry.cloud import frame_cloud

from .conftest import FLOOR_Y, person_distance

pytestmark = pytest.mark.unit


def test_frame_cloud_holds_the_person_and_the_floor_near_the_feet(scene):
    cloud = frame_cloud(scene.depth, scene.color, scene.background, scene.rig)
    assert len(cloud) > 1000
    assert np.percentile(person_distance(cloud.points), 99) < 0.006
    # normals are radial on the cylinder's side and face the camera
    radial = cloud.points[:, [0, 2]] - [0.0, 2.6]
    radial /= np.linalg.norm(radial, axis=1, keepdims=True)
    cosine = np.sum(cloud.normals[:, [0, 2]] * radial, axis=1)
    assert np.median(cosine) > 0.95
    assert (np.sum(cloud.normals * cloud.points, axis=1) < 0).all()
    assert cloud.color_valid.mean() > 0.95 and (cloud.colors[cloud.color_valid, 0] == 200).all()
    assert cloud.pixels.dtype == np.int32
    np.testing.assert_allclose(scene.depth[cloud.pixels[:, 1], cloud.pixels[:, 0]],
                               cloud.points[:, 2])
    # P_bg: background points near the person, including the floor around the feet
    bg = cloud.background_points
    assert len(bg) > 0
    lo, hi = cloud.points.min(0) - 0.151, cloud.points.max(0) + 0.151
    assert ((bg >= lo) & (bg <= hi)).all()
    assert (np.abs(bg[:, 1] - FLOOR_Y) < 0.01).sum() > 50


def test_point_budget_is_deterministic_per_seed(scene):
    model = background_model(scene.background, scene.intr)
    a = frame_cloud(scene.depth, None, model, scene.rig, max_points=300, seed=1)
    b = frame_cloud(scene.depth, None, model, scene.rig, max_points=300, seed=1)
    c = frame_cloud(scene.depth, None, model, scene.rig, max_points=300, seed=2)
    assert len(a) == 300 and len(a.background_points) <= 300
    np.testing.assert_array_equal(a.points, b.points)
    assert not np.array_equal(a.points, c.points)
    assert not a.color_valid.any()


def test_empty_frame_gives_empty_clouds(scene):
    cloud = frame_cloud(scene.background, scene.color, scene.background, scene.rig)
    assert len(cloud) == 0 and cloud.points.shape == (0, 3) and cloud.background_points.shape == (
        0, 3)


def test_a_given_mask_replaces_background_subtraction(scene):
    half = scene.person & (np.arange(scene.person.shape[1]) < 80)  # the person's left half
    cloud = frame_cloud(scene.depth, None, scene.background, scene.rig, mask=half)
    assert len(cloud) == half.sum() and (cloud.pixels[:, 0] < 80).all()
    assert len(cloud.background_points) > 0


def test_without_a_background_a_mask_gives_the_person_and_no_background_points(scene):
    cloud = frame_cloud(scene.depth, None, None, scene.rig, mask=scene.person,
                        with_free_space=True)
    assert len(cloud) == (scene.person & (scene.depth > 0)).sum()
    assert len(cloud.background_points) == 0 and not cloud.free_space.seen_m.any()
    with pytest.raises(ValueError, match="background or a mask"):
        frame_cloud(scene.depth, None, None, scene.rig)
