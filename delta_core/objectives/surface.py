"""Posed model surface points at correspondences, evaluated without posing the whole mesh.

A correspondence is a triangle (three vertex ids) and barycentric weights. Only the 3·N
vertices involved are shaped and skinned (with each vertex's strongest ``M`` skin weights), so
the cost of a residual and of its Jacobian scales with the number of data points, not with the
mesh resolution. Joints follow the shape linearly (the regressor is folded into
``joint_dirs``). Model frame as in :mod:`delta_core.model.body`; ``camera_rotation`` maps it
into the depth camera's frame (x right, y down, z forward).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.model.body import BodyModel, _global_transforms
from delta_core.model.rotation import axis_angle_to_matrix

#: Model (+Y up, facing +Z) to depth camera (y down, z forward): a person upright facing the
#: sensor has ``theta[0] = 0``.
MODEL_TO_CAMERA = np.diag([1.0, -1.0, -1.0])


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SkinnedSurface:
    """Per-resolution arrays for :func:`surface_points`.

    template (V,3); shape_dirs (V,3,K); head_dirs (V,3,Kh); joint_template (J,3); joint_dirs
    (J,3,K); joint_head_dirs (J,3,Kh); weight_ids / weight_vals (V,M) the M strongest skin
    weights per vertex, renormalised; parents (J,) static.
    """

    template: jax.Array
    shape_dirs: jax.Array
    head_dirs: jax.Array
    joint_template: jax.Array
    joint_dirs: jax.Array
    joint_head_dirs: jax.Array
    weight_ids: jax.Array
    weight_vals: jax.Array
    parents: tuple[int, ...] = field(metadata=dict(static=True))


def skinned_surface(body: BodyModel, n_shape: int, n_head: int,
                    max_influences: int = 8) -> SkinnedSurface:
    """Precompute a :class:`SkinnedSurface` using the first ``n_shape`` body and ``n_head``
    head components (numpy, once per model and resolution; keeps the body's float dtype)."""
    w = np.asarray(body.skin_weights)
    m = min(max_influences, w.shape[1])
    ids = np.argsort(-w, axis=1)[:, :m]
    vals = np.take_along_axis(w, ids, axis=1)
    vals = vals / vals.sum(axis=1, keepdims=True)
    reg = np.asarray(body.joint_regressor)
    sd = np.asarray(body.shape_dirs)[..., :n_shape]
    hd = np.asarray(body.head_dirs)[..., :n_head]
    f32 = body.template.dtype
    return SkinnedSurface(
        template=jnp.asarray(body.template, f32), shape_dirs=jnp.asarray(sd, f32),
        head_dirs=jnp.asarray(hd, f32),
        joint_template=jnp.asarray(reg @ np.asarray(body.template), f32),
        joint_dirs=jnp.asarray(np.einsum("jv,vck->jck", reg, sd), f32),
        joint_head_dirs=jnp.asarray(np.einsum("jv,vck->jck", reg, hd), f32),
        weight_ids=jnp.asarray(ids, jnp.int32), weight_vals=jnp.asarray(vals, f32),
        parents=tuple(body.parents))


def rest_joints_of(s: SkinnedSurface, beta: jax.Array, beta_head: jax.Array) -> jax.Array:
    """Rest joints (J,3) of shape ``beta (K,)``, ``beta_head (Kh,)``."""
    return (s.joint_template + jnp.einsum("jck,k->jc", s.joint_dirs, beta)
            + jnp.einsum("jck,k->jc", s.joint_head_dirs, beta_head))


def surface_points(s: SkinnedSurface, beta: jax.Array, beta_head: jax.Array, theta: jax.Array,
                   trans: jax.Array, vertex_ids: jax.Array, bary: jax.Array,
                   camera_rotation: jax.Array) -> tuple[jax.Array, jax.Array, jax.Array]:
    """Posed surface points in the camera frame.

    beta (K,), beta_head (Kh,), theta (J,3) axis-angles, trans (3,) camera-frame translation,
    vertex_ids (N,3), bary (N,3), camera_rotation (3,3) -> points (N,3), unit triangle
    normals (N,3), posed joints (J,3), all in the camera frame, metres.
    """
    ids = vertex_ids.reshape(-1)
    rest = (s.template[ids] + jnp.einsum("nck,k->nc", s.shape_dirs[ids], beta)
            + jnp.einsum("nck,k->nc", s.head_dirs[ids], beta_head))          # (3N,3)
    joints = rest_joints_of(s, beta, beta_head)
    g_rot, g_pos = _global_transforms(s.parents, axis_angle_to_matrix(theta), joints)
    g_trans = g_pos - jnp.einsum("jab,jb->ja", g_rot, joints)
    w_ids, w = s.weight_ids[ids], s.weight_vals[ids]                          # (3N,M)
    rot = jnp.einsum("nm,nmab->nab", w, g_rot[w_ids])
    tr = jnp.einsum("nm,nma->na", w, g_trans[w_ids])
    posed = (jnp.einsum("nab,nb->na", rot, rest) + tr) @ camera_rotation.T + trans
    tri = posed.reshape(-1, 3, 3)
    points = jnp.einsum("nk,nkc->nc", bary, tri)
    n = jnp.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n2 = jnp.sum(n * n, axis=-1, keepdims=True)
    normals = n * jax.lax.rsqrt(jnp.where(n2 > 1e-20, n2, 1.0))
    return points, normals, g_pos @ camera_rotation.T + trans
