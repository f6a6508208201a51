"""The Delta body model as JAX pytrees: shape (PCA vertex offsets), pose (linear blend skinning).

Frames and units: metres, +Y up, the body facing +Z, feet on ``y = 0`` in the mean rest shape,
rest pose = MakeHuman's A-pose. Unlike the paper's SCAPE-style triangle deformations, the
shape space here is one of *vertex offsets* from a mean, posed by skinning (like SMPL).

Pose convention (SMPL-like): ``theta[j]`` is the axis-angle rotation of joint ``j`` relative to
its parent, expressed in the rest frame's axes (every rest joint frame is world-aligned), with
``theta[0]`` the global orientation about the root joint; ``trans (3,)`` is added last.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, fields, replace

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.model.rotation import axis_angle_to_matrix


class StaticDict(dict):
    """A ``dict`` that hashes by its JSON form, so it can be static pytree metadata."""

    def __hash__(self) -> int:  # type: ignore[override]
        return hash(json.dumps(self, sort_keys=True, default=str))


def _static(**kw):
    return field(metadata=dict(static=True), **kw)


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class BodyModel:
    """One sex at one resolution. ``V`` vertices, ``F`` triangles, ``J`` joints.

    template (V,3) mean rest shape; shape_dirs (V,3,K) body PCA components already scaled by
    shape_std (K,) metres, so ``beta ~ N(0, I)``; head_dirs (V,3,Kh) / head_std (Kh,) the
    head-only space, same convention; faces (F,3) int32; skin_weights (V,J) rows summing to 1;
    joint_regressor (J,V) rows summing to 1; parents (J,) static, ``parents[j] < j``, root -1.

    Optional sparse copy, filled by :func:`with_sparse_weights` (``load_model`` does) and then
    used by :func:`rest_joints` for speed: regressor_index/regressor_values (J,R) the nonzero
    regressor weights per joint (zero-padded). Skinning stays dense: a (V,J) matmul is faster
    on the CPU than gathering the few nonzero weights per vertex.
    """

    template: jax.Array
    shape_dirs: jax.Array
    shape_std: jax.Array
    head_dirs: jax.Array
    head_std: jax.Array
    faces: jax.Array
    skin_weights: jax.Array
    joint_regressor: jax.Array
    parents: tuple[int, ...] = _static()
    regressor_index: jax.Array | None = None
    regressor_values: jax.Array | None = None

    def with_dtype(self, dtype) -> BodyModel:
        """The same model with its float arrays cast to ``dtype`` (e.g. ``jnp.float64``)."""
        ints = ("faces", "parents", "regressor_index")
        return replace(self, **{f.name: getattr(self, f.name).astype(dtype) for f in fields(self)
                                if f.name not in ints and getattr(self, f.name) is not None})


def _row_sparse(dense: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nonzeros of each row of ``dense (N,M)`` as zero-padded ``(N,S)`` index and value arrays."""
    nonzero = dense != 0
    width = max(int(nonzero.sum(axis=1).max()), 1)
    order = np.argsort(~nonzero, axis=1, kind="stable")[:, :width]
    values = np.take_along_axis(dense, order, axis=1) * np.take_along_axis(nonzero, order, 1)
    return order.astype(np.int32), values


def with_sparse_weights(body: BodyModel) -> BodyModel:
    """``body`` with the sparse copy of its joint regressor filled in."""
    r_idx, r_val = _row_sparse(np.asarray(body.joint_regressor))
    return replace(body, regressor_index=jnp.asarray(r_idx),
                   regressor_values=jnp.asarray(r_val, body.template.dtype))


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class PosePrior:
    """Gaussian over the axis-angles of the joints ``joint_index`` (all but the root).

    mean (D,) with ``D = 3 * len(joint_index)`` (joint-major, x/y/z); precision_cholesky (D,D)
    lower ``L`` with precision ``L @ L.T``; lower/upper (D,) joint limits in radians per
    axis-angle component (the data's range, widened; wide where data are thin).
    """

    mean: jax.Array
    precision_cholesky: jax.Array
    lower: jax.Array
    upper: jax.Array
    joint_index: tuple[int, ...] = _static()


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class DeltaModel:
    """Both resolutions of one sex, their mapping, UVs, head region and pose prior.

    coarse_idx (Vc,3) int32 fine vertex ids and coarse_bary (Vc,3) barycentric weights embed
    each coarse vertex in the fine surface; uvs (Vt,2) with uv_faces (F,3) are the fine UV
    layout (OpenGL convention: v up, origin bottom-left; seams split uv points, not vertices);
    head_mask (Vf,) bool the fine head region; joint_names are cmu_mb bone names (a joint is
    the head of its bone), in the order of the models' joints.
    """

    fine: BodyModel
    coarse: BodyModel
    coarse_idx: jax.Array
    coarse_bary: jax.Array
    uvs: jax.Array
    uv_faces: jax.Array
    head_mask: jax.Array
    pose_prior: PosePrior
    sex: str = _static()
    joint_names: tuple[str, ...] = _static()
    meta: StaticDict = _static(default_factory=StaticDict)


def rest_vertices(body: BodyModel, beta: jax.Array, beta_head: jax.Array | None = None,
                  offsets: jax.Array | None = None) -> jax.Array:
    """Shaped rest vertices (V,3) from ``beta (K',)``, ``beta_head (Kh',)`` (the first K'/Kh'
    components are used) and a free per-vertex ``offsets (V,3)`` field, metres."""
    k = beta.shape[-1]
    verts = body.template + jnp.einsum("vck,k->vc", body.shape_dirs[..., :k], beta)
    if beta_head is not None:
        kh = beta_head.shape[-1]
        verts = verts + jnp.einsum("vck,k->vc", body.head_dirs[..., :kh], beta_head)
    if offsets is not None:
        verts = verts + offsets
    return verts


def rest_joints(body: BodyModel, rest: jax.Array) -> jax.Array:
    """Rest joint positions (J,3) regressed from rest vertices ``rest (V,3)``."""
    if body.regressor_index is None:
        return body.joint_regressor @ rest
    return jnp.einsum("jr,jrc->jc", body.regressor_values, rest[body.regressor_index])


def global_transforms(parents: tuple[int, ...], rot: jax.Array,
                      joints: jax.Array) -> tuple[jax.Array, jax.Array]:
    """World rotations (J,3,3) and posed joint positions (J,3) along the kinematic chain.

    Pointer jumping: each step composes every joint's transform with that of its current
    ancestor pointer and doubles the pointer, so ``log2(depth)`` batched steps replace a
    sequential walk over the joints (a few large ops instead of many tiny ones)."""
    n = len(parents)
    par = np.array([p if p >= 0 else n for p in parents])  # n: an identity sentinel
    offsets = joints - joints[np.where(par < n, par, 0)] * (par < n)[:, None]
    g_rot = jnp.concatenate([rot, jnp.eye(3, dtype=rot.dtype)[None]])
    g_pos = jnp.concatenate([offsets, jnp.zeros((1, 3), joints.dtype)])
    pointer = np.append(par, n)
    while np.any(pointer[:n] < n):
        r_anc = g_rot[pointer]
        g_pos = jnp.einsum("jab,jb->ja", r_anc, g_pos) + g_pos[pointer]
        g_rot = r_anc @ g_rot
        pointer = pointer[pointer]
    return g_rot[:n], g_pos[:n]


def pose_vertices(body: BodyModel, rest: jax.Array, theta: jax.Array,
                  trans: jax.Array) -> tuple[jax.Array, jax.Array]:
    """Linear blend skinning: ``rest (V,3)``, ``theta (J,3)`` axis-angles, ``trans (3,)`` ->
    posed vertices (V,3) and posed joints (J,3), metres."""
    joints = rest_joints(body, rest)
    g_rot, g_pos = global_transforms(body.parents, axis_angle_to_matrix(theta), joints)
    g_trans = g_pos - jnp.einsum("jab,jb->ja", g_rot, joints)
    per_joint = jnp.concatenate([g_rot.reshape(-1, 9), g_trans], axis=1)  # (J,12)
    blend = per_joint.T @ body.skin_weights.T  # (12,V); this layout is the fast one on CPU
    x, y, z = rest[:, 0], rest[:, 1], rest[:, 2]
    verts = jnp.stack([blend[3 * a] * x + blend[3 * a + 1] * y + blend[3 * a + 2] * z
                       + blend[9 + a] for a in range(3)], axis=1)
    return verts + trans, g_pos + trans


def vertex_normals(verts: jax.Array, faces: jax.Array) -> jax.Array:
    """Unit, area-weighted vertex normals (V,3) of ``verts (V,3)`` with ``faces (F,3)``
    (counter-clockwise = outward). Isolated vertices get a zero normal."""
    tri = verts[faces]
    face_n = jnp.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # 2 * area * unit normal
    acc = jnp.zeros_like(verts)
    for k in range(3):
        acc = acc.at[faces[:, k]].add(face_n)
    norm2 = jnp.sum(acc * acc, axis=-1, keepdims=True)
    ok = norm2 > 1e-30
    return jnp.where(ok, acc / jnp.sqrt(jnp.where(ok, norm2, 1.0)), 0.0)


def coarse_from_fine(model: DeltaModel, fine_verts: jax.Array) -> jax.Array:
    """Map fine vertices ``(...,Vf,3)`` to their coarse twins ``(...,Vc,3)``."""
    picked = fine_verts[..., model.coarse_idx, :]  # (...,Vc,3,3)
    return jnp.einsum("...vkc,vk->...vc", picked, model.coarse_bary.astype(fine_verts.dtype))
