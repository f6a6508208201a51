"""The poses of limbs the camera does not see: confidence, a still subject's shared pose, and
interpolation over hidden frames (built sequences, no fitting)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from delta_core.stages.unseen import (
    interpolate_unseen,
    is_still,
    joint_confidence,
    limb_vertices,
    shared_pose,
)

pytestmark = pytest.mark.unit

#: a root, a trunk joint with two limbs of two joints each
PARENTS = (-1, 0, 1, 2, 1, 4)


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees((Rotation.from_rotvec(a).inv() * Rotation.from_rotvec(b)).magnitude())


def _sequence(rng: np.random.Generator, t: int = 8):
    """A still pose (J,3) and its frames: the root turning, each frame's joints off by up to
    ~2° of fitting noise, and joints 4-5 (the far limb) hidden and thrown anywhere in frames
    2-5."""
    pose = rng.normal(scale=0.4, size=(len(PARENTS), 3))
    theta = np.repeat(pose[None], t, axis=0) + rng.normal(scale=0.02, size=(t, len(PARENTS), 3))
    theta[:, 0] = [[0.0, k * np.pi / 4, 0.0] for k in range(t)]
    confidence = np.full((t, len(PARENTS)), 0.9)
    hidden = slice(2, 6)
    confidence[hidden, 4:] = 0.02
    theta[hidden, 4:] = rng.normal(scale=1.2, size=(4, 2, 3))
    return pose, theta, confidence


def test_limb_vertices_follow_the_kinematic_chain():
    weights = np.eye(len(PARENTS))[[0, 1, 2, 3, 3, 4, 5]]  # vertex -> its bone
    limbs = limb_vertices(weights, PARENTS)
    assert limbs[0].all()  # the root moves everything
    assert limbs[2].tolist() == [False, False, True, True, True, False, False]
    assert limbs[5].tolist() == [False] * 6 + [True]
    seen = np.array([[True, True, True, True, False, False, False]])
    conf = joint_confidence(seen, limbs)
    assert conf[0, 2] == pytest.approx(2 / 3) and conf[0, 4] == 0.0 and conf[0, 1] == 0.5


def test_a_still_subjects_shared_pose_is_recovered_and_the_hidden_limb_rejoins_it():
    pose, theta, confidence = _sequence(np.random.default_rng(0))
    limbs = range(1, len(PARENTS))
    assert is_still(theta, confidence, limbs)
    shared = shared_pose(theta, confidence)
    assert np.array_equal(shared[:, 0], theta[:, 0])  # each frame keeps its orientation
    for j in limbs:
        assert np.allclose(shared[:, j], shared[0, j])  # one pose for all frames
        assert _angle_deg(shared[0, j], pose[j]) < 2.0
    before = _angle_deg(theta[3, 5], pose[5])
    assert before > 10.0 and _angle_deg(shared[3, 5], pose[5]) < 2.0


def test_a_moving_subject_is_not_still():
    rng = np.random.default_rng(1)
    _, theta, confidence = _sequence(rng)
    theta[:, 2, 0] = np.linspace(-0.6, 0.6, len(theta))  # a seen limb swings 70°
    assert not is_still(theta, confidence, range(1, len(PARENTS)))
    assert not is_still(theta[:3], confidence[:3], range(1, len(PARENTS)))  # too few frames


def test_a_limb_hidden_for_several_frames_keeps_its_pose_between_the_frames_that_see_it():
    rng = np.random.default_rng(2)
    t = 12
    times = np.arange(t) * 33.3
    swing = np.linspace(0.0, 0.8, t)  # the limb turns steadily about x
    theta = rng.normal(scale=0.01, size=(t, len(PARENTS), 3))
    theta[:, 4, 0] = swing
    truth = theta.copy()
    confidence = np.full((t, len(PARENTS)), 0.8)
    confidence[3:8, 4:] = 0.05  # hidden for five frames, thrown anywhere there
    theta[3:8, 4:] = rng.normal(scale=1.0, size=(5, 2, 3))
    fixed = interpolate_unseen(theta, confidence, times)
    assert np.array_equal(fixed[~(confidence[:, 4] < 0.25), 4], theta[confidence[:, 4] >= 0.25, 4])
    assert _angle_deg(fixed[3:8, 4], truth[3:8, 4]).max() < 3.0  # the truth has ~1° noise
    assert _angle_deg(theta[3:8, 4], truth[3:8, 4]).max() > 20.0
    assert np.array_equal(fixed[:, :4], theta[:, :4])  # the seen joints are untouched
    # hidden from frame 3 to the end: held at the last frame that saw it
    confidence[8:, 5] = 0.0
    held = interpolate_unseen(theta, confidence, times)
    assert np.allclose(held[3:, 5], theta[2, 5])


def test_a_rigid_motion_of_the_posed_body_is_carried_by_its_root(female_model):
    """``rigid_fit`` recovers a rigid motion, and ``moved_root`` turns it into the root
    rotation and translation that pose the body there."""
    import jax.numpy as jnp

    from delta_core.model import pose_vertices, rest_vertices
    from delta_core.objectives.surface import MODEL_TO_CAMERA
    from delta_core.stages.unseen import moved_root, rigid_fit

    fine = female_model.fine
    rng = np.random.default_rng(4)
    rest = rest_vertices(fine, jnp.zeros(fine.shape_dirs.shape[-1]))
    theta = rng.normal(scale=0.2, size=(len(fine.parents), 3))
    trans = np.array([0.1, -0.2, 2.5])

    def camera(th, tr):
        v = np.asarray(pose_vertices(fine, rest, jnp.asarray(th, jnp.float32), jnp.zeros(3))[0])
        return v @ MODEL_TO_CAMERA.T + tr

    before = camera(theta, trans)
    r = Rotation.from_rotvec([0.1, 0.7, -0.2]).as_matrix()
    t = np.array([0.3, 0.05, -0.4])
    r_fit, t_fit = rigid_fit(before, before @ r.T + t, np.ones(len(before)))
    assert np.allclose(r_fit, r, atol=1e-5) and np.allclose(t_fit, t, atol=1e-4)
    root_joint = np.asarray(pose_vertices(fine, rest, jnp.zeros((len(fine.parents), 3)),
                                          jnp.zeros(3))[1][0])
    moved = theta.copy()
    moved[0], new_trans = moved_root(theta[0], trans, r, t, root_joint, MODEL_TO_CAMERA)
    assert np.abs(camera(moved, new_trans) - (before @ r.T + t)).max() < 1e-4
