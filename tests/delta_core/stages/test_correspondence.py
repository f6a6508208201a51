import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from delta_core.geometry.cloud import frame_cloud
from delta_core.stages.correspondence import (
    PinholeGrid,
    match,
    match_free_space,
    pad,
    visible_faces,
)
from tests.delta_core.geometry.conftest import FLOOR_Y, PERSON_R, PERSON_TOP, PERSON_Z, render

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


def standing_cylinder(top: float, bottom: float, r: float = PERSON_R):
    """A closed cylinder mesh (vertices, faces), axis vertical at x = 0, z = PERSON_Z, from
    y = ``top`` to ``bottom`` (camera frame, y down)."""
    c = trimesh.creation.cylinder(radius=r, height=bottom - top, sections=96)
    v, f = trimesh.remesh.subdivide_to_size(c.vertices, c.faces, max_edge=0.01)
    v = v[:, [0, 2, 1]] + [0.0, 0.5 * (top + bottom), PERSON_Z]
    f = f[:, ::-1]  # the axis swap mirrors: keep the outward winding
    return v, f


def test_free_space_pulls_what_grows_past_the_silhouette_back_to_it():
    scene = render(width=320, height=240)
    intr = scene.intr
    free = frame_cloud(scene.depth, None, scene.background, scene.rig,
                       with_free_space=True).free_space
    grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, 320, 240, stride=1)
    pixel_m = PERSON_Z / intr.fx  # one pixel at the person's distance
    rng = np.random.default_rng(0)

    # 5 cm too tall, 4 cm too long into the floor, 1.5 cm too wide
    v, f = standing_cylinder(PERSON_TOP - 0.05, FLOOR_Y + 0.04, PERSON_R + 0.015)
    c = match_free_space(v, f, visible_faces(v, f, grid), free, 10_000, rng)
    x = v[c.vertex_ids[:, 0]]
    top = x[:, 1] < PERSON_TOP - 0.01
    side = ~top & (x[:, 1] > PERSON_TOP + 0.1) & (x[:, 1] < FLOOR_Y - 0.1)
    assert top.sum() > 20 and side.sum() > 100
    # the top is pulled down to the silhouette's top, the sides in to its edges
    assert np.abs(c.targets[top, 1] - PERSON_TOP).max() < pixel_m
    assert (c.normals[top, 1] > 0).all() and np.median(c.normals[top, 1]) > 0.9  # down
    ray = c.targets[side] / c.targets[side, 2:3]
    edge = PERSON_R * PERSON_Z / np.sqrt(PERSON_Z**2 - PERSON_R**2)  # |x| / z at the rim
    assert np.abs(np.abs(ray[:, 0]) - edge / PERSON_Z).max() * PERSON_Z < pixel_m
    np.testing.assert_allclose(c.distances, np.linalg.norm(c.targets - x, axis=1), atol=1e-6)
    assert (c.weights == 1).all()
    # where the floor is just behind the model (its foot), the camera did not see past it
    assert (x[:, 1] < FLOOR_Y - 0.01).all()

    # the true surface: nothing past the silhouette by more than a pixel
    v, f = standing_cylinder(PERSON_TOP, FLOOR_Y)
    c = match_free_space(v, f, visible_faces(v, f, grid), free, 10_000, rng)
    assert len(c.distances) < 0.02 * len(v) and (c.distances < pixel_m).all()
    # the budget: a random subset of the matches
    v, f = standing_cylinder(PERSON_TOP - 0.05, FLOOR_Y, PERSON_R + 0.015)
    assert len(match_free_space(v, f, visible_faces(v, f, grid), free, 40, rng).targets) == 40
