"""The head pose refinement on depth clouds ray-cast from the model with its head turned."""

from __future__ import annotations

import numpy as np
import open3d as o3d
import pytest
from scipy.spatial.transform import Rotation

from delta_core.geometry.cloud import FrameCloud
from delta_core.model.body import global_transforms
from delta_core.model.rotation import axis_angle_to_matrix
from delta_core.stages.correspondence import PinholeGrid
from delta_core.stages.head_pose import head_vertices, refine_head_poses
from delta_core.stages.posed import posed_model

GRID = PinholeGrid.from_intrinsics(365.5, 365.5, 255.5, 211.5, 512, 424)

#: Two frames' true head turns (axis-angle, radians): ~7° nod and turn, ~6° tilt the other way.
TURNS = np.array([[0.08, 0.09, 0.0], [-0.05, -0.03, 0.08]], np.float32)


def _cloud(vertices: np.ndarray, faces: np.ndarray, noise_m: float,
           rng: np.random.Generator) -> FrameCloud:
    """What a depth camera at the origin sees of the mesh: first hits of the grid's rays."""
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                        o3d.core.Tensor(faces.astype(np.uint32)))
    d = GRID.directions.reshape(-1, 3).astype(np.float32)
    rays = np.concatenate([np.zeros_like(d), d], axis=1)
    t = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    hit = np.isfinite(t)
    pts = (d[hit] * t[hit, None]).astype(np.float32)
    pts += rng.normal(0, noise_m, pts.shape).astype(np.float32)
    n = len(pts)
    return FrameCloud(pts, np.zeros_like(pts), np.zeros((n, 3), np.uint8), np.zeros(n, bool),
                      np.zeros((n, 2), np.int32), np.zeros((0, 3), np.float32))


def _head_rotation(model, theta: np.ndarray) -> Rotation:
    g, _ = global_transforms(model.fine.parents, axis_angle_to_matrix(theta),
                             np.zeros((len(model.joint_names), 3), np.float32))
    return Rotation.from_matrix(np.asarray(g[model.joint_names.index("Head")]))


@pytest.mark.slow
def test_the_head_turn_is_recovered_from_the_heads_depth_points(female_model):
    names = female_model.joint_names
    head = names.index("Head")
    beta, beta_head = np.zeros(20, np.float32), np.zeros(20, np.float32)
    faces = np.asarray(female_model.fine.faces)
    offsets = np.zeros((len(female_model.fine.template), 3), np.float32)
    start = np.zeros((2, len(names), 3), np.float32)
    start[:, names.index("LeftArm")] = [0.0, 0.0, 0.3]   # something besides the head
    truth = start.copy()
    truth[:, head] = TURNS
    # place the head 1.2 m in front of the camera, on its axis
    at_origin = np.asarray(posed_model(female_model, beta, beta_head, offsets, truth,
                                       np.zeros((2, 3), np.float32)))
    on_head = head_vertices(female_model)
    trans = (np.array([0.0, 0.0, 1.2]) - at_origin[:, on_head].mean(1)).astype(np.float32)
    true_verts = np.asarray(posed_model(female_model, beta, beta_head, offsets, truth, trans))
    rng = np.random.default_rng(0)
    clouds = [_cloud(v, faces, 0.001, rng) for v in true_verts]
    theta, stats = refine_head_poses(female_model, beta, beta_head, None, start, trans,
                                     clouds, GRID)
    for t in range(2):
        error = (_head_rotation(female_model, theta[t]).inv()
                 * _head_rotation(female_model, truth[t])).magnitude()
        started = (_head_rotation(female_model, start[t]).inv()
                   * _head_rotation(female_model, truth[t])).magnitude()
        assert np.degrees(started) > 5.0
        assert np.degrees(error) < 1.0, (t, np.degrees(error))
    others = np.ones(len(names), bool)
    others[head] = False
    np.testing.assert_array_equal(theta[:, others], start[:, others])
    assert stats["head_points_mean"] > 500
