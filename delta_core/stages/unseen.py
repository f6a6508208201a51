"""Poses of the limbs the camera does not see: confidence, a still subject's shared pose, and
interpolation over the frames where a limb is hidden.

Stage 1 fits every frame's pose to that frame's points; a limb behind the body (the far arm in
a side view, both arms from behind) has no points and is held only by the pose prior, so it
drifts. The sequence knows better: the same limb is seen in other frames. Pure functions over
``theta (T,J,3)`` (local axis-angles per frame, ``theta[:, 0]`` the body's orientation, left
as it is) and ``confidence (T,J)`` in [0, 1]: the share of the vertices a joint moves (its
bone's and its descendants') that the camera saw in that frame, out of those facing it.

- :func:`is_still`: the subject stood still and turned (a static protocol, a turntable): the
  well-seen joints hardly change their local rotation from frame to frame.
- :func:`shared_pose`: one pose for all frames, each joint the confidence-weighted mean of its
  rotations (only the body's orientation stays per frame).
- :func:`interpolate_unseen`: a joint seen too little in a frame takes the rotation
  interpolated (on SO(3)) between the nearest frames that see it, held from one side at the
  ends of the sequence.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation, Slerp


def limb_vertices(skin_weights: np.ndarray, parents: Sequence[int]) -> np.ndarray:
    """(J,V) bool: the vertices each joint's rotation moves, those skinned mostly to its bone
    or to a bone below it (``parents[j] < j``, -1 for the root)."""
    n_j = len(parents)
    below = np.eye(n_j, dtype=bool)  # below[a, b]: b is a or a descendant of a
    for j in range(n_j - 1, 0, -1):  # children come after their parents
        below[parents[j]] |= below[j]
    bone = np.argmax(skin_weights, axis=1)
    return below[:, bone]


def joint_confidence(seen: np.ndarray, limbs: np.ndarray,
                     facing: np.ndarray | None = None) -> np.ndarray:
    """(T,J) per frame the share of each joint's limb vertices (``limbs (J,V)``) that are
    ``seen (T,V)``, out of those ``facing (T,V)`` the camera (all of them when None: a limb
    in full view shows the camera only its front, so its share of all vertices stays near
    one half); 0 for a joint none of whose vertices face the camera."""
    limb = limbs.T.astype(np.float64)
    share = (seen & facing if facing is not None else seen).astype(np.float64) @ limb
    count = (facing.astype(np.float64) @ limb if facing is not None
             else np.broadcast_to(limbs.sum(axis=1), share.shape))
    return np.where(count > 0, share / np.maximum(count, 1), 0.0)


def _weighted_mean(rotvecs: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The weighted mean rotation (3,) of ``rotvecs (T,3)``; the plain mean where all weights
    are zero."""
    if weights.sum() <= 0:
        weights = np.ones(len(rotvecs))
    return Rotation.from_rotvec(rotvecs).mean(weights=weights).as_rotvec()


def _weights(confidence: np.ndarray, min_share: float) -> np.ndarray:
    """Averaging weights: the confidence, zero below ``min_share``."""
    return np.where(confidence >= min_share, confidence, 0.0)


def joint_spread_deg(theta: np.ndarray, confidence: np.ndarray, joints: Sequence[int],
                     min_share: float) -> np.ndarray:
    """Per joint of ``joints``: the largest angle (degrees) between a frame's rotation and the
    joint's weighted mean, over the frames that see it (``confidence >= min_share``); NaN for
    a joint fewer than two frames see."""
    out = np.full(len(joints), np.nan)
    for k, j in enumerate(joints):
        w = _weights(confidence[:, j], min_share)
        if (w > 0).sum() < 2:
            continue
        mean = Rotation.from_rotvec(_weighted_mean(theta[:, j], w))
        seen = np.flatnonzero(w > 0)
        diff = (mean.inv() * Rotation.from_rotvec(theta[seen, j])).magnitude()
        out[k] = np.degrees(diff.max())
    return out


def is_still(theta: np.ndarray, confidence: np.ndarray, joints: Sequence[int], *,
             min_share: float = 0.5, max_spread_deg: float = 12.0,
             min_frames: int = 4) -> bool:
    """True when the subject held one pose: at least ``min_frames`` frames, and every joint of
    ``joints`` seen in two or more frames (``confidence >= min_share``) stays within
    ``max_spread_deg`` of its weighted mean rotation in all of them (most of the limbs must be
    measured: at least half of ``joints``)."""
    if theta.shape[0] < min_frames:
        return False
    spread = joint_spread_deg(theta, confidence, joints, min_share)
    measured = spread[np.isfinite(spread)]
    return len(measured) >= 0.5 * len(joints) and bool(np.all(measured <= max_spread_deg))


def shared_pose(theta: np.ndarray, confidence: np.ndarray, *,
                min_share: float = 0.1) -> np.ndarray:
    """``theta (T,J,3)`` with every joint but the root set, in all frames, to its mean rotation
    weighted by ``confidence (T,J)`` (frames below ``min_share`` left out; all frames equally
    where none reaches it)."""
    out = theta.copy()
    for j in range(1, theta.shape[1]):
        out[:, j] = _weighted_mean(theta[:, j], _weights(confidence[:, j], min_share))
    return out


def interpolate_unseen(theta: np.ndarray, confidence: np.ndarray, times: np.ndarray, *,
                       min_share: float = 0.25) -> np.ndarray:
    """``theta (T,J,3)`` with each non-root joint's rotation, in the frames where its
    ``confidence (T,J)`` is below ``min_share``, replaced by the spherical interpolation at
    ``times (T,)`` between the nearest earlier and later frames that see it (held at the
    nearest one at the ends); a joint no frame sees is left as it is."""
    out = theta.copy()
    times = np.asarray(times, np.float64)
    for j in range(1, theta.shape[1]):
        ok = confidence[:, j] >= min_share
        if ok.all() or not ok.any():
            continue
        seen = np.flatnonzero(ok)
        hidden = np.flatnonzero(~ok)
        t = np.clip(times[hidden], times[seen[0]], times[seen[-1]])
        if len(seen) == 1:
            out[hidden, j] = theta[seen[0], j]
            continue
        slerp = Slerp(times[seen], Rotation.from_rotvec(theta[seen, j]))
        out[hidden, j] = slerp(t).as_rotvec()
    return out


def rigid_fit(source: np.ndarray, target: np.ndarray, weights: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """The rotation ``R (3,3)`` and translation ``t (3,)`` minimising ``Σ w ‖R s + t − x‖²``
    over ``source (N,3)``, ``target (N,3)``, ``weights (N,)`` (weighted Kabsch)."""
    w = weights / weights.sum()
    cs, ct = w @ source, w @ target
    h = (source - cs).T @ ((target - ct) * w[:, None])
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return r, ct - r @ cs


def moved_root(root: np.ndarray, trans: np.ndarray, rotation: np.ndarray,
               translation: np.ndarray, root_joint: np.ndarray,
               model_to_camera: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The root axis-angle (3,) and translation (3,) that move a body posed with ``root``,
    ``trans`` (camera points ``C · pose(θ) + trans``, ``C = model_to_camera``, the root
    turning about its rest joint ``root_joint (3,)``, model frame) by the camera-frame rigid
    motion ``rotation``, ``translation``: ``R₀' = Cᵀ R C R₀``,
    ``trans' = R (C j₀ + trans) + t − C j₀``."""
    c = np.asarray(model_to_camera, np.float64)
    r0 = Rotation.from_rotvec(root).as_matrix()
    new_root = Rotation.from_matrix(c.T @ rotation @ c @ r0).as_rotvec()
    cj = c @ root_joint
    return new_root, rotation @ (cj + trans) + translation - cj
