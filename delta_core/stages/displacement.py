"""The displacement map D (paper Sec. 4, stage 3): what the fused cloud P∪ says about the
surface below the mesh's resolution, as offsets along the model's normal over its UV layout.

Each texel ``y`` of the ``(H, W)`` map covers a part of the UV layout and so of the model's
surface. A point ``p`` of P∪ belongs to the texel that holds the UV position of its closest
model point ``x`` when ``|p − x| < max_distance`` (the paper's 1 cm); its offset is
``(p − x) · n(x)`` with ``n`` the interpolated vertex normal, and the texel's value is the
median of its points' offsets. With far fewer points than the paper's 10⁷ a texel holds only a
few noisy points, so the texel medians are pooled robustly: each texel takes the median of the
medians in a ``window × window`` neighbourhood (chart texels only; ``window = 1``: the paper's
per-texel median). Texels of the charts that got no point are filled smoothly from
their neighbours (harmonic interpolation within the charts, fading to 0 far from any data),
and the charts are padded by ``pad`` texels so that bilinear lookups along their borders stay
inside the data. Layout: row 0 = v 1, column 0 = u 0, NaN outside (padded) charts — what
:func:`delta_core.export.normal_map.normal_map_from_displacement` takes. Metres.
"""

from __future__ import annotations

import warnings

import jax.numpy as jnp
import numpy as np
import open3d as o3d
import scipy.sparse as sp
from numpy.lib.stride_tricks import sliding_window_view
from scipy.ndimage import distance_transform_edt
from scipy.sparse.linalg import spsolve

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


def texel_medians(index: np.ndarray, values: np.ndarray, n_texels: int
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Median (n_texels,) of ``values (N,)`` grouped by texel ``index (N,)`` (NaN where a
    texel has none) and the count of values per texel (n_texels,)."""
    order = np.lexsort((values, index))
    idx, vals = index[order], values[order]
    texel, start, count = np.unique(idx, return_index=True, return_counts=True)
    lo, hi = start + (count - 1) // 2, start + count // 2
    median = np.full(n_texels, np.nan)
    median[texel] = 0.5 * (vals[lo] + vals[hi])
    counts = np.zeros(n_texels, np.int64)
    counts[texel] = count
    return median, counts


def window_median(values: np.ndarray, window: int) -> np.ndarray:
    """Median over the finite texels of each ``window × window`` neighbourhood (odd) of
    ``values (H, W)`` (NaN = no value); NaN where a neighbourhood has none."""
    if window == 1:
        return values.copy()
    r = window // 2
    padded = np.pad(values, r, constant_values=np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN neighbourhoods
        return np.nanmedian(sliding_window_view(padded, (window, window)), axis=(-2, -1))


def fill_charts(values: np.ndarray, inside: np.ndarray, fade: float = 1e-3) -> np.ndarray:
    """``values (H, W)`` with its NaN texels inside the charts (``inside (H, W)``) replaced by
    the harmonic interpolation of the known ones over the charts' 4-neighbour grid; ``fade``
    pulls filled texels towards 0 (a decay length of ``fade**-0.5`` texels), so a chart with no
    known texel is 0. Texels outside stay as they are."""
    known = inside & np.isfinite(values)
    unknown = inside & ~known
    n = int(unknown.sum())
    out = np.where(known, values, np.nan)
    if n == 0:
        return out
    ids = np.full(values.shape, -1, np.int64)
    ids[unknown] = np.arange(n)
    h, w = values.shape
    diag = np.full(n, fade)
    rhs = np.zeros(n)
    rows, cols = [], []
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        r, c = np.nonzero(unknown)
        rn, cn = r + dr, c + dc
        ok = (rn >= 0) & (rn < h) & (cn >= 0) & (cn < w)
        r, c, rn, cn = r[ok], c[ok], rn[ok], cn[ok]
        neighbour = inside[rn, cn]
        i = ids[r[neighbour], c[neighbour]]
        np.add.at(diag, i, 1.0)
        is_known = known[rn[neighbour], cn[neighbour]]
        np.add.at(rhs, i[is_known], values[rn[neighbour], cn[neighbour]][is_known])
        rows.append(i[~is_known])
        cols.append(ids[rn[neighbour], cn[neighbour]][~is_known])
    r, c = np.concatenate(rows), np.concatenate(cols)
    a = sp.csr_matrix((np.full(len(r), -1.0), (r, c)), shape=(n, n)) + sp.diags(diag)
    out[unknown] = spsolve(a.tocsc(), rhs)
    return out


def pad_charts(values: np.ndarray, inside: np.ndarray, pad: int) -> np.ndarray:
    """``values (H, W)`` with the texels within ``pad`` texels of a chart set to the nearest
    chart texel's value; farther texels NaN."""
    out = pad_seams(values, inside)
    out[distance_transform_edt(~inside) > pad] = np.nan
    return out


def displacement_map(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray,
                     uvs: np.ndarray, uv_faces: np.ndarray, atlas: UvAtlas, *,
                     max_distance: float = 0.01, window: int = 5, pad: int = 2
                     ) -> tuple[np.ndarray, dict[str, float]]:
    """D (H, W) float32 metres of ``points (N, 3)`` (P∪) over the mesh ``vertices (V, 3)``,
    ``faces (F, 3)`` with the layout ``uvs (Vt, 2)``, ``uv_faces (F, 3)`` rasterised as
    ``atlas`` (:func:`delta_core.geometry.uv_atlas.uv_atlas`; see the module docstring), and
    its statistics (points used, texels measured, median points per measured texel, share of
    the chart texels measured)."""
    h = w = atlas.size
    tri, bary, offset, dist = normal_offsets(points, vertices, faces)
    near = dist < max_distance
    uv = np.einsum("nk,nkc->nc", bary[near], np.asarray(uvs, np.float64)[uv_faces[tri[near]]])
    col = np.clip((uv[:, 0] * w).astype(np.int64), 0, w - 1)
    row = np.clip(((1.0 - uv[:, 1]) * h).astype(np.int64), 0, h - 1)
    median, counts = texel_medians(row * w + col, offset[near], h * w)
    inside = atlas.covered
    measured = median.reshape(h, w)
    measured[~inside] = np.nan
    pooled = window_median(measured, window)
    pooled[~inside] = np.nan
    filled = pad_charts(fill_charts(pooled, inside), inside, pad)
    hit = inside.ravel() & (counts > 0)
    stats = {"points": int(len(points)), "points_used": int(near.sum()),
             "texels_measured": int(hit.sum()),
             "measured_share": float(hit.sum() / max(inside.sum(), 1)),
             "median_points_per_texel": float(np.median(counts[hit])) if hit.any() else 0.0}
    return filled.astype(np.float32), stats
