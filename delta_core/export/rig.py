"""Bone-aligned joint frames for an exported skeleton, and the motion re-expressed in them.

The body model poses each joint with a rotation relative to its parent about axes that are
the world's (every joint's rest frame is the identity). Engines and DCC tools expect each
joint's local frame along its bone instead, as Blender and Mixamo rigs have it: local +Y from
the joint to its *tail* (the child that continues the bone), local +Z as close to the body's
forward (+Z) as the bone allows (or to up, +Y, for a bone that itself points forward, such as
a foot), +X completing a right-handed frame. A joint without a child (a toe, the head, a finger
tip) keeps its parent's bone direction.

With ``B (J, 3, 3)`` the world bind rotations of the joints, the rest node of joint ``j`` under
parent ``p`` has rotation ``Bₚᵀ Bⱼ`` and translation ``Bₚᵀ (Jⱼ − Jₚ)``; its inverse bind
matrix is the inverse of ``[Bⱼ | Jⱼ]``; a model rotation ``Rⱼ`` (relative to the parent, world
axes) becomes the node rotation ``Bₚᵀ Rⱼ Bⱼ``. The skinned vertices are the model's, exactly.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

#: A bone pointing within this cosine of the forward axis rolls its +Z towards up instead.
FORWARD_BONE_COS = 0.9
#: Children nearer than this (metres) to their parent's head do not set its direction.
COINCIDENT_M = 1e-4


def bone_tails(joints: np.ndarray, parents: tuple[int, ...]) -> np.ndarray:
    """(J,) for each joint the child its bone points to, or -1 for a leaf.

    Among the children not coincident with the joint, the one that continues the incoming
    bone (the nearest ancestor to the joint, skipping ancestors at the joint's own head) most
    straightly, or the one most aligned with up (+Y) for the root.
    """
    joints = np.asarray(joints, np.float64)
    tails = np.full(len(parents), -1)
    for j in range(len(parents)):
        children = [c for c, p in enumerate(parents) if p == j
                    and np.linalg.norm(joints[c] - joints[j]) > COINCIDENT_M]
        if not children:
            continue
        incoming = _incoming(joints, parents, j)
        directions = [_unit(joints[c] - joints[j]) for c in children]
        tails[j] = children[int(np.argmax([d @ incoming for d in directions]))]
    return tails


def bone_frames(joints: np.ndarray, parents: tuple[int, ...]) -> np.ndarray:
    """(J, 3, 3) world bind rotations (columns: the joint's local X, Y, Z axes) with +Y along
    each bone to its tail (see the module docstring)."""
    joints = np.asarray(joints, np.float64)
    tails = bone_tails(joints, parents)
    frames = np.zeros((len(parents), 3, 3))
    for j, parent in enumerate(parents):
        if tails[j] >= 0:
            y = _unit(joints[tails[j]] - joints[j])
        elif parent >= 0:
            y = frames[parent][:, 1]
        else:
            y = np.array([0.0, 1.0, 0.0])
        reference = np.array([0.0, 0.0, 1.0])
        if abs(y @ reference) > FORWARD_BONE_COS:
            reference = np.array([0.0, 1.0, 0.0])
        z = _unit(reference - (reference @ y) * y)
        frames[j] = np.stack([np.cross(y, z), y, z], axis=1)
    return frames


def bone_lengths(joints: np.ndarray, parents: tuple[int, ...]) -> np.ndarray:
    """(J,) metres from each joint to its tail; a leaf gets half its parent's length."""
    joints = np.asarray(joints, np.float64)
    tails = bone_tails(joints, parents)
    lengths = np.zeros(len(parents))
    for j, parent in enumerate(parents):
        if tails[j] >= 0:
            lengths[j] = np.linalg.norm(joints[tails[j]] - joints[j])
        elif parent >= 0:
            lengths[j] = 0.5 * lengths[parent]
    return lengths


def rest_locals(joints: np.ndarray, parents: tuple[int, ...], frames: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """(J, 4) rest node rotations (x, y, z, w) and (J, 3) translations (metres) of the
    joints with world bind rotations ``frames (J, 3, 3)``."""
    joints = np.asarray(joints, np.float64)
    rotations, translations = np.zeros((len(parents), 3, 3)), np.zeros((len(parents), 3))
    for j, p in enumerate(parents):
        parent_frame = frames[p] if p >= 0 else np.eye(3)
        parent_head = joints[p] if p >= 0 else np.zeros(3)
        rotations[j] = parent_frame.T @ frames[j]
        translations[j] = parent_frame.T @ (joints[j] - parent_head)
    return Rotation.from_matrix(rotations).as_quat(), translations


def inverse_bind_matrices(joints: np.ndarray, frames: np.ndarray) -> np.ndarray:
    """(J, 4, 4) inverses of the joints' bind transforms ``[frames | joints]``."""
    joints = np.asarray(joints, np.float64)
    matrices = np.tile(np.eye(4), (len(joints), 1, 1))
    matrices[:, :3, :3] = frames.transpose(0, 2, 1)
    matrices[:, :3, 3] = -np.einsum("jba,jb->ja", frames, joints)
    return matrices


def bone_rotations(rotations: np.ndarray, parents: tuple[int, ...], frames: np.ndarray
                   ) -> np.ndarray:
    """(T, J, 4) node rotations (x, y, z, w) of model rotations ``rotations (T, J, 4)``
    (relative to the parent, about world axes): ``Bₚᵀ Rⱼ Bⱼ``."""
    t, n = rotations.shape[:2]
    r = Rotation.from_quat(np.asarray(rotations, np.float64).reshape(-1, 4)).as_matrix()
    r = r.reshape(t, n, 3, 3)
    parent_frames = np.stack([frames[p] if p >= 0 else np.eye(3) for p in parents])
    local = np.einsum("jba,tjbc,jcd->tjad", parent_frames, r, frames)
    return Rotation.from_matrix(local.reshape(-1, 3, 3)).as_quat().reshape(t, n, 4)


def _incoming(joints: np.ndarray, parents: tuple[int, ...], j: int) -> np.ndarray:
    """Unit direction of the bone arriving at joint ``j``; up (+Y) when it has no length."""
    p = parents[j]
    while p >= 0:
        d = joints[j] - joints[p]
        if np.linalg.norm(d) > COINCIDENT_M:
            return d / np.linalg.norm(d)
        p = parents[p]
    return np.array([0.0, 1.0, 0.0])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)
