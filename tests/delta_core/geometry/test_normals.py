import numpy as np
import pytest

from delta_core.geometry.normals import grid_normals

pytestmark = pytest.mark.unit


def plane_grid(normal, offset, size=20):
    """Points (size, size, 3) of the plane n . X = offset seen along rays (x, y, 1)."""
    y, x = np.mgrid[-0.2:0.2:size * 1j, -0.2:0.2:size * 1j]
    rays = np.stack([x, y, np.ones_like(x)], -1)
    z = offset / (rays @ normal)
    return rays * z[..., None]


def test_plane_normal_is_recovered_and_faces_the_camera():
    n = np.array([0.3, -0.2, -1.0])
    n /= np.linalg.norm(n)
    points = plane_grid(n, -2.0)
    normals = grid_normals(points, np.ones(points.shape[:2], bool))
    np.testing.assert_allclose(normals, np.tile(n, (400, 1)), atol=1e-5)


def test_depth_jumps_and_missing_neighbours_are_not_crossed():
    near = plane_grid(np.array([0.0, 0.0, -1.0]), -1.0)
    far = plane_grid(np.array([0.0, 0.6, -0.8]), -1.5)
    points = np.where((np.arange(20) < 10)[None, :, None], near, far)
    valid = np.ones((20, 20), bool)
    valid[5, 5] = False
    normals = np.zeros((20, 20, 3))
    normals[valid] = grid_normals(points, valid)
    np.testing.assert_allclose(normals[:, :10][valid[:, :10]], [[0, 0, -1]] * 199, atol=1e-5)
    np.testing.assert_allclose(normals[:, 10:], np.broadcast_to([0, 0.6, -0.8], (20, 10, 3)),
                               atol=1e-5)


def test_isolated_points_point_to_the_camera():
    points = np.zeros((3, 3, 3))
    points[1, 1] = [0.0, 0.6, 0.8]
    valid = np.zeros((3, 3), bool)
    valid[1, 1] = True
    normals = grid_normals(points, valid)
    assert normals.shape == (1, 3)
    np.testing.assert_allclose(normals[0], [0.0, -0.6, -0.8], atol=1e-6)
