"""The generator's true poses in the fitting stages' convention.

``ground_truth/subject.json`` poses the model as ``camera = R · pose_vertices(θ, t) + t_c``
(``camera_from_model``); the stages use ``camera = MODEL_TO_CAMERA · pose_vertices(θ', 0) +
t'``. Both describe the same posed surface.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
from scipy.spatial.transform import Rotation

from delta_core.model import DeltaModel, rest_joints, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA


def stage_poses(model: DeltaModel, subject: dict) -> tuple[np.ndarray, np.ndarray]:
    """``theta (T,J,3)`` and camera-frame ``trans (T,3)`` of every frame of a parsed
    ``subject.json``, in the stages' convention."""
    r_cm = np.asarray(subject["camera_from_model"]["rotation"], np.float64)
    t_cm = np.asarray(subject["camera_from_model"]["translation_m"], np.float64)
    q = MODEL_TO_CAMERA.T @ r_cm
    rest = rest_vertices(model.fine, jnp.asarray(subject["beta"], jnp.float32),
                         jnp.asarray(subject["beta_head"], jnp.float32))
    j0 = np.asarray(rest_joints(model.fine, rest), np.float64)[0]
    thetas, transes = [], []
    for f in subject["frames"]:
        theta = np.asarray(f["theta"], np.float64).copy()
        theta[0] = (Rotation.from_matrix(q) * Rotation.from_rotvec(theta[0])).as_rotvec()
        # the root turns about its joint: R·(x + t) = C·(Q·x) + R·t, Q·x = LBS_θ'(x) − (j0 − Q·j0)
        trans = r_cm @ np.asarray(f["trans"]) + t_cm - MODEL_TO_CAMERA @ (j0 - q @ j0)
        thetas.append(theta)
        transes.append(trans)
    return np.asarray(thetas, np.float32), np.asarray(transes, np.float32)


def truth_stage_arrays(model: DeltaModel, subject: dict, frames: dict, *,
                       offsets: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """A stage-2 result from a synthetic recording's parsed ``subject.json`` and
    ``frames.json``, for testing later stages: its shape coefficients with ``offsets (V, 3)``
    (default zeros), the true poses, the true joints and, as alignments, that body posed per
    frame (``beta``, ``beta_head``, ``offsets``, ``theta``, ``trans``, ``joints``, ``frames``,
    ``t_ms``, ``alignments``; camera frame, metres). A ``subject`` with a changed ``beta``
    gives a wrong shape in the true poses."""
    import jax

    from delta_core.model import pose_vertices

    fine = model.fine
    beta = np.asarray(subject["beta"], np.float32)
    beta_head = np.asarray(subject["beta_head"], np.float32)
    if offsets is None:
        offsets = np.zeros(fine.template.shape, np.float32)
    rest = rest_vertices(fine, jnp.asarray(beta), jnp.asarray(beta_head), jnp.asarray(offsets))
    theta, trans = stage_poses(model, subject)
    posed = jax.jit(lambda th: pose_vertices(fine, rest, th, jnp.zeros(3))[0])
    alignments = np.stack([np.asarray(posed(jnp.asarray(th))) @ MODEL_TO_CAMERA.T + t
                           for th, t in zip(theta, trans, strict=True)]).astype(np.float32)
    by_index = {f["index"]: f for f in frames["frames"]}
    order = [frames["joints"].index(n) for n in model.joint_names]
    indices = [f["index"] for f in subject["frames"]]
    return {"beta": beta, "beta_head": beta_head, "offsets": np.asarray(offsets, np.float32),
            "theta": theta, "trans": trans,
            "joints": np.stack([np.asarray(by_index[i]["joints_m"])[order]
                                for i in indices]).astype(np.float32),
            "frames": np.asarray(indices), "t_ms": np.asarray([by_index[i]["t_ms"]
                                                               for i in indices]),
            "alignments": alignments}
