"""The floor frame of a motion recorded in a tilted camera's frame."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from delta_core.export.floor import floor_frame

pytestmark = pytest.mark.unit


def _motion(tilt_deg: float, frames: int = 5):
    """A box "body" (feet at y = 0, root at 0.9 m) turning about its up axis and walking
    along +X, seen by a camera tilted by ``tilt_deg`` and 2.2 m away."""
    camera = Rotation.from_euler("x", tilt_deg, degrees=True)
    shift = np.array([0.3, -0.8, -2.2])
    corners = np.array([[x, y, z] for x in (-0.2, 0.2) for y in (0.0, 1.7) for z in (-0.1, 0.1)])
    roots, positions, bodies = [], [], []
    for t in range(frames):
        turn = Rotation.from_euler("y", 20 + 10 * t, degrees=True)
        walk = np.array([0.1 * t, 0.0, 0.0])
        root = np.array([0.0, 0.9, 0.0]) + walk
        roots.append((camera * turn).as_matrix())
        positions.append(camera.apply(root) + shift)
        bodies.append(camera.apply(turn.apply(corners - [0, 0.9, 0]) + root) + shift)
    return np.array(roots), np.array(positions), np.array(bodies), camera


@pytest.mark.parametrize("tilt", [0.0, 6.0, -8.0])
def test_floor_frame_puts_the_feet_on_y0_and_the_root_over_the_origin(tilt):
    roots, positions, bodies, camera = _motion(tilt)
    frame = floor_frame(roots, positions, bodies)
    np.testing.assert_allclose(frame.apply(bodies)[:, :, 1].min(axis=1), 0.0, atol=1e-9)
    start = frame.apply(positions[0])
    np.testing.assert_allclose(start, [0.0, 0.9, 0.0], atol=1e-9)
    # up is the camera's tilted up; the first frame faces +Z; the walk stays level
    np.testing.assert_allclose(frame.rotation[1], camera.apply([0, 1, 0]), atol=1e-9)
    np.testing.assert_allclose(frame.rotation @ roots[0][:, 2], [0, 0, 1], atol=1e-9)
    walk = frame.apply(positions)
    np.testing.assert_allclose(walk[:, 1], 0.9, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(walk[-1] - walk[0]), 0.4, atol=1e-9)


def test_a_known_floor_normal_wins_over_the_body_axis():
    roots, positions, bodies, _ = _motion(5.0)
    frame = floor_frame(roots, positions, bodies, up=np.array([0.0, 2.0, 0.0]))
    np.testing.assert_allclose(frame.rotation[1], [0, 1, 0])
    assert frame.apply(bodies)[:, :, 1].min(axis=1) == pytest.approx(
        np.zeros(len(bodies)), abs=0.05)
