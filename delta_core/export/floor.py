"""The floor frame of a recorded motion: where an engine expects the character.

The fitted poses are in the depth camera's frame (turned to y-up): the body stands metres away
from the origin and leans by the camera's tilt. Engines expect the character on the floor at
the origin, facing +Z, Y up, its root motion on the floor plane. The floor frame is:

- **up**: the floor's normal when it is known; else the mean of the body's up axis (the root
  joint's rotated +Y) over the frames, i.e. the person stands upright on average;
- **floor height**: the median over the frames of the lowest point of the posed body along up
  (the soles; the median ignores a frame whose foot is fitted through the floor);
- **origin**: the point of the floor under the root joint in the first frame;
- **forward (+Z)**: the body's forward axis (the root's rotated +Z) in the first frame,
  projected onto the floor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FloorFrame:
    """A rigid change of frame ``x' = rotation @ (x - origin)``.

    rotation: (3, 3) rows are the floor frame's X (the body's left), Y (up), Z (forward) in
        the motion's frame. origin: (3,) metres, the point that becomes (0, 0, 0).
    """

    rotation: np.ndarray
    origin: np.ndarray

    def apply(self, points: np.ndarray) -> np.ndarray:
        """(..., 3) points in the floor frame."""
        return (np.asarray(points, np.float64) - self.origin) @ self.rotation.T


def floor_frame(root_rotations: np.ndarray, root_positions: np.ndarray, body: np.ndarray,
                up: np.ndarray | None = None) -> FloorFrame:
    """The floor frame (see the module docstring) of a motion.

    root_rotations: (T, 3, 3) world rotations of the root joint; root_positions: (T, 3)
    metres; body: (T, N, 3) metres, points of the posed body per frame (e.g. its vertices),
    whose lowest along up sets the floor. up: (3,) the floor's normal, or None to take the
    body's mean up axis.
    """
    root_rotations = np.asarray(root_rotations, np.float64)
    root_positions = np.asarray(root_positions, np.float64)
    if up is None:
        up = root_rotations[:, :, 1].mean(axis=0)
    up = np.asarray(up, np.float64) / np.linalg.norm(up)
    forward = root_rotations[0][:, 2] - (root_rotations[0][:, 2] @ up) * up
    if np.linalg.norm(forward) < 1e-6:  # the body lies along up: keep the frame's +Z
        forward = np.array([0.0, 0.0, 1.0]) - up[2] * up
    forward /= np.linalg.norm(forward)
    rotation = np.stack([np.cross(up, forward), up, forward])
    height = float(np.median((np.asarray(body, np.float64) @ up).min(axis=1)))
    origin = root_positions[0] - (root_positions[0] @ up - height) * up
    return FloorFrame(rotation=rotation, origin=origin)
