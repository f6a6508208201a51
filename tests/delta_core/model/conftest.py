"""A toy body built by code: a vertical tube with a three-joint chain, and x64 for gradients."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from delta_core.model import BodyModel, DeltaModel, PosePrior

RINGS, SIDES = 13, 8  # tube from y=0 to y=3, rings every 0.25


def toy_body(dtype=jnp.float64, k: int = 4, kh: int = 3, seed: int = 0) -> BodyModel:
    """Tube of radius 0.2 along +Y; joints at y = 0, 1, 2 (chain 0 -> 1 -> 2); smooth weights."""
    rng = np.random.default_rng(seed)
    ang = np.arange(SIDES) * 2 * np.pi / SIDES
    ys = np.linspace(0.0, 3.0, RINGS)
    verts = np.array([[0.2 * np.cos(a), y, 0.2 * np.sin(a)] for y in ys for a in ang])
    faces = []
    for r in range(RINGS - 1):
        for s in range(SIDES):
            a, b = r * SIDES + s, r * SIDES + (s + 1) % SIDES
            faces += [[a, a + SIDES, b], [b, a + SIDES, b + SIDES]]
    centres = np.array([0.0, 1.0, 2.0])
    y = verts[:, 1]
    w = np.stack([np.clip(1.0 - y, 0, 1), np.clip(1 - np.abs(y - 1.5), 0, 1),
                  np.clip(y - 2.0, 0, 1)], 1)
    w[(y > 1.0) & (y < 1.5), 0] = 0.0
    w = w / w.sum(1, keepdims=True)
    reg = np.zeros((3, len(verts)))
    for j, c in enumerate(centres):
        ring = np.flatnonzero(np.isclose(y, c))
        reg[j, ring] = 1.0 / len(ring)
    dirs = rng.normal(0, 0.01, (len(verts), 3, k))
    head = np.where((y > 2.5)[:, None, None], rng.normal(0, 0.005, (len(verts), 3, kh)), 0.0)
    return BodyModel(
        template=jnp.asarray(verts, dtype), shape_dirs=jnp.asarray(dirs, dtype),
        shape_std=jnp.ones(k, dtype), head_dirs=jnp.asarray(head, dtype),
        head_std=jnp.ones(kh, dtype), faces=jnp.asarray(faces, jnp.int32),
        skin_weights=jnp.asarray(w, dtype), joint_regressor=jnp.asarray(reg, dtype),
        parents=(-1, 0, 1))


def toy_model(dtype=jnp.float64) -> DeltaModel:
    """Fine = the toy tube; coarse = every other ring, embedded exactly (bary 1 on a vertex,
    or halfway between two)."""
    fine = toy_body(dtype)
    keep = np.arange(0, RINGS, 2)
    idx = np.array([[r * SIDES + s, r * SIDES + (s + 1) % SIDES, r * SIDES + s]
                    for r in keep for s in range(SIDES)], dtype=np.int32)
    bary = np.tile([0.5, 0.5, 0.0], (len(idx), 1))
    coarse = BodyModel(**{f: getattr(fine, f) for f in ("shape_std", "head_std", "parents")},
                       template=jnp.einsum("vkc,vk->vc", fine.template[idx], bary),
                       shape_dirs=jnp.einsum("vkcn,vk->vcn", fine.shape_dirs[idx], bary),
                       head_dirs=jnp.einsum("vkcn,vk->vcn", fine.head_dirs[idx], bary),
                       faces=jnp.zeros((0, 3), jnp.int32),
                       skin_weights=jnp.einsum("vkj,vk->vj", fine.skin_weights[idx], bary),
                       joint_regressor=jnp.ones((3, len(idx)), dtype) / len(idx))
    d = 6
    prior = PosePrior(mean=jnp.linspace(-0.1, 0.1, d, dtype=dtype),
                      precision_cholesky=jnp.asarray(np.tril(np.eye(d) * 2 + 0.1), dtype),
                      lower=-jnp.ones(d, dtype), upper=jnp.ones(d, dtype), joint_index=(1, 2))
    return DeltaModel(fine=fine, coarse=coarse, coarse_idx=jnp.asarray(idx),
                      coarse_bary=jnp.asarray(bary, dtype), uvs=jnp.zeros((4, 2), jnp.float32),
                      uv_faces=jnp.zeros((0, 3), jnp.int32),
                      head_mask=jnp.asarray(fine.template[:, 1] > 2.5), pose_prior=prior,
                      sex="female", joint_names=("Root", "Mid", "Tip"))
