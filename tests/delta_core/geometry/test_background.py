import numpy as np
import pytest

from delta_core.geometry.background import background_model, foreground_mask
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
