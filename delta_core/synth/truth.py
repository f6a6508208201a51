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
