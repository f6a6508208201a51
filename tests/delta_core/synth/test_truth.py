import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from delta_core.model import pose_vertices, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA
from delta_core.synth.truth import stage_poses

pytestmark = pytest.mark.unit


def test_stage_poses_describe_the_same_camera_frame_surface(female_model):
    rng = np.random.default_rng(0)
    body = female_model.fine
    n_j = len(female_model.joint_names)
    beta, head = rng.normal(0, 1, 20).astype(np.float32), np.zeros(20, np.float32)
    r_cm = Rotation.from_euler("xyz", [175, 20, 3], degrees=True).as_matrix()
    t_cm = np.array([0.1, 0.9, 2.2])
    frames = [{"theta": (rng.normal(0, 0.2, (n_j, 3))).tolist(),
               "trans": rng.normal(0, 0.3, 3).tolist()} for _ in range(2)]
    subject = {"beta": beta.tolist(), "beta_head": head.tolist(), "frames": frames,
               "camera_from_model": {"rotation": r_cm.tolist(), "translation_m": t_cm.tolist()}}
    theta, trans = stage_poses(female_model, subject)
    rest = rest_vertices(body, jnp.asarray(beta), jnp.asarray(head))
    for f, th, tr in zip(frames, theta, trans, strict=True):
        truth = np.asarray(pose_vertices(body, rest, jnp.asarray(f["theta"], jnp.float32),
                                         jnp.asarray(f["trans"], jnp.float32))[0]) @ r_cm.T + t_cm
        ours = np.asarray(pose_vertices(body, rest, jnp.asarray(th), jnp.zeros(3))[0]) \
            @ MODEL_TO_CAMERA.T + tr
        assert np.abs(ours - truth).max() < 1e-4
