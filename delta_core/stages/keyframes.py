"""Stage 2's keyframes: the frames whose alignments fit the personalised shape and texture.

Stage 2 costs seconds of fitting per frame, and consecutive frames of a recording mostly show
the same side of the body. So stage 2 fits its alignments, shape and texture on a subset of
frames chosen for coverage: views spread around the subject's vertical axis, among them the
best-fitting frames (stage 1's inlier ratio and residual), and over the recording's time where
the subject does not turn (a walk towards the camera, a bend). Every other frame keeps a pose
(stage 1's, see ``delta_core.pipeline``).

The view of a frame is its **azimuth**: the direction from the body to the camera in the
body's own horizontal plane (the model's y-up frame, turned by the root joint's rotation),
``atan2(x, z)`` in radians: 0 the camera sees the front, ±π the back, +π/2 its left side.
"""

from __future__ import annotations

import numpy as np

from delta_core.objectives.surface import MODEL_TO_CAMERA

#: Distances between frames in :func:`choose_keyframes` add the time between them as this
#: many radians per recording length: views a few degrees apart are told apart by time.
TIME_WEIGHT_RAD = 0.5
#: A frame's score is its distance to the chosen ones times ``1 - QUALITY_SHARE`` plus that
#: times its quality in [0, 1]: a better-fitting frame wins over a slightly more distant one.
QUALITY_SHARE = 0.5


def _rotation(axis_angle: np.ndarray) -> np.ndarray:
    """Axis-angles ``(T,3)`` (radians) -> rotation matrices ``(T,3,3)`` (Rodrigues)."""
    aa = np.asarray(axis_angle, np.float64).reshape(-1, 3)
    angle = np.linalg.norm(aa, axis=1)
    axis = aa / np.where(angle > 1e-12, angle, 1.0)[:, None]
    x, y, z = axis.T
    zero = np.zeros_like(x)
    k = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], 1).reshape(-1, 3, 3)
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


def view_azimuths(root_axis_angle: np.ndarray, root_position_m: np.ndarray) -> np.ndarray:
    """Each frame's view azimuth (T,) in radians (see the module's docstring) from the root
    joint's rotation ``root_axis_angle (T,3)`` (model frame, axis-angle) and its position
    ``root_position_m (T,3)`` in the depth camera's frame."""
    to_camera = -np.asarray(root_position_m, np.float64)           # body -> camera, camera frame
    in_model = to_camera @ MODEL_TO_CAMERA                          # MODEL_TO_CAMERAᵀ v, per row
    in_body = np.einsum("tji,tj->ti", _rotation(root_axis_angle), in_model)  # Rᵀ v per frame
    return np.arctan2(in_body[:, 0], in_body[:, 2])


def fit_quality(inlier_ratio: np.ndarray, residual_mm: np.ndarray) -> np.ndarray:
    """A frame's quality in [0, 1] from stage 1's fit: its inlier ratio over ``1 + residual /
    10 mm``, divided by the best frame's (NaN, a frame without a fit: 0)."""
    q = np.asarray(inlier_ratio, np.float64) / (1.0 + np.asarray(residual_mm, np.float64) / 10)
    q = np.where(np.isfinite(q), np.clip(q, 0.0, None), 0.0)
    return q / q.max() if q.max() > 0 else np.ones_like(q)


def choose_keyframes(azimuth_rad: np.ndarray, quality: np.ndarray, count: int) -> list[int]:
    """``count`` frames (sorted positions into ``azimuth_rad (T,)``) spread over the views and
    the recording's time, preferring a high ``quality (T,)`` in [0, 1]; all frames when
    ``count`` is 0 or at least T.

    Greedy farthest-point choice: the best frame first, then repeatedly the frame whose
    distance to the chosen ones (the angle between views, plus :data:`TIME_WEIGHT_RAD` per
    recording length between times) weighted by its quality is largest; ties go to the
    earlier frame. Deterministic, so every worker of a job chooses the same frames."""
    az = np.asarray(azimuth_rad, np.float64)
    q = np.asarray(quality, np.float64)
    n = len(az)
    if az.shape != q.shape or az.ndim != 1:
        raise ValueError(f"azimuths {az.shape} and qualities {q.shape} must be (T,) alike")
    if count < 0:
        raise ValueError(f"count must be >= 0 (0: all frames), got {count}")
    if count == 0 or count >= n:
        return list(range(n))
    t = np.arange(n) / max(n - 1, 1)
    weight = (1.0 - QUALITY_SHARE) + QUALITY_SHARE * np.clip(q, 0.0, 1.0)

    def distance(k: int) -> np.ndarray:
        turn = np.abs(np.angle(np.exp(1j * (az - az[k]))))
        return np.hypot(turn, TIME_WEIGHT_RAD * (t - t[k]))

    chosen = [int(np.argmax(q))]
    nearest = distance(chosen[0])
    for _ in range(count - 1):
        score = np.where(nearest > 0, nearest * weight, -1.0)
        score[chosen] = -1.0
        k = int(np.argmax(score))
        chosen.append(k)
        nearest = np.minimum(nearest, distance(k))
    return sorted(chosen)
