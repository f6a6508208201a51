"""Posed model surface points at correspondences, evaluated without posing the whole mesh,
and the Jacobian of their projections.

A correspondence is a triangle (three vertex ids) and barycentric weights. Template, shape
components and skin weights are interpolated at the point once per correspondence round
(outside the jit); inside, only those N points are shaped and skinned (with their ``M``
strongest weights), so a residual and its Jacobian cost O(N), not O(mesh). At a vertex this is
exact linear blend skinning; inside a triangle it blends the weights instead of the skinned
corners, a second-order difference. Joints follow the shape linearly (the regressor is folded into
``joint_dirs``). :func:`projected_point_jacobian` differentiates the points through the
chain rule, forward-mode autodiff only over the joints' transforms (J × 12 numbers): a point
depends on the pose only through the transforms of its few joints, so this costs a fraction
of forward-mode over all N points. Model frame as in :mod:`delta_core.model.body`;
``camera_rotation`` maps it into the depth camera's frame (x right, y down, z forward).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.model.body import BodyModel, global_transforms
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
    parents: tuple[int, ...] = field(metadata=dict(static=True))


def skinned_surface(body: BodyModel, n_shape: int, n_head: int,
                    offsets: np.ndarray | None = None) -> SkinnedSurface:
    """Precompute a :class:`SkinnedSurface` using the first ``n_shape`` body and ``n_head``
    head components (numpy, once per model and resolution; keeps the body's float dtype).
    ``offsets (V,3)``: a personalised rest-shape field added to the template (the joints
    follow it through the regressor)."""
    reg = np.asarray(body.joint_regressor)
    sd = np.asarray(body.shape_dirs)[..., :n_shape]
    hd = np.asarray(body.head_dirs)[..., :n_head]
    f32 = body.template.dtype
    template = np.asarray(body.template) + (0.0 if offsets is None else np.asarray(offsets))
    return SkinnedSurface(
        template=jnp.asarray(template, f32), shape_dirs=jnp.asarray(sd, f32),
        head_dirs=jnp.asarray(hd, f32),
        joint_template=jnp.asarray(reg @ template, f32),
        joint_dirs=jnp.asarray(np.einsum("jv,vck->jck", reg, sd), f32),
        joint_head_dirs=jnp.asarray(np.einsum("jv,vck->jck", reg, hd), f32),
        parents=tuple(body.parents))


def rest_joints_of(s: SkinnedSurface, beta: jax.Array, beta_head: jax.Array) -> jax.Array:
    """Rest joints (J,3) of shape ``beta (K,)``, ``beta_head (Kh,)``."""
    return (s.joint_template + jnp.einsum("jck,k->jc", s.joint_dirs, beta)
            + jnp.einsum("jck,k->jc", s.joint_head_dirs, beta_head))


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SurfaceSamples:
    """Model surface points at correspondences, in the rest pose, linear in the shape.

    rest (N,3) template positions; dirs (N,3,K) and head_dirs (N,3,Kh) their shape
    components; weight_ids / weight_vals (N,M) skin weights; all interpolated barycentrically
    from the triangle's vertices. The rest point of shape β is ``rest + dirs·β + head_dirs·β_h``.
    """

    rest: jax.Array
    dirs: jax.Array
    head_dirs: jax.Array
    weight_ids: jax.Array
    weight_vals: jax.Array


def surface_samples(s: SkinnedSurface, body_weights: np.ndarray, vertex_ids: np.ndarray,
                    bary: np.ndarray, max_influences: int = 4) -> SurfaceSamples:
    """Interpolate the model at triangles ``vertex_ids (N,3)`` with ``bary (N,3)`` (numpy,
    outside the jit); ``body_weights (V,J)`` the dense skin weights; the ``max_influences``
    strongest interpolated weights are kept, renormalised."""
    b = bary[..., None]
    rest = (np.asarray(s.template)[vertex_ids] * b).sum(1)
    dirs = np.einsum("nk,nkcq->ncq", bary,
                     np.asarray(s.shape_dirs)[vertex_ids])
    head = np.einsum("nk,nkcq->ncq", bary, np.asarray(s.head_dirs)[vertex_ids])
    w = np.einsum("nk,nkj->nj", bary, body_weights[vertex_ids])
    m = min(max_influences, w.shape[1])
    ids = np.argpartition(-w, m - 1, axis=1)[:, :m]
    vals = np.take_along_axis(w, ids, axis=1)
    vals = vals / np.maximum(vals.sum(axis=1, keepdims=True), 1e-12)
    dt = s.template.dtype
    return SurfaceSamples(jnp.asarray(rest, dt), jnp.asarray(dirs, dt), jnp.asarray(head, dt),
                          jnp.asarray(ids, jnp.int32), jnp.asarray(vals, dt))


def joint_transforms(s: SkinnedSurface, beta: jax.Array, beta_head: jax.Array,
                     theta: jax.Array) -> jax.Array:
    """The skinning transforms (J, 12) of each joint, rotation row-major then translation:
    a rest point ``x`` moved by joint j alone goes to ``R_j x + t_j`` (model frame)."""
    joints = rest_joints_of(s, beta, beta_head)
    g_rot, g_pos = global_transforms(s.parents, axis_angle_to_matrix(theta), joints)
    g_trans = g_pos - jnp.einsum("jab,jb->ja", g_rot, joints)
    return jnp.concatenate([g_rot.reshape(-1, 9), g_trans], axis=1)


def projected_point_jacobian(s: SkinnedSurface, samples: SurfaceSamples, beta: jax.Array,
                             beta_head: jax.Array, theta: jax.Array,
                             camera_rotation: jax.Array, directions: jax.Array,
                             free: jax.Array | None = None
                             ) -> tuple[jax.Array, jax.Array, jax.Array]:
    """Jacobian of ``directions[n] · posed_n`` (``directions (N,3)`` in the camera frame,
    ``posed`` as :func:`posed_samples`) with respect to ``beta (K,)``, ``beta_head (Kh,)`` and
    the rotations of the joints ``free (Jf,)`` (default all) of ``theta (J,3)``: (N,K),
    (N,Kh), (N,Jf,3). With respect to the translation it is ``directions`` itself.

    Chain rule: ``posed_n = C Σ_m w_nm (R_m x_n + t_m) + trans``. With ``a_n = Cᵀ d_n`` the
    derivative of ``d_n · posed_n`` by joint j's transform is ``w_nj [a_n ⊗ x_n, a_n]``, by the
    rest point ``x_n`` it is ``(Σ_m w_nm R_m)ᵀ a_n``; the transforms' own Jacobian (J × 12 by
    K + Kh + 3J) comes from forward-mode autodiff."""
    n = samples.rest.shape[0]
    n_joints = len(s.parents)
    free = jnp.arange(n_joints) if free is None else free

    def transforms(b: jax.Array, h: jax.Array, theta_free: jax.Array) -> jax.Array:
        return joint_transforms(s, b, h, theta.at[free].set(theta_free))

    g = joint_transforms(s, beta, beta_head, theta)
    dg_beta, dg_head, dg_theta = jax.jacfwd(transforms, argnums=(0, 1, 2))(
        beta, beta_head, theta[free])
    rest = (samples.rest + jnp.einsum("nck,k->nc", samples.dirs, beta)
            + jnp.einsum("nck,k->nc", samples.head_dirs, beta_head))
    a = directions @ camera_rotation                                   # (N,3) model frame
    a12 = jnp.concatenate([(a[:, :, None] * rest[:, None, :]).reshape(n, 9), a], axis=1)
    per_joint = jnp.zeros((n, n_joints, 12), a.dtype).at[
        jnp.arange(n)[:, None], samples.weight_ids].add(
        samples.weight_vals[..., None] * a12[:, None, :]).reshape(n, n_joints * 12)
    j_beta = per_joint @ dg_beta.reshape(n_joints * 12, -1)
    j_head = per_joint @ dg_head.reshape(n_joints * 12, -1)
    j_theta = (per_joint @ dg_theta.reshape(n_joints * 12, -1)).reshape(n, -1, 3)
    rot = jnp.einsum("nm,nmab->nab", samples.weight_vals,
                     g[:, :9].reshape(n_joints, 3, 3)[samples.weight_ids])
    by_rest = jnp.einsum("na,nab->nb", a, rot)                          # d(d·posed)/dx_n
    j_beta = j_beta + jnp.einsum("nc,nck->nk", by_rest, samples.dirs)
    j_head = j_head + jnp.einsum("nc,nck->nk", by_rest, samples.head_dirs)
    return j_beta, j_head, j_theta


def posed_samples(s: SkinnedSurface, samples: SurfaceSamples, beta: jax.Array,
                  beta_head: jax.Array, theta: jax.Array, trans: jax.Array,
                  camera_rotation: jax.Array) -> tuple[jax.Array, jax.Array]:
    """Posed sample points (N,3) and posed joints (J,3) in the camera frame, metres.

    beta (K,), beta_head (Kh,), theta (J,3) axis-angles, trans (3,) camera-frame
    translation, camera_rotation (3,3) model-to-camera rotation.
    """
    rest = (samples.rest + jnp.einsum("nck,k->nc", samples.dirs, beta)
            + jnp.einsum("nck,k->nc", samples.head_dirs, beta_head))
    joints = rest_joints_of(s, beta, beta_head)
    g_rot, g_pos = global_transforms(s.parents, axis_angle_to_matrix(theta), joints)
    g_trans = g_pos - jnp.einsum("jab,jb->ja", g_rot, joints)
    w = samples.weight_vals
    rot = jnp.einsum("nm,nmab->nab", w, g_rot[samples.weight_ids])
    tr = jnp.einsum("nm,nma->na", w, g_trans[samples.weight_ids])
    posed = (jnp.einsum("nab,nb->na", rot, rest) + tr) @ camera_rotation.T + trans
    return posed, g_pos @ camera_rotation.T + trans
