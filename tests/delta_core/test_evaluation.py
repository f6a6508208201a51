import jax
import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.evaluation import (
    bounded_rotations,
    displaced_registration,
    heat_map_image,
    register,
    tracking_error,
)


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




@pytest.mark.slow
def test_registration_undoes_rigid_motion_and_a_small_pose_change(male_model):
    from scipy.spatial.transform import Rotation

    from delta_core.model import pose_vertices, rest_vertices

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
