"""The plain data an avatar is exported from: a skinned, textured mesh and a skeletal motion.

Everything is numpy, in metres and in the glTF frame (+Y up, facing +Z, standing on the
origin). The writers in this package (``gltf``, ``obj``, ``ply``) read only these types, so
they do not depend on the body model; :mod:`delta_core.export.from_model` builds them from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class RiggedMesh:
    """A skinned triangle mesh in its bind pose.

    vertices: (V, 3) float32, metres, bind pose (e.g. A-pose).
    faces: (F, 3) int32, counter-clockwise seen from outside.
    uvs: (Vt, 2) float32 texture coordinates, OBJ/OpenGL convention: origin at the bottom-left
        of the image, v up (image row 0 is v = 1). ``uv_faces`` (F, 3) int32 indexes them per
        corner, so UV seams need no duplicated positions.
    joint_names: J readable names; parents: J parent indices, ``parents[0] == -1``, each parent
        listed before its children.
    joints: (J, 3) float32 bind-pose joint positions (heads of the bones), metres.
    skin_weights: (V, J) float32, rows sum to 1 (export keeps the 4 strongest, renormalised).
    texture: (H, W, 3) uint8 colour map over the UVs (row 0 = top), or None.
    normal_map: (H, W, 3) uint8 tangent-space normal map (OpenGL/glTF convention: green = +v),
        or None.
    extras: JSON-able metadata (sex, shape coefficients, model version, units...).
    """

    vertices: np.ndarray
    faces: np.ndarray
    uvs: np.ndarray
    uv_faces: np.ndarray
    joint_names: tuple[str, ...]
    parents: tuple[int, ...]
    joints: np.ndarray
    skin_weights: np.ndarray
    texture: np.ndarray | None = None
    normal_map: np.ndarray | None = None
    extras: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        v, f, j = len(self.vertices), len(self.faces), len(self.joint_names)
        _check(self.vertices, (v, 3), "vertices")
        _check(self.faces, (f, 3), "faces")
        _check(self.uvs, (len(self.uvs), 2), "uvs")
        _check(self.uv_faces, (f, 3), "uv_faces")
        _check(self.joints, (j, 3), "joints")
        _check(self.skin_weights, (v, j), "skin_weights")
        if len(self.parents) != j or self.parents[0] != -1:
            raise ValueError(f"parents must have {j} entries with parents[0] == -1")
        if any(not -1 <= p < i for i, p in enumerate(self.parents[1:], start=1)):
            raise ValueError("parents must list each parent before its children")
        if f and (self.faces.min() < 0 or self.faces.max() >= v):
            raise ValueError("faces index outside vertices")
        if f and (self.uv_faces.min() < 0 or self.uv_faces.max() >= len(self.uvs)):
            raise ValueError("uv_faces index outside uvs")
        for name in ("texture", "normal_map"):
            image = getattr(self, name)
            if image is not None and (image.ndim != 3 or image.shape[2] != 3
                                      or image.dtype != np.uint8):
                raise ValueError(f"{name} must be (H, W, 3) uint8, got {image.shape} {image.dtype}")


@dataclass(frozen=True)
class Animation:
    """A skeletal motion sampled at a fixed rate, for the joints of one :class:`RiggedMesh`.

    fps: frames per second of the recording.
    rotations: (T, J, 4) unit quaternions (x, y, z, w), each joint's rotation relative to its
        parent, applied at the joint's bind position (identity = bind pose).
    root_translation: (T, 3) metres added to the root joint's bind position.
    """

    fps: float
    rotations: np.ndarray
    root_translation: np.ndarray

    def __post_init__(self) -> None:
        t = len(self.rotations)
        if not self.fps > 0:
            raise ValueError(f"fps must be positive, got {self.fps}")
        if t < 1 or self.rotations.ndim != 3 or self.rotations.shape[2] != 4:
            raise ValueError(f"rotations must be (T, J, 4), got {self.rotations.shape}")
        _check(self.root_translation, (t, 3), "root_translation")


def _check(array: np.ndarray, shape: tuple[int, ...], name: str) -> None:
    if np.shape(array) != shape:
        raise ValueError(f"{name} must have shape {shape}, got {np.shape(array)}")
