"""Stage 1 (paper Sec. 4, objective 3): pose and shape per 3-frame interval, coarse to fine.

The sequence is cut into intervals of ``n' = 3`` consecutive usable frames sliding by one. In
each interval one shape and three poses minimise

    λ_S Σ_i E_S(M(S_j(β), θ^i); P^i, P_bg) + λ_vel E_vel + λ_θ Σ_i E_θ(θ^i) + λ_β E_β(β)

first with the coarse model (resolution 2, 10 shape components), then from there with the fine
one (resolution 1, 20 body + 20 head components). E_S is a Geman–McClure penalty of
point-to-plane distances to the closest *visible* model point, with background points P_bg competing
(:mod:`delta_core.stages.correspondence`), plus the same penalty from visible model vertices
to their nearest data points and, on the head only, free space (visible head points the camera
saw past, pulled to the silhouette: the crown returns no depth); correspondences are
recomputed between Levenberg–Marquardt solves. In the first interval each frame's facing (yaw)
is screened on its own by short coarse fits from eight directions; each later interval starts
from the previous one. An interval whose new frame loses its points or whose residual jumps (a
limb caught in a wrong place while hidden) is fitted again from the limbs at the prior's mean
pose and, if that does not help, from freshly screened facings; the candidate that explains
the points best is kept. The output is the mean of the fine shape coefficients over intervals
and, per frame, the mean of its (up to three) pose estimates; then the limbs the camera did not
see are put right from the frames that saw them (:mod:`delta_core.stages.unseen`): a subject
who stood still and turned gets one pose shared by all frames (only the body's orientation and
position per frame), anyone else's hidden joints are interpolated between the frames that see
them. Each joint of each frame has a confidence: the share of its limb's vertices seen.

Poses: ``theta (J,3)`` axis-angles of the model's joints (``theta[0]`` the body's orientation
relative to upright-facing-the-sensor); ``trans (3,)`` in the depth camera's frame, metres:
camera-frame vertices are ``MODEL_TO_CAMERA @ pose_vertices(...) + trans``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import jax
import jax.numpy as jnp
import numpy as np
from jax.flatten_util import ravel_pytree
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from delta_core.errors import FitError
from delta_core.geometry.cloud import FrameCloud
from delta_core.model import (
    FROZEN_JOINTS,
    BodyModel,
    DeltaModel,
    joint_limit_residuals,
    pose_prior_residuals,
    pose_vertices,
    rest_vertices,
)
from delta_core.objectives.robust import geman_mcclure_residual
from delta_core.objectives.surface import (
    MODEL_TO_CAMERA,
    SkinnedSurface,
    SurfaceSamples,
    posed_samples,
    projected_point_jacobian,
    skinned_surface,
    surface_samples,
)
from delta_core.objectives.velocity import velocity_residuals
from delta_core.solvers import LeastSquaresSettings, least_squares, solution_cost
from delta_core.stages.correspondence import (
    Correspondences,
    PinholeGrid,
    concat,
    match,
    match_free_space,
    match_model_to_data,
    no_matches,
    pad,
    visible_faces,
    visible_vertices,
)
from delta_core.stages.posed import camera_joints, posed_model
from delta_core.stages.unseen import (
    interpolate_unseen,
    is_still,
    joint_confidence,
    limb_vertices,
    moved_root,
    rigid_fit,
    shared_pose,
)

Progress = Callable[[float, str], None]

@dataclass(frozen=True)
class Level:
    """One resolution's solve: model resolution (1 fine, 2 coarse), shape components, data
    points per frame, correspondence rounds, LM iterations per round, robust scale σ (m)."""

    resolution: int
    n_shape: int
    n_head: int
    n_points: int
    rounds: int
    lm_iterations: int
    sigma_m: float


@dataclass(frozen=True)
class Stage1Settings:
    """Weights and sizes of stage 1 (energies are sums of squared residuals)."""

    coarse: Level = Level(2, 10, 0, 1200, 5, 6, 0.05)
    fine: Level = Level(1, 20, 20, 2000, 3, 6, 0.02)
    #: rounds for intervals after the first (warm start)
    warm_rounds: tuple[int, int] = (3, 2)
    #: frames between the starts of consecutive intervals: 1 (the paper's sliding window,
    #: each frame fitted in up to three intervals) or 2 (half the intervals, each frame in
    #: one or two); the last interval always ends at the last frame
    interval_step: int = 1
    noise_m: float = 0.01          # data residuals are divided by this
    data_weight: float = 1.0       # λ_S, per 1000 data points
    pose_weight: float = 1.0       # λ_θ on the whitened Mahalanobis residuals
    shape_weight: float = 10.0     # λ_β
    limit_weight: float = 1000.0   # joint limits (residual in radians)
    velocity_rad: float = 0.05     # E_vel residuals divided by this (rad per frame²)
    velocity_m: float = 0.02       # translation second differences divided by this (m)
    max_match_m: float = 0.25      # correspondences farther than this are ignored
    #: a visible model point is in free space where the camera measured this far behind it
    free_space_margin_m: float = 0.03
    #: weight of a free-space match relative to a data point's
    free_space_weight: float = 3.0
    #: the joints whose vertices free space may match: the head, whose crown a standing
    #: person shows the camera only edge-on or as dark hair (no depth return), so E_S leaves
    #: its height to the shape space. Not the limbs: the term is one-sided, so a limb whose
    #: pose is off spills past its silhouette, is pulled in and the interval's shared shape
    #: shrinks to fit it
    free_space_joints: tuple[str, ...] = ("Head",)
    min_points: int = 300          # frames with fewer foreground points are skipped
    inlier_m: float = 0.03         # a point within this of the model surface is an inlier
    min_inlier_ratio: float = 0.5  # below: the fit of a frame has failed -> re-initialise
    #: a new frame whose robust residual exceeds this times the recent median has failed
    jump_ratio: float = 1.5
    recent_frames: int = 10        # how many recent frames that median is over
    frozen_joints: tuple[str, ...] = FROZEN_JOINTS
    #: yaws (rad) tried for each frame of the first interval, and a re-initialised one
    facings: tuple[float, ...] = tuple(k * np.pi / 4 for k in range(8))
    facing_rounds: int = 3         # correspondence rounds of each facing trial
    #: a visible model vertex within this of a data point counts as seen (joint confidence)
    seen_m: float = 0.03
    #: a joint whose limb has a smaller share of its vertices seen in a frame is hidden there:
    #: its rotation is interpolated between the frames that see it
    hidden_share: float = 0.25
    #: the subject stood still when every joint seen (share >= still_share) in two or more
    #: frames stays within still_spread_deg of its mean rotation; then all frames share a pose
    still_share: float = 0.5
    still_spread_deg: float = 12.0
    seed: int = 0


@dataclass(frozen=True)
class FrameFit:
    """Fit statistics of one frame: mean distance (mm) of its matched points to the visible
    model surface, and the fraction of its points within ``inlier_m``."""

    index: int
    residual_mm: float
    inlier_ratio: float
    reinitialised: bool = False


@dataclass(frozen=True)
class Stage1Result:
    """Shape ``beta (20,)``, ``beta_head (20,)``; per used frame ``theta (T,J,3)``, ``trans
    (T,3)``, camera-frame ``joints (T,J,3)``; ``frames`` the used frame indices; ``skipped``
    the frames with too few points; ``fits`` per-frame statistics; ``timings`` seconds;
    ``confidence (T,J)`` the share of each joint's limb vertices seen in each frame; ``still``
    whether the subject stood still (one pose shared by all frames)."""

    beta: np.ndarray
    beta_head: np.ndarray
    theta: np.ndarray
    trans: np.ndarray
    joints: np.ndarray
    frames: tuple[int, ...]
    skipped: tuple[int, ...]
    fits: tuple[FrameFit, ...]
    timings: dict[str, float] = field(default_factory=dict)
    confidence: np.ndarray | None = None
    still: bool = False


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class IntervalData:
    """Correspondences of the T frames of an interval, N per frame: ``samples`` the model
    surface at the matches (fields (T,N,...)); normals (T,N,3) of the matched triangles (held
    fixed within a solve); targets (T,N,3) data points; weights (T,N); sigma () robust scale
    (m); scales (6,) the residual scales of data, pose prior, joint limits, shape prior, pose
    and translation velocity (arguments, not constants: other weights need no recompiling)."""

    samples: SurfaceSamples
    normals: jax.Array
    targets: jax.Array
    weights: jax.Array
    sigma: jax.Array
    scales: jax.Array


class _LevelSolver:
    """Jitted functions of one resolution, compiled once and reused by every interval.

    Parameters of an interval: ``beta (K,)``, ``beta_head (Kh,)``, ``theta (T,Jf,3)`` (the
    free joints), ``trans (T,3)``. The Jacobian is assembled per frame: a frame's data
    residuals depend only on the shape and that frame's pose.
    """

    def __init__(self, model: DeltaModel, level: Level, settings: Stage1Settings,
                 free: np.ndarray):
        self.level = level
        body: BodyModel = model.fine if level.resolution == 1 else model.coarse
        self.faces = np.asarray(body.faces)
        self.skin_weights = np.asarray(body.skin_weights)
        #: (V,) vertices that free space may match: skinned mostly to its joints
        in_free_space = [model.joint_names.index(n) for n in settings.free_space_joints]
        self.free_space_vertices = self.skin_weights[:, in_free_space].sum(axis=1) > 0.5
        self.surface: SkinnedSurface = skinned_surface(body, level.n_shape, level.n_head)
        n_joints = len(body.parents)
        cam = jnp.asarray(MODEL_TO_CAMERA, jnp.float32)
        prior = model.pose_prior
        free_j = jnp.asarray(free)
        s = settings
        self.scales = jnp.asarray([
            np.sqrt(s.data_weight * 1000.0 / (1.5 * level.n_points)) / s.noise_m,
            np.sqrt(s.pose_weight), np.sqrt(s.limit_weight), np.sqrt(s.shape_weight),
            1.0 / s.velocity_rad, 1.0 / s.velocity_m], jnp.float32)

        def full_pose(theta_free: jax.Array) -> jax.Array:  # (Jf,3) -> (J,3)
            return jnp.zeros((n_joints, 3), theta_free.dtype).at[free_j].set(theta_free)

        def frame_residuals(beta, beta_head, theta_t, trans_t, smp, nrm, tgt, w, sigma, scale):
            pts, _ = posed_samples(self.surface, smp, beta, beta_head, full_pose(theta_t),
                                   trans_t, cam)
            r = jnp.sum(nrm * (tgt - pts), axis=-1)
            return geman_mcclure_residual(r, sigma) * w * scale

        def data_residuals(p: dict, d: IntervalData) -> jax.Array:
            return jax.vmap(frame_residuals, in_axes=(None, None, 0, 0, 0, 0, 0, 0, None, None))(
                p["beta"], p["beta_head"], p["theta"], p["trans"], d.samples, d.normals,
                d.targets, d.weights, d.sigma, d.scales[0]).reshape(-1)

        def prior_residuals(p: dict, sc: jax.Array) -> jax.Array:
            theta = jax.vmap(full_pose)(p["theta"])
            parts = [jax.vmap(lambda th: pose_prior_residuals(prior, th))(theta).reshape(-1)
                     * sc[1],
                     jax.vmap(lambda th: joint_limit_residuals(prior, th))(theta).reshape(-1)
                     * sc[2],
                     jnp.concatenate([p["beta"], p["beta_head"]]) * sc[3]]
            if theta.shape[0] >= 3:
                parts.append(velocity_residuals(p["theta"]).reshape(-1) * sc[4])
                parts.append(velocity_residuals(p["trans"]).reshape(-1) * sc[5])
            return jnp.concatenate(parts)

        def residuals(p: dict, d: IntervalData) -> jax.Array:
            return jnp.concatenate([data_residuals(p, d), prior_residuals(p, d.scales)])

        def frame_jacobian(beta, beta_head, theta_t, trans_t, smp, nrm, tgt, w, sigma, scale):
            """A frame's data residuals by (beta, beta_head, theta_t, trans_t), (N,K), (N,Kh),
            (N,Jf,3), (N,3): the robust slope times the point-to-plane direction, through
            the chain rule of :func:`projected_point_jacobian`."""
            theta = full_pose(theta_t)
            pts, _ = posed_samples(self.surface, smp, beta, beta_head, theta, trans_t, cam)
            e = jnp.sum(nrm * (tgt - pts), axis=-1)
            slope = jax.vmap(jax.grad(geman_mcclure_residual), in_axes=(0, None))(e, sigma)
            direction = -(slope * w * scale)[:, None] * nrm
            jb, jh, jth = projected_point_jacobian(self.surface, smp, beta, beta_head, theta,
                                                   cam, direction, free_j)
            return jb, jh, jth, direction

        def jacobian(flat: jax.Array, d: IntervalData, unravel) -> jax.Array:
            """(m, n) in ravel order (beta, beta_head, theta, trans), block-sparse per frame."""
            p = unravel(flat)
            t = p["trans"].shape[0]
            jb, jh, jth, jtr = jax.vmap(
                frame_jacobian, in_axes=(None, None, 0, 0, 0, 0, 0, 0, None, None))(
                p["beta"], p["beta_head"], p["theta"], p["trans"], d.samples, d.normals,
                d.targets, d.weights, d.sigma, d.scales[0])
            n_pts = jb.shape[1]
            eye = jnp.eye(t, dtype=flat.dtype)
            jth = jnp.einsum("tnp,ts->tnsp", jth.reshape(t, n_pts, -1), eye).reshape(
                t, n_pts, -1)
            jtr = jnp.einsum("tnp,ts->tnsp", jtr, eye).reshape(t, n_pts, -1)
            j_data = jnp.concatenate([jb, jh, jth, jtr], axis=-1).reshape(t * n_pts, -1)
            j_prior = jax.jacfwd(lambda f: prior_residuals(unravel(f), d.scales))(flat)
            return jnp.concatenate([j_data, j_prior])

        def normal_equations(flat: jax.Array, d: IntervalData, unravel):
            """(cost, JᵀJ (n,n), Jᵀr (n,)) assembled from the per-frame blocks of the data
            Jacobian (shape × shape summed over frames, shape × frame t's pose, frame t's
            pose × itself: no products with the other frames' zero columns) plus the priors'
            (dense, few rows). Same ravel order as :func:`jacobian`."""
            p = unravel(flat)
            t = p["trans"].shape[0]
            args = (p["beta"], p["beta_head"], p["theta"], p["trans"], d.samples, d.normals,
                    d.targets, d.weights, d.sigma, d.scales[0])
            axes = (None, None, 0, 0, 0, 0, 0, 0, None, None)
            r = jax.vmap(frame_residuals, in_axes=axes)(*args)            # (T,N)
            jb, jh, jth, jtr = jax.vmap(frame_jacobian, in_axes=axes)(*args)
            a = jnp.concatenate([jb, jh], axis=-1)                         # (T,N,S) shape
            b = jnp.concatenate([jth.reshape(*jth.shape[:2], -1), jtr], axis=-1)  # (T,N,P)
            n_s, n_th = a.shape[-1], jth.shape[2] * 3
            h = jnp.zeros((flat.size, flat.size), flat.dtype)
            g = jnp.zeros(flat.size, flat.dtype)
            h = h.at[:n_s, :n_s].set(jnp.einsum("tns,tnq->sq", a, a))
            g = g.at[:n_s].set(jnp.einsum("tns,tn->s", a, r))
            sp = jnp.einsum("tns,tnp->tsp", a, b)
            pp = jnp.einsum("tnp,tnq->tpq", b, b)
            gp = jnp.einsum("tnp,tn->tp", b, r)
            for k in range(t):
                cols = jnp.asarray(np.concatenate([
                    n_s + k * n_th + np.arange(n_th), n_s + t * n_th + 3 * k + np.arange(3)]))
                h = h.at[:n_s, cols].set(sp[k]).at[cols, :n_s].set(sp[k].T)
                h = h.at[cols[:, None], cols[None, :]].set(pp[k])
                g = g.at[cols].set(gp[k])
            rp = prior_residuals(p, d.scales)
            jp = jax.jacfwd(lambda f: prior_residuals(unravel(f), d.scales))(flat)
            cost = 0.5 * (jnp.sum(r * r) + jnp.sum(rp * rp))
            return cost, h + jp.T @ jp, g + jp.T @ rp

        lm = LeastSquaresSettings(max_iter=level.lm_iterations, tol=1e-5)

        @jax.jit
        def solve(p: dict, d: IntervalData):
            unravel = ravel_pytree(p)[1]
            sol = least_squares(residuals, p, d, settings=lm,
                                normal_fn=lambda f, d: normal_equations(f, d, unravel))
            return sol.params, sol.cost

        @jax.jit
        def interval_normal_equations(p: dict, d: IntervalData):
            flat, unravel = ravel_pytree(p)
            return normal_equations(flat, d, unravel)

        self.normal_equations = interval_normal_equations

        cost = jax.jit(lambda p, d: solution_cost(residuals, p, d))

        @jax.jit
        def posed(p: dict) -> jax.Array:
            kh = p["beta_head"].shape[0]
            rest = rest_vertices(body, p["beta"], p["beta_head"] if kh else None)

            def one(theta_t, trans_t):
                return pose_vertices(body, rest, full_pose(theta_t), jnp.zeros(3))[0] @ cam.T \
                    + trans_t

            return jax.vmap(one)(p["theta"], p["trans"])

        self.solve, self.cost, self.posed = solve, cost, posed
        self.residuals = residuals

        @jax.jit
        def interval_jacobian(p: dict, d: IntervalData) -> jax.Array:
            flat, unravel = ravel_pytree(p)
            return jacobian(flat, d, unravel)

        self.jacobian = interval_jacobian

    def interval_data(self, matches: Sequence[Correspondences]) -> IntervalData:
        """Stack the (padded) matches of an interval's frames for the solver."""
        smp = [surface_samples(self.surface, self.skin_weights, c.vertex_ids, c.bary)
               for c in matches]
        samples = jax.tree_util.tree_map(lambda *a: jnp.stack(a), *smp)
        stack = {k: jnp.asarray(np.stack([getattr(c, k) for c in matches]))
                 for k in ("normals", "targets", "weights")}
        return IntervalData(samples=samples, **stack,
                            sigma=jnp.asarray(self.level.sigma_m, jnp.float32),
                            scales=self.scales)


def _frozen_free(model: DeltaModel, frozen: Sequence[str]) -> np.ndarray:
    names = model.joint_names
    return np.array([j for j, n in enumerate(names) if n not in frozen], np.int32)


def _correspond(solver: _LevelSolver, params: dict, clouds: Sequence[FrameCloud],
                trees: Sequence[tuple], grid: PinholeGrid, settings: Stage1Settings,
                rng: np.random.Generator) -> tuple[IntervalData, list[Correspondences]]:
    """Both directions per frame: data→visible model (``n_points``, the paper's E_S), visible
    model→data (``n_points // 2``) and, where the cloud records free space, visible head
    points the camera saw past → the silhouette (``n_points // 8``); returns the solver data
    and the data→model matches (for statistics)."""
    verts = np.asarray(solver.posed(params))
    n_data, n_model = solver.level.n_points, solver.level.n_points // 2
    n_free = solver.level.n_points // 8 if any(c.free_space is not None for c in clouds) else 0
    raw, both = [], []
    for t, cloud in enumerate(clouds):
        background, data_tree = trees[t]
        pts = cloud.points
        if len(pts) > n_data:
            pts = pts[np.sort(rng.choice(len(pts), n_data, replace=False))]
        vis = visible_faces(verts[t], solver.faces, grid)
        fwd = match(pts, verts[t], solver.faces, grid, background=background,
                    max_distance=settings.max_match_m, face_ids=vis)
        rev = match_model_to_data(verts[t], solver.faces, vis, data_tree, cloud.normals,
                                  n_model, rng, background=background)
        rows = concat(pad(fwd, n_data, rng), pad(rev, n_model, rng))
        if n_free:
            free = (match_free_space(verts[t], solver.faces, vis, cloud.free_space, n_free, rng,
                                     margin_m=settings.free_space_margin_m,
                                     vertex_mask=solver.free_space_vertices)
                    if cloud.free_space is not None else no_matches())
            free = replace(free, weights=free.weights * np.float32(settings.free_space_weight))
            rows = concat(rows, pad(free, n_free, rng))
        raw.append(fwd)
        both.append(rows)
    return solver.interval_data(both), raw


def _fit(solver: _LevelSolver, params: dict, clouds, trees, grid, settings, rounds, rng):
    """Alternate correspondences and LM solves; returns params, final cost and matches."""
    for _ in range(rounds):
        data, _ = _correspond(solver, params, clouds, trees, grid, settings, rng)
        params, _ = solver.solve(params, data)
    data, raw = _correspond(solver, params, clouds, trees, grid, settings, rng)
    return params, float(solver.cost(params, data)), raw


def _frame_fit(c: Correspondences, n_points: int, settings: Stage1Settings, index: int,
               reinit: bool = False) -> FrameFit:
    used = c.weights > 0
    inl = used & (c.distances < settings.inlier_m)
    mean = float(np.mean(c.distances[used])) * 1000 if used.any() else float("nan")
    return FrameFit(index, mean, float(inl.sum() / max(n_points, 1)), reinit)


def _to_fine(params: dict, level: Level) -> dict:
    beta = jnp.zeros(level.n_shape).at[: params["beta"].shape[0]].set(params["beta"])
    head = jnp.zeros(level.n_head).at[: params["beta_head"].shape[0]].set(params["beta_head"])
    return {**params, "beta": beta, "beta_head": head}


def _to_coarse(params: dict, level: Level) -> dict:
    return {**params, "beta": params["beta"][: level.n_shape],
            "beta_head": jnp.zeros(level.n_head)}


def _initial_params(model: DeltaModel, clouds: Sequence[FrameCloud], free: np.ndarray,
                    level: Level, yaw: float) -> dict:
    """Mean shape, mean pose, turned by ``yaw`` about the vertical, at the clouds' centroid."""
    theta = np.zeros((len(model.joint_names), 3), np.float32)
    prior = model.pose_prior
    theta[np.asarray(prior.joint_index)] = np.asarray(prior.mean).reshape(-1, 3)
    theta[0] = [0.0, yaw, 0.0]
    centre_model = np.asarray(model.coarse.template).mean(axis=0)
    trans = []
    for cloud in clouds:
        c = np.median(cloud.points, axis=0) + [0.0, 0.0, 0.1]  # seen surface -> body centre
        trans.append(c - MODEL_TO_CAMERA @ centre_model)
    t = len(clouds)
    return {"beta": jnp.zeros(level.n_shape), "beta_head": jnp.zeros(level.n_head),
            "theta": jnp.asarray(np.repeat(theta[None, free], t, axis=0)),
            "trans": jnp.asarray(np.asarray(trans, np.float32))}


def _shift(params: dict, t_new: int, step: int = 1) -> dict:
    """Start the next interval ``step`` frames later: drop the first ``step`` frames,
    extrapolate as many new last ones (root and translation at constant velocity, other
    joints held)."""
    th, tr = params["theta"], params["trans"]
    for _ in range(step):
        nxt_th, nxt_tr = th[-1], tr[-1]
        if th.shape[0] >= 2:  # constant velocity for the body's orientation and position only
            nxt_th = nxt_th.at[0].set(2 * th[-1, 0] - th[-2, 0])
            nxt_tr = 2 * tr[-1] - tr[-2]
        th = jnp.concatenate([th[1:], nxt_th[None]])
        tr = jnp.concatenate([tr[1:], nxt_tr[None]])
    return {**params, "theta": th[-t_new:], "trans": tr[-t_new:]}


def _interval_starts(n_frames: int, size: int, step: int) -> list[int]:
    """The first frames of the intervals of ``size`` frames over ``n_frames``, ``step``
    apart, the last one moved to end at the last frame."""
    if step < 1:
        raise ValueError(f"interval_step must be >= 1, got {step}")
    starts = list(range(0, n_frames - size + 1, step))
    if starts[-1] != n_frames - size:
        starts.append(n_frames - size)
    return starts


def _average_poses(estimates: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray,
                                                                            np.ndarray]:
    """Mean of pose estimates (theta (J,3), trans (3,)): rotations of the root averaged on
    SO(3), other joints' axis-angles averaged, translations averaged."""
    thetas = np.stack([e[0] for e in estimates])
    root = Rotation.from_rotvec(thetas[:, 0]).mean().as_rotvec()
    theta = thetas.mean(axis=0)
    theta[0] = root
    return theta, np.mean([e[1] for e in estimates], axis=0)


def run_stage1(model: DeltaModel, clouds: Sequence[FrameCloud], frame_indices: Sequence[int],
               grid: PinholeGrid, settings: Stage1Settings = Stage1Settings(),
               progress: Progress | None = None) -> Stage1Result:
    """Fit shape and per-frame pose to ``clouds`` (one per frame, depth-camera frame).

    ``grid`` gives the visibility rays of the depth camera. Frames with fewer than
    ``settings.min_points`` points are skipped and reported. Raises ``FitError`` when no frame
    is usable.
    """
    timings: dict[str, float] = {}
    usable = [i for i, c in enumerate(clouds) if len(c) >= settings.min_points]
    skipped = tuple(frame_indices[i] for i in range(len(clouds)) if i not in usable)
    if not usable:
        raise FitError(f"no frame has at least {settings.min_points} foreground points "
                       f"(of {len(clouds)} frames): is the person in front of the sensor?")
    rng = np.random.default_rng(settings.seed)
    free = _frozen_free(model, settings.frozen_joints)
    t0 = time.perf_counter()
    coarse = _LevelSolver(model, settings.coarse, settings, free)
    fine = _LevelSolver(model, settings.fine, settings, free)
    timings["setup_s"] = time.perf_counter() - t0
    trees = {i: (cKDTree(clouds[i].background_points) if len(clouds[i].background_points)
                 else None, cKDTree(clouds[i].points)) for i in usable}
    size = min(3, len(usable))
    starts = _interval_starts(len(usable), size, settings.interval_step)
    estimates: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {i: [] for i in usable}
    betas: list[np.ndarray] = []
    fits: dict[int, FrameFit] = {}
    prev: dict | None = None
    recent: list[float] = []  # robust residuals (m) of the frames fitted so far, in order
    interval_times = []
    for n, s in enumerate(starts):
        frames = usable[s:s + size]
        cl = [clouds[i] for i in frames]
        tr = [trees[i] for i in frames]
        t_start = time.perf_counter()
        if prev is None:
            params, raw, reinit = _first_interval(model, coarse, fine, cl, tr, grid, free,
                                                  settings, rng)
        else:
            advance = s - starts[n - 1]
            params, raw, reinit = _next_interval(model, coarse, fine,
                                                 _shift(prev, size, advance), cl,
                                                 tr, grid, free, settings, rng,
                                                 recent[-settings.recent_frames:])
        interval_times.append(time.perf_counter() - t_start)
        theta_full = np.zeros((len(frames), len(model.joint_names), 3), np.float32)
        theta_full[:, free] = np.asarray(params["theta"])
        for k, i in enumerate(frames):
            estimates[i].append((theta_full[k], np.asarray(params["trans"][k])))
            fits[i] = _frame_fit(raw[k], min(len(clouds[i]), fine.level.n_points), settings,
                                 frame_indices[i], reinit)
        betas.append(np.concatenate([np.asarray(params["beta"]),
                                     np.asarray(params["beta_head"])]))
        new = raw if prev is None else raw[-advance:]  # the frames this interval added
        recent += [_robust_residual(c, settings.max_match_m) for c in new]
        prev = params
        if progress:
            progress((n + 1) / len(starts), f"interval {n + 1}/{len(starts)}")
    timings["fit_s"] = float(sum(interval_times))
    timings["first_interval_s"] = interval_times[0]
    if len(interval_times) > 1:
        timings["interval_median_s"] = float(np.median(interval_times[1:]))
    shape = np.mean(betas, axis=0)
    beta, beta_head = shape[: settings.fine.n_shape], shape[settings.fine.n_shape:]
    thetas, transes = zip(*(_average_poses(estimates[i]) for i in usable), strict=True)
    theta, trans = np.stack(thetas).astype(np.float32), np.stack(transes).astype(np.float32)
    t0 = time.perf_counter()
    seen, facing = _seen_vertices(model, beta, beta_head, theta, trans,
                                  [trees[i][1] for i in usable], settings)
    limbs_of = limb_vertices(np.asarray(model.fine.skin_weights), model.fine.parents)
    confidence = joint_confidence(seen, limbs_of, facing)
    limbs = [int(j) for j in free if j != 0]
    still = is_still(theta, confidence, limbs, min_share=settings.still_share,
                     max_spread_deg=settings.still_spread_deg)
    if still:
        shared = shared_pose(theta, confidence).astype(np.float32)
        theta, trans = _realigned(model, beta, beta_head, theta, shared, trans, seen)
    else:
        theta = interpolate_unseen(theta, confidence,
                                   np.asarray([frame_indices[i] for i in usable], np.float64),
                                   min_share=settings.hidden_share).astype(np.float32)
    timings["unseen_s"] = time.perf_counter() - t0
    joints = camera_joints(model, beta, beta_head, None, theta, trans)
    return Stage1Result(beta.astype(np.float32), beta_head.astype(np.float32), theta, trans,
                        joints, tuple(frame_indices[i] for i in usable), skipped,
                        tuple(fits[i] for i in usable), timings,
                        confidence.astype(np.float32), still)


def _realigned(model: DeltaModel, beta, beta_head, theta, shared, trans, seen
               ) -> tuple[np.ndarray, np.ndarray]:
    """The ``shared (T,J,3)`` pose with each frame's root rotation and translation moved so
    that its seen vertices (``seen (T,V)``) lie where the frame's own fit ``theta``,
    ``trans`` put them (which explains that frame's points): one body pose for all frames,
    only the body's orientation and position per frame."""
    own = np.asarray(posed_model(model, beta, beta_head, None, theta, trans), np.float64)
    moved = np.asarray(posed_model(model, beta, beta_head, None, shared, trans), np.float64)
    rest = rest_vertices(model.fine, jnp.asarray(beta), jnp.asarray(beta_head))
    root_joint = np.asarray(pose_vertices(model.fine, rest, jnp.zeros_like(jnp.asarray(
        theta[0])), jnp.zeros(3))[1][0], np.float64)
    out_theta, out_trans = shared.copy(), np.asarray(trans, np.float64).copy()
    for t in range(len(theta)):
        w = seen[t].astype(np.float64)
        if w.sum() < 100:  # too little seen to tell: align the whole body
            w = np.ones_like(w)
        r, d = rigid_fit(moved[t], own[t], w)
        out_theta[t, 0], out_trans[t] = moved_root(shared[t, 0], out_trans[t], r, d,
                                                   root_joint, MODEL_TO_CAMERA)
    return out_theta.astype(np.float32), out_trans.astype(np.float32)


def _seen_vertices(model: DeltaModel, beta, beta_head, theta, trans, data_trees,
                   settings: Stage1Settings) -> tuple[np.ndarray, np.ndarray]:
    """(T,V) bool each: the fine model's vertices seen in each frame (facing the camera, not
    hidden by the body, within ``settings.seen_m`` of a data point) and those facing it."""
    faces = np.asarray(model.fine.faces)
    verts = np.asarray(posed_model(model, beta, beta_head, None, theta, trans))
    seen = np.zeros(verts.shape[:2], bool)
    facing = np.zeros(verts.shape[:2], bool)
    for t, tree in enumerate(data_trees):
        v = verts[t]
        normals = np.zeros_like(v)
        cross = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
        for k in range(3):
            np.add.at(normals, faces[:, k], cross)
        facing[t] = np.einsum("vi,vi->v", normals, v) < 0  # camera at the origin
        visible = np.flatnonzero(facing[t] & visible_vertices(v, faces))
        near = tree.query(v[visible], distance_upper_bound=settings.seen_m)[0]
        seen[t, visible[np.isfinite(near)]] = True
    return seen, facing


def _coarse_then_fine(coarse, fine, params, cl, tr, grid, settings, rng, rounds):
    params, _, _ = _fit(coarse, params, cl, tr, grid, settings, rounds[0], rng)
    return _fit(fine, _to_fine(params, fine.level), cl, tr, grid, settings, rounds[1], rng)


def _first_interval(model, coarse, fine, cl, tr, grid, free, settings, rng):
    """Each frame's facing found on its own, then the interval fitted from those facings."""
    init = _initial_params(model, cl, free, coarse.level, 0.0)
    init = _with_facings(init, _screen_facings(model, coarse, cl, tr, grid, free, settings, rng))
    p, _, raw = _coarse_then_fine(coarse, fine, init, cl, tr, grid, settings, rng,
                                  (coarse.level.rounds, fine.level.rounds))
    return p, raw, False


def _with_facings(params: dict, yaws: Sequence[float]) -> dict:
    """``params`` with each frame's root turned to its yaw (rad, about the body's vertical)."""
    theta = np.asarray(params["theta"]).copy()
    theta[:, 0] = [[0.0, y, 0.0] for y in yaws]
    return {**params, "theta": jnp.asarray(theta)}


def _screen_facings(model, coarse, cl, tr, grid, free, settings, rng) -> list[float]:
    """Per frame, the yaw of ``settings.facings`` whose short coarse fit explains the frame's
    points best. The (frame, yaw) trials are packed as many at a time as the interval has
    frames into one interval whose "frames" are independent (velocity weights zero), so the
    compiled solver is reused."""
    trials = [(k, yaw) for k in range(len(cl)) for yaw in settings.facings]
    score = {}
    for start in range(0, len(trials), len(cl)):
        batch = trials[start:start + len(cl)]
        batch += [batch[-1]] * (len(cl) - len(batch))
        clouds, trees = [cl[k] for k, _ in batch], [tr[k] for k, _ in batch]
        init = _initial_params(model, clouds, free, coarse.level, 0.0)
        params = _with_facings(init, [y for _, y in batch])
        for _ in range(settings.facing_rounds):
            data, _ = _correspond(coarse, params, clouds, trees, grid, settings, rng)
            data = replace(data, scales=data.scales.at[4:].set(0.0))
            params, _ = coarse.solve(params, data)
        _, raw = _correspond(coarse, params, clouds, trees, grid, settings, rng)
        for (k, yaw), c in zip(batch, raw, strict=True):
            score[k, yaw] = _robust_residual(c, settings.inlier_m)
    return [min(settings.facings, key=lambda y, k=k: score[k, y]) for k in range(len(cl))]


def _robust_residual(c: Correspondences, cap_m: float) -> float:
    """Mean distance (m) of a frame's points to the model, each capped at ``cap_m``
    (unmatched points count as the cap)."""
    return float(np.where(c.weights > 0, np.minimum(c.distances, cap_m), cap_m).mean())


def _failed(raw: Sequence[Correspondences], n_points: int, settings: Stage1Settings,
            recent: Sequence[float]) -> bool:
    """The interval's fit has failed: its new (last) frame has too few inliers, or one of its
    frames' robust residual jumped above ``jump_ratio`` times the median of the ``recent``
    frames' residuals."""
    last = raw[-1]
    ok = (last.weights > 0) & (last.distances < settings.inlier_m)
    if ok.sum() < settings.min_inlier_ratio * min(len(last.weights), n_points):
        return True
    worst = max(_robust_residual(c, settings.max_match_m) for c in raw)
    return len(recent) >= 3 and worst > settings.jump_ratio * float(np.median(recent))


def _interval_residual(raw: Sequence[Correspondences], settings: Stage1Settings) -> float:
    """Mean over an interval's frames of their capped mean point distance (m)."""
    return float(np.mean([_robust_residual(c, settings.max_match_m) for c in raw]))


def _next_interval(model, coarse, fine, start, cl, tr, grid, free, settings, rng, recent):
    """Warm start from the previous interval. When the new frame's fit has failed, also try
    the same root with the limbs back at the prior's mean pose, and (if that fails too) each
    frame's facing screened afresh; keep the candidate whose points are explained best."""
    params, _, raw = _coarse_then_fine(coarse, fine, _to_coarse(start, coarse.level), cl, tr,
                                       grid, settings, rng, settings.warm_rounds)
    if not _failed(raw, fine.level.n_points, settings, recent):
        return params, raw, False
    best = (params, raw)
    mean_pose = _initial_params(model, cl, free, coarse.level, 0.0)
    reset = {**mean_pose, "beta": start["beta"][: coarse.level.n_shape],
             "theta": mean_pose["theta"].at[:, 0].set(start["theta"][:, 0]),
             "trans": start["trans"]}
    rounds = (coarse.level.rounds, fine.level.rounds)
    p, _, r = _coarse_then_fine(coarse, fine, reset, cl, tr, grid, settings, rng, rounds)
    if _interval_residual(r, settings) < _interval_residual(best[1], settings):
        best = (p, r)
    if _failed(best[1], fine.level.n_points, settings, recent):
        yaws = _screen_facings(model, coarse, cl, tr, grid, free, settings, rng)
        init = _with_facings({**mean_pose, "beta": start["beta"][: coarse.level.n_shape]}, yaws)
        p, _, r = _coarse_then_fine(coarse, fine, init, cl, tr, grid, settings, rng, rounds)
        if _interval_residual(r, settings) < _interval_residual(best[1], settings):
            best = (p, r)
    return best[0], best[1], True
