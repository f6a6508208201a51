"""Head pose refinement (paper Sec. 4, stage 2: "for the face, refine the head pose first").

Stage 1 fits the whole body at once; its neck and head rotations are what the body's many
points leave over, a few degrees off per frame, which smears the face across frames in the
texture and in stage 3's fused cloud. Here, per frame, only the rotation of the head joint
(``joints``) changes, fitted to the depth points on the head: each point whose closest visible
model triangle is on the head (skinning on those joints ≥ ``head_share``) is matched to that
triangle, the Geman–McClure point-to-plane distance is minimised by Levenberg–Marquardt, and
the correspondences are recomputed ``icp_rounds`` times. A Gaussian prior of ``prior_deg``
per axis holds each round's change small. The head is not a sphere (nose, chin, brow, ears),
so its depth surface fixes its rotation; the paper starts the face from an average face and
uses its appearance, here the depth surface of the personalised head does the job. Camera
frame as in stage 1 (depth camera, metres); frames are solved together under ``vmap``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.geometry.cloud import FrameCloud
from delta_core.model import DeltaModel
from delta_core.objectives.robust import geman_mcclure_residual
from delta_core.objectives.surface import (
    MODEL_TO_CAMERA,
    posed_samples,
    skinned_surface,
    surface_samples,
)
from delta_core.solvers import LeastSquaresSettings, least_squares
from delta_core.stages.correspondence import PinholeGrid, match, pad
from delta_core.stages.posed import posed_model

#: Joints whose rotations the refinement changes: the head's own. (Freeing the neck too lets
#: opposed neck and head turns shift the head sideways, which the fit then uses to absorb
#: shape mismatch: on static8-m101 the neck's error grew from 2° to 8–18°.)
HEAD_JOINTS = ("Head",)


@dataclass(frozen=True)
class HeadPoseSettings:
    """Sizes and scales (metres unless noted) of the head pose refinement."""

    joints: tuple[str, ...] = HEAD_JOINTS
    head_share: float = 0.5      # a vertex is on the head when skinned this much to ``joints``
    n_points: int = 1500         # head points per frame (padded / subsampled)
    icp_rounds: int = 4
    lm_iterations: int = 6
    sigma_m: float = 0.01        # Geman–McClure scale
    noise_m: float = 0.002       # point-to-plane residuals are divided by this
    max_match_m: float = 0.03
    prior_deg: float = 5.0       # per joint and axis, on each round's change


def head_vertices(model: DeltaModel, settings: HeadPoseSettings = HeadPoseSettings()
                  ) -> np.ndarray:
    """(V,) bool: the fine mesh's vertices skinned at least ``head_share`` to the head
    joints."""
    ids = [model.joint_names.index(n) for n in settings.joints]
    return np.asarray(model.fine.skin_weights)[:, ids].sum(1) >= settings.head_share


def make_head_solver(model: DeltaModel, settings: HeadPoseSettings):
    """``solve(theta (T,J,3), trans (T,3), samples, normals (T,N,3), targets (T,N,3), weights
    (T,N), surface, beta, beta_head) -> theta``: jitted, vmapped over frames; only the head
    joints' rotations change."""
    s = settings
    ids = jnp.asarray([model.joint_names.index(n) for n in s.joints])
    cam = jnp.asarray(MODEL_TO_CAMERA, jnp.float32)
    prior_scale = 1.0 / np.radians(s.prior_deg)
    lm = LeastSquaresSettings(max_iter=s.lm_iterations, tol=1e-7)

    def residuals(change, a):
        theta, trans, smp, nrm, tgt, w, surf, beta, beta_head = a
        pts, _ = posed_samples(surf, smp, beta, beta_head, theta.at[ids].add(change), trans,
                               cam)
        r = jnp.sum(nrm * (tgt - pts), -1)
        data = geman_mcclure_residual(r, s.sigma_m) * w / s.noise_m
        return jnp.concatenate([data, change.reshape(-1) * prior_scale])

    def one(theta, trans, smp, nrm, tgt, w, surf, beta, beta_head):
        change = least_squares(residuals, jnp.zeros((len(s.joints), 3), theta.dtype),
                               (theta, trans, smp, nrm, tgt, w, surf, beta, beta_head),
                               settings=lm).params
        return theta.at[ids].add(change)

    return jax.jit(jax.vmap(one, in_axes=(0, 0, 0, 0, 0, 0, None, None, None)))


def refine_head_poses(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray,
                      offsets: np.ndarray | None, theta: np.ndarray, trans: np.ndarray,
                      clouds: Sequence[FrameCloud], grid: PinholeGrid,
                      settings: HeadPoseSettings = HeadPoseSettings(), seed: int = 0,
                      solve=None) -> tuple[np.ndarray, dict[str, float]]:
    """``theta (T,J,3)`` with the head joints refitted to each frame's ``clouds`` (depth
    camera); the shape (β, β_head, ``offsets (V,3)`` or None) and ``trans (T,3)`` fixed.
    ``solve``: from :func:`make_head_solver` (made here when None). Returns the poses and
    figures (mean head points matched per frame, mean and largest change, deg).

    Fit it to a personalised shape: against stage 1's PCA head (static8-m101) the rotation
    absorbed the shape's mismatch and the head's error grew (2.4° → 3.9° mean); after stage
    2's shape it fell (2.5° → 1.8°)."""
    s = settings
    rng = np.random.default_rng(seed)
    body = model.fine
    faces = np.asarray(body.faces)
    on_head = head_vertices(model, s)
    surf = skinned_surface(body, len(beta), len(beta_head), offsets)
    skin = np.asarray(body.skin_weights)
    solve = solve or make_head_solver(model, s)
    beta_j = jnp.asarray(beta, jnp.float32)
    head_j = jnp.asarray(beta_head, jnp.float32)
    start = np.asarray(theta, np.float32)
    theta = start.copy()
    matched = []
    for _ in range(s.icp_rounds):
        verts = np.asarray(posed_model(model, beta, beta_head, offsets, theta, trans))
        smp, nrm, tgt, w = [], [], [], []
        matched = []
        for t, cloud in enumerate(clouds):
            c = match(cloud.points, verts[t], faces, grid, max_distance=s.max_match_m)
            keep = (c.weights > 0) & on_head[c.vertex_ids].all(1)
            c = pad(type(c)(*(getattr(c, f)[keep] for f in type(c).FIELDS)), s.n_points, rng)
            matched.append(int(keep.sum()))
            smp.append(surface_samples(surf, skin, c.vertex_ids, c.bary))
            nrm.append(c.normals)
            tgt.append(c.targets)
            w.append(c.weights)
        samples = jax.tree_util.tree_map(lambda *a: jnp.stack(a), *smp)
        theta = np.asarray(solve(jnp.asarray(theta), jnp.asarray(trans, jnp.float32), samples,
                                 jnp.asarray(np.stack(nrm)), jnp.asarray(np.stack(tgt)),
                                 jnp.asarray(np.stack(w)), surf, beta_j, head_j))
    ids = [model.joint_names.index(n) for n in s.joints]
    change = np.degrees(np.linalg.norm(theta[:, ids] - start[:, ids], axis=-1))
    return theta, {"head_points_mean": float(np.mean(matched)) if matched else 0.0,
                   "head_change_deg_mean": float(change.mean()),
                   "head_change_deg_max": float(change.max()) if change.size else 0.0}
