import numpy as np
import pytest

from delta_core.synth.posing import pose_frame, skin, skin_matrices


@pytest.mark.unit
def test_a_bent_chain_and_floor_contact():
    """Two bones along +y; bending the second by 90 degrees about z swings its end to -x."""
    parents = (-1, 0, 1)
    joints = np.array([[0.0, 1.0, 0.0], [0.0, 1.5, 0.0], [0.0, 2.0, 0.0]])
    rest = np.array([[0.0, 0.5, 0.0], [0.0, 2.0, 0.0]])
    weights = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    theta = np.zeros((3, 3))
    theta[1, 2] = np.pi / 2
    m = skin_matrices(parents, joints, theta, np.array([1.0, 0.0, 0.0]))
    assert np.allclose(skin(weights, rest, m), [[1.0, 0.5, 0.0], [0.5, 1.5, 0.0]])
    frame = pose_frame(parents, rest, joints, weights, theta, np.array([1.0, 0.3, 0.0]))
    assert frame.vertices[:, 1].min() == pytest.approx(0.0)  # lowered onto the floor
    assert np.allclose(frame.trans, [1.0, -0.5, 0.0])
    assert np.allclose(frame.joints[2], [0.5, 1.0, 0.0])
    assert np.allclose(skin(weights, rest, frame.skin), frame.vertices)


def test_numpy_skinning_agrees_with_the_model(female_model):
    import jax.numpy as jnp

    from delta_core.model import pose_vertices, rest_joints

    fine = female_model.fine
    rest = np.asarray(fine.template, dtype=np.float64)
    theta = np.random.default_rng(0).normal(scale=0.3, size=(len(fine.parents), 3))
    trans = np.array([0.1, 0.2, -0.3])
    want, want_joints = pose_vertices(fine, jnp.asarray(rest, jnp.float32),
                                      jnp.asarray(theta, jnp.float32), jnp.asarray(trans))
    joints = np.asarray(rest_joints(fine, jnp.asarray(rest, jnp.float32)), dtype=np.float64)
    m = skin_matrices(fine.parents, joints, theta, trans)
    got = skin(np.asarray(fine.skin_weights, dtype=np.float64), rest, m)
    assert np.abs(got - np.asarray(want)).max() < 1e-4
    got_joints = np.einsum("jab,jb->ja", m[:, :, :3], joints) + m[:, :, 3]
    assert np.abs(got_joints - np.asarray(want_joints)).max() < 1e-4


