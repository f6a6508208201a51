import numpy as np
import pytest

from delta_core.geometry.camera import Intrinsics
from delta_core.synth.render import (
    TriMesh,
    cast,
    interpolate,
    pixel_grid_rays,
)

pytestmark = pytest.mark.unit
INTR = Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5)


def _plane(z_at, size=20.0) -> TriMesh:
    """A big quad whose depth at (x, y) is ``z_at(x, y)`` (a plane)."""
    xy = np.array([[-size, -size], [size, -size], [size, size], [-size, size]])
    verts = np.array([[x, y, z_at(x, y)] for x, y in xy])
    return TriMesh(verts, np.array([[0, 1, 2], [0, 2, 3]]))


def test_fronto_parallel_plane_renders_at_its_depth():
    rays = pixel_grid_rays(INTR, 512, 424).reshape(-1, 3)
    hits = cast([_plane(lambda x, y: 2.0)], np.zeros(3), rays)
    assert np.allclose(hits.z, 2.0, atol=1e-6)
    assert np.allclose(hits.cos_incidence, 1.0 / np.linalg.norm(rays, axis=1), atol=1e-6)


def test_tilted_plane_depth_along_the_optical_axis():
    # plane z = 2 + 0.5 y: along ray (a, b, 1) the depth is 2 / (1 - 0.5 b)
    rays = pixel_grid_rays(INTR, 64, 48, supersample=2).reshape(-1, 3)
    hits = cast([_plane(lambda x, y: 2.0 + 0.5 * y)], np.zeros(3), rays)
    assert np.allclose(hits.z, 2.0 / (1.0 - 0.5 * rays[:, 1]), atol=1e-5)
    assert np.allclose(hits.points[:, 2], hits.z)


def test_rays_from_an_offset_origin_and_misses():
    rays = np.array([[0.0, 0.0, 1.0], [5.0, 0.0, 1.0]])
    hits = cast([_plane(lambda x, y: 3.0, size=1.0)], np.array([0.5, 0.0, 1.0]), rays)
    assert hits.z[0] == pytest.approx(2.0)
    assert hits.points[0] == pytest.approx([0.5, 0.0, 3.0])
    assert hits.mesh.tolist() == [0, -1] and np.isinf(hits.z[1])


def test_supersample_rays_cover_the_pixel_footprint():
    rays = pixel_grid_rays(INTR, 4, 3, supersample=2)
    assert rays.shape == (3, 4, 4, 3)
    u = rays[..., 0] * INTR.fx + INTR.cx
    assert np.allclose(u.mean(axis=2), np.arange(4)[None, :])
    assert np.allclose(np.sort(u[0, 0]), [-0.25, -0.25, 0.25, 0.25])


def test_interpolate_uses_barycentric_corners():
    values = np.array([[0.0], [10.0], [20.0]])
    out = interpolate(values, np.array([[0, 1, 2]]), np.array([0, 0]),
                      np.array([[0.0, 0.0], [0.25, 0.5]]))
    assert out[:, 0].tolist() == pytest.approx([0.0, 12.5])
