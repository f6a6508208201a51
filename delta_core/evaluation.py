"""Accuracy against ground truth, as the paper measures it (Sec. 5).

Registration error: for every ground-truth scan vertex, the distance to the closest point on
the avatar's surface, after the avatar's pose and a rigid transform (no scale) are adjusted to
minimise it. The pose adjustment starts from the scan's own pose where the ground truth gives
the scan's skeleton (each bone of the avatar's trunk and limbs turned onto the scan's bone:
a scan's "A-pose" need not bend its elbows or pitch its head like the model's rest pose) and
is kept plausible from there: hands, fingers and toes fixed, every other joint within
``max_joint_deg`` of the start (a smooth bound), and a rotation prior.
Also the reverse (avatar-to-scan) distance, their symmetric mean and the standing-height
difference, in the same posture: the avatar in the scan's skeleton pose (not fitted to the
surface) where the skeleton is known, else its rest pose (a head pitched 5° further back
alone raises the crown by ~5 mm). Tracking error: per-joint distances between estimated and
true joints per frame.
Frames: the scan and the avatar in the model's y-up frame (metres); joints in the depth
camera's frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import jax
import jax.numpy as jnp
import numpy as np
import open3d as o3d
from scipy.spatial.transform import Rotation

from delta_core.export.displaced import displaced_surface
from delta_core.model import (
    FROZEN_JOINTS,
    DeltaModel,
    pose_vertices,
    rest_joints,
    rest_vertices,
)
from delta_core.objectives.robust import geman_mcclure_residual
from delta_core.objectives.surface import posed_samples, skinned_surface, surface_samples
from delta_core.solvers import LeastSquaresSettings, least_squares
from delta_core.stages.correspondence import match

#: Bones (joint, its child joint) the starting pose turns onto the scan's skeleton: the trunk
#: from the pelvis to the head, the hips, the limbs.
SKELETON_BONES = (("Hips", "LowerBack"), ("LowerBack", "Spine"), ("Spine", "Spine1"),
                  ("Spine1", "Neck"), ("Neck", "Neck1"), ("Neck1", "Head"),
                  ("LHipJoint", "LeftUpLeg"), ("RHipJoint", "RightUpLeg"),
                  ("LeftArm", "LeftForeArm"), ("LeftForeArm", "LeftHand"),
                  ("RightArm", "RightForeArm"), ("RightForeArm", "RightHand"),
                  ("LeftUpLeg", "LeftLeg"), ("LeftLeg", "LeftFoot"),
                  ("RightUpLeg", "RightLeg"), ("RightLeg", "RightFoot"))


@dataclass(frozen=True)
class RegistrationSettings:
    max_joint_deg: float = 25.0   # bound on every adjusted joint's rotation from the start
    prior_weight: float = 1.0     # rotation prior, per radian, relative to data per 1000 points
    n_points: int = 4000          # scan vertices used while fitting (all are measured)
    rounds: int = 5
    lm_iterations: int = 8
    sigma_m: float = 0.02         # robust scale of the fit
    #: joints the adjustment leaves at the avatar's rest rotation (those no stage fits)
    fixed_joints: tuple[str, ...] = FROZEN_JOINTS


@dataclass(frozen=True)
class Registration:
    """Distances (mm) scan→avatar and avatar→scan after the adjustment; standing height
    minus the scan's (mm) in the starting posture and in the rest pose; the largest joint
    rotation (deg) of the adjustment from its starting pose; the adjusted avatar vertices
    (V,3); per-scan-vertex errors (S,) in metres."""

    scan_to_avatar_mm: dict[str, float]
    avatar_to_scan_mm: dict[str, float]
    symmetric_mean_mm: float
    height_difference_mm: float
    rest_height_difference_mm: float
    max_joint_change_deg: float
    vertices: np.ndarray
    scan_errors_m: np.ndarray


def scan_skeleton(frames_doc: dict) -> dict[str, np.ndarray] | None:
    """The scan's rest joints (name -> (3,), scan coordinates, metres) from a ground-truth
    ``frames.json`` that has per-bone ``skin_matrices`` (bind pose -> camera, 3x4): each joint
    is the head of its bone, so ``x_bind = R⁻¹ (x_camera - t)`` in any frame. None without."""
    frame = frames_doc["frames"][0] if frames_doc.get("frames") else {}
    if "skin_matrices" not in frame:
        return None
    m = np.asarray(frame["skin_matrices"], np.float64)
    x = np.asarray(frame["joints_m"], np.float64)
    return {name: np.linalg.solve(m[j, :, :3], x[j] - m[j, :, 3])
            for j, name in enumerate(frames_doc["joints"])}


def skeleton_pose(names: tuple[str, ...], parents: tuple[int, ...], rest_joints: np.ndarray,
                  target: dict[str, np.ndarray], bones=SKELETON_BONES) -> np.ndarray:
    """Local axis-angles (J,3) that turn each of ``bones`` of a skeleton with ``rest_joints
    (J,3)`` onto the same bone's direction in ``target`` by the smallest rotation, down the
    kinematic chain (``parents[j] < j``); every other joint stays at rest."""
    child = {a: b for a, b in bones if a in target and b in target}
    theta = np.zeros((len(names), 3))
    world = np.repeat(np.eye(3)[None], len(names), axis=0)
    for j, name in enumerate(names):
        up = world[parents[j]] if parents[j] >= 0 else np.eye(3)
        if name in child:
            c = names.index(child[name])
            a = rest_joints[c] - rest_joints[j]
            b = up.T @ (target[child[name]] - target[name])
            axis = np.cross(a, b)
            angle = np.arctan2(np.linalg.norm(axis), a @ b)
            theta[j] = axis / max(np.linalg.norm(axis), 1e-12) * angle
        world[j] = up @ Rotation.from_rotvec(theta[j]).as_matrix()
    return theta


def _summary(d: np.ndarray) -> dict[str, float]:
    mm = d * 1000.0
    return {"mean": float(mm.mean()), "median": float(np.median(mm)),
            "p95": float(np.percentile(mm, 95)), "max": float(mm.max())}


def _distances(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                        o3d.core.Tensor(faces.astype(np.uint32)))
    return scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy()


def bounded_rotations(phi: jax.Array, max_angle: float) -> jax.Array:
    """Map free ``phi (...,3)`` to axis-angles of norm < ``max_angle`` (radians), smoothly and
    NaN-safe at zero: ``θ = φ · a·tanh(|φ|/a)/|φ|``."""
    n2 = jnp.sum(phi * phi, axis=-1, keepdims=True)
    small = n2 < 1e-12
    n = jnp.sqrt(jnp.where(small, 1.0, n2))
    scale = jnp.where(small, 1.0 - n2 / (3 * max_angle**2), max_angle * jnp.tanh(n / max_angle) / n)
    return phi * scale


def register(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray | None,
             scan_vertices: np.ndarray, scan_faces: np.ndarray,
             settings: RegistrationSettings = RegistrationSettings(),
             seed: int = 0, offsets: np.ndarray | None = None,
             scan_joints: dict[str, np.ndarray] | None = None) -> Registration:
    """Adjust the avatar (A-pose, y-up; shape β, β_head and the personalised ``offsets
    (V,3)`` when given) to the scan and measure the registration error. ``scan_joints`` (see
    :func:`scan_skeleton`), when given, set the starting pose of the trunk and limbs and the
    posture the height is compared in."""
    body = model.fine
    names = model.joint_names
    adjust = np.array([j for j, n in enumerate(names) if n not in settings.fixed_joints and j],
                      np.int32)
    n_j = len(names)
    kh = 0 if beta_head is None else len(beta_head)
    beta_j = jnp.asarray(beta, jnp.float32)
    head_j = jnp.asarray(beta_head if kh else np.zeros(0), jnp.float32)
    surf = skinned_surface(body, len(beta), kh, offsets)
    faces = np.asarray(body.faces)
    weights = np.asarray(body.skin_weights)
    eye = jnp.eye(3, dtype=jnp.float32)
    max_angle = np.radians(settings.max_joint_deg)
    data_scale = np.sqrt(1000.0 / settings.n_points) / 0.01
    prior_scale = np.sqrt(settings.prior_weight)

    rest = rest_vertices(body, beta_j, head_j if kh else None,
                         None if offsets is None else jnp.asarray(offsets, jnp.float32))
    start = np.zeros((n_j, 3), np.float32)
    if scan_joints is not None:
        start = skeleton_pose(names, body.parents, np.asarray(rest_joints(body, rest)),
                              scan_joints).astype(np.float32)
    start_j = jnp.asarray(start)

    def change_of(p: dict) -> jax.Array:
        return bounded_rotations(p["phi"], max_angle)

    def theta_of(p: dict) -> jax.Array:
        theta = start_j.at[0].set(p["root"])
        return theta.at[adjust].add(change_of(p))

    def residuals(p: dict, d: tuple) -> jax.Array:
        smp, nrm, tgt, w = d
        pts, _ = posed_samples(surf, smp, beta_j, head_j, theta_of(p), p["trans"], eye)
        r = jnp.sum(nrm * (tgt - pts), axis=-1)
        data = geman_mcclure_residual(r, settings.sigma_m) * w * data_scale
        return jnp.concatenate([data, change_of(p).reshape(-1) * prior_scale])

    solve = jax.jit(lambda p, d: least_squares(
        residuals, p, d, settings=LeastSquaresSettings(max_iter=settings.lm_iterations)).params)

    @jax.jit
    def posed(p: dict) -> jax.Array:
        return pose_vertices(body, rest, theta_of(p), p["trans"])[0]

    rng = np.random.default_rng(seed)
    pick = rng.choice(len(scan_vertices), min(settings.n_points, len(scan_vertices)),
                      replace=False)
    targets = scan_vertices[pick].astype(np.float32)
    params = {"root": start_j[0], "trans": jnp.zeros(3),
              "phi": jnp.zeros((len(adjust), 3))}
    for _ in range(settings.rounds):
        verts = np.asarray(posed(params))
        c = match(targets, verts, faces, None, max_distance=0.1, visible_only=False)
        smp = surface_samples(surf, weights, c.vertex_ids, c.bary)
        params = solve(params, (smp, jnp.asarray(c.normals), jnp.asarray(targets),
                                jnp.asarray(c.weights)))
    verts = np.asarray(posed(params))
    fwd = _distances(scan_vertices, verts, faces)
    rev = _distances(verts, scan_vertices, scan_faces)
    scan_height = np.ptp(scan_vertices[:, 1])
    rest_height = np.ptp(np.asarray(rest)[:, 1]) - scan_height
    in_posture = np.asarray(pose_vertices(body, rest, start_j, jnp.zeros(3))[0])
    height = np.ptp(in_posture[:, 1]) - scan_height
    change = np.degrees(np.linalg.norm(np.asarray(change_of(params)), axis=1).max())
    fwd_s, rev_s = _summary(fwd), _summary(rev)
    return Registration(fwd_s, rev_s, 0.5 * (fwd_s["mean"] + rev_s["mean"]),
                        float(height * 1000.0), float(rest_height * 1000.0), float(change),
                        verts, fwd)


def displaced_registration(model: DeltaModel, registration: Registration,
                           displacement: np.ndarray, scan_vertices: np.ndarray,
                           scan_faces: np.ndarray, levels: int = 1) -> dict[str, dict | float]:
    """The registration's adjusted avatar subdivided ``levels`` times with ``displacement
    (H, W)`` (metres along the normal) applied (:mod:`delta_core.export.displaced`): its
    distances (mm) scan→avatar and avatar→scan and their symmetric mean, and — for a fair
    reverse distance, sampled at the same subdivided vertices — avatar→scan of the
    subdivided avatar without D."""
    faces, uvs, uv_faces = np.asarray(model.fine.faces), np.asarray(model.uvs), np.asarray(
        model.uv_faces)
    verts, sub_faces, *_ = displaced_surface(registration.vertices, faces, uvs, uv_faces,
                                             displacement, levels)
    plain, *_ = displaced_surface(registration.vertices, faces, uvs, uv_faces,
                                  np.zeros_like(displacement), levels)
    fwd = _summary(_distances(scan_vertices, verts, sub_faces))
    rev = _summary(_distances(verts, scan_vertices, scan_faces))
    return {"scan_to_avatar_mm": fwd, "avatar_to_scan_mm": rev,
            "symmetric_mean_mm": 0.5 * (fwd["mean"] + rev["mean"]),
            "undisplaced_avatar_to_scan_mm": _summary(_distances(plain, scan_vertices,
                                                                 scan_faces))}


def tracking_error(estimated: dict[int, np.ndarray], truth: dict[int, np.ndarray]
                   ) -> dict[str, float]:
    """Per-joint distances (mm) over the frames both have: ``estimated`` / ``truth`` map a
    frame index to joints (J,3), same joint order. Mean over all, worst frame's mean, max."""
    common = sorted(set(estimated) & set(truth))
    if not common:
        return {"frames": 0}
    per_frame = [np.linalg.norm(estimated[i] - truth[i], axis=1) * 1000.0 for i in common]
    means = [float(e.mean()) for e in per_frame]
    return {"frames": len(common), "mean_mm": float(np.mean(means)),
            "worst_frame_mean_mm": float(np.max(means)),
            "worst_frame": int(common[int(np.argmax(means))]),
            "max_joint_mm": float(np.max([e.max() for e in per_frame]))}


def heat_colors(errors_m: np.ndarray, top_mm: float = 10.0) -> np.ndarray:
    """Blue (0 mm) → cyan → green → yellow → red (≥ ``top_mm``) as (N,3) uint8."""
    t = np.clip(errors_m * 1000.0 / top_mm, 0.0, 1.0)
    stops = np.array([[0, 0, 255], [0, 255, 255], [0, 255, 0], [255, 255, 0], [255, 0, 0]],
                     float)
    x = t * 4
    i = np.minimum(x.astype(int), 3)
    f = (x - i)[:, None]
    return ((1 - f) * stops[i] + f * stops[i + 1]).astype(np.uint8)


def heat_map_image(vertices: np.ndarray, faces: np.ndarray, errors_m: np.ndarray,
                   height_px: int = 600) -> np.ndarray:
    """Front and back orthographic views (y up) of the scan mesh coloured by the per-vertex
    error, ray-cast so that only the surface facing the viewer shows; (H, 2W, 3) uint8 on
    white."""
    lo, hi = vertices.min(0), vertices.max(0)
    scale = (height_px - 20) / max(hi[1] - lo[1], 1e-6)
    width = int((hi[0] - lo[0]) * scale) + 20
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                        o3d.core.Tensor(faces.astype(np.uint32)))
    uu, vv = np.meshgrid(np.arange(width), np.arange(height_px))
    y = hi[1] - (vv - 10) / scale
    panels = []
    for side in (1.0, -1.0):  # front: viewer on +z looking down -z; back: mirrored
        x = (lo[0] + (uu - 10) / scale) if side > 0 else (hi[0] - (uu - 10) / scale)
        origin = np.stack([x, y, np.full_like(x, side * (abs(lo[2]) + abs(hi[2]) + 1))], -1)
        direction = np.broadcast_to([0.0, 0.0, -side], origin.shape)
        hit = scene.cast_rays(o3d.core.Tensor(
            np.concatenate([origin, direction], -1).reshape(-1, 6).astype(np.float32)))
        prim = hit["primitive_ids"].numpy()
        ok = prim != o3d.t.geometry.RaycastingScene.INVALID_ID
        uv = hit["primitive_uvs"].numpy()[ok]
        tri = faces[prim[ok].astype(np.int64)]
        e = ((1 - uv[:, 0] - uv[:, 1]) * errors_m[tri[:, 0]] + uv[:, 0] * errors_m[tri[:, 1]]
             + uv[:, 1] * errors_m[tri[:, 2]])
        img = np.full((height_px * width, 3), 255, np.uint8)
        img[ok] = heat_colors(e)
        panels.append(img.reshape(height_px, width, 3))
    return np.concatenate(panels, axis=1)
