"""A fitted avatar exported with the download options: format, level of detail, texture size,
pose, animation, an anonymised (blurred) face and the displacement map baked into a
subdivided mesh instead of the normal map; and its measurements.

This is what a download endpoint calls once it has loaded the model and the stages' results
into a :class:`FittedAvatar`. Invalid options raise :class:`ExportOptionError` (HTTP 4xx).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from delta_core.errors import DeltaError
from delta_core.export.anonymise import (
    blur_face,
    flatten_face_displacement,
    flatten_face_offsets,
)
from delta_core.export.displaced import displaced_rigged_mesh
from delta_core.export.from_model import LODS, animation_from_poses, rigged_mesh_from_model
from delta_core.export.gltf import write_glb
from delta_core.export.images import resized_colour, resized_normal_map
from delta_core.export.measurements import measurements
from delta_core.export.normal_map import normal_map_from_displacement, uv_scale
from delta_core.export.obj import write_obj_zip
from delta_core.export.ply import write_ply
from delta_core.model import DeltaModel

FORMATS = ("glb", "obj", "ply")
TEXTURE_SIZES = (512, 1024, 2048)
NAMED_POSES = ("a-pose", "t-pose")
SUBDIVISIONS = (0, 1, 2)


class ExportOptionError(DeltaError):
    """An export option is unknown, out of range or does not go with the others."""


@dataclass(frozen=True)
class FittedAvatar:
    """What the reconstruction found, in the model's terms.

    beta (K,), beta_head (Kh,) or None: shape coefficients; offsets (Vf, 3) metres of fine
    detail or None; theta (T, J, 3) axis-angles and trans (T, 3) metres: the pose of each
    recorded frame, at ``fps``; texture (H, W, 3) uint8 over the model's UVs or None;
    displacement (H, W) metres along the normal over the UVs (NaN outside the charts) or None.
    """

    beta: np.ndarray
    beta_head: np.ndarray | None
    offsets: np.ndarray | None
    theta: np.ndarray
    trans: np.ndarray
    fps: float
    texture: np.ndarray | None = None
    displacement: np.ndarray | None = None


def export_avatar(model: DeltaModel, avatar: FittedAvatar, fmt: str = "glb", *, lod: int = 1,
                  texture_size: int | None = None, pose: str | int = "a-pose",
                  animation: bool = False, anonymise_face: bool = False,
                  subdivisions: int = 0) -> bytes:
    """The avatar as a file's bytes.

    fmt: "glb", "obj" (zip of OBJ + MTL + PNGs) or "ply" (vertex colours from the texture).
    lod: 1 = fine mesh, 2 = coarse. texture_size: 512, 1024, 2048 or None (as fitted).
    pose: "a-pose", "t-pose" or a frame index (that frame's body pose, baked in).
    animation: add the recorded motion (GLB in the A-pose only).
    anonymise_face: blur the face region of the texture and give the body the model's mean
        face, without fine face detail (:mod:`delta_core.export.anonymise`).
    subdivisions: 1 or 2: the fine mesh subdivided that often (4× or 16× the triangles) with
        the displacement map baked into its vertices instead of the normal map
        (:mod:`delta_core.export.displaced`); needs stage 3's map.
    """
    _check_options(avatar, fmt, lod, texture_size, pose, animation, subdivisions)
    if anonymise_face:
        avatar = _anonymised(model, avatar)
    texture, normal_map = _maps(model, avatar, texture_size,
                                  with_normal_map=not subdivisions)
    theta = avatar.theta[int(pose)] if isinstance(pose, int | np.integer) else pose
    mesh = rigged_mesh_from_model(model, avatar.beta, avatar.beta_head, avatar.offsets,
                                  pose=theta, lod=lod, texture=texture, normal_map=normal_map)
    if subdivisions:
        mesh = displaced_rigged_mesh(mesh, avatar.displacement, subdivisions)
    if fmt == "obj":
        return write_obj_zip(mesh)
    if fmt == "ply":
        return write_ply(mesh)
    motion = animation_from_poses(avatar.theta, avatar.trans, avatar.fps) if animation else None
    return write_glb(mesh, animation=motion)


def measure_avatar(model: DeltaModel, avatar: FittedAvatar) -> dict[str, float]:
    """The measurements (metres, see :mod:`delta_core.export.measurements`) of the fitted body
    in its rest A-pose at the fine level of detail."""
    mesh = rigged_mesh_from_model(model, avatar.beta, avatar.beta_head, avatar.offsets)
    return measurements(mesh.vertices, mesh.faces, mesh.joints, mesh.joint_names)


def _anonymised(model: DeltaModel, avatar: FittedAvatar) -> FittedAvatar:
    """The avatar with the mean face (no head components, no face offsets or displacement)
    and the face region of its texture blurred."""
    return replace(
        avatar, beta_head=None,
        offsets=None if avatar.offsets is None else flatten_face_offsets(model, avatar.offsets),
        texture=None if avatar.texture is None else blur_face(model, avatar.texture),
        displacement=None if avatar.displacement is None
        else flatten_face_displacement(model, avatar.displacement))


def _maps(model: DeltaModel, avatar: FittedAvatar, size: int | None,
          with_normal_map: bool = True) -> tuple[np.ndarray | None, np.ndarray | None]:
    """The texture and (when ``with_normal_map``) the normal map from the displacement map,
    resized to ``size``."""
    texture = avatar.texture
    normal_map = None
    if with_normal_map and avatar.displacement is not None:
        rest = rigged_mesh_from_model(model, avatar.beta, avatar.beta_head, avatar.offsets)
        su, sv = uv_scale(rest.vertices, rest.faces, rest.uvs, rest.uv_faces)
        normal_map = normal_map_from_displacement(avatar.displacement, su, sv)
    if size is not None:
        texture = None if texture is None else resized_colour(texture, size)
        normal_map = None if normal_map is None else resized_normal_map(normal_map, size)
    return texture, normal_map


def _check_options(avatar: FittedAvatar, fmt: str, lod: int, texture_size: int | None,
                   pose: str | int, animation: bool, subdivisions: int = 0) -> None:
    frames = len(avatar.theta)
    if fmt not in FORMATS:
        raise ExportOptionError(f"unknown format {fmt!r}: use one of {', '.join(FORMATS)}")
    if lod not in LODS:
        raise ExportOptionError(f"level of detail {lod} does not exist: use 1 (fine) or "
                                "2 (coarse)")
    if texture_size is not None and texture_size not in TEXTURE_SIZES:
        raise ExportOptionError(f"texture size {texture_size} is not offered: use "
                                f"{', '.join(map(str, TEXTURE_SIZES))}")
    if isinstance(pose, str) and pose not in NAMED_POSES:
        raise ExportOptionError(f"unknown pose {pose!r}: use a-pose, t-pose or a frame index")
    if isinstance(pose, int | np.integer) and not 0 <= pose < frames:
        raise ExportOptionError(f"frame {pose} does not exist: the recording has frames "
                                f"0 to {frames - 1}")
    if animation and fmt != "glb":
        raise ExportOptionError(f"animation is only in GLB files, not {fmt}")
    if animation and pose != "a-pose":
        raise ExportOptionError("animation needs the a-pose (the motion is relative to it)")
    if subdivisions not in SUBDIVISIONS:
        raise ExportOptionError(f"{subdivisions} subdivisions are not offered: use 0, 1 or 2")
    if subdivisions and avatar.displacement is None:
        raise ExportOptionError("subdivisions bake the displacement map into the mesh, and "
                                "this avatar has none (stage 3 has not run)")
    if subdivisions and lod != 1:
        raise ExportOptionError("subdivisions refine the fine mesh: use lod 1")
