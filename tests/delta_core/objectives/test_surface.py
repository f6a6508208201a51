"""surface_points agrees with full-mesh skinning on a small model built by code."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest
import trimesh

from delta_core.model import BodyModel, pose_vertices, rest_vertices
from delta_core.objectives.surface import (
    MODEL_TO_CAMERA,
    posed_samples,
    projected_point_jacobian,
    skinned_surface,
    surface_samples,
)

pytestmark = pytest.mark.unit


def chain_model(seed: int = 0) -> BodyModel:
    """A capsule along +Y with a 3-joint chain, random weights (<= 3 per vertex) and shapes."""
    rng = np.random.default_rng(seed)
    mesh = trimesh.creation.capsule(height=1.0, radius=0.1, count=[12, 12])
    mesh = mesh.subdivide_to_size(max_edge=0.04)  # the capsule's sides are 1 m triangles
    v = np.asarray(mesh.vertices)[:, [0, 2, 1]] + [0, 0.6, 0]  # axis along y, y in [0, 1.2]
    j_y = np.array([0.1, 0.5, 0.9])
    w = np.exp(-((v[:, 1:2] - j_y[None]) ** 2) / 0.02)
    w[np.arange(len(v)), np.argmin(w, axis=1)] = 0.0
    w /= w.sum(1, keepdims=True)
    reg = np.zeros((3, len(v)))
    for j, y in enumerate(j_y):
        near = np.argsort(np.abs(v[:, 1] - y))[:8]
        reg[j, near] = 1 / 8
    f = np.float64
    return BodyModel(
        template=jnp.asarray(v, f), shape_dirs=jnp.asarray(rng.normal(size=(len(v), 3, 4)) * 0.002),
        shape_std=jnp.ones(4), head_dirs=jnp.asarray(rng.normal(size=(len(v), 3, 2)) * 0.002),
        head_std=jnp.ones(2), faces=jnp.asarray(mesh.faces, jnp.int32),
        skin_weights=jnp.asarray(w, f), joint_regressor=jnp.asarray(reg, f), parents=(-1, 0, 1))


def test_exact_at_vertices_close_inside_triangles():
    with jax.enable_x64(True):
        body = chain_model()
        rng = np.random.default_rng(1)
        beta, beta_h = jnp.asarray(rng.normal(size=4)), jnp.asarray(rng.normal(size=2))
        theta = jnp.asarray(rng.normal(size=(3, 3)) * 0.4)
        trans = jnp.array([0.1, 0.2, 2.0])
        cam = jnp.asarray(MODEL_TO_CAMERA)
        faces = np.asarray(body.faces)
        tri = faces[rng.integers(0, len(faces), 50)]
        s = skinned_surface(body, 4, 2)
        rest = rest_vertices(body, beta, beta_h)
        verts, j_full = pose_vertices(body, rest, theta, jnp.zeros(3))
        verts = np.asarray(verts) @ MODEL_TO_CAMERA.T + np.asarray(trans)
        weights = np.asarray(body.skin_weights)
        corner = np.eye(3)[rng.integers(0, 3, 50)]
        smp = surface_samples(s, weights, tri, corner, max_influences=3)
        pts, joints = posed_samples(s, smp, beta, beta_h, theta, trans, cam)
        expect = verts[tri[np.arange(50), corner.argmax(1)]]
        np.testing.assert_allclose(pts, expect, atol=1e-9)
        np.testing.assert_allclose(joints, np.asarray(j_full) @ MODEL_TO_CAMERA.T + trans,
                                   atol=1e-9)
        bary = rng.dirichlet(np.ones(3), 50)
        pts, _ = posed_samples(s, surface_samples(s, weights, tri, bary, 3), beta, beta_h,
                               theta, trans, cam)
        inside = np.einsum("nk,nkc->nc", bary, verts[tri])
        assert np.abs(np.asarray(pts) - inside).max() < 0.01  # second order in triangle size


def test_jacobian_matches_finite_differences():
    with jax.enable_x64(True):
        body = chain_model(2)
        s = skinned_surface(body, 4, 2)
        faces = np.asarray(body.faces)
        smp = surface_samples(s, np.asarray(body.skin_weights), faces[:20], np.full((20, 3), 1 / 3))
        cam = jnp.asarray(MODEL_TO_CAMERA)

        def f(x):
            return posed_samples(s, smp, x[9:13], jnp.zeros(2), x[:9].reshape(3, 3),
                                 jnp.zeros(3), cam)[0].reshape(-1)

        x0 = jnp.asarray(np.random.default_rng(3).normal(size=13) * 0.3)
        jac = jax.jacfwd(f)(x0)
        eps = 1e-6
        fd = np.stack([(f(x0.at[i].add(eps)) - f(x0.at[i].add(-eps))) / (2 * eps)
                       for i in range(13)], axis=1)
        np.testing.assert_allclose(jac, fd, atol=1e-6)


def test_projected_point_jacobian_matches_autodiff():
    with jax.enable_x64(True):
        body = chain_model(4)
        s = skinned_surface(body, 4, 2)
        rng = np.random.default_rng(5)
        faces = np.asarray(body.faces)
        tri = faces[rng.integers(0, len(faces), 40)]
        smp = surface_samples(s, np.asarray(body.skin_weights), tri,
                              rng.dirichlet(np.ones(3), 40), max_influences=3)
        cam = jnp.asarray(MODEL_TO_CAMERA)
        beta, head = jnp.asarray(rng.normal(size=4)), jnp.asarray(rng.normal(size=2))
        theta = jnp.asarray(rng.normal(size=(3, 3)) * 0.5)
        trans = jnp.array([0.1, -0.2, 2.0])
        directions = jnp.asarray(rng.normal(size=(40, 3)))

        def projected(b, h, th):
            pts = posed_samples(s, smp, b, h, th, trans, cam)[0]
            return jnp.sum(directions * pts, axis=1)

        expect = jax.jacfwd(projected, argnums=(0, 1, 2))(beta, head, theta)
        got = projected_point_jacobian(s, smp, beta, head, theta, cam, directions)
        for e, g in zip(expect, got, strict=True):
            assert g.shape == e.shape
            np.testing.assert_allclose(g, e, atol=1e-10)
        free = jnp.array([0, 2])  # only some joints' rotations
        got = projected_point_jacobian(s, smp, beta, head, theta, cam, directions, free)
        np.testing.assert_allclose(got[2], expect[2][:, free], atol=1e-10)
        np.testing.assert_allclose(got[0], expect[0], atol=1e-10)
