"""Stage 2's keyframes: views spread around the body, good fits preferred, deterministic."""

import numpy as np
import pytest

from delta_core.stages.keyframes import choose_keyframes, fit_quality, view_azimuths

pytestmark = pytest.mark.unit


def _yaw(angles: np.ndarray) -> np.ndarray:
    """Axis-angles (T,3) of turns by ``angles`` about the model's vertical (y) axis."""
    return np.stack([np.zeros_like(angles), angles, np.zeros_like(angles)], 1)


def _gaps_deg(azimuths: np.ndarray) -> np.ndarray:
    a = np.sort(np.mod(azimuths, 2 * np.pi))
    return np.degrees(np.diff(np.append(a, a[0] + 2 * np.pi)))


def test_the_azimuth_is_the_body_turn_seen_from_the_camera():
    turns = np.radians([0.0, 30.0, -90.0, 180.0])
    ahead = np.tile([0.0, 0.1, 2.0], (4, 1))  # in front of the depth camera
    np.testing.assert_allclose(np.angle(np.exp(1j * (view_azimuths(_yaw(turns), ahead)
                                                     + turns))), 0.0, atol=1e-9)
    # not turning but standing to the camera's right: the camera sees the body's left side
    # a little (the body's +x, the camera's +x, points away from the camera)
    side = view_azimuths(_yaw(np.zeros(1)), np.array([[1.0, 0.0, 1.0]]))
    assert side[0] == pytest.approx(np.radians(-45.0))


def test_a_full_turn_is_covered_evenly():
    n, count = 60, 8
    azimuths = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    chosen = choose_keyframes(azimuths, np.ones(n), count)
    assert len(chosen) == count and chosen == sorted(set(chosen))
    assert _gaps_deg(azimuths[chosen]).max() <= 60.0  # ideal 45


def test_of_two_frames_showing_the_same_view_the_better_fit_is_chosen():
    n = 36
    azimuths = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    quality = np.ones(n)
    quality[9] = 0.2  # a poor fit at 90 degrees; its neighbours show nearly the same view
    chosen = choose_keyframes(azimuths, quality, 4)
    assert 9 not in chosen and (8 in chosen or 10 in chosen)


def test_without_a_turn_the_keyframes_spread_over_time():
    chosen = choose_keyframes(np.zeros(50), np.ones(50), 5)
    assert chosen[0] == 0 and chosen[-1] == 49
    assert np.diff(chosen).min() >= 8


def test_zero_or_more_than_there_are_means_every_frame():
    assert choose_keyframes(np.zeros(4), np.ones(4), 0) == [0, 1, 2, 3]
    assert choose_keyframes(np.zeros(4), np.ones(4), 9) == [0, 1, 2, 3]
    with pytest.raises(ValueError, match="count"):
        choose_keyframes(np.zeros(4), np.ones(4), -1)
    with pytest.raises(ValueError, match="alike"):
        choose_keyframes(np.zeros(4), np.ones(3), 2)


def test_fit_quality_prefers_inliers_and_low_residuals_and_drops_frames_without_a_fit():
    q = fit_quality(np.array([0.9, 0.9, 0.6, np.nan]), np.array([2.0, 8.0, 2.0, 3.0]))
    assert q[0] == 1.0 and q[0] > q[1] and q[0] > q[2] and q[3] == 0.0
    assert np.all(fit_quality(np.full(3, np.nan), np.full(3, np.nan)) == 1.0)
