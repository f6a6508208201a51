"""Build a :class:`DeltaModel` from parsed MakeHuman sources (numpy; no file I/O).

Steps: sample adults in the phenotype space (macro + local targets), ground every body on
``y = 0``, PCA of the vertex offsets computed in target space (samples are ``W @ T``, so the
covariance is ``T.T @ cov(W) @ T`` and never needs the samples), a head-only PCA, a sparse
joint regressor fitted to the rig's joint definitions over the samples, and a quadric-decimated
coarse resolution embedded barycentrically in the fine surface.
"""

from __future__ import annotations

from dataclasses import dataclass

import jax
import jax.numpy as jnp
import numpy as np
from scipy import sparse

from delta_core.model import phenotype

BODY_COMPONENTS = 20
COARSE_COMPONENTS = 10
HEAD_COMPONENTS = 20
COARSE_TRIANGLES = 1800  # ~900 vertices
BODY_SIGMA = 0.3  # local body sliders, N(0, sigma)
FACE_SIGMA = 0.4  # local face sliders
REGRESSOR_SUPPORT = 500  # vertices per joint in the fine joint regressor
COARSE_SUPPORT = 60
REGRESSOR_SAMPLES = 400


@dataclass(frozen=True)
class BuildConfig:
    """What a build samples: per sex ``n_train`` PCA bodies, ``n_test`` held-out ones,
    ``n_head`` face variations; ``seed`` makes the build reproducible."""

    n_train: int = 2000
    n_test: int = 200
    n_head: int = 2000
    seed: int = 0


@dataclass(frozen=True)
class ShapeSpace:
    """PCA of offsets: ``mean (M,)``, orthonormal ``basis (M,K)``, ``var (K,)`` m², and the
    fraction of variance each component explains ``explained (K,)``."""

    mean: np.ndarray
    basis: np.ndarray
    var: np.ndarray
    explained: np.ndarray


def bone_order(rig: dict[str, dict]) -> tuple[tuple[str, ...], tuple[int, ...]]:
    """Bones in repeated passes over the sorted names, each pass taking every bone whose parent
    is already taken (the order of the fixtures' ``frames.json``); returns (names, parents)."""
    order: list[str] = []
    left = sorted(rig)
    while left:
        taken, before = set(order), len(order)
        for name in left:
            if not rig[name]["parent"] or rig[name]["parent"] in taken:
                order.append(name)
                taken.add(name)
        if len(order) == before:
            raise ValueError("rig has bones whose parents are missing")
        left = [n for n in left if n not in taken]
    index = {n: k for k, n in enumerate(order)}
    parents = tuple(index[rig[n]["parent"]] if rig[n]["parent"] else -1 for n in order)
    return tuple(order), parents


def joint_selector(rig: dict[str, dict], names: tuple[str, ...], groups: dict[str, np.ndarray],
                   end: str = "head") -> list[np.ndarray]:
    """Per bone, the base-mesh vertices whose mean is its ``end`` (MakeHuman's CUBE/MEAN)."""
    out = []
    for name in names:
        spec = rig[name][end]
        if spec["strategy"] == "CUBE":
            out.append(groups[spec["cube_name"]])
        elif spec["strategy"] == "MEAN":
            out.append(np.asarray(spec["vertex_indices"], dtype=np.int64))
        else:
            raise ValueError(f"bone {name}: unsupported joint strategy {spec['strategy']}")
    return out


@dataclass(frozen=True)
class Targets:
    """Target offsets ``(T, M)`` (metres; M = 3 x vertices) as a dense block of the first ``Td``
    targets (the macro targets touch every vertex) and a sparse CSR block of the rest (local
    targets touch a few hundred vertices)."""

    dense: np.ndarray
    sparse: sparse.csr_array

    @property
    def n_dense(self) -> int:
        return self.dense.shape[0]

    def combine(self, weights: np.ndarray) -> np.ndarray:
        """``weights (N,T) @ targets`` -> ``(N,M)``."""
        nd = self.n_dense
        return weights[:, :nd] @ self.dense + (self.sparse.T @ weights[:, nd:].T).T

    def transpose_apply(self, m: np.ndarray) -> np.ndarray:
        """``targets.T @ m (T,k)`` -> ``(M,k)``."""
        nd = self.n_dense
        return self.dense.T @ m[:nd] + self.sparse.T @ m[nd:]

    def gram(self) -> np.ndarray:
        """``targets @ targets.T`` -> ``(T,T)``."""
        dd = self.dense @ self.dense.T
        sd = np.asarray(self.sparse @ self.dense.T)
        ss = (self.sparse @ self.sparse.T).toarray()
        return np.block([[dd, sd.T], [sd, ss]])

    def columns(self, cols: np.ndarray | slice, scale: np.ndarray | None = None) -> Targets:
        """The columns ``cols`` only, optionally multiplied by ``scale`` per column."""
        dense, sp = self.dense[:, cols], self.sparse[:, cols]
        if scale is not None:
            dense, sp = dense * scale, sparse.csr_array(sp.multiply(scale[None, :]))
        return Targets(dense, sparse.csr_array(sp))


def target_matrix(sources, names: list[str], rows: np.ndarray, n_dense: int) -> Targets:
    """Offsets of the targets ``names`` on base vertices ``rows``; the first ``n_dense`` names
    go to the dense block."""
    pos = np.full(len(sources.base), -1, dtype=np.int64)
    pos[rows] = np.arange(len(rows))
    dense = np.zeros((n_dense, len(rows), 3))
    r, c, v = [], [], []
    for i, name in enumerate(names):
        t = sources.targets[name]
        p = pos[t.index]
        ok = p >= 0
        if i < n_dense:
            dense[i, p[ok]] = t.offsets[ok]
        else:
            cols = (p[ok, None] * 3 + np.arange(3)).reshape(-1)
            r.append(np.full(len(cols), i - n_dense))
            c.append(cols)
            v.append(t.offsets[ok].reshape(-1))
    shape = (len(names) - n_dense, len(rows) * 3)
    if r:
        sp = sparse.csr_array((np.concatenate(v), (np.concatenate(r), np.concatenate(c))),
                              shape=shape)
    else:
        sp = sparse.csr_array(shape)
    return Targets(dense.reshape(n_dense, len(rows) * 3), sp)


def sample_weights(sources, sex: str, n: int, rng: np.random.Generator,
                   body_mods, face_mods) -> tuple[list[str], np.ndarray, int]:
    """Target names, weights ``(n, T)`` of ``n`` random adult bodies of ``sex`` (the height
    slider of each solved for its drawn stature), and the number of macro targets, which come
    first."""
    macro = sorted(k for k, t in sources.targets.items()
                   if phenotype.macro_target_levels(k) is not None and len(t.index))
    sliders = phenotype.sample_adults(sex, n, rng)
    local = phenotype.local_weights(
        body_mods, phenotype.sample_local(body_mods, n, BODY_SIGMA, rng))
    local.update(phenotype.local_weights(
        face_mods, phenotype.sample_local(face_mods, n, FACE_SIGMA, rng)))
    local_names = sorted(k for k in local if k in sources.targets)
    names = macro + local_names
    w_local = np.stack([local[k] for k in local_names], 1)

    def weights_at(height: np.ndarray) -> np.ndarray:
        w_macro = phenotype.macro_weights(dict(sliders, height=height), macro)
        return np.concatenate([w_macro, w_local], axis=1)

    body_y = sources.base[sources.body_index, 1]
    order = np.argsort(body_y, kind="stable")
    ends = sources.body_index[np.concatenate([order[:400], order[-400:]])]
    t_y = target_matrix(sources, names, ends, len(macro)).columns(slice(1, None, 3))
    base_y = sources.base[ends, 1]

    def stature(height: float) -> np.ndarray:
        y = base_y + t_y.combine(weights_at(np.full(n, height)))
        return y.max(axis=1) - y.min(axis=1)

    height = phenotype.solve_height(sliders["stature"], stature(0.0), stature(0.5), stature(1.0))
    weights = weights_at(height)
    used = np.any(weights != 0.0, axis=0)
    n_macro = int(used[: len(macro)].sum())
    return [k for k, u in zip(names, used, strict=True) if u], weights[:, used], n_macro


def pca_in_target_space(weights: np.ndarray, targets: Targets, k: int) -> ShapeSpace:
    """PCA of the samples ``weights (N,T) @ targets (T,M)`` without forming them."""
    mean_w = weights.mean(axis=0)
    cov_w = np.cov(weights, rowvar=False).reshape(weights.shape[1], weights.shape[1])
    gram = targets.gram()
    lam, u = np.linalg.eigh(gram)
    keep = lam > lam.max() * 1e-12
    lam, u = lam[keep], u[:, keep]
    half = u * np.sqrt(lam)  # (T,r): targets = half @ q.T with q orthonormal
    middle = half.T @ cov_w @ half
    var, vecs = np.linalg.eigh(middle)
    order = np.argsort(var)[::-1]
    var, vecs = np.clip(var[order], 0.0, None), vecs[:, order]
    basis = targets.transpose_apply((u / np.sqrt(lam)) @ vecs[:, :k])  # (M,k)
    basis /= np.linalg.norm(basis, axis=0)
    sign = np.sign(basis[np.argmax(np.abs(basis), axis=0), np.arange(basis.shape[1])])
    total = var.sum()
    return ShapeSpace(targets.combine(mean_w[None])[0], basis * sign, var[:k], var[:k] / total)


def fit_regressor(samples: np.ndarray, joints: np.ndarray, rest: np.ndarray,
                  rest_joints: np.ndarray, support: int, ridge: float = 1e-4) -> np.ndarray:
    """Sparse affine-invariant joint regressor ``(J,V)`` (rows sum to 1).

    ``samples (N,V,3)`` vertices and ``joints (N,J,3)`` their joints; joint ``j`` uses the
    ``support`` vertices of ``rest (V,3)`` nearest to ``rest_joints[j]``, with a ridge towards
    uniform weights (relative to the data scale)."""
    n_j = joints.shape[1]
    reg = np.zeros((n_j, rest.shape[0]))
    for j in range(n_j):
        idx = np.argsort(np.linalg.norm(rest - rest_joints[j], axis=1), kind="stable")[:support]
        a = samples[:, idx, :].transpose(0, 2, 1).reshape(-1, support)  # (3N, S)
        b = joints[:, j, :].reshape(-1)
        ata = a.T @ a
        lam = ridge * np.trace(ata) / support
        w0 = np.full(support, 1.0 / support)
        kkt = np.zeros((support + 1, support + 1))
        kkt[:support, :support] = ata + lam * np.eye(support)
        kkt[:support, support] = 1.0
        kkt[support, :support] = 1.0
        rhs = np.concatenate([a.T @ b + lam * w0, [1.0]])
        reg[j, idx] = np.linalg.solve(kkt, rhs)[:support]
    return reg


def decimate(verts: np.ndarray, faces: np.ndarray, triangles: int) -> tuple[np.ndarray, np.ndarray]:
    """Quadric-error decimation (open3d) -> (coarse vertices (Vc,3), faces (Fc,3))."""
    import open3d as o3d

    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(verts),
                                     o3d.utility.Vector3iVector(faces.astype(np.int32)))
    small = mesh.simplify_quadric_decimation(target_number_of_triangles=triangles)
    small.remove_unreferenced_vertices()
    return np.asarray(small.vertices), np.asarray(small.triangles)


def embed(points: np.ndarray, verts: np.ndarray,
          faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest point on the surface ``(verts, faces)`` of each of ``points (P,3)``, as vertex
    ids ``(P,3)`` and barycentric weights ``(P,3)``."""
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    tensor = o3d.core.Tensor
    scene.add_triangles(tensor(verts.astype(np.float32)),  # type: ignore[call-overload]
                        tensor(faces.astype(np.uint32)))  # type: ignore[call-overload]
    hit = scene.compute_closest_points(tensor(points.astype(np.float32)))  # type: ignore[call-overload]
    tri = faces[hit["primitive_ids"].numpy().astype(np.int64)]
    uv = hit["primitive_uvs"].numpy().astype(np.float64)
    # refine the barycentrics in float64 by projecting onto the found triangle's plane
    a, b, c = (verts[tri[:, k]] for k in range(3))
    bary = _barycentric(points, a, b, c)
    bad = ~np.all(np.isfinite(bary), axis=1)
    bary[bad] = np.stack([1 - uv[bad].sum(1), uv[bad, 0], uv[bad, 1]], 1)
    bary = np.clip(bary, 0.0, None)
    return tri.astype(np.int32), bary / bary.sum(axis=1, keepdims=True)


def _barycentric(p, a, b, c):
    v0, v1, v2 = b - a, c - a, p - a
    d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
    d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
    den = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    return np.stack([1 - v - w, v, w], axis=1)


def _f32(a: np.ndarray) -> jax.Array:
    return jnp.asarray(a, jnp.float32)


def _i32(a: np.ndarray) -> jax.Array:
    return jnp.asarray(a, jnp.int32)


def _mapper(idx: np.ndarray, bary: np.ndarray):
    """``x (Vf,...) -> (Vc,...)``, the barycentric map of :func:`embed`."""
    def apply(x: np.ndarray) -> np.ndarray:
        w = bary.reshape(bary.shape + (1,) * (x.ndim - 1))
        return (x[idx] * w).sum(axis=1)
    return apply


def _mean_error_mm(residual: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Mean per-vertex Euclidean norm, mm, of ``residual (N,V*3)`` (over ``mask (V,)``)."""
    err = np.linalg.norm(residual.reshape(residual.shape[0], -1, 3), axis=2)
    if mask is not None:
        err = err[:, mask]
    return float(err.mean() * 1000.0)


def head_mask_of(sources) -> np.ndarray:
    """``(V,)`` bool: body vertices with a uv point in the head segment."""
    mask = np.zeros(len(sources.body_index), dtype=bool)
    corner_head = sources.head_uv[sources.uv_faces]
    np.logical_or.at(mask, sources.faces.reshape(-1), corner_head.reshape(-1))
    return mask


def skin_weights_of(sources, names: tuple[str, ...]) -> np.ndarray:
    """``(V,J)`` rig weights on the body vertices, rows normalised; unweighted vertices take
    the weights of their nearest weighted vertex."""
    pos = np.full(len(sources.base), -1, dtype=np.int64)
    pos[sources.body_index] = np.arange(len(sources.body_index))
    w = np.zeros((len(sources.body_index), len(names)))
    for j, name in enumerate(names):
        vid, val = sources.weights.get(name, (np.zeros(0, np.int64), np.zeros(0)))
        p = pos[vid]
        ok = p >= 0
        np.add.at(w, (p[ok], j), val[ok])
    total = w.sum(axis=1)
    empty = total <= 0
    if empty.any():
        rest = sources.base[sources.body_index]
        good = np.flatnonzero(~empty)
        for v in np.flatnonzero(empty):
            w[v] = w[good[np.argmin(np.linalg.norm(rest[good] - rest[v], axis=1))]]
        total = w.sum(axis=1)
    return w / total[:, None]


def build_model(sources, sex: str, pose_prior, config: BuildConfig = BuildConfig()):
    """Build the :class:`~delta_core.model.body.DeltaModel` of ``sex`` (numpy float32 arrays)
    from :class:`~delta_core.io.makehuman.MakeHumanSources` and a ``pose_prior``."""
    from delta_core.model.body import BodyModel, DeltaModel, StaticDict

    rng = np.random.default_rng([config.seed, ("female", "male").index(sex)])
    joint_names, parents = bone_order(sources.rig)
    selectors = joint_selector(sources.rig, joint_names, sources.groups)
    body = sources.body_index
    n_v = len(body)
    extra = np.setdiff1d(np.unique(np.concatenate(selectors)), body)
    rows = np.concatenate([body, extra])
    row_of = np.full(len(sources.base), -1, dtype=np.int64)
    row_of[rows] = np.arange(len(rows))

    body_mods = phenotype.local_modifiers(sources.catalogue, phenotype.BODY_GROUPS)
    face_mods = phenotype.local_modifiers(sources.catalogue, phenotype.FACE_GROUPS)
    n_all = config.n_train + config.n_test
    names, weights, n_macro = sample_weights(sources, sex, n_all, rng, body_mods, face_mods)
    targets = target_matrix(sources, names, rows, n_macro)
    base = sources.base[rows].reshape(-1)

    # ground every body: a per-sample translation in y, as one more (dense) "target"
    low = np.argsort(sources.base[body, 1], kind="stable")[:400] * 3 + 1
    feet_y = base[low] + targets.columns(low).combine(weights)
    ground = np.zeros((1, targets.dense.shape[1]))
    ground[0, 1::3] = 1.0
    targets = Targets(np.concatenate([targets.dense, ground]), targets.sparse)
    weights = np.insert(weights, n_macro, -feet_y.min(axis=1), axis=1)

    train, test = weights[: config.n_train], weights[config.n_train:]
    t_body = targets.columns(slice(0, n_v * 3))
    space = pca_in_target_space(train, t_body, BODY_COMPONENTS)
    template = base[: n_v * 3] + space.mean

    head_mask = head_mask_of(sources)
    head_vals = phenotype.sample_local(face_mods, config.n_head, FACE_SIGMA, rng)
    head_w = phenotype.local_weights(face_mods, head_vals)
    head_names = sorted(k for k in head_w if k in sources.targets)
    w_head = np.stack([head_w[k] for k in head_names], 1)
    t_head = target_matrix(sources, head_names, body, 0).columns(
        slice(None), np.repeat(head_mask, 3).astype(np.float64))
    head = pca_in_target_space(w_head, t_head, HEAD_COMPONENTS)

    # held-out reconstruction
    x_test = t_body.combine(test) + base[: n_v * 3] - template
    res_body = x_test - (x_test @ space.basis) @ space.basis.T
    both = np.concatenate([space.basis, head.basis], axis=1)
    coef, *_ = np.linalg.lstsq(both, x_test.T, rcond=None)
    res_both = x_test - (both @ coef).T

    # joint regressor over sampled bodies (the rig's joints are means of helper vertices)
    def joints_of(verts_rows: np.ndarray) -> np.ndarray:
        return np.stack([verts_rows[:, row_of[s]].mean(axis=1) for s in selectors], axis=1)

    reg_w = train[:REGRESSOR_SAMPLES]
    x_reg = (base + targets.combine(reg_w)).reshape(len(reg_w), -1, 3)
    j_reg = joints_of(x_reg)
    rest = template.reshape(n_v, 3)
    fine_reg = fit_regressor(x_reg[:, :n_v], j_reg, rest, j_reg.mean(0), REGRESSOR_SUPPORT)
    x_tst = (base + targets.combine(test)).reshape(len(test), -1, 3)
    j_true = joints_of(x_tst)
    j_fine = fine_reg @ x_tst[:, :n_v]

    # coarse resolution
    c_verts, c_faces = decimate(rest, sources.faces, COARSE_TRIANGLES)
    c_idx, c_bary = embed(c_verts, rest, sources.faces)
    to_coarse = _mapper(c_idx, c_bary)
    sigma = np.sqrt(space.var)
    shape_dirs = (space.basis * sigma).reshape(n_v, 3, -1)
    head_sigma = np.sqrt(head.var)
    head_dirs = (head.basis * head_sigma).reshape(n_v, 3, -1)
    skin = skin_weights_of(sources, joint_names)
    c_skin = to_coarse(skin)
    coarse_reg = fit_regressor(to_coarse(x_reg[:, :n_v].transpose(1, 0, 2)).transpose(1, 0, 2),
                               fine_reg @ x_reg[:, :n_v],
                               to_coarse(rest), j_reg.mean(0), COARSE_SUPPORT)
    j_coarse = np.matmul(coarse_reg,
                         to_coarse(x_tst[:, :n_v].transpose(1, 0, 2)).transpose(1, 0, 2))

    def mm(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.linalg.norm(a - b, axis=-1).mean() * 1000.0)

    fine = BodyModel(
        template=_f32(rest), shape_dirs=_f32(shape_dirs), shape_std=_f32(sigma),
        head_dirs=_f32(head_dirs), head_std=_f32(head_sigma),
        faces=_i32(sources.faces), skin_weights=_f32(skin),
        joint_regressor=_f32(fine_reg), parents=parents)
    coarse = BodyModel(
        template=_f32(to_coarse(rest)),
        shape_dirs=_f32(to_coarse(shape_dirs[..., :COARSE_COMPONENTS])),
        shape_std=_f32(sigma[:COARSE_COMPONENTS]),
        head_dirs=_f32(to_coarse(head_dirs)), head_std=_f32(head_sigma),
        faces=_i32(c_faces),
        skin_weights=_f32(c_skin / c_skin.sum(1, keepdims=True)),
        joint_regressor=_f32(coarse_reg), parents=parents)
    meta = StaticDict(
        sex=sex, seed=config.seed, n_train=config.n_train, n_test=config.n_test,
        n_head=config.n_head, n_targets=len(names), n_head_targets=len(head_names),
        vertices_fine=n_v, faces_fine=len(sources.faces), vertices_coarse=len(c_verts),
        faces_coarse=len(c_faces), joints=len(joint_names),
        body_explained=[round(float(x), 6) for x in space.explained],
        head_explained=[round(float(x), 6) for x in head.explained],
        heldout_mean_error_mm=round(_mean_error_mm(res_body), 3),
        heldout_head_error_body_only_mm=round(_mean_error_mm(res_body, head_mask), 3),
        heldout_head_error_with_head_mm=round(_mean_error_mm(res_both, head_mask), 3),
        heldout_joint_regressor_error_mm=round(mm(j_fine, j_true), 3),
        heldout_coarse_joint_error_mm=round(mm(j_coarse, j_fine), 3),
        height_m=round(float(rest[:, 1].max() - rest[:, 1].min()), 4),
    )
    return DeltaModel(fine=fine, coarse=coarse, coarse_idx=_i32(c_idx), coarse_bary=_f32(c_bary),
                      uvs=_f32(sources.uvs), uv_faces=_i32(sources.uv_faces),
                      head_mask=jnp.asarray(head_mask), pose_prior=pose_prior, sex=sex,
                      joint_names=joint_names, meta=meta)
