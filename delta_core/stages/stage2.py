"""Stage 2 (paper Sec. 4, objective 6): per-frame alignments, a personalised shape, the texture.

From stage 1's shape and poses, at resolution 1 only, alternate for ``rounds`` rounds:

1. **Alignments** T^t, one free mesh per frame (the model's topology, camera frame), each
   minimising λ_S E_S (Geman–McClure point-to-plane distances of the frame's points to the
   alignment's visible surface, correspondences recomputed between solves) + λ_cpl E_cpl
   (edge vectors of T^t against the posed model M(S, θ^t); edges the camera does not see are
   held stiffer, so the hidden side follows the model) + λ_U E_U (ratio-of-Gaussians
   photometric term against the colour frame, textured with the current U; coarse to fine in
   image space, one scale per round) + a weak pull of each vertex towards the model. The
   frames are independent problems, solved together under ``vmap`` by matrix-free
   Levenberg–Marquardt.
2. **Poses** θ^t: the posed model refitted to its alignment (visible vertices; the hidden ones,
   which follow the model, weakly) with the pose prior and joint limits; hands, fingers and
   toes keep stage 1's rotation.
3. **Shape** S = S(β) + O: a free per-vertex offset field O (V,3), solved by linear least
   squares from all alignments "unposed" through the skinning of their frames (seen vertices
   weigh more; none on the hands, whose pose is not fitted) with a smoothness term over mesh
   edges (E_sh; the paper penalises differences of adjacent triangles' deformation
   gradients, here the membrane energy of O over edges).
   Then the head's rotation alone is refitted to the head's depth points on the personalised
   head (:mod:`head_pose`; the paper refines the head pose for the face).
4. **Texture** U: blended from all frames on the alignments (:mod:`texture_map`).

Steps 1–2 are per frame (:func:`align_frames`, on any subset of the frames), 3–4 over all
frames (:func:`next_round`); :func:`run_stage2` runs the rounds in one process, the service
runs the per-frame step in parts on several workers (``delta_core.pipeline``).

Camera frame as in stage 1 (depth camera, x right, y down, z forward, metres): posed model
vertices are ``MODEL_TO_CAMERA @ pose_vertices(...) + trans``. The colour camera is reached by
the rig's ``rotation``/``translation_m``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.geometry.camera import StereoRig
from delta_core.geometry.cloud import FrameCloud
from delta_core.geometry.color import from_srgb8, to_srgb8
from delta_core.geometry.uv_atlas import UvAtlas, uv_atlas
from delta_core.model import (
    FROZEN_JOINTS,
    DeltaModel,
    joint_limit_residuals,
    pose_prior_residuals,
    shaped_share,
)
from delta_core.objectives.coupling import coupling_residuals, mesh_edges
from delta_core.objectives.photometric import (
    Camera,
    PhotometricFrame,
    PixelRaster,
    downsample,
    photometric_residuals,
    rasterise,
    ratio_of_gaussians,
)
from delta_core.objectives.robust import geman_mcclure_residual
from delta_core.objectives.surface import (
    MODEL_TO_CAMERA,
    posed_samples,
    skinned_surface,
    surface_samples,
)
from delta_core.solvers import LeastSquaresSettings, least_squares
from delta_core.stages.correspondence import PinholeGrid, match, pad, visible_faces
from delta_core.stages.head_pose import HeadPoseSettings, make_head_solver, refine_head_poses
from delta_core.stages.posed import camera_joints, posed_model
from delta_core.stages.texture_map import DepthCheck, TextureMap, TextureSettings, blend_texture

Progress = Callable[[float, str], None]


@dataclass(frozen=True)
class Stage2Settings:
    """Weights (as residual scales, metres unless noted) and sizes of stage 2."""

    rounds: int = 3
    #: colour-image downsampling of E_U per round (coarse to fine in image space; 0: no E_U,
    #: the first round, where the alignments are still far from the data, is geometric only)
    image_scales: tuple[int, ...] = (0, 4, 2)
    correspondence_rounds: int = 2
    lm_iterations: int = 8
    cg_iterations: int = 30
    #: rounds with E_U refine an alignment already close to the data: fewer, costlier steps
    photometric_lm_iterations: int = 3
    photometric_cg_iterations: int = 30
    n_points: int = 5000           # data points per frame
    sigma_m: float = 0.01          # Geman–McClure scale of E_S
    noise_m: float = 0.002         # E_S residuals are divided by this
    coupling_m: float = 0.003      # E_cpl edge residual scale, edges the depth camera sees
    hidden_coupling_m: float = 0.0005   # ... edges it does not see
    anchor_m: float = 0.03         # weak pull of every alignment vertex towards the model
    photometric_weight: float = 1.0     # λ_U per 10,000 compared pixels
    max_match_m: float = 0.1
    pose_noise_m: float = 0.005    # pose refit: vertex residuals divided by this
    pose_points: int = 3000        # seen vertices used in the pose refit
    #: unseen vertices in the pose refit, held at their alignment (which follows the model
    #: there) with this weight relative to a seen one: a limb the camera does not see stays
    #: where the last pose put it instead of drifting with the prior
    pose_hidden_points: int = 1000
    pose_hidden_weight: float = 0.3
    pose_weight: float = 1.0
    limit_weight: float = 1000.0
    pose_iterations: int = 8
    shape_smoothness: float = 1.0   # λ_sh relative to one seen vertex in one frame
    shape_hidden_weight: float = 0.02   # weight of a vertex no depth pixel saw, per frame
    shape_cg_iterations: int = 300
    frozen_joints: tuple[str, ...] = FROZEN_JOINTS  # kept at stage 1's rotation
    #: the head's rotation refitted to the head's depth points after each shape refit, so
    #: the next alignments (and the texture) see the face where it is; None: not refined
    head_pose: HeadPoseSettings | None = field(default_factory=HeadPoseSettings)
    texture: TextureSettings = field(default_factory=TextureSettings)
    #: the size of stage 1's texture (blended on stage 1's posed model at the start: a
    #: figure to compare with, ``texture_stage1.png``) when no E_U reads it; its photometric
    #: error is measured at 1/2 of the colour resolution, where a 512² map holds all the
    #: detail a 2048² one would show
    initial_texture_size: int = 512
    seed: int = 0


@dataclass(frozen=True)
class Stage2Frame:
    """One frame's input: ``cloud`` (depth-camera points), ``color (Hc,Wc,3)`` uint8 sRGB,
    ``depth_m (H,W)`` the depth image (0 = no return)."""

    cloud: FrameCloud
    color: np.ndarray
    depth_m: np.ndarray


@dataclass(frozen=True)
class Stage2Result:
    """``offsets (V,3)`` the personalised shape beyond β (rest pose, model frame, metres);
    per frame ``theta (T,J,3)``, ``trans (T,3)``, ``joints (T,J,3)`` (camera frame),
    ``alignments (T,V,3)`` (camera frame); ``texture`` the final blended map and
    ``initial_texture`` the one blended on stage 1's posed model; ``stats`` per-frame and
    per-round figures; ``timings`` seconds."""

    offsets: np.ndarray
    theta: np.ndarray
    trans: np.ndarray
    joints: np.ndarray
    alignments: np.ndarray
    texture: TextureMap
    initial_texture: TextureMap
    stats: dict
    timings: dict[str, float | list[float]]


# --- alignments ---------------------------------------------------------------------------

@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class AlignmentData:
    """One frame's fixed inputs of the alignment solve: ``model (V,3)`` the posed model;
    data correspondences ``vertex_ids (N,3)``, ``bary (N,3)``, ``normals (N,3)``,
    ``targets (N,3)``, ``weights (N,)``; ``edge_scale (E,)`` 1/coupling scale per edge;
    ``colour`` the photometric frame (or None) and the weight of its residuals."""

    model: jax.Array
    vertex_ids: jax.Array
    bary: jax.Array
    normals: jax.Array
    targets: jax.Array
    weights: jax.Array
    edge_scale: jax.Array
    colour: PhotometricFrame | None
    photometric_scale: jax.Array


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SharedData:
    """Inputs of the alignment solve common to all frames: the depth-to-colour ``rotation
    (3,3)`` and ``translation (3,)``, the current ``texture (T,T,3)`` linear RGB."""

    rotation: jax.Array
    translation: jax.Array
    texture: jax.Array


def alignment_residuals(vertices: jax.Array, d: AlignmentData, shared: SharedData,
                        edges: jax.Array, faces: jax.Array, uv_corners: jax.Array,
                        s: Stage2Settings) -> jax.Array:
    """All residuals of one frame's alignment ``vertices (V,3)`` (camera frame)."""
    pts = jnp.einsum("nk,nkc->nc", d.bary, vertices[d.vertex_ids])
    r = jnp.sum(d.normals * (d.targets - pts), -1)
    data = geman_mcclure_residual(r, s.sigma_m) * d.weights / s.noise_m
    cpl = coupling_residuals(vertices, d.model, edges, d.edge_scale)
    anchor = (vertices - d.model).reshape(-1) / s.anchor_m
    parts = [data, cpl, anchor]
    if d.colour is not None:
        in_colour = vertices @ shared.rotation.T + shared.translation
        parts.append(photometric_residuals(in_colour, faces, uv_corners, shared.texture,
                                           d.colour)
                     * d.photometric_scale)
    return jnp.concatenate(parts)


def alignment_jtj_diagonal(vertices: jax.Array, d: AlignmentData, edges: jax.Array,
                           s: Stage2Settings) -> jax.Array:
    """diag(JᵀJ) (V·3,) of the geometric residuals of :func:`alignment_residuals` (E_S,
    E_cpl, anchor) at ``vertices (V,3)``: the Jacobi preconditioner of the alignment solve
    (E_U's share is left to the conjugate gradients)."""
    pts = jnp.einsum("nk,nkc->nc", d.bary, vertices[d.vertex_ids])
    r = jnp.sum(d.normals * (d.targets - pts), -1)
    sigma2 = s.sigma_m * s.sigma_m
    slope = s.sigma_m * sigma2 * jax.lax.rsqrt(r * r + sigma2) ** 3  # d GM(r) / dr
    scale = (slope * d.weights / s.noise_m) ** 2                     # (N,)
    data = (scale[:, None, None] * d.bary[..., None] ** 2 * d.normals[:, None, :] ** 2)
    diag = jnp.zeros_like(vertices).at[d.vertex_ids].add(data)
    e2 = (d.edge_scale ** 2)[:, None]
    diag = diag.at[edges[:, 0]].add(e2).at[edges[:, 1]].add(e2)
    return (diag + 1.0 / s.anchor_m ** 2).reshape(-1)


def make_alignment_solver(faces: np.ndarray, edges: np.ndarray, uv_corners: np.ndarray,
                          s: Stage2Settings, photometric: bool = False):
    """``solve(vertices (T,V,3), data (batched AlignmentData), shared) -> (T,V,3)``, jitted,
    vmapped over frames."""
    faces_j, edges_j = jnp.asarray(faces), jnp.asarray(edges)
    uv_j = jnp.asarray(uv_corners, jnp.float32)
    lm = LeastSquaresSettings(
        max_iter=s.photometric_lm_iterations if photometric else s.lm_iterations, tol=1e-6,
        matrix_free=True,
        cg_iterations=s.photometric_cg_iterations if photometric else s.cg_iterations)

    def one(v, d, shared):
        return least_squares(
            lambda x, a: alignment_residuals(x, a[0], a[1], edges_j, faces_j, uv_j, s),
            v, (d, shared), settings=lm,
            precondition_fn=lambda x, a: alignment_jtj_diagonal(x.reshape(-1, 3), a[0],
                                                                edges_j, s)).params

    return jax.jit(jax.vmap(one, in_axes=(0, 0, None)))


def _edge_scales(faces: np.ndarray, edges: np.ndarray, seen_faces: np.ndarray,
                 s: Stage2Settings) -> np.ndarray:
    """1/coupling scale per edge: ``coupling_m`` for edges of seen triangles, else stiffer."""
    seen_v = np.zeros(faces.max() + 1, bool)
    seen_v[np.unique(faces[seen_faces])] = True
    seen = seen_v[edges[:, 0]] & seen_v[edges[:, 1]]
    return np.where(seen, 1.0 / s.coupling_m, 1.0 / s.hidden_coupling_m).astype(np.float32)


def photometric_frames(vertices_colour: Sequence[np.ndarray], faces: np.ndarray,
                       images: Sequence[np.ndarray], background: np.ndarray, rig: StereoRig,
                       scale: int, window: tuple[int, int, int] | None = None,
                       margin_px: int = 16) -> tuple[list[PhotometricFrame],
                                                     tuple[int, int, int]]:
    """E_U's inputs for each frame at 1/``scale`` resolution, cropped to one window size
    around the body so frames batch and the filters run on the body's pixels only.
    ``vertices_colour`` (V,3) per frame, colour-camera frame; ``images`` and ``background``
    (Hc,Wc,3) uint8 sRGB. ``window`` (height, width, pixels) fixes the crop and raster sizes
    (so repeated solves reuse one compiled program); when not given it is
    :func:`photometric_window`'s. Returns the frames and the window used."""
    cam, (h, w) = _colour_camera(rig, scale)
    bg = downsample(from_srgb8(background), scale).astype(np.float32)
    rasters = [rasterise(v, faces, cam, h, w) for v in vertices_colour]
    boxes = [_box(r) for r in rasters]
    window = window or _window_of(rasters, boxes, h, w, margin_px)
    hc, wc, n_px = window
    frames = []
    for r, box, img in zip(rasters, boxes, images, strict=True):
        r0 = int(np.clip((box[0] + box[1] + 1 - hc) // 2, 0, h - hc))
        c0 = int(np.clip((box[2] + box[3] + 1 - wc) // 2, 0, w - wc))
        rows, cols, face = np.asarray(r.rows) - r0, np.asarray(r.cols) - c0, np.asarray(r.face)
        keep = np.flatnonzero((rows >= 0) & (rows < hc) & (cols >= 0) & (cols < wc))[:n_px]
        n = len(keep)
        idx = np.zeros((3, n_px), np.int32)
        idx[0, :n], idx[1, :n], idx[2, :n] = rows[keep], cols[keep], face[keep]
        valid = np.zeros(n_px, np.float32)
        valid[:n] = 1.0
        raster = PixelRaster(*(jnp.asarray(x) for x in idx), jnp.asarray(valid), hc, wc)
        mask = np.zeros((hc, wc), np.float32)
        mask[idx[0, :n], idx[1, :n]] = 1.0
        obs = downsample(from_srgb8(img), scale).astype(np.float32)[r0:r0 + hc, c0:c0 + wc]
        crop_cam = Camera(cam.fx, cam.fy, cam.cx - c0, cam.cy - r0)
        frames.append(PhotometricFrame(ratio_of_gaussians(jnp.asarray(obs)),
                                       jnp.asarray(bg[r0:r0 + hc, c0:c0 + wc]),
                                       jnp.asarray(mask), raster, crop_cam))
    return frames, window


def photometric_window(vertices_colour: Sequence[np.ndarray], faces: np.ndarray,
                       rig: StereoRig, scale: int, margin_px: int = 16) -> tuple[int, int, int]:
    """The crop (height, width, pixels) at 1/``scale`` that holds every frame's body
    (``vertices_colour`` (V,3) per frame) with ``margin_px`` around it, rounded up."""
    cam, (h, w) = _colour_camera(rig, scale)
    rasters = [rasterise(v, faces, cam, h, w) for v in vertices_colour]
    return _window_of(rasters, [_box(r) for r in rasters], h, w, margin_px)


def _colour_camera(rig: StereoRig, scale: int) -> tuple[Camera, tuple[int, int]]:
    """The colour camera at 1/``scale`` and its image's (height, width) (see ``downsample``)."""
    c = rig.color.downsampled(scale)
    width, height = rig.color_size
    return (Camera(*(jnp.float32(x) for x in (c.fx, c.fy, c.cx, c.cy))),
            (height // scale, width // scale))


def _box(r) -> tuple[int, int, int, int]:
    rows, cols = np.asarray(r.rows), np.asarray(r.cols)
    return (rows.min(), rows.max(), cols.min(), cols.max()) if len(rows) else (0, 0, 0, 0)


def _window_of(rasters, boxes, h: int, w: int, margin_px: int) -> tuple[int, int, int]:
    def up(x: float, q: int) -> int:
        return int(np.ceil(x / q) * q)

    return (min(h, up(max(b[1] - b[0] for b in boxes) + 1 + 2 * margin_px, 32)),
            min(w, up(max(b[3] - b[2] for b in boxes) + 1 + 2 * margin_px, 32)),
            up(1.2 * max(max(len(np.asarray(r.rows)) for r in rasters), 1), 4096))


def depth_check(depth_m: np.ndarray, rig: StereoRig) -> DepthCheck:
    """The texture blend's check of a colour view against the frame's ``depth_m (H,W)``."""
    rot = np.asarray(rig.rotation, np.float64)
    return DepthCheck(depth_m, rig.depth, rot.T, -rot.T @ np.asarray(rig.translation_m))


def to_colour(vertices: np.ndarray, rig: StereoRig) -> np.ndarray:
    """Depth-camera points (...,3) -> colour-camera points (...,3) float32."""
    return (np.asarray(vertices, np.float64) @ np.asarray(rig.rotation).T
            + rig.translation_m).astype(np.float32)


# --- poses ----------------------------------------------------------------------------------

def make_pose_solver(model: DeltaModel, free: np.ndarray, s: Stage2Settings):
    """``solve(theta_free (T,Jf,3), trans (T,3), samples, targets (T,N,3), weights (T,N),
    surface) -> (theta_free, trans)``: the posed model fitted to alignment vertices."""
    n_joints = len(model.joint_names)
    prior = model.pose_prior
    cam = jnp.asarray(MODEL_TO_CAMERA, jnp.float32)
    free_j = jnp.asarray(free)
    lm = LeastSquaresSettings(max_iter=s.pose_iterations, tol=1e-6)

    def full(theta_free):
        return jnp.zeros((n_joints, 3), theta_free.dtype).at[free_j].set(theta_free)

    def residuals(p, a):
        surf, smp, beta, beta_head, tgt, w = a
        theta = full(p["theta"])
        pts, _ = posed_samples(surf, smp, beta, beta_head, theta, p["trans"], cam)
        fit = ((tgt - pts) * w[:, None]).reshape(-1) / s.pose_noise_m
        return jnp.concatenate([fit, pose_prior_residuals(prior, theta) * np.sqrt(s.pose_weight),
                                joint_limit_residuals(prior, theta) * np.sqrt(s.limit_weight)])

    def one(theta_free, trans, smp, tgt, w, surf, beta, beta_head):
        p = least_squares(residuals, {"theta": theta_free, "trans": trans},
                          (surf, smp, beta, beta_head, tgt, w), settings=lm).params
        return p["theta"], p["trans"]

    return jax.jit(jax.vmap(one, in_axes=(0, 0, 0, 0, 0, None, None, None)))


# --- shape ------------------------------------------------------------------------------------

def solve_offsets(model: DeltaModel, beta: jax.Array, beta_head: jax.Array, theta: jax.Array,
                  trans: jax.Array, targets: jax.Array, confidence: jax.Array,
                  edges: jax.Array, smoothness: float, iterations: int,
                  share: jax.Array) -> jax.Array:
    """Offsets O = share ⊙ X (V,3) minimising ``Σ_t Σ_v share_v c_v^t |M(S(β) + O, θ^t)_v −
    T_v^t|² + smoothness · Σ_(i,j)∈edges |O_i − O_j|² + 1e-6 |X|²``: ``share (V,)`` in [0, 1]
    (:func:`~delta_core.model.shaped_share`) confines them and weighs the evidence, so where
    the pose is not fitted the alignments neither shape the body nor move it.

    For fixed poses the posed model is affine in O (the joints follow O through the
    regressor), so this is a linear least-squares problem: conjugate gradients on its normal
    equations with Jacobian products of the posing, Jacobi-preconditioned. theta (T,J,3),
    trans (T,3) camera frame, targets (T,V,3) the alignments, confidence (T,V), edges (E,2).
    """
    m = share[:, None]

    def posed(o):
        return posed_model(model, beta, beta_head, o, theta, trans)

    zero = jnp.zeros_like(model.fine.template)
    base, linear = jax.linearize(posed, zero)
    linear_t = jax.linear_transpose(linear, zero)
    c = (confidence * share)[..., None]
    i, j = edges[:, 0], edges[:, 1]
    n = zero.shape[0]
    degree = jnp.zeros(n).at[i].add(1.0).at[j].add(1.0)

    def matvec(x):
        o = m * x
        diff = o[i] - o[j]
        lap = jnp.zeros_like(o).at[i].add(diff).at[j].add(-diff)
        return m * (linear_t(c * linear(o))[0] + smoothness * lap) + 1e-6 * x

    rhs = m * linear_t(c * (targets - base))[0]
    pre = 1.0 / (share**2 * (share * confidence.sum(0) + smoothness * degree) + 1e-6)
    x, _ = jax.scipy.sparse.linalg.cg(matvec, rhs, maxiter=iterations,
                                      M=lambda x: pre[:, None] * x)
    return m * x


# --- the stage ----------------------------------------------------------------------------------
#
# One round is a per-frame step (alignments and poses: independent problems, any subset of
# frames at a time, on any machine) and a step over all frames (shape, head poses, texture).
# ``run_stage2`` runs them in one process; the service runs the per-frame step in parts on
# several workers (``delta_core.pipeline``'s stage-2 steps). A frame's random samples depend on
# the seed, the round and the frame's index only, and E_U's crop is fixed per round from all
# frames, so a part gives the same result whichever frames share its batch.

@dataclass(frozen=True)
class Stage2Problem:
    """What every step of stage 2 reads and no step changes: the model and stage 1's shape
    ``beta (K,)``, ``beta_head (Kh,)``; the ``rig``, the depth camera's visibility ``grid`` and
    the colour background shot ``background_color (Hc,Wc,3)`` uint8; the mesh's ``faces
    (F,3)``, ``edges (E,2)``, ``uv_corners (F,3,2)``, the ``free`` joints' indices and a UV
    ``atlases`` per texture size the stage blends."""

    model: DeltaModel
    beta: np.ndarray
    beta_head: np.ndarray
    rig: StereoRig
    grid: PinholeGrid
    background_color: np.ndarray
    settings: Stage2Settings
    faces: np.ndarray
    edges: np.ndarray
    uv_corners: np.ndarray
    free: np.ndarray
    atlases: dict[int, UvAtlas]


@dataclass(frozen=True)
class Stage2Solvers:
    """The compiled solves (one per model and settings; reusable across recordings):
    alignments without and with E_U, poses, head poses (None when not refined)."""

    align: Callable
    align_photometric: Callable
    pose: Callable
    head: Callable | None


@dataclass(frozen=True)
class Stage2State:
    """The fit at the start of round ``rnd`` (0-based; ``rnd == rounds`` after the last):
    ``offsets (V,3)`` (rest pose, model frame, metres), per frame ``theta (T,J,3)``,
    ``trans (T,3)`` and ``alignments (T,V,3)`` (camera frame); ``texture`` the map this
    round's E_U reads (None without E_U; after the last round the final full-size map) and
    ``window`` E_U's crop (see :func:`photometric_frames`)."""

    rnd: int
    offsets: np.ndarray
    theta: np.ndarray
    trans: np.ndarray
    alignments: np.ndarray
    texture: TextureMap | None
    window: tuple[int, int, int] | None


@dataclass(frozen=True)
class AlignedFrames:
    """A round's per-frame step for some frames, in their order: ``alignments (t,V,3)``,
    ``theta (t,J,3)``, ``trans (t,3)`` (camera frame), ``seen (t,V)`` the vertices the depth
    camera sees; ``seconds`` of its alignments and pose refit, ``solve_seconds`` of each
    batched alignment solve (the first of a shape compiles)."""

    alignments: np.ndarray
    theta: np.ndarray
    trans: np.ndarray
    seen: np.ndarray
    seconds: dict[str, float]
    solve_seconds: tuple[float, ...] = ()


def make_stage2_problem(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray,
                        rig: StereoRig, grid: PinholeGrid, background_color: np.ndarray,
                        settings: Stage2Settings = Stage2Settings()) -> Stage2Problem:
    s = settings
    faces = np.asarray(model.fine.faces)
    uvs, uv_faces = np.asarray(model.uvs), np.asarray(model.uv_faces)
    sizes = ({s.texture.size, s.initial_texture_size}
             | {s.texture.size // (2 * k) for k in s.image_scales if k})
    return Stage2Problem(
        model, np.asarray(beta, np.float32), np.asarray(beta_head, np.float32), rig, grid,
        background_color, s, faces, mesh_edges(faces), uvs[uv_faces], _free_joints(model, s),
        {size: uv_atlas(uvs, uv_faces, size) for size in sorted(sizes)})


def make_stage2_solvers(model: DeltaModel,
                        settings: Stage2Settings = Stage2Settings()) -> Stage2Solvers:
    s = settings
    faces = np.asarray(model.fine.faces)
    edges = mesh_edges(faces)
    uv_corners = np.asarray(model.uvs)[np.asarray(model.uv_faces)]
    return Stage2Solvers(make_alignment_solver(faces, edges, uv_corners, s),
                         make_alignment_solver(faces, edges, uv_corners, s, True),
                         make_pose_solver(model, _free_joints(model, s), s),
                         make_head_solver(model, s.head_pose) if s.head_pose else None)


def _free_joints(model: DeltaModel, s: Stage2Settings) -> np.ndarray:
    """Indices of the joints whose rotation stage 2 fits (not ``s.frozen_joints``)."""
    return np.array([j for j, n in enumerate(model.joint_names) if n not in s.frozen_joints],
                    np.int32)


def begin_stage2(p: Stage2Problem, theta: np.ndarray, trans: np.ndarray,
                 frames: Sequence[Stage2Frame]) -> tuple[Stage2State, TextureMap]:
    """Round 0's state from stage 1's ``theta (T,J,3)``, ``trans (T,3)`` (the alignments
    start on the posed model, no offsets) and the texture blended on that posed model."""
    offsets = np.zeros(np.asarray(p.model.fine.template).shape, np.float32)
    theta = np.asarray(theta, np.float32)
    trans = np.asarray(trans, np.float32)
    verts = np.asarray(posed_model(p.model, p.beta, p.beta_head, offsets, theta, trans))
    scale = _image_scale(p.settings, 0)
    initial = (_blend(p, verts, frames, scale) if scale
               else _blend(p, verts, frames, size=p.settings.initial_texture_size))
    window = _window(p, verts, scale) if scale else None
    return Stage2State(0, offsets, theta, trans, verts, initial if scale else None,
                       window), initial


def align_frames(p: Stage2Problem, solvers: Stage2Solvers, state: Stage2State,
                 frame_ids: Sequence[int], frames: Sequence[Stage2Frame]) -> AlignedFrames:
    """Round ``state.rnd``'s alignments and then poses of the frames ``frame_ids`` (indices
    into the state's frames), ``frames`` their inputs."""
    s, faces, ids = p.settings, p.faces, np.asarray(frame_ids, int)
    rngs = [np.random.default_rng([s.seed, state.rnd, int(i)]) for i in ids]
    theta, trans = state.theta[ids], state.trans[ids]
    model_verts = np.asarray(posed_model(p.model, p.beta, p.beta_head, state.offsets, theta,
                                         trans))
    alignments = state.alignments[ids]
    scale = _image_scale(s, state.rnd)
    texture = (_eu_texture(state.texture.srgb, scale, s.texture.size) if scale
               else jnp.zeros((1, 1, 3), jnp.float32))
    shared = SharedData(jnp.asarray(p.rig.rotation, jnp.float32),
                        jnp.asarray(p.rig.translation_m, jnp.float32), texture)
    solve = solvers.align_photometric if scale else solvers.align
    t0 = time.perf_counter()
    solve_seconds = []
    for _ in range(s.correspondence_rounds):
        data = []
        for t, fr in enumerate(frames):
            seen = visible_faces(alignments[t], faces, p.grid)
            pts = fr.cloud.points
            if len(pts) > s.n_points:
                pts = pts[np.sort(rngs[t].choice(len(pts), s.n_points, replace=False))]
            c = pad(match(pts, alignments[t], faces, p.grid, face_ids=seen,
                          max_distance=s.max_match_m), s.n_points, rngs[t])
            data.append((model_verts[t], c, _edge_scales(faces, p.edges, seen, s)))
        colour = []
        if scale:
            colour, _ = photometric_frames(
                [to_colour(a, p.rig) for a in alignments], faces, [fr.color for fr in frames],
                p.background_color, p.rig, scale, state.window)
        batch = _batch(data, colour, s)
        t_solve = time.perf_counter()
        alignments = np.asarray(solve(jnp.asarray(alignments), batch, shared))
        solve_seconds.append(time.perf_counter() - t_solve)
    t1 = time.perf_counter()
    seen = np.stack([_seen_vertices(a, faces, p.grid) for a in alignments])  # (t,V)
    theta, trans = refit_poses(p.model, solvers.pose, p.free, jnp.asarray(p.beta),
                               jnp.asarray(p.beta_head), state.offsets, theta, trans,
                               alignments, seen, s, rngs)
    return AlignedFrames(alignments, theta, trans, seen,
                         {"alignments_s": t1 - t0, "poses_s": time.perf_counter() - t1},
                         tuple(solve_seconds))


def merge_aligned(parts: Sequence[AlignedFrames]) -> AlignedFrames:
    """Parts of one round, in frame order, as one."""
    return AlignedFrames(*(np.concatenate([getattr(a, k) for a in parts])
                           for k in ("alignments", "theta", "trans", "seen")),
                         {k: sum(a.seconds.get(k, 0.0) for a in parts)
                          for k in ("alignments_s", "poses_s")})


def next_round(p: Stage2Problem, solvers: Stage2Solvers, state: Stage2State,
               aligned: AlignedFrames, frames: Sequence[Stage2Frame]
               ) -> tuple[Stage2State, dict]:
    """The step over all frames that ends round ``state.rnd``, given its per-frame step
    ``aligned`` (every frame): the shape refit, the head poses, the texture (at the next
    round's E_U resolution, full size after the last round). Returns the next round's state
    and this round's figures."""
    s, model = p.settings, p.model
    timings = {}
    t0 = time.perf_counter()
    offsets = _refit_shape(model, jnp.asarray(p.beta), jnp.asarray(p.beta_head), aligned.theta,
                           aligned.trans, aligned.alignments, aligned.seen, p.edges, s)
    timings["shape_s"] = time.perf_counter() - t0
    theta, head_stats = aligned.theta, {}
    if s.head_pose:
        t0 = time.perf_counter()
        theta, head_stats = refine_head_poses(
            model, p.beta, p.beta_head, offsets, theta, aligned.trans,
            [f.cloud for f in frames], p.grid, s.head_pose, s.seed + state.rnd, solvers.head)
        timings["head_s"] = time.perf_counter() - t0
    model_verts = np.asarray(posed_model(model, p.beta, p.beta_head, offsets, theta,
                                         aligned.trans))
    t0 = time.perf_counter()
    rnd = state.rnd + 1
    scale = _image_scale(s, rnd) if rnd < s.rounds else 0
    # a texture only E_U reads next is blended at that round's image resolution
    texture = _blend(p, aligned.alignments, frames, scale)
    window = _window(p, aligned.alignments, scale) if scale else None
    timings["texture_s"] = time.perf_counter() - t0
    dev = np.linalg.norm(aligned.alignments - model_verts, axis=-1)
    stats = {"round": rnd, "image_scale": _image_scale(s, state.rnd),
             "alignment_to_model_mm_mean": float(dev.mean() * 1000),
             "alignment_to_model_mm_p95": float(np.percentile(dev, 95) * 1000),
             "offset_mm_mean": float(np.linalg.norm(offsets, axis=1).mean() * 1000),
             **head_stats, "seconds": {**aligned.seconds, **timings}}
    return Stage2State(rnd, offsets, theta, aligned.trans, aligned.alignments, texture,
                       window), stats


def finish_stage2(p: Stage2Problem, state: Stage2State, frames: Sequence[Stage2Frame],
                  initial_texture: TextureMap, theta_stage1: np.ndarray,
                  trans_stage1: np.ndarray, rounds: Sequence[dict]) -> Stage2Result:
    """The result of the last round's state (its ``texture`` the final map), with the
    figures that compare it with stage 1's fit (``theta_stage1``, ``trans_stage1``,
    ``initial_texture``) and the ``rounds``' figures."""
    model, faces = p.model, p.faces
    theta, trans, offsets, alignments = state.theta, state.trans, state.offsets, state.alignments
    joints = camera_joints(model, p.beta, p.beta_head, offsets, theta, trans)
    model_verts = np.asarray(posed_model(model, p.beta, p.beta_head, offsets, theta, trans))
    images = [f.color for f in frames]
    stage1_verts = np.asarray(posed_model(model, p.beta, p.beta_head, np.zeros_like(offsets),
                                          theta_stage1, trans_stage1))
    args = (faces, p.uv_corners)
    stats = {"rounds": list(rounds), "photometric_error": {
        "stage1_model_stage1_texture": photometric_error(
            stage1_verts, *args, initial_texture.srgb, images, p.background_color, p.rig),
        "alignments_final_texture": photometric_error(
            alignments, *args, state.texture.srgb, images, p.background_color, p.rig),
        "model_final_texture": photometric_error(
            model_verts, *args, state.texture.srgb, images, p.background_color, p.rig)}}
    fits = []
    for t, fr in enumerate(frames):
        fit = {}
        for name, verts in (("", alignments[t]), ("stage1_", stage1_verts[t])):
            c = match(fr.cloud.points, verts, faces, p.grid, max_distance=p.settings.max_match_m)
            d = c.distances[c.weights > 0] * 1000
            fit |= {f"{name}residual_mm": float(d.mean()) if len(d) else float("nan"),
                    f"{name}residual_median_mm": float(np.median(d)) if len(d) else float("nan"),
                    f"{name}inlier_ratio": float((d < 10).sum() / max(len(c.weights), 1))}
        fits.append(fit)
    stats["fits"] = fits
    return Stage2Result(offsets.astype(np.float32), theta, trans, joints,
                        alignments.astype(np.float32), state.texture, initial_texture, stats,
                        {})


def run_stage2(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray, theta: np.ndarray,
               trans: np.ndarray, frames: Sequence[Stage2Frame], background_color: np.ndarray,
               rig: StereoRig, grid: PinholeGrid, settings: Stage2Settings = Stage2Settings(),
               progress: Progress | None = None,
               solvers: Stage2Solvers | None = None) -> Stage2Result:
    """Refine stage 1's fit (``beta (K,)``, ``beta_head (Kh,)``, per frame ``theta (T,J,3)``,
    ``trans (T,3)`` camera frame) on ``frames`` (their clouds and colour images), all rounds
    in this process, every frame in one batch; ``background_color (Hc,Wc,3)`` uint8 is the
    colour background shot, ``grid`` the depth camera's visibility rays."""
    t_start = time.perf_counter()
    p = make_stage2_problem(model, beta, beta_head, rig, grid, background_color, settings)
    solvers = solvers or make_stage2_solvers(model, settings)
    t0 = time.perf_counter()
    state, initial = begin_stage2(p, theta, trans, frames)
    timings: dict[str, float | list[float]] = {"texture_s": time.perf_counter() - t0}
    solve_seconds: list[float] = []
    rounds = []
    everyone = range(len(frames))
    for rnd in range(settings.rounds):
        aligned = align_frames(p, solvers, state, everyone, frames)
        solve_seconds += aligned.solve_seconds
        if progress:
            progress((2 * rnd + 1) / (2 * settings.rounds), f"round {rnd + 1}: alignments, poses")
        state, stats = next_round(p, solvers, state, aligned, frames)
        rounds.append(stats)
        timings |= {f"{k.removesuffix('_s')}_round{rnd + 1}_s": v
                    for k, v in stats["seconds"].items()}
        if progress:
            progress((2 * rnd + 2) / (2 * settings.rounds), f"round {rnd + 1}: shape, texture")
    timings["fit_s"] = time.perf_counter() - t_start
    t0 = time.perf_counter()
    result = finish_stage2(p, state, frames, initial, theta, trans, rounds)
    timings["evaluation_s"] = time.perf_counter() - t0
    timings["total_s"] = time.perf_counter() - t_start
    timings["fit_per_frame_s"] = timings["fit_s"] / max(len(frames), 1)
    timings["alignment_solves_s"] = solve_seconds
    return replace(result, timings=timings)


def _blend(p: Stage2Problem, surfaces: np.ndarray, frames: Sequence[Stage2Frame],
           image_scale: int = 0, size: int | None = None) -> TextureMap:
    """The texture of ``surfaces (T,V,3)`` (depth-camera frame): full size (or ``size``),
    or for E_U at 1/``image_scale`` the size matching those images, blended from them."""
    s = p.settings
    size = (s.texture.size // (2 * image_scale) if image_scale
            else size or s.texture.size)
    intr, images = p.rig.color, [f.color for f in frames]
    if image_scale:
        intr = p.rig.color.downsampled(image_scale)
        images = [to_srgb8(downsample(from_srgb8(im), image_scale)) for im in images]
    return blend_texture(p.atlases[size], p.faces,
                         ((to_colour(v, p.rig), im, depth_check(f.depth_m, p.rig))
                          for v, im, f in zip(surfaces, images, frames, strict=True)),
                         intr, replace(s.texture, size=size))


def _window(p: Stage2Problem, surfaces: np.ndarray, scale: int) -> tuple[int, int, int]:
    """E_U's crop for a round at 1/``scale`` from every frame's ``surfaces (T,V,3)``."""
    return photometric_window([to_colour(v, p.rig) for v in surfaces], p.faces, p.rig, scale)


def photometric_error(vertices: Sequence[np.ndarray], faces: np.ndarray,
                      uv_corners: np.ndarray, texture_srgb: np.ndarray,
                      images: Sequence[np.ndarray], background: np.ndarray, rig: StereoRig,
                      scale: int = 2) -> float:
    """Mean over frames and over the body's pixels of ``|Γ(I) − Γ(Ĩ)|`` (per channel), the
    rendered textured surface ``vertices`` (depth-camera frame, one (V,3) per frame) against
    the colour frames, at 1/``scale`` resolution."""
    from delta_core.objectives.photometric import render

    tex = _eu_texture(texture_srgb, scale, texture_srgb.shape[0])
    errors = []
    cams = [to_colour(v, rig) for v in vertices]
    for v, f in zip(cams, photometric_frames(cams, faces, images, background, rig, scale)[0],
                    strict=True):
        shown = render(jnp.asarray(v), jnp.asarray(faces),
                       jnp.asarray(uv_corners, jnp.float32), tex, f.raster, f.camera,
                       f.background)
        diff = jnp.abs(f.observed_rog - ratio_of_gaussians(shown)) * f.mask[..., None]
        errors.append(float(diff.sum() / (3 * jnp.maximum(f.mask.sum(), 1))))
    return float(np.mean(errors))


def _eu_texture(srgb: np.ndarray, image_scale: int, full_size: int) -> jax.Array:
    """A texture ``srgb (S,S,3)`` uint8 in linear light at about E_U's image sampling at
    1/``image_scale`` (a texel of the ``full_size`` map ~1 mm, a full-resolution pixel
    ~2 mm)."""
    factor = srgb.shape[0] * max(2 * image_scale, 1) // full_size
    return jnp.asarray(downsample(from_srgb8(srgb), max(factor, 1)), jnp.float32)


def _image_scale(s: Stage2Settings, rnd: int) -> int:
    """E_U's image downsampling in round ``rnd`` (0: none)."""
    return s.image_scales[min(rnd, len(s.image_scales) - 1)] if s.image_scales else 0


def _batch(data, colour, s: Stage2Settings) -> AlignmentData:
    """Stack per-frame inputs into one batched :class:`AlignmentData`."""
    stack = {
        "model": np.stack([m for m, _, _ in data]),
        "vertex_ids": np.stack([c.vertex_ids for _, c, _ in data]),
        "bary": np.stack([c.bary for _, c, _ in data]),
        "normals": np.stack([c.normals for _, c, _ in data]),
        "targets": np.stack([c.targets for _, c, _ in data]),
        "weights": np.stack([c.weights for _, c, _ in data]),
        "edge_scale": np.stack([e for _, _, e in data]),
    }
    t = len(data)
    frames = jax.tree_util.tree_map(lambda *a: jnp.stack(a), *colour) if colour else None
    px = (np.array([np.asarray(c.mask).sum() for c in colour]) if colour
          else np.full(t, 10_000.0))
    scale = np.sqrt(s.photometric_weight * 10_000.0 / np.maximum(px, 1.0))
    return AlignmentData(**{k: jnp.asarray(v) for k, v in stack.items()}, colour=frames,
                         photometric_scale=jnp.asarray(scale, jnp.float32))


def _seen_vertices(vertices: np.ndarray, faces: np.ndarray, grid: PinholeGrid) -> np.ndarray:
    seen = np.zeros(len(vertices), bool)
    seen[np.unique(faces[visible_faces(vertices, faces, grid)])] = True
    return seen


def refit_poses(model, pose_solve, free, beta_j, head_j, offsets, theta, trans, alignments,
                seen_vertices, s, rngs):
    """θ^t (T,J,3), trans^t (T,3) of the posed model fitted to each of ``alignments (T,V,3)``
    (camera frame) from ``theta``, ``trans``: a sample of its ``seen_vertices (T,V)`` and,
    ``pose_hidden_weight`` as strongly, of the unseen ones; ``pose_solve`` from
    :func:`make_pose_solver` for the ``free`` joints, the shape ``beta_j``, ``head_j``,
    ``offsets (V,3)``; ``rngs`` one generator per frame draws its sample."""
    body = model.fine
    surf = skinned_surface(body, beta_j.shape[0], head_j.shape[0], offsets)
    weights = np.asarray(body.skin_weights)
    n = s.pose_points + s.pose_hidden_points
    smp, tgt, w = [], [], []
    for t in range(len(alignments)):
        ids, ww = [], []
        for pool, count, weight in ((np.flatnonzero(seen_vertices[t]), s.pose_points, 1.0),
                                    (np.flatnonzero(~seen_vertices[t]), s.pose_hidden_points,
                                     s.pose_hidden_weight)):
            k = min(count, len(pool))
            ids.append(np.sort(rngs[t].choice(pool, k, replace=False)))
            ids.append(np.zeros(count - k, np.int64))
            ww += [np.full(k, weight, np.float32), np.zeros(count - k, np.float32)]
        ids, ww = np.concatenate(ids), np.concatenate(ww)
        one_hot = np.zeros((n, 3), np.float32)
        one_hot[:, 0] = 1.0
        smp.append(surface_samples(surf, weights, np.repeat(ids[:, None], 3, 1), one_hot))
        tgt.append(alignments[t][ids])
        w.append(ww)
    samples = jax.tree_util.tree_map(lambda *a: jnp.stack(a), *smp)
    th, tr = pose_solve(jnp.asarray(theta[:, free]), jnp.asarray(trans), samples,
                        jnp.asarray(np.stack(tgt)), jnp.asarray(np.stack(w)), surf, beta_j,
                        head_j)
    theta = theta.copy()
    theta[:, free] = np.asarray(th)
    return theta, np.asarray(tr)


def _refit_shape(model, beta_j, head_j, theta, trans, alignments, seen_vertices, edges,
                 s) -> np.ndarray:
    """The offsets O that best explain all alignments through each frame's pose; vertices
    seen (T,V) in a frame weigh more."""
    conf = np.where(seen_vertices, 1.0, s.shape_hidden_weight).astype(np.float32)
    o = solve_offsets(model, beta_j, head_j, jnp.asarray(theta), jnp.asarray(trans),
                      jnp.asarray(alignments), jnp.asarray(conf), jnp.asarray(edges),
                      s.shape_smoothness * len(alignments), s.shape_cg_iterations,
                      shaped_share(model))  # the hands: as stage 3 confines them
    return np.asarray(o, np.float32)
