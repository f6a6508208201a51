import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from delta_core.stages.correspondence import PinholeGrid, match, pad, visible_faces

pytestmark = pytest.mark.unit

GRID = PinholeGrid.from_intrinsics(365.5, 365.5, 255.5, 211.5, 512, 424, stride=2)


def sphere_at(z: float, r: float = 0.3):
    s = trimesh.creation.icosphere(subdivisions=3, radius=r)
    return np.asarray(s.vertices) + [0, 0, z], np.asarray(s.faces)


def test_back_facing_half_is_not_visible():
    v, f = sphere_at(2.0)
    vis = visible_faces(v, f, GRID)
    centres = v[f[vis]].mean(axis=1)
    assert len(vis) > 0.3 * len(f)
    assert (centres[:, 2] < 2.0 + 0.05).all()  # only the camera-facing half


def test_points_match_only_visible_surface():
    v, f = sphere_at(2.0)
    # a point just behind the sphere's centre, nearest (in 3D) to the far side
    far_point = np.array([[0.0, 0.0, 2.0 + 0.28]])
    near_point = np.array([[0.0, 0.0, 2.0 - 0.31]])
    c_all = match(far_point, v, f, GRID, visible_only=False)
    c_vis = match(far_point, v, f, GRID)
    assert c_all.distances[0] < 0.03
    assert c_vis.distances[0] > 0.2  # forced onto the front half
    c = match(near_point, v, f, GRID)
    x = (v[c.vertex_ids[0]] * c.bary[0, :, None]).sum(0)
    np.testing.assert_allclose(x, [0, 0, 1.7], atol=0.01)
    assert c.weights[0] == 1.0


def test_background_competes():
    v, f = sphere_at(2.0)
    p = np.array([[0.0, 0.0, 1.69], [0.0, 0.6, 2.5]])
    bg = cKDTree(np.array([[0.0, 0.6, 2.51]]))
    c = match(p, v, f, GRID, background=bg)
    assert c.weights.tolist() == [1.0, 0.0]


def test_pad_fixes_size():
    v, f = sphere_at(2.0)
    c = match(np.array([[0.0, 0.0, 1.6]] * 5), v, f, GRID)
    rng = np.random.default_rng(0)
    assert pad(c, 8, rng).weights.tolist() == [1.0] * 5 + [0.0] * 3
    assert pad(c, 3, rng).targets.shape == (3, 3)
