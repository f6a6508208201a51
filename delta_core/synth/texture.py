"""Procedural albedo texture of the synthetic subject, painted in the model's UV space.

Every texel is mapped to the rest-pose surface point it covers (by casting rays at the UV
layout, so any layout works) and painted by where that point is on the body: skin of a random
tone, tight top and shorts, hair, and small high-contrast "body stamps" (checkers, rings,
crosses, stripes, 3-6 cm) like the ink stamps on the subjects of Bogo et al. 2015. The image
is linear albedo in [0, 1], ``(T, T, 3)``, row 0 at v = 1 (OpenGL uv, v up).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt

from delta_core.synth.render import TriMesh, cast, interpolate

#: Linear skin albedos from light to dark.
SKIN_TONES = np.array([[0.62, 0.42, 0.33], [0.55, 0.36, 0.26], [0.45, 0.28, 0.19],
                       [0.32, 0.19, 0.12], [0.18, 0.1, 0.06]])
CLOTH_COLOURS = np.array([[0.55, 0.03, 0.03], [0.03, 0.08, 0.45], [0.02, 0.02, 0.02],
                          [0.05, 0.3, 0.08], [0.5, 0.35, 0.02], [0.3, 0.03, 0.35]])
HAIR_COLOURS = np.array([[0.02, 0.015, 0.01], [0.12, 0.06, 0.02], [0.45, 0.32, 0.12]])
INK = np.array([0.01, 0.01, 0.02])
TORSO_BONES = ("Spine", "Spine1", "LowerBack", "LeftShoulder", "RightShoulder")
PELVIS_BONES = ("Hips", "LHipJoint", "RHipJoint", "LowerBack", "LeftUpLeg", "RightUpLeg")
HEAD_BONES = ("Head", "Neck1")


@dataclass(frozen=True)
class Outfit:
    """Colours (linear albedo (3,)) and cut: the top ends ``top_hem_m`` above the ``Hips``
    joint, the shorts cover ``shorts_cover`` of the thigh (hip to knee)."""

    skin: np.ndarray
    top: np.ndarray
    bottom: np.ndarray
    hair: np.ndarray
    top_hem_m: float
    shorts_cover: float


def random_outfit(rng: np.random.Generator) -> Outfit:
    """Draw skin tone, clothing and hair colours and the cut."""
    skin = SKIN_TONES[rng.integers(len(SKIN_TONES))] * rng.uniform(0.92, 1.08)
    top, bottom = CLOTH_COLOURS[rng.choice(len(CLOTH_COLOURS), 2, replace=False)]
    return Outfit(skin=skin, top=top, bottom=bottom, hair=HAIR_COLOURS[rng.integers(3)],
                  top_hem_m=float(rng.uniform(0.05, 0.2)),
                  shorts_cover=float(rng.uniform(0.2, 0.5)))


@dataclass(frozen=True)
class TexelSurface:
    """What each texel of a ``(T, T)`` texture covers on the rest-pose body.

    ``points (T,T,3)`` and ``normals (T,T,3)`` model frame, ``bone (T,T)`` the dominant joint
    of the nearest corner, -1 for texels outside every UV triangle.
    """

    points: np.ndarray
    normals: np.ndarray
    bone: np.ndarray


def texel_surface(uvs: np.ndarray, uv_faces: np.ndarray, rest: np.ndarray, normals: np.ndarray,
                  faces: np.ndarray, skin_weights: np.ndarray, size: int) -> TexelSurface:
    """Map the texels of a ``size``-square texture onto the surface ``rest (V,3)`` with
    ``normals (V,3)``, ``faces (F,3)`` laid out by ``uvs (Vt,2)`` / ``uv_faces (F,3)``."""
    flat = np.concatenate([np.asarray(uvs, dtype=np.float64), np.zeros((len(uvs), 1))], axis=1)
    centres = (np.arange(size) + 0.5) / size
    u, v = np.meshgrid(centres, 1.0 - centres)
    origins = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], axis=1)
    down = np.tile([0.0, 0.0, -1.0], (u.size, 1))  # one ray per texel onto the flat layout
    hits = cast([TriMesh(flat, np.asarray(uv_faces))], origins, down)
    ok = hits.mesh >= 0
    tri, bary = hits.triangle[ok], hits.bary[ok]
    points = np.zeros((u.size, 3))
    nrm = np.zeros((u.size, 3))
    bone = np.full(u.size, -1, dtype=np.int64)
    points[ok] = interpolate(np.asarray(rest), faces, tri, bary)
    n = interpolate(np.asarray(normals), faces, tri, bary)
    nrm[ok] = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    w = np.stack([1.0 - bary[:, 0] - bary[:, 1], bary[:, 0], bary[:, 1]], axis=1)
    nearest = np.asarray(faces)[tri, np.argmax(w, axis=1)]
    bone[ok] = np.argmax(np.asarray(skin_weights)[nearest], axis=1)
    shape = (size, size)
    return TexelSurface(points.reshape(*shape, 3), nrm.reshape(*shape, 3), bone.reshape(shape))


def _bone_mask(bone: np.ndarray, joint_names: tuple[str, ...],
               names: tuple[str, ...]) -> np.ndarray:
    """Texels whose dominant joint is one of ``names``."""
    ids = [joint_names.index(n) for n in names if n in joint_names]
    return np.isin(bone, ids)


def _stamp_pattern(kind: int, a: np.ndarray, b: np.ndarray, radius: float) -> np.ndarray:
    """Ink mask of stamp ``kind`` at tangent coordinates ``a, b`` (metres) of a stamp of
    ``radius``: 0 checkerboard, 1 ring with dot, 2 cross, 3 stripes."""
    r = np.hypot(a, b)
    if kind == 0:
        cell = radius / 2
        inside = (np.abs(a) < radius * 0.8) & (np.abs(b) < radius * 0.8)
        return inside & ((np.floor(a / cell) + np.floor(b / cell)) % 2 == 0)
    if kind == 1:
        return (np.abs(r - radius * 0.7) < radius * 0.15) | (r < radius * 0.2)
    if kind == 2:
        arm = radius * 0.18
        return (r < radius) & ((np.abs(a) < arm) | (np.abs(b) < arm))
    return (r < radius) & (np.floor(a / (radius * 0.3)) % 2 == 0)


def paint(surface: TexelSurface, rest_joints: np.ndarray, joint_names: tuple[str, ...],
          outfit: Outfit, rng: np.random.Generator, n_stamps: int = 40) -> np.ndarray:
    """Albedo image (T,T,3) float32 linear in [0,1] for ``surface`` (see :class:`TexelSurface`);
    ``rest_joints (J,3)`` model frame, named by ``joint_names`` (cmu_mb)."""
    p, bone = surface.points, surface.bone
    y = p[..., 1]
    joint = dict(zip(joint_names, np.asarray(rest_joints), strict=True))
    hips_y = joint["Hips"][1]
    knee_y = 0.5 * (joint["LeftLeg"][1] + joint["RightLeg"][1])
    neck_y = joint["Neck"][1]
    valid = bone >= 0
    # skin with slow tone variation
    wobble = 1.0 + 0.05 * np.sin(p[..., 0] * 17.0 + 1.3) * np.sin(y * 11.0 + p[..., 2] * 13.0)
    image = outfit.skin[None, None, :] * wobble[..., None]
    arm_x = 0.5 * (abs(joint["LeftArm"][0]) + abs(joint["RightArm"][0]))  # shoulder heads
    top = (_bone_mask(bone, joint_names, TORSO_BONES + ("LeftArm", "RightArm"))
           & (y > hips_y + outfit.top_hem_m) & (y < neck_y - 0.06)
           & (np.abs(p[..., 0] - joint["Hips"][0]) < arm_x))
    bottom = _bone_mask(bone, joint_names, PELVIS_BONES) & (y <= hips_y + outfit.top_hem_m) & (
        y > hips_y - outfit.shorts_cover * (hips_y - knee_y))
    head_top = p[..., 1][valid].max()
    head = joint["Head"]
    hair = _bone_mask(bone, joint_names, HEAD_BONES) & (
        (y > head_top - 0.07) | ((p[..., 2] < head[2] - 0.02) & (y > head[1] + 0.03)))
    image[top] = outfit.top
    image[bottom] = outfit.bottom
    image[hair] = outfit.hair
    # body stamps at random surface points away from hair, hands and feet
    extremity = _bone_mask(bone, joint_names, tuple(
        n for n in joint_names if any(k in n for k in ("Hand", "Finger", "Thumb", "Foot", "Toe"))))
    head_or_neck = _bone_mask(bone, joint_names, HEAD_BONES + ("Neck",))
    candidates = np.flatnonzero((valid & ~hair & ~extremity & ~head_or_neck).ravel())
    if candidates.size and n_stamps:
        flat_p, flat_n = p.reshape(-1, 3), surface.normals.reshape(-1, 3)
        flat_img = image.reshape(-1, 3)
        by_x = candidates[np.argsort(flat_p[candidates, 0], kind="stable")]
        xs = flat_p[by_x, 0]
        for centre in rng.choice(candidates, size=min(n_stamps, candidates.size), replace=False):
            radius = rng.uniform(0.015, 0.03)
            n = flat_n[centre]
            t1 = np.cross(n, [0.0, 1.0, 0.0] if abs(n[1]) < 0.9 else [1.0, 0.0, 0.0])
            t1 /= np.linalg.norm(t1)
            t2 = np.cross(n, t1)
            c = flat_p[centre]
            lo, hi = np.searchsorted(xs, [c[0] - 1.5 * radius, c[0] + 1.5 * radius])
            slab = by_x[lo:hi]
            near = slab[np.abs(flat_p[slab] - c).max(axis=1) < radius * 1.5]
            near = near[flat_n[near] @ n > 0.5]
            d = flat_p[near] - flat_p[centre]
            ink = _stamp_pattern(int(rng.integers(4)), d @ t1, d @ t2, radius)
            flat_img[near[ink]] = INK
    # texels outside the layout take their nearest painted neighbour's colour, so bilinear
    # lookups along UV seams do not bleed a foreign colour in
    rows, cols = distance_transform_edt(~valid, return_distances=False, return_indices=True)
    image = image[rows, cols]
    return np.clip(image, 0.0, 1.0).astype(np.float32)
