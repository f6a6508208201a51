"""Forward functions of the body model on a toy tube built by code."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.model import (
    coarse_from_fine,
    pose_vertices,
    rest_joints,
    rest_vertices,
    vertex_normals,
)

from .conftest import SIDES, toy_body, toy_model

pytestmark = pytest.mark.unit


def test_zero_pose_gives_rest_shape(x64):
    body = toy_body()
    rest = rest_vertices(body, jnp.array([0.5, -1.0, 0.2, 0.0]), jnp.array([1.0, 0.0, -2.0]))
    verts, joints = pose_vertices(body, rest, jnp.zeros((3, 3)), jnp.zeros(3))
    np.testing.assert_allclose(verts, rest, atol=1e-12)
    np.testing.assert_allclose(joints, rest_joints(body, rest), atol=1e-12)


def test_translation_moves_everything(x64):
    body = toy_body()
    t = jnp.array([0.1, -0.2, 0.3])
    verts, joints = pose_vertices(body, body.template, jnp.zeros((3, 3)), t)
    np.testing.assert_allclose(verts - body.template, np.broadcast_to(t, verts.shape), atol=1e-12)
    np.testing.assert_allclose(joints[0], np.array([0, 0, 0]) + t, atol=1e-12)


def test_joint_rotation_moves_only_influenced_vertices(x64):
    body = toy_body()
    theta = jnp.zeros((3, 3)).at[2].set(jnp.array([0.0, 0.0, 0.7]))
    verts, joints = pose_vertices(body, body.template, theta, jnp.zeros(3))
    moved = np.linalg.norm(np.asarray(verts - body.template), axis=1) > 1e-9
    influenced = np.asarray(body.skin_weights[:, 2]) > 0
    assert influenced.any() and (~influenced).any()
    np.testing.assert_array_equal(moved, influenced)
    # the rotated joint's own position and its ancestors stay put
    np.testing.assert_allclose(joints, rest_joints(body, body.template), atol=1e-12)


def test_rotation_about_joint_rigidly_moves_fully_weighted_vertices(x64):
    body = toy_body()
    theta = jnp.zeros((3, 3)).at[1].set(jnp.array([0.0, 0.0, np.pi / 2]))
    verts, _ = pose_vertices(body, body.template, theta, jnp.zeros(3))
    tip = np.asarray(body.template[:, 1]) == 3.0  # weight 1 on joint 2, child of joint 1
    # a quarter turn about +Z through joint 1 (0, 1, 0): (x, y) -> (-(y - 1), x + 1)
    expect = np.asarray(body.template)[tip].copy()
    x, y = expect[:, 0].copy(), expect[:, 1].copy()
    expect[:, 0], expect[:, 1] = -(y - 1.0), x + 1.0
    np.testing.assert_allclose(np.asarray(verts)[tip], expect, atol=1e-12)


def test_joints_move_with_shape(x64):
    body = toy_body()
    beta = jnp.array([2.0, 0.0, -1.0, 0.5])
    rest = rest_vertices(body, beta)
    moved = rest_joints(body, rest) - rest_joints(body, body.template)
    expect = body.joint_regressor @ jnp.einsum("vck,k->vc", body.shape_dirs, beta)
    assert float(jnp.abs(moved).max()) > 1e-4
    np.testing.assert_allclose(moved, expect, atol=1e-12)


def test_fewer_components_and_offsets(x64):
    body = toy_body()
    offsets = jnp.full(body.template.shape, 0.01)
    a = rest_vertices(body, jnp.array([1.0, 2.0]), offsets=offsets)
    b = rest_vertices(body, jnp.array([1.0, 2.0, 0.0, 0.0])) + offsets
    np.testing.assert_allclose(a, b, atol=1e-12)


def _forward(body, params):
    beta, theta, trans = params[:4], params[4:13].reshape(3, 3), params[13:16]
    verts, joints = pose_vertices(body, rest_vertices(body, beta), theta, trans)
    return jnp.concatenate([verts.reshape(-1), joints.reshape(-1)])


@pytest.mark.parametrize("at_zero", [True, False])
def test_jacobians_agree_with_finite_differences(x64, at_zero):
    body = toy_body()
    rng = np.random.default_rng(1)
    params = np.zeros(16) if at_zero else rng.normal(0, 0.5, 16)
    f = jax.jit(lambda p: _forward(body, p))
    jf = jax.jacfwd(f)(jnp.asarray(params))
    jr = jax.jacrev(f)(jnp.asarray(params))
    eps = 1e-6
    fd = np.stack([(f(params + eps * e) - f(params - eps * e)) / (2 * eps)
                   for e in np.eye(16)], axis=1)
    assert np.all(np.isfinite(jf)) and np.all(np.isfinite(jr))
    np.testing.assert_allclose(jf, fd, atol=1e-7)
    np.testing.assert_allclose(jr, jf, atol=1e-12)


def test_vmap_over_frames_matches_loop(x64):
    body = toy_body()
    thetas = jnp.asarray(np.random.default_rng(2).normal(0, 0.4, (5, 3, 3)))
    trans = jnp.zeros((5, 3))
    batched = jax.vmap(lambda th, t: pose_vertices(body, body.template, th, t))(thetas, trans)
    for i in range(5):
        v, j = pose_vertices(body, body.template, thetas[i], trans[i])
        np.testing.assert_allclose(batched[0][i], v, atol=1e-12)
        np.testing.assert_allclose(batched[1][i], j, atol=1e-12)


def test_float32_by_default():
    body = toy_body(jnp.float32)
    verts, joints = jax.jit(pose_vertices)(body, body.template, jnp.zeros((3, 3), jnp.float32),
                                           jnp.zeros(3, jnp.float32))
    assert verts.dtype == jnp.float32 and joints.dtype == jnp.float32


def test_with_dtype_casts_floats_only():
    body = toy_body(jnp.float32).with_dtype(jnp.float16)
    assert body.template.dtype == jnp.float16 and body.faces.dtype == jnp.int32


def test_vertex_normals_point_outward_and_are_unit(x64):
    body = toy_body()
    n = np.asarray(vertex_normals(body.template, body.faces))
    v = np.asarray(body.template)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    middle = (v[:, 1] > 0.1) & (v[:, 1] < 2.9)
    radial = v[middle] * np.array([1.0, 0.0, 1.0])
    cos = (n[middle] * radial).sum(1) / np.linalg.norm(radial, axis=1)
    assert cos.min() > 0.99


def test_coarse_from_fine_maps_shapes_and_batches(x64):
    model = toy_model()
    beta = jnp.array([1.0, -0.5, 0.3, 2.0])
    fine = rest_vertices(model.fine, beta)
    coarse = rest_vertices(model.coarse, beta)
    np.testing.assert_allclose(coarse_from_fine(model, fine), coarse, atol=1e-12)
    stacked = jnp.stack([fine, model.fine.template])
    out = coarse_from_fine(model, stacked)
    assert out.shape == (2,) + coarse.shape
    np.testing.assert_allclose(out[1], model.coarse.template, atol=1e-12)


def test_model_is_a_pytree_usable_under_jit(x64):
    model = toy_model()
    f = jax.jit(lambda m, v: coarse_from_fine(m, v))
    np.testing.assert_allclose(f(model, model.fine.template), model.coarse.template, atol=1e-12)


def test_sparse_regressor_copy_gives_the_same_joints(x64):
    from delta_core.model import with_sparse_weights

    body = toy_body()
    sparse = with_sparse_weights(body)
    assert sparse.regressor_index.shape[1] == SIDES
    rest = rest_vertices(body, jnp.array([1.0, -1.0, 0.5, 0.2]))
    np.testing.assert_allclose(rest_joints(sparse, rest), rest_joints(body, rest), atol=1e-12)
    theta = jnp.asarray(np.random.default_rng(4).normal(0, 0.3, (3, 3)))
    for a, b in zip(pose_vertices(sparse, rest, theta, jnp.zeros(3)),
                    pose_vertices(body, rest, theta, jnp.zeros(3)), strict=True):
        np.testing.assert_allclose(a, b, atol=1e-12)
