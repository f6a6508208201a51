import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from delta_core.evaluation import (
    bounded_rotations,
    displaced_registration,
    heat_map_image,
    register,
    scan_skeleton,
    skeleton_pose,
    tracking_error,
)
from delta_core.model import pose_vertices, rest_joints, rest_vertices


@pytest.mark.unit
def test_bounded_rotations_stay_bounded_and_are_smooth_at_zero():
    phi = jnp.asarray(np.random.default_rng(0).normal(size=(100, 3)) * 3.0)
    theta = bounded_rotations(phi, 0.4)
    assert float(jnp.linalg.norm(theta, axis=1).max()) <= 0.4 + 1e-6
    small = jnp.array([1e-4, 0.0, 0.0])
    np.testing.assert_allclose(bounded_rotations(small, 0.4), small, rtol=1e-6)
    grad = jax.jacfwd(lambda p: bounded_rotations(p, 0.4))(jnp.zeros(3))
    np.testing.assert_allclose(grad, np.eye(3), atol=1e-6)


@pytest.mark.unit
def test_tracking_error_over_common_frames():
    est = {0: np.zeros((2, 3)), 1: np.zeros((2, 3)), 5: np.zeros((2, 3))}
    true = {0: np.zeros((2, 3)), 1: np.array([[0.0, 0.0, 0.01], [0.0, 0.0, 0.03]])}
    t = tracking_error(est, true)
    assert t["frames"] == 2 and t["worst_frame"] == 1
    assert t["mean_mm"] == pytest.approx(10.0) and t["max_joint_mm"] == pytest.approx(30.0)


@pytest.mark.unit
def test_heat_map_shows_front_and_back_surfaces():
    import trimesh

    box = trimesh.creation.box(extents=(0.4, 1.0, 0.2))
    v = np.asarray(box.vertices) + [0, 0.5, 0]
    img = heat_map_image(v, np.asarray(box.faces), np.where(v[:, 2] > 0, 0.02, 0.0))
    w = img.shape[1] // 2
    red = lambda p: ((p[..., 0] > 200) & (p[..., 1] < 50)).sum()  # noqa: E731
    blue = lambda p: ((p[..., 2] > 200) & (p[..., 0] < 50)).sum()  # noqa: E731
    assert red(img[:, :w]) > 10 * max(blue(img[:, :w]), 1)   # front face: large error
    assert blue(img[:, w:]) > 10 * max(red(img[:, w:]), 1)   # back face: none




def _bent_elbows(model, degrees: float):
    """The male model with both forearms bent forward by ``degrees``: vertices, joints."""
    theta = np.zeros((len(model.joint_names), 3), np.float32)
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        theta[model.joint_names.index(f"{side}ForeArm")] = [0.0, sign * np.radians(degrees), 0.0]
    rest = rest_vertices(model.fine, jnp.zeros(20))
    verts, joints = pose_vertices(model.fine, rest, jnp.asarray(theta), jnp.zeros(3))
    return np.asarray(verts), np.asarray(joints), np.asarray(rest)


@pytest.mark.unit
def test_skeleton_pose_turns_bones_onto_the_target_skeleton(male_model):
    names, parents = male_model.joint_names, male_model.fine.parents
    _, joints, rest = _bent_elbows(male_model, 40.0)
    rest_j = np.asarray(rest_joints(male_model.fine, jnp.asarray(rest)))
    target = dict(zip(names, joints, strict=True))
    theta = skeleton_pose(names, parents, rest_j, target)
    _, posed = pose_vertices(male_model.fine, jnp.asarray(rest), jnp.asarray(theta, jnp.float32),
                             jnp.zeros(3))
    posed = np.asarray(posed)
    for a, b in (("LeftForeArm", "LeftHand"), ("RightForeArm", "RightHand"),
                 ("LeftArm", "LeftForeArm")):
        i, j = names.index(a), names.index(b)
        u, v = posed[j] - posed[i], joints[j] - joints[i]
        angle = np.degrees(np.arccos(np.clip(u @ v / np.linalg.norm(u) / np.linalg.norm(v), -1, 1)))
        assert angle < 0.5, (a, angle)
    assert np.allclose(theta[names.index("Spine")], 0.0, atol=1e-6)  # straight: left at rest
    assert np.allclose(theta[names.index("LeftHand")], 0.0)   # not turned: no child bone


@pytest.mark.slow
def test_height_is_compared_in_the_scans_posture(male_model):
    """A scan of the avatar's own shape with its spine bent and head bowed is as tall as the
    avatar in that posture, though shorter than its rest pose."""
    names = male_model.joint_names
    theta = np.zeros((len(names), 3), np.float32)
    for joint, deg in (("Spine1", 12.0), ("Neck1", 10.0)):
        theta[names.index(joint)] = [np.radians(deg), 0.0, 0.0]
    rest = rest_vertices(male_model.fine, jnp.zeros(20))
    scan, joints = pose_vertices(male_model.fine, rest, jnp.asarray(theta), jnp.zeros(3))
    scan = np.asarray(scan)
    rest_np = np.asarray(rest)
    assert np.ptp(rest_np[:, 1]) - np.ptp(scan[:, 1]) > 0.01    # the posture costs > 1 cm
    reg = register(male_model, np.zeros(20, np.float32), None, scan,
                   np.asarray(male_model.fine.faces),
                   scan_joints=dict(zip(names, np.asarray(joints), strict=True)))
    assert abs(reg.height_difference_mm) < 0.5
    assert reg.rest_height_difference_mm == pytest.approx(
        (np.ptp(rest_np[:, 1]) - np.ptp(scan[:, 1])) * 1000, abs=1e-3)
    assert reg.scan_to_avatar_mm["mean"] < 0.3


@pytest.mark.unit
def test_scan_skeleton_inverts_the_skin_matrices():
    rng = np.random.default_rng(0)
    bind = rng.normal(size=(3, 3))
    mats = []
    for _ in range(3):
        r = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
        mats.append(np.concatenate([r, rng.normal(size=(3, 1))], axis=1))
    camera = [m[:, :3] @ x + m[:, 3] for m, x in zip(mats, bind, strict=True)]
    doc = {"joints": ["a", "b", "c"], "frames": [{"joints_m": np.asarray(camera).tolist(),
                                                  "skin_matrices": np.asarray(mats).tolist()}]}
    skel = scan_skeleton(doc)
    np.testing.assert_allclose([skel[n] for n in "abc"], bind, atol=1e-9)
    assert scan_skeleton({"joints": ["a"], "frames": [{"joints_m": [[0, 0, 0]]}]}) is None


@pytest.mark.slow
def test_registration_reaches_a_scan_pose_beyond_its_bound_from_the_scan_skeleton(male_model):
    scan, joints, _ = _bent_elbows(male_model, 40.0)   # beyond the 25° bound from the A-pose
    faces = np.asarray(male_model.fine.faces)
    beta = np.zeros(20, np.float32)
    blind = register(male_model, beta, None, scan, faces)
    seeing = register(male_model, beta, None, scan, faces,
                      scan_joints=dict(zip(male_model.joint_names, joints, strict=True)))
    assert blind.scan_to_avatar_mm["mean"] > 1.0 and blind.max_joint_change_deg > 24.0
    assert seeing.scan_to_avatar_mm["mean"] < 0.3   # (the forearms' twist is left to the fit)


@pytest.mark.slow
def test_registration_undoes_rigid_motion_and_a_small_pose_change(male_model):
    body = male_model.fine
    beta = np.zeros(20, np.float32)
    beta[:3] = [1.0, -0.5, 0.3]
    theta = np.zeros((len(male_model.joint_names), 3), np.float32)
    theta[male_model.joint_names.index("LeftForeArm")] = [0.0, 0.0, np.radians(12)]
    rest = rest_vertices(body, jnp.asarray(beta))
    scan, _ = pose_vertices(body, rest, jnp.asarray(theta), jnp.zeros(3))
    rot = Rotation.from_euler("y", 4, degrees=True).as_matrix()
    scan = np.asarray(scan) @ rot.T + [0.01, 0.0, -0.015]
    reg = register(male_model, beta, None, scan, np.asarray(body.faces))
    assert reg.scan_to_avatar_mm["mean"] < 1.0
    assert reg.max_joint_change_deg < 25.0
    assert abs(reg.height_difference_mm) < 1.0

    taller = rest_vertices(body, jnp.asarray(np.eye(20, dtype=np.float32)[0] * 3))
    other = register(male_model, beta, None, np.asarray(taller), np.asarray(body.faces))
    assert other.scan_to_avatar_mm["mean"] > reg.scan_to_avatar_mm["mean"] + 2.0
    assert other.max_joint_change_deg <= 25.0

    # a scan 3 mm "thicker" than the body: only the displacement map explains it
    from delta_core.export.displaced import displaced_surface

    d = np.full((64, 64), 0.003)
    thick, thick_faces, *_ = displaced_surface(scan, np.asarray(body.faces),
                                               np.asarray(male_model.uvs),
                                               np.asarray(male_model.uv_faces), d, 1)
    plain = register(male_model, beta, None, thick, thick_faces)
    with_d = displaced_registration(male_model, plain, d, thick, thick_faces)
    assert plain.scan_to_avatar_mm["mean"] > 2.0
    # (the pose and rigid adjustment is the undisplaced avatar's: it shifts towards the
    # thicker side, so D closes the gap by half or more, not to zero)
    assert with_d["scan_to_avatar_mm"]["mean"] < 0.5 * plain.scan_to_avatar_mm["mean"]
    assert with_d["avatar_to_scan_mm"]["mean"] < 0.5 * with_d[
        "undisplaced_avatar_to_scan_mm"]["mean"]


@pytest.mark.unit
@pytest.mark.parametrize("name", ["static8-m101", "rotate-f102", "dance-m103"])
def test_the_fixtures_scan_skeleton_is_the_same_from_every_frame(shared_fixtures, name):
    import json

    doc = json.loads((shared_fixtures / name / "ground_truth" / "frames.json").read_text())
    first = scan_skeleton(doc)
    last = scan_skeleton({**doc, "frames": doc["frames"][-1:]})
    assert set(first) == set(doc["joints"])
    np.testing.assert_allclose([first[n] for n in first], [last[n] for n in first], atol=1e-4)
