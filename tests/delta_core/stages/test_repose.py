import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from delta_core.model import pose_vertices, rest_vertices
from delta_core.stages.correspondence import match
from delta_core.stages.repose import (
    from_surface_coordinates,
    repose,
    surface_coordinates,
    triangle_frames,
)

pytestmark = pytest.mark.unit


def random_triangles(rng: np.random.Generator, n: int) -> np.ndarray:
    return rng.normal(size=(n, 3, 3))


def test_frames_are_right_handed_orthonormal_and_outward():
    rng = np.random.default_rng(0)
    frames = np.asarray(triangle_frames(jnp.asarray(random_triangles(rng, 50))))
    assert np.allclose(frames @ frames.transpose(0, 2, 1), np.eye(3), atol=1e-5)
    assert np.allclose(np.linalg.det(frames), 1.0, atol=1e-5)
    ccw_in_xy = jnp.asarray([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])
    assert np.allclose(triangle_frames(ccw_in_xy)[0], np.eye(3), atol=1e-6)


def test_a_triangle_has_the_same_frame_in_every_mesh_up_to_its_rotation():
    rng = np.random.default_rng(1)
    tri = random_triangles(rng, 40)
    q = Rotation.random(random_state=2).as_matrix()
    moved = tri @ q.T + np.array([0.4, -2.0, 1.0])
    a = np.asarray(triangle_frames(jnp.asarray(tri)))
    b = np.asarray(triangle_frames(jnp.asarray(moved)))
    assert np.allclose(b, a @ q.T, atol=1e-5)
    # and the local coordinates of points near them do not change
    vertices = tri.reshape(-1, 3)
    ids = np.arange(len(vertices)).reshape(-1, 3)
    bary = rng.dirichlet(np.ones(3), size=len(ids))
    points = rng.normal(size=(len(ids), 3))
    local = surface_coordinates(jnp.asarray(points), ids, jnp.asarray(bary), jnp.asarray(vertices))
    local_moved = surface_coordinates(jnp.asarray(points @ q.T + [0.4, -2.0, 1.0]), ids,
                                      jnp.asarray(bary), jnp.asarray(moved.reshape(-1, 3)))
    assert np.allclose(local, local_moved, atol=1e-5)
    back = from_surface_coordinates(local, ids, jnp.asarray(bary), jnp.asarray(vertices))
    assert np.allclose(back, points, atol=1e-5)


def test_points_on_the_posed_body_repose_exactly_onto_the_rest_body(female_model):
    fine = female_model.fine
    rng = np.random.default_rng(3)
    faces = np.asarray(fine.faces)
    rest = rest_vertices(fine, jnp.asarray(rng.normal(size=20), jnp.float32))
    theta = np.zeros((len(female_model.joint_names), 3), np.float32)
    theta[female_model.joint_names.index("LeftForeArm")] = (0.0, 0.0, 1.2)
    theta[female_model.joint_names.index("RightUpLeg")] = (0.6, 0.0, 0.0)
    theta[0] = (0.2, 1.0, 0.0)
    posed = np.asarray(jax.jit(pose_vertices)(fine, rest, jnp.asarray(theta),
                                              jnp.asarray([0.1, 0.0, 2.0]))[0])
    tri = rng.choice(len(faces), 3000)
    bary = rng.dirichlet(np.ones(3), size=len(tri))
    on_surface = np.einsum("nk,nkc->nc", bary, posed[faces[tri]])
    c = match(on_surface, posed, faces, None, visible_only=False)
    assert (c.distances < 1e-5).all()
    out = np.asarray(repose(jnp.asarray(on_surface), c.vertex_ids, c.bary, jnp.asarray(posed),
                            rest))
    expected = np.einsum("nk,nkc->nc", bary, np.asarray(rest)[faces[tri]])
    assert np.abs(out - expected).max() < 2e-5
    # a point off the surface along the normal keeps its distance on the other side
    frames = np.asarray(triangle_frames(jnp.asarray(posed[faces[tri]])))
    off = on_surface + 0.004 * frames[:, 2]
    moved = np.asarray(repose(jnp.asarray(off), faces[tri], bary, jnp.asarray(posed), rest))
    rest_frames = np.asarray(triangle_frames(np.asarray(rest)[faces[tri]]))
    assert np.abs(moved - (expected + 0.004 * rest_frames[:, 2])).max() < 2e-5
