import numpy as np
import pytest

from delta_core.geometry.background import (
    BackgroundCheck,
    background_model,
    check_background,
    foreground_mask,
)
from delta_core.geometry.camera import backproject

from .conftest import FLOOR_Y, person_distance, render

pytestmark = pytest.mark.unit


def test_segments_the_person_without_flying_pixels_or_floor(scene):
    model = background_model(scene.background, scene.intr)
    mask = foreground_mask(scene.depth, model)
    points, _ = backproject(np.where(mask, scene.depth, 0), scene.intr)
    # kept points lie on the person's surface (flying pixels are centimetres to metres off)
    error = person_distance(points)
    assert np.percentile(error, 99) < 0.006 and error.max() < 0.03
    # the mixed pixels outside the silhouette are gone, and so is the floor under the feet
    assert (mask & ~scene.person).sum() < 0.005 * mask.sum()
    # few person pixels are lost: the soles within the tolerance of the floor, some edge pixels
    lost = (scene.person & ~mask).sum() / scene.person.sum()
    assert lost < 0.08
    # the floor around the feet is in view (else the test would prove nothing)
    floor_points, _ = backproject(np.where(~scene.person, scene.background, 0), scene.intr)
    near_feet = (np.abs(floor_points[:, 1] - FLOOR_Y) < 0.01) & (
        person_distance(floor_points) < 0.3)
    assert near_feet.sum() > 50


def test_without_flying_pixel_filter_the_scene_would_fail():
    """The scene's flying pixels are real: a plain depth threshold keeps them."""
    s = render()
    plain = (s.depth > 0) & (s.depth < s.background - 0.05)
    points, _ = backproject(np.where(plain, s.depth, 0), s.intr)
    assert person_distance(points).max() > 0.05


def test_background_holes_and_specks_are_not_foreground():
    s = render(flying=False, seed=3)
    rng = np.random.default_rng(0)
    background = s.background.copy()
    holes = rng.random(background.shape) < 0.03
    background[holes] = 0  # dropouts in the background shot
    depth = s.depth.copy()
    speck = (slice(5, 8), slice(5, 8))
    depth[speck] = 1.0  # a 3x3 speck far from the person
    mask = foreground_mask(depth, background_model(background, s.intr))
    assert not (mask & ~s.person).any()
    assert (mask & s.person).sum() > 0.9 * s.person.sum()


def test_noisy_far_floor_needs_a_larger_margin():
    """Where the background is noisy (far floor at grazing angles), the margin grows."""
    s = render(flying=False, seed=4)
    rng = np.random.default_rng(5)
    noisy = s.background > 2.5  # the far floor and the wall
    background = s.background + np.where(noisy, rng.normal(0, 0.03, s.background.shape), 0)
    depth = s.depth + np.where(noisy & ~s.person, rng.normal(0, 0.03, s.depth.shape), 0)
    background, depth = background.astype(np.float32), depth.astype(np.float32)
    mask = foreground_mask(depth, background_model(background, s.intr))
    assert not (mask & ~s.person).any()
    assert (mask & s.person).sum() > 0.9 * s.person.sum()


def test_empty_scene_has_no_foreground(scene):
    model = background_model(scene.background, scene.intr)
    assert not foreground_mask(scene.background, model).any()
    assert not foreground_mask(np.zeros_like(scene.depth), model).any()


def test_a_clean_shot_is_usable(scene):
    check = check_background(scene.background, scene.depth[None])
    assert check.usable and check.covered > 0.99 and check.agree > 0.9 and check.behind == 0


def test_no_shot_an_empty_one_and_one_with_holes_everywhere_are_not_usable(scene):
    assert check_background(None, scene.depth[None]) == BackgroundCheck(
        False, "there is no background shot")
    empty = check_background(np.zeros_like(scene.background), scene.depth[None])
    assert not empty.usable and empty.reason.startswith("the background shot is empty")
    sparse = np.where(np.random.default_rng(0).random(scene.background.shape) < 0.5,
                      scene.background, 0)  # half its pixels measured
    assert not check_background(sparse, scene.depth[None]).usable


def test_a_shot_of_another_place_or_pose_is_not_usable(scene):
    larger_room = check_background(scene.background * 1.5, scene.depth[None])
    assert not larger_room.usable and larger_room.agree < 0.1
    assert "another scene or camera pose" in larger_room.reason
    turned = render(seed=2).background[::-1]  # the camera upside down: the floor above
    check = check_background(turned, scene.depth[None])
    assert not check.usable and check.behind > 0.1


def test_a_shot_with_the_person_in_it_is_not_usable(scene):
    """The person moved after the shot: the frames see the wall where the shot has them."""
    occupied = scene.depth
    moved = np.roll(scene.depth, 30, axis=1)  # the person 30 pixels to the right
    moved[:, :30] = scene.background[:, :30]
    check = check_background(occupied, moved[None])
    assert not check.usable and check.behind > 0.01
    assert "something in it is gone" in check.reason
