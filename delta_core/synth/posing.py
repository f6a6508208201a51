"""Posing the synthetic subject in numpy: forward kinematics and linear blend skinning.

The convention of :func:`delta_core.model.pose_vertices` (SMPL-like; a test checks that both
agree), without its JIT compile time, and with the per-joint transforms exposed because the
ground truth records them (``frames.json`` ``skin_matrices``). Metres, model/room frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def skin_matrices(parents: tuple[int, ...], rest_joints: np.ndarray, theta: np.ndarray,
                  trans: np.ndarray) -> np.ndarray:
    """Per-joint 3x4 ``[R|t]`` (J,3,4) taking rest points to posed ones: ``parents (J,)``
    (root -1), ``rest_joints (J,3)``, ``theta (J,3)`` axis-angles, ``trans (3,)`` metres."""
    from scipy.spatial.transform import Rotation

    local = Rotation.from_rotvec(np.asarray(theta, dtype=np.float64)).as_matrix()
    rot = np.empty_like(local)
    pos = np.empty_like(rest_joints)
    for j, p in enumerate(parents):
        if p < 0:
            rot[j], pos[j] = local[j], rest_joints[j]
        else:
            rot[j] = rot[p] @ local[j]
            pos[j] = pos[p] + rot[p] @ (rest_joints[j] - rest_joints[p])
    t = pos + trans - np.einsum("jab,jb->ja", rot, rest_joints)
    return np.concatenate([rot, t[:, :, None]], axis=2)


def skin(weights: np.ndarray, rest: np.ndarray, matrices: np.ndarray) -> np.ndarray:
    """Linear blend skinning: ``weights (V,J)``, ``rest (V,3)``, ``matrices (J,3,4)`` -> (V,3)."""
    blend = (weights @ matrices.reshape(len(matrices), 12)).reshape(-1, 3, 4)
    return np.einsum("vab,vb->va", blend[:, :, :3], rest) + blend[:, :, 3]


@dataclass(frozen=True)
class PosedFrame:
    """One frame in the room frame: ``vertices (V,3)``, ``joints (J,3)``, ``skin (J,3,4)``
    (``posed = sum_k w_k (R_k x + t_k)`` for rest points ``x``), ``trans (3,)`` used."""

    vertices: np.ndarray
    joints: np.ndarray
    skin: np.ndarray
    trans: np.ndarray


def pose_frame(parents: tuple[int, ...], rest: np.ndarray, rest_joints: np.ndarray,
               skin_weights: np.ndarray, theta: np.ndarray, trans: np.ndarray) -> PosedFrame:
    """Pose ``rest (V,3)`` (joints ``rest_joints (J,3)``, ``skin_weights (V,J)``) by ``theta
    (J,3)`` and ``trans (3,)``, then lower or raise it so its lowest vertex touches y = 0."""
    matrices = skin_matrices(parents, rest_joints, theta, trans)
    verts = skin(skin_weights, rest, matrices)
    lift = np.array([0.0, -verts[:, 1].min(), 0.0])
    matrices[:, :, 3] += lift
    joints = np.einsum("jab,jb->ja", matrices[:, :, :3], rest_joints) + matrices[:, :, 3]
    return PosedFrame(verts + lift, joints, matrices, np.asarray(trans) + lift)
