"""Stage 3 (paper Sec. 4, Eqs. 9 and 10): fuse all frames in one pose, refine the shape, and
the displacement map.

1. **P∪ (Eq. 9).** Each frame's points are matched to the closest *visible* point of that
   frame's alignment T^t (background points competing, as in stage 1) and reposed through
   that correspondence onto the body ``M(S, θ_ref)`` in the reference pose θ_ref = the rest
   A-pose (:mod:`delta_core.stages.repose`). The union over frames is one dense, noisy cloud
   of the whole body in the model's frame (y up, metres).
2. **Shape (Eq. 10).** ``λ_S E_S(T∪; P∪) + λ_cpl E_cpl(T∪, S; θ_ref)`` on a random sample of
   P∪, over an alignment T∪ (V, 3) and the shape S = (β, β_head, per-vertex offsets O):
   E_S a Geman–McClure penalty (by iteratively reweighted least squares) of each sample
   point's distance to its closest point on T∪; E_cpl the edge-vector coupling of T∪ to
   ``M(S)`` (:mod:`delta_core.objectives.coupling`) plus a weak per-vertex tie ``T∪ − M(S)``
   that fixes the translation edge vectors leave free; the offsets' change from the starting
   ones (stage 2's personalised shape, which P∪ refines) is kept smooth by a bi-Laplacian term
   (uniform "umbrella" Laplacian) and small by a weak size prior (its scale times the vertex's
   shaped share: the hands keep stage 2's), β by its unit-normal prior; T∪'s vertices that
   face the floor and that no sampled point reaches (the soles) are held at the start.
   (With these priors on the offsets themselves, stage 3 smoothed away stage 2's shape where
   P∪ is thin: on rotate-f102 2.46 mm against 2.36 mm.) As in the paper the problem is solved
   alternately: correspondences, then (T∪, O) — for fixed correspondences a sparse linear
   least-squares problem of 2V unknowns per coordinate (2 × 13,380), far too large for the
   dense Levenberg–Marquardt of :mod:`delta_core.solvers`, so it is solved by a sparse LU
   factorisation (SciPy) — then (β, β_head) with :func:`delta_core.solvers.least_squares`.
3. **D** from P∪ against the refined body (:mod:`delta_core.stages.displacement`), scaled by
   the shaped share (none on the hands).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import jax
import jax.numpy as jnp
import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu
from scipy.spatial import cKDTree

from delta_core.errors import FitError
from delta_core.geometry.cloud import FrameCloud
from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.model import BodyModel, DeltaModel, rest_vertices, shaped_share, vertex_normals
from delta_core.objectives.coupling import coupling_residuals, mesh_edges
from delta_core.solvers import LeastSquaresSettings, least_squares
from delta_core.stages.correspondence import PinholeGrid, match
from delta_core.stages.displacement import closest_points, displacement_map
from delta_core.stages.repose import repose


@dataclass(frozen=True)
class Stage3Settings:
    """Sizes and weights of stage 3. Energies are sums of squared residuals, each residual
    divided by its ``*_m`` scale (metres)."""

    repose_max_m: float = 0.015    # frame points farther from their alignment are not fused
    min_facing: float = 0.3        # nor points seen at a grazing angle (|cos| of normal, ray)
    fused_max_points: int = 3_000_000  # P∪'s size bound: each frame gives at most its share
    sample_size: int = 200_000     # P∪ points used in objective (10)
    rounds: int = 3                # correspondence rounds of (10)
    robust_m: float = 0.01         # Geman–McClure scale of E_S
    match_max_m: float = 0.05      # sample points farther from T∪ are ignored in a round
    data_m: float = 0.002          # E_S residual scale, for one point per vertex on average
    coupling_m: float = 0.001      # E_cpl edge-vector residual scale
    anchor_m: float = 0.01         # per-vertex T∪ − M(S) residual scale
    smooth_m: float = 0.0005       # Laplacian of the offsets' change
    offset_m: float = 0.05         # size of the offsets' change
    shape_weight: float = 1.0      # β, β_head prior (unit normal)
    #: T∪'s vertices that face the floor (normal's y below -0.5) and lie on no triangle a
    #: sampled P∪ point is closest to (on the starting surface) are held there by this
    #: residual scale (m): the soles, which no camera above the floor sees, would otherwise
    #: follow the feet's sides outwards through the smoothness (1.6 mm lower on rotate-f102)
    hold_m: float = 0.001
    displacement_size: int = 512   # D is size × size texels
    displacement_max_m: float = 0.01  # P∪ points farther from the body do not enter D
    displacement_min_points: float = 16.0  # D pools each texel's offsets over at least this many
    #: D's offsets are shrunk towards 0 by this (m), about the robust spread of P∪'s offsets
    #: (1.6-1.8 mm on the fixtures, Kinect v2 noise and the alignments' disagreement): with
    #: 1 mm what is left below it still moved the medians up by micrometres
    displacement_floor_m: float = 0.002
    seed: int = 0


#: Fewer fused points than this: the alignments do not fit the recording.
MIN_FUSED_POINTS = 1000
#: Points per frame are padded to a multiple of this before the (jitted) reposing.
REPOSE_BLOCK = 4096
_repose = jax.jit(repose)


def fuse_frame(cloud: FrameCloud, alignment: np.ndarray, faces: np.ndarray,
               reference: np.ndarray, grid: PinholeGrid, settings: Stage3Settings,
               n_frames: int = 1, seed: int = 0) -> np.ndarray:
    """One frame's share of P∪: the points of ``cloud`` (depth-camera frame) that face the
    camera (``min_facing``: grazing views are the noisiest, with mixed pixels at the
    silhouette) within ``repose_max_m`` of the visible part of ``alignment (V, 3)`` (same
    frame), not explained by the background, reposed onto ``reference (V, 3)`` (faces
    ``(F, 3)``) -> (M, 3) float32 in the reference's frame. Of a sequence of ``n_frames``, a
    frame gives at most ``fused_max_points / n_frames`` points (a random subset, by
    ``seed``)."""
    facing = np.abs(np.sum(cloud.normals * cloud.points, axis=1)) > settings.min_facing * (
        np.linalg.norm(cloud.points, axis=1))
    points = cloud.points[facing]
    cap = -(-settings.fused_max_points // n_frames)
    if len(points) > cap:
        rng = np.random.default_rng(seed)
        points = points[np.sort(rng.choice(len(points), cap, replace=False))]
    background = cKDTree(cloud.background_points) if len(cloud.background_points) else None
    c = match(points, alignment, faces, grid, background=background,
              max_distance=settings.repose_max_m)
    keep = np.flatnonzero(c.weights > 0)
    n = len(keep)
    padded = np.resize(keep, -(-n // REPOSE_BLOCK) * REPOSE_BLOCK)  # few shapes to compile
    out = _repose(jnp.asarray(points[padded]), jnp.asarray(c.vertex_ids[padded]),
                  jnp.asarray(c.bary[padded]), jnp.asarray(alignment, jnp.float32),
                  jnp.asarray(reference, jnp.float32))
    return np.asarray(out, np.float32)[:n]


@dataclass(frozen=True)
class RefinedShape:
    """The shape after objective (10): ``beta (K,)``, ``beta_head (Kh,)``, ``offsets (V, 3)``
    metres (rest pose, added to ``rest_vertices(beta, beta_head)``), the alignment
    ``alignment (V, 3)`` T∪ (model frame, rest pose), and per round its fit statistics."""

    beta: np.ndarray
    beta_head: np.ndarray
    offsets: np.ndarray
    alignment: np.ndarray
    rounds: tuple[dict, ...]


def uniform_laplacian(faces: np.ndarray, n_vertices: int) -> sp.csr_matrix:
    """(V, V) umbrella Laplacian ``L x = x_i − mean of x over i's neighbours``."""
    e = mesh_edges(faces)
    adj = sp.coo_matrix((np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])),
                        shape=(n_vertices, n_vertices)).tocsr()
    degree = np.maximum(np.asarray(adj.sum(axis=1)).ravel(), 1.0)
    return (sp.identity(n_vertices) - sp.diags(1.0 / degree) @ adj).tocsr()


def edge_incidence(edges: np.ndarray, n_vertices: int) -> sp.csr_matrix:
    """(E, V) matrix taking vertex values to their edge differences ``x_j − x_i``."""
    rows = np.repeat(np.arange(len(edges)), 2)
    vals = np.tile([-1.0, 1.0], len(edges))
    return sp.csr_matrix((vals, (rows, edges.reshape(-1))), shape=(len(edges), n_vertices))


def _shape_residuals(params: dict, args: tuple) -> jax.Array:
    """(β, β_head) given T∪ and the offsets: E_cpl, the per-vertex tie and the prior."""
    body, alignment, offsets, edges, scales = args
    model = rest_vertices(body, params["beta"], params["beta_head"], offsets)
    return jnp.concatenate([coupling_residuals(alignment, model, edges) / scales[0],
                            ((alignment - model) / scales[1]).reshape(-1),
                            params["beta"] * scales[2], params["beta_head"] * scales[2]])


@jax.jit
def _solve_shape(params: dict, args: tuple) -> dict:
    return least_squares(_shape_residuals, params, args,
                         settings=LeastSquaresSettings(max_iter=5)).params


def refine_shape(body: BodyModel, beta: np.ndarray, beta_head: np.ndarray,
                 offsets: np.ndarray | None, fused: np.ndarray,
                 settings: Stage3Settings = Stage3Settings(),
                 share: np.ndarray | None = None) -> RefinedShape:
    """Minimise objective (10) (see the module docstring) from the shape ``beta (K,)``,
    ``beta_head (Kh,)``, ``offsets (V, 3)`` or None, on P∪ ``fused (N, 3)`` (model frame,
    rest pose, metres) with ``body`` the fine model. ``share (V,)`` in [0, 1] scales each
    vertex's size prior (:func:`~delta_core.model.shaped_share`: offsets keep their start
    where it is 0)."""
    s = settings
    faces = np.asarray(body.faces).astype(np.int64)
    n_v = body.template.shape[0]
    rng = np.random.default_rng(s.seed)
    sample = fused[rng.choice(len(fused), min(s.sample_size, len(fused)), replace=False)]
    sample = sample.astype(np.float64)
    edges = mesh_edges(faces)
    inc = edge_incidence(edges, n_v)
    lap = uniform_laplacian(faces, n_v)
    eye = sp.identity(n_v, format="csr")
    tie = (inc.T @ inc) / s.coupling_m**2 + eye / s.anchor_m**2       # G: E_cpl + tie
    size = np.ones(n_v) if share is None else np.maximum(np.asarray(share, np.float64), 1e-3)
    reg = (lap.T @ lap) / s.smooth_m**2 + sp.diags(1.0 / (s.offset_m * size)**2)  # R: priors
    params = {"beta": jnp.asarray(beta, jnp.float32), "beta_head": jnp.asarray(beta_head,
                                                                              jnp.float32)}
    scales = jnp.asarray([s.coupling_m, s.anchor_m, np.sqrt(s.shape_weight)], jnp.float32)
    body32 = body.with_dtype(jnp.float32)
    base = np.asarray(rest_vertices(body32, params["beta"], params["beta_head"]), np.float64)
    o = np.zeros((n_v, 3)) if offsets is None else np.asarray(offsets, np.float64)
    o_start = o.copy()
    t = base + o
    t_start, hold = t.copy(), None
    facing_floor = np.asarray(vertex_normals(jnp.asarray(t, jnp.float32), body.faces))[:, 1] < -0.5
    rounds = []
    for _ in range(s.rounds):
        started = time.perf_counter()
        tri, bary, closest = closest_points(sample, t, faces)
        dist = np.linalg.norm(closest - sample, axis=1)
        # Geman–McClure IRLS weight ρ'(r)/2r, points beyond match_max_m ignored
        w = (s.robust_m**2 / (dist**2 + s.robust_m**2)) ** 2 * (dist < s.match_max_m)
        if hold is None:  # the first round's matches are on the starting surface
            reached = np.zeros(n_v, bool)
            reached[faces[tri[dist < s.match_max_m]]] = True
            hold = sp.diags((facing_floor & ~reached) / s.hold_m**2)
        a = w * (n_v / len(sample)) / s.data_m**2
        b = sp.csr_matrix((bary.reshape(-1), (np.repeat(np.arange(len(sample)), 3),
                                              faces[tri].reshape(-1))), shape=(len(sample), n_v))
        data = b.T @ sp.diags(a) @ b
        system = sp.bmat([[data + tie + hold, -tie], [-tie, tie + reg]], format="csc")
        rhs = np.concatenate([b.T @ (a[:, None] * sample) + tie @ base + hold @ t_start,
                              -(tie @ base) + reg @ o_start])
        x = splu(system).solve(rhs)
        t, o = x[:n_v], x[n_v:]
        params = _solve_shape(params, (body32, jnp.asarray(t, jnp.float32),
                                       jnp.asarray(o, jnp.float32), jnp.asarray(edges), scales))
        base = np.asarray(rest_vertices(body32, params["beta"], params["beta_head"]), np.float64)
        cpl = np.asarray(coupling_residuals(jnp.asarray(t), jnp.asarray(base + o),
                                            jnp.asarray(edges))).reshape(-1, 3)
        used = dist < s.match_max_m
        rounds.append({"median_distance_mm": float(np.median(dist) * 1e3),
                       "mean_distance_mm": float(dist[used].mean() * 1e3),
                       "within_robust_share": float(np.mean(dist < s.robust_m)),
                       "coupling_rms_mm": float(np.sqrt((cpl**2).sum(1).mean()) * 1e3),
                       "offsets_rms_mm": float(np.sqrt((o**2).sum(1).mean()) * 1e3),
                       "held_vertices": int((hold.diagonal() > 0).sum()),
                       "seconds": time.perf_counter() - started})
    return RefinedShape(np.asarray(params["beta"], np.float32),
                        np.asarray(params["beta_head"], np.float32), o.astype(np.float32),
                        t.astype(np.float32), tuple(rounds))


@dataclass(frozen=True)
class Stage3Result:
    """The refined shape (:class:`RefinedShape`), the displacement map ``displacement (H, W)``
    float32 metres (NaN outside the UV charts), and statistics (counts, fit, seconds)."""

    shape: RefinedShape
    displacement: np.ndarray
    stats: dict = field(default_factory=dict)


def run_stage3(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray,
               offsets: np.ndarray | None, fused: np.ndarray,
               settings: Stage3Settings = Stage3Settings(),
               even: np.ndarray | None = None) -> Stage3Result:
    """Objective (10) and D on P∪ ``fused (N, 3)`` (built with :func:`fuse_frame` on the body
    ``rest_vertices(model.fine, beta, beta_head, offsets)``); ``even (N,)`` bool marks the
    points of even-numbered frames, for D's split-half agreement
    (:func:`~delta_core.stages.displacement.displacement_map`)."""
    if len(fused) < MIN_FUSED_POINTS:
        raise FitError(f"stage 3 found {len(fused)} points within {settings.repose_max_m:g} m "
                       f"of their frame's alignment (at least {MIN_FUSED_POINTS} needed): the "
                       "stage-2 alignments do not match the recording")
    started = time.perf_counter()
    share = np.asarray(shaped_share(model))
    shape = refine_shape(model.fine, beta, beta_head, offsets, fused, settings, share)
    refine_s = time.perf_counter() - started
    body = model.fine
    rest = np.asarray(rest_vertices(body, jnp.asarray(shape.beta), jnp.asarray(shape.beta_head),
                                    jnp.asarray(shape.offsets)), np.float64)
    uvs, uv_faces = np.asarray(model.uvs), np.asarray(model.uv_faces)
    atlas = uv_atlas(uvs, uv_faces, settings.displacement_size)
    disp, disp_stats = displacement_map(fused.astype(np.float64), rest, np.asarray(body.faces),
                                        uvs, uv_faces, atlas,
                                        max_distance=settings.displacement_max_m,
                                        min_points=settings.displacement_min_points,
                                        share=share, even=even,
                                        floor_m=settings.displacement_floor_m)
    stats = {"fused_points": int(len(fused)),
             "sample_points": int(min(settings.sample_size, len(fused))),
             "rounds": list(shape.rounds), "displacement": disp_stats,
             "displacement_mm": _summary(disp[atlas.covered] * 1e3),
             "timings": {"refine_s": refine_s,
                         "displacement_s": time.perf_counter() - started - refine_s}}
    return Stage3Result(shape, disp, stats)


def _summary(values: np.ndarray) -> dict[str, float]:
    a = np.abs(values)
    return {"mean_abs": float(a.mean()), "p95_abs": float(np.percentile(a, 95)),
            "max_abs": float(a.max())}
