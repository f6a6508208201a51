import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.model import pose_vertices, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA
from delta_core.stages.posed import camera_joints, posed_model


@pytest.mark.unit
def test_posed_model_and_joints_are_the_skinned_body_in_the_camera_frame(female_model):
    rng = np.random.default_rng(0)
    n_j = len(female_model.joint_names)
    beta, head = rng.normal(0, 1, 20).astype(np.float32), np.zeros(20, np.float32)
    offsets = rng.normal(0, 0.002, (len(female_model.fine.template), 3)).astype(np.float32)
    theta = rng.normal(0, 0.1, (2, n_j, 3)).astype(np.float32)
    trans = np.array([[0.0, 0.9, 2.2], [0.1, 0.8, 2.0]], np.float32)
    verts = np.asarray(posed_model(female_model, beta, head, offsets, theta, trans))
    joints = camera_joints(female_model, beta, head, offsets, theta, trans)
    rest = rest_vertices(female_model.fine, jnp.asarray(beta), jnp.asarray(head),
                         jnp.asarray(offsets))
    for t in range(2):
        v, j = pose_vertices(female_model.fine, rest, jnp.asarray(theta[t]), jnp.zeros(3))
        np.testing.assert_allclose(verts[t], np.asarray(v) @ MODEL_TO_CAMERA.T + trans[t],
                                   atol=1e-5)
        np.testing.assert_allclose(joints[t], np.asarray(j) @ MODEL_TO_CAMERA.T + trans[t],
                                   atol=1e-5)
    # without offsets: the PCA shape alone
    plain = np.asarray(posed_model(female_model, beta, head, None, theta, trans))
    assert np.abs(plain - verts).max() > 1e-3
