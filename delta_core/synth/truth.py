"""The ground truth of a synthetic recording as a fitting stage's result, so that a later stage
can be tested or benchmarked on its own (e.g. stage 3 from a "perfect stage 2").

``subject.json`` gives the pose per frame in the room frame (``pose_vertices(rest, θ, t)``
then ``camera_from_model``); the stages' files use the camera-frame convention of
:mod:`delta_core.objectives.surface`: ``pose_vertices(rest, θ', 0) @ MODEL_TO_CAMERA.T + t'``.
Both differ only in the root rotation and the translation.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from scipy.spatial.transform import Rotation

from delta_core.model import DeltaModel, pose_vertices, rest_joints, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA


def camera_pose(theta: np.ndarray, trans: np.ndarray, root: np.ndarray, rotation: np.ndarray,
                translation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Room-frame pose ``theta (J, 3)``, ``trans (3,)`` of a body whose rest root joint is
    ``root (3,)``, seen by a camera with ``camera = rotation @ room + translation``, as the
    stages' ``(theta', trans')`` (see the module docstring)."""
    extra = MODEL_TO_CAMERA.T @ np.asarray(rotation)  # the root turns by this, about ``root``
    theta = np.array(theta, np.float64)
    theta[0] = (Rotation.from_matrix(extra) * Rotation.from_rotvec(theta[0])).as_rotvec()
    t = rotation @ (np.asarray(trans) + root) + translation - MODEL_TO_CAMERA @ root
    return theta, t


def truth_stage_arrays(model: DeltaModel, subject: dict, frames: dict, *,
                       offsets: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Stage-2 style arrays (``beta``, ``beta_head``, ``offsets``, ``theta``, ``trans``,
    ``joints``, ``frames``, ``t_ms``, ``alignments``) from a synthetic recording's parsed
    ``subject.json`` and ``frames.json``: the true shape coefficients with ``offsets (V, 3)``
    (default zeros, i.e. without the personal detail), the true poses, and as alignments the
    body of that shape posed per frame (camera frame, metres)."""
    fine = model.fine
    beta = np.asarray(subject["beta"], np.float32)
    beta_head = np.asarray(subject["beta_head"], np.float32)
    if offsets is None:
        offsets = np.zeros(fine.template.shape, np.float32)
    rest = rest_vertices(fine, jnp.asarray(beta), jnp.asarray(beta_head), jnp.asarray(offsets))
    root = np.asarray(rest_joints(fine, rest))[0].astype(np.float64)
    cam = subject["camera_from_model"]
    rot, tr = np.asarray(cam["rotation"]), np.asarray(cam["translation_m"])
    poses = [camera_pose(np.asarray(f["theta"]), np.asarray(f["trans"]), root, rot, tr)
             for f in subject["frames"]]
    theta = np.stack([p[0] for p in poses]).astype(np.float32)
    trans = np.stack([p[1] for p in poses]).astype(np.float32)
    posed = jax.jit(lambda th: pose_vertices(fine, rest, th, jnp.zeros(3))[0])
    alignments = np.stack([np.asarray(posed(jnp.asarray(th))) @ MODEL_TO_CAMERA.T + t
                           for th, t in zip(theta, trans, strict=True)]).astype(np.float32)
    by_index = {f["index"]: f for f in frames["frames"]}
    order = [frames["joints"].index(n) for n in model.joint_names]
    return {"beta": beta, "beta_head": beta_head, "offsets": np.asarray(offsets, np.float32),
            "theta": theta, "trans": trans,
            "joints": np.stack([np.asarray(by_index[f["index"]]["joints_m"])[order]
                                for f in subject["frames"]]).astype(np.float32),
            "frames": np.asarray([f["index"] for f in subject["frames"]]),
            "t_ms": np.asarray([by_index[f["index"]]["t_ms"] for f in subject["frames"]]),
            "alignments": alignments}
