"""The displacement map D (paper Sec. 4, stage 3): what the fused cloud P∪ says about the
surface below the mesh's resolution, as offsets along the model's normal over its UV layout.

Each texel ``y`` of the ``(H, W)`` map covers a part of the UV layout and so of the model's
surface. A point ``p`` of P∪ belongs to the texel that holds the UV position of its closest
model point ``x`` when ``|p − x| < max_distance`` (the paper's 1 cm); its offset is
``(p − x) · n(x)`` with ``n`` the interpolated vertex normal.

The paper stores each texel's median offset, from 10⁷ points. With 10⁵–10⁶ points a texel of
a 512² map holds one or two, and their median is the sensor's noise: applied to the mesh it
made every registration figure worse. So the estimate here is noise-aware:

* **Adaptive pooling.** Each texel's offset is a robust (winsorised at ``clip`` noise scales,
  re-centred ``rounds`` times) mean of the points of a Gaussian neighbourhood in UV space, at
  the finest of :data:`POOLING_SCALES` whose effective point count reaches ``min_points``: a
  single texel where P∪ is dense, wider where it is sparse.
* **Thresholding.** The pooled offset ``μ`` has the standard error ``e = σ / √n`` (``σ`` the
  offsets' robust spread about their local estimates, ``n`` the effective count). Among ~10⁵
  chart texels pure noise exceeds a few ``e`` somewhere, so ``μ`` is kept only beyond the
  universal threshold ``λ = e √(2 ln N)`` (Donoho & Johnstone; ``N`` the chart texels), by the
  non-negative garrote ``μ − λ²/μ`` (Gao 1998: continuous, nearly unbiased for a detail well
  above the noise), and is 0 below it. Texels far from any data (``n`` → 0) are 0.
  Measured on our recordings, every weaker rule (the plain median, a Wiener shrinkage) made
  the registration error worse: what P∪ holds below the mesh's resolution is mostly noise.
* **Split-half agreement** (when the points' frames are given). A detail of the surface is
  in every frame that sees it; a bias of some frames (a misregistered alignment, grazing
  views) is not. So the map is estimated from the even and from the odd frames apart and a
  texel keeps the smaller of the two offsets where both have the same sign, else 0. The
  threshold rule alone left such biases in: on rotate-f102 D with
  the thresholds only made the scan→avatar median 0.005 mm and the avatar→scan mean
  0.009 mm worse; with the agreement 0.001 and 0.001 mm, the mean and p95 better.

Outside the charts the map is NaN, except that the charts are padded by ``pad`` texels so that
bilinear lookups along their borders stay inside the data. Layout: row 0 = v 1, column 0 =
u 0 — what :func:`delta_core.export.normal_map.normal_map_from_displacement` and
:mod:`delta_core.export.displaced` take. Metres.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import open3d as o3d
from scipy.ndimage import distance_transform_edt, gaussian_filter

from delta_core.geometry.uv_atlas import UvAtlas, pad_seams
from delta_core.model import vertex_normals


def closest_points(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest points of ``points (N, 3)`` on the mesh ``vertices (V, 3)``, ``faces (F, 3)``
    (all triangles): triangle ids (N,), barycentric weights (N, 3), the points (N, 3)."""
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, np.uint32)))
    out = scene.compute_closest_points(o3d.core.Tensor(np.ascontiguousarray(points, np.float32)))
    w = out["primitive_uvs"].numpy().astype(np.float64)
    bary = np.stack([1.0 - w[:, 0] - w[:, 1], w[:, 0], w[:, 1]], axis=1)
    return out["primitive_ids"].numpy().astype(np.int64), bary, out["points"].numpy()


def normal_offsets(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Closest surface points of ``points (N, 3)`` on the mesh ``vertices (V, 3)``, ``faces
    (F, 3)``: their triangles (N,), barycentric weights (N, 3), signed offsets (N,) of the
    points along the interpolated vertex normal there, and distances (N,) to them."""
    tri, bary, closest = closest_points(points, vertices, faces)
    n = np.asarray(vertex_normals(jnp.asarray(vertices, jnp.float32), jnp.asarray(faces)))
    normal = np.einsum("nk,nkc->nc", bary, n[faces[tri]])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    diff = points - closest
    return tri, bary, np.sum(diff * normal, axis=1), np.linalg.norm(diff, axis=1)


def pad_charts(values: np.ndarray, inside: np.ndarray, pad: int) -> np.ndarray:
    """``values (H, W)`` with the texels within ``pad`` texels of a chart set to the nearest
    chart texel's value; farther texels NaN."""
    out = pad_seams(values, inside)
    out[distance_transform_edt(~inside) > pad] = np.nan
    return out


#: Gaussian pooling radii (standard deviations, texels) tried from the finest; 0 = one texel.
#: No wider: at 4–8 texels (1.4–2.7 cm on a 512² map) a pool estimates what
#: the mesh resolves itself and, where P∪ is sparse (the crown, which no frame sees from
#: above), extrapolates — on rotate-f102 that put all of D's damage on the head (its scan
#: vertices 0.91 → 0.98 mm with D).
POOLING_SCALES = (0.0, 1.0, 2.0)


def _pooled(values: np.ndarray, scale: float) -> np.ndarray:
    return values.copy() if scale == 0 else gaussian_filter(values, scale, mode="constant")


def _effective_count(scale: float) -> float:
    """1 / Σ g² of the normalised Gaussian kernel of ``scale`` texels: how many texels' worth
    of independent points one pooled value averages at a density of one point per texel."""
    return 1.0 if scale == 0 else 4.0 * np.pi * scale**2


def pooled_offsets(texel: np.ndarray, offsets: np.ndarray, inside: np.ndarray, *,
                   min_points: float = 16.0, clip: float = 2.5, rounds: int = 3
                   ) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """Robust pooled offsets of points with flat texel indices ``texel (N,)`` and ``offsets
    (N,)`` over the chart texels ``inside (H, W)`` (see the module docstring): the pooled
    offset (H, W) (0 outside the charts), its effective point count (H, W), the offsets'
    robust spread σ (metres) and the pooling scale chosen per texel (H, W), texels."""
    h, w = inside.shape
    mask = inside.astype(np.float64)
    counts = np.bincount(texel, minlength=h * w).reshape(h, w) * mask
    density = [_pooled(counts, s) for s in POOLING_SCALES]
    n_eff = [d * _effective_count(s) for d, s in zip(density, POOLING_SCALES, strict=True)]
    level = np.full((h, w), len(POOLING_SCALES) - 1)
    for k in range(len(POOLING_SCALES) - 2, -1, -1):
        level[n_eff[k] >= min_points] = k
    chosen_n = np.choose(level, n_eff)
    clipped, spread = offsets, np.inf
    for _ in range(rounds):
        sums = np.bincount(texel, clipped, h * w).reshape(h, w) * mask
        pooled = [_pooled(sums, s) for s in POOLING_SCALES]
        mean = np.choose(level, [np.where(d > 1e-12, p / np.maximum(d, 1e-12), 0.0)
                                 for p, d in zip(pooled, density, strict=True)])
        centre = mean.ravel()[texel]
        spread = 1.4826 * float(np.median(np.abs(offsets - centre))) + 1e-6
        clipped = np.clip(offsets, centre - clip * spread, centre + clip * spread)
    return mean * mask, chosen_n * mask, spread, np.asarray(POOLING_SCALES)[level]


def garrote(values: np.ndarray, errors: np.ndarray, n: int) -> np.ndarray:
    """``values`` thresholded at ``λ = errors · √(2 ln n)`` by the non-negative garrote
    ``v − λ²/v`` for ``|v| > λ``, else 0 (same shapes)."""
    lam2 = errors**2 * 2.0 * np.log(max(n, 2))
    big = values**2 > lam2
    return np.where(big, values - lam2 / np.where(big, values, 1.0), 0.0)


def agreement(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per element the smaller magnitude of ``a`` and ``b`` where both have the same sign,
    else 0 (NaN where either is NaN)."""
    agree = np.sign(a) * np.minimum(np.abs(a), np.abs(b))
    return np.where(a * b > 0, agree, np.where(np.isnan(a) | np.isnan(b), np.nan, 0.0))


def displacement_map(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray,
                     uvs: np.ndarray, uv_faces: np.ndarray, atlas: UvAtlas, *,
                     max_distance: float = 0.01, min_points: float = 16.0, pad: int = 2,
                     share: np.ndarray | None = None, even: np.ndarray | None = None,
                     floor_m: float = 0.0) -> tuple[np.ndarray, dict[str, float]]:
    """D (H, W) float32 metres of ``points (N, 3)`` (P∪) over the mesh ``vertices (V, 3)``,
    ``faces (F, 3)`` with the layout ``uvs (Vt, 2)``, ``uv_faces (F, 3)`` rasterised as
    ``atlas`` (:func:`delta_core.geometry.uv_atlas.uv_atlas`; see the module docstring), and
    its statistics (points used, share of the chart texels with a point, points per such
    texel, the offsets' spread, the share of texels kept at one texel's scale, the share
    with a displacement). ``share (V,)`` in [0, 1], when given, scales D by its value
    interpolated at each texel (none where the shape is not personalised:
    :func:`~delta_core.model.shaped_share`). ``even (N,)`` bool, when given, marks the points
    of even-numbered frames: D is then what the even and the odd frames agree on. Offsets are
    then shrunk towards 0 by ``floor_m`` (soft threshold: what P∪ cannot resolve is dropped
    and no texel jumps at the threshold)."""
    h = w = atlas.size
    tri, bary, offset, dist = normal_offsets(points, vertices, faces)
    near = dist < max_distance
    uv = np.einsum("nk,nkc->nc", bary[near], np.asarray(uvs, np.float64)[uv_faces[tri[near]]])
    col = np.clip((uv[:, 0] * w).astype(np.int64), 0, w - 1)
    row = np.clip(((1.0 - uv[:, 1]) * h).astype(np.int64), 0, h - 1)
    texel = row * w + col
    inside = atlas.covered
    n_chart = int(inside.sum())

    def estimate(sel: np.ndarray | slice) -> tuple[np.ndarray, float, np.ndarray]:
        mean, n_eff, spread, scale = pooled_offsets(texel[sel], offset[near][sel], inside,
                                                    min_points=min_points)
        return garrote(mean, spread / np.sqrt(np.maximum(n_eff, 1e-12)), n_chart), spread, scale

    if even is None:
        kept, spread, scale = estimate(slice(None))
    else:
        (a, spread_a, scale), (b, spread_b, _) = (estimate(e) for e in (even[near], ~even[near]))
        kept, spread = agreement(a, b), 0.5 * (spread_a + spread_b)
    kept = np.sign(kept) * np.maximum(np.abs(kept) - floor_m, 0.0)
    if share is not None:
        corner = np.asarray(share, np.float64)[np.asarray(faces)[np.maximum(atlas.face, 0)]]
        kept = kept * np.einsum("hwk,hwk->hw", corner, atlas.bary)
    d = pad_charts(np.where(inside, kept, np.nan), inside, pad)
    counts = np.bincount(texel[inside.ravel()[texel]], minlength=h * w)
    hit = counts > 0
    stats = {"points": int(len(points)), "points_used": int(near.sum()),
             "measured_share": float(hit.sum() / max(n_chart, 1)),
             "median_points_per_texel": float(np.median(counts[hit])) if hit.any() else 0.0,
             "offset_spread_mm": spread * 1e3,
             "single_texel_share": float(np.mean(scale[inside] == 0)),
             "displaced_share": float(np.mean(kept[inside] != 0))}
    return d.astype(np.float32), stats
