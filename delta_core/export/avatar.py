"""A fitted avatar exported with the download options: format, level of detail, texture size,
pose, animation (on the floor, with root motion or in place), an anonymised (blurred) face,
the displacement map baked into a subdivided mesh instead of the normal map, the skeleton's
bone names (a retarget preset), the GLB's vertex and texture encodings and the ``web``
preset; and its measurements.

This is what a download endpoint calls once it has loaded the model and the stages' results
into a :class:`FittedAvatar`. Invalid options raise :class:`ExportOptionError` (HTTP 4xx).
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass, replace

import numpy as np

from delta_core.errors import DeltaError
from delta_core.export import meshopt
from delta_core.export.anonymise import (
    blur_face,
    flatten_face_displacement,
    flatten_face_offsets,
)
from delta_core.export.displaced import displaced_rigged_mesh
from delta_core.export.from_model import LODS, floor_animation, rigged_mesh_from_model
from delta_core.export.gltf import COMPRESSIONS, TEXTURE_FORMATS, write_glb
from delta_core.export.images import resized_colour, resized_normal_map
from delta_core.export.measurements import measurements
from delta_core.export.normal_map import normal_map_from_displacement, uv_scale
from delta_core.export.obj import write_obj_zip
from delta_core.export.ply import write_ply
from delta_core.export.retarget import PRESETS
from delta_core.export.vrm import VrmMeta, glb_to_vrm
from delta_core.io import basisu
from delta_core.model import DeltaModel

FORMATS = ("glb", "obj", "ply", "vrm")
TEXTURE_SIZES = (512, 1024, 2048)
NAMED_POSES = ("a-pose", "t-pose")
SUBDIVISIONS = (0, 1, 2)
#: Delivery presets: name -> the GLB options it stands for.
DELIVERY_PRESETS = {"web": {"compression": "meshopt", "texture_format": "ktx2",
                            "texture_size": 1024}}
#: Encodings this build cannot write (their library is not installed), and why.
UNAVAILABLE_COMPRESSIONS = {
    **({} if importlib.util.find_spec("DracoPy") is not None else
       {"draco": "Draco (KHR_draco_mesh_compression) needs the DracoPy library, not installed"}),
    **({} if meshopt.MISSING is None else
       {"meshopt": f"meshopt (EXT_meshopt_compression) needs {meshopt.MISSING}"})}
UNAVAILABLE_TEXTURE_FORMATS = (
    {} if basisu.MISSING is None else {"ktx2": f"KTX2 (KHR_texture_basisu) needs {basisu.MISSING}"})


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
                  texture_size: int | None = None, pose: str | int | None = None,
                  animation: bool = False, anonymise_face: bool = False,
                  subdivisions: int = 0, in_place: bool = False, rig: str | None = None,
                  compression: str | None = None, texture_format: str | None = None,
                  preset: str | None = None, vrm_meta: dict | None = None) -> bytes:
    """The avatar as a file's bytes.

    fmt: "glb", "obj" (zip of OBJ + MTL + PNGs), "ply" (vertex colours from the texture) or
        "vrm" (VRM 1.0: a GLB in the T-pose with the ``VRMC_vrm`` humanoid and meta, see
        :mod:`delta_core.export.vrm`).
    lod: 1 = fine mesh, 2 = coarse. texture_size: 512, 1024, 2048 or None (as fitted).
    pose: "a-pose", "t-pose" or a frame index (that frame's body pose, baked in); default
        a-pose, t-pose for VRM (its only pose).
    animation: add the recorded motion (GLB in the A-pose only).
    anonymise_face: blur the face region of the texture and give the body the model's mean
        face, without fine face detail (:mod:`delta_core.export.anonymise`).
    subdivisions: 1 or 2: the fine mesh subdivided that often (4× or 16× the triangles) with
        the displacement map baked into its vertices instead of the normal map
        (:mod:`delta_core.export.displaced`); needs stage 3's map.
    in_place: the animation's root keeps its place on the floor (no horizontal root motion).
    rig: name the joints after a retarget preset (mixamo, unity, unreal, vrm; GLB only).
    compression: "none", "quantize" (``KHR_mesh_quantization``), "draco"
        (``KHR_draco_mesh_compression``, needs DracoPy) or "meshopt" (``EXT_meshopt_compression``
        over quantized attributes, needs the meshoptimizer library); GLB only.
    texture_format: "png", "jpeg", "webp" (``EXT_texture_webp``) or "ktx2"
        (``KHR_texture_basisu``, needs the basisu command); GLB only.
    preset: "web": meshopt, KTX2, 1024² textures (options given explicitly win).
    vrm_meta: VRM only: :class:`~delta_core.export.vrm.VrmMeta` fields (name, authors,
        license_url, avatar_permission, commercial_usage, ...); the rest take its defaults.
    """
    meta = _vrm_meta(fmt, vrm_meta, pose, animation)
    if pose is None:
        pose = "t-pose" if fmt == "vrm" else "a-pose"
    if preset is not None:
        if preset not in DELIVERY_PRESETS:
            raise ExportOptionError(f"unknown preset {preset!r}: use "
                                    f"{', '.join(DELIVERY_PRESETS)}")
        given = {"compression": compression, "texture_format": texture_format,
                 "texture_size": texture_size}
        chosen = {k: v if given[k] is None else given[k]
                  for k, v in DELIVERY_PRESETS[preset].items()}
        compression, texture_format = chosen["compression"], chosen["texture_format"]
        texture_size = chosen["texture_size"]
    _check_options(avatar, fmt, lod, texture_size, pose, animation, subdivisions)
    _check_delivery(fmt, animation, in_place, rig, compression, texture_format)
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
    if fmt == "vrm":
        glb = write_glb(mesh, rig=rig or "vrm", compression=compression or "none",
                        texture_format=texture_format or "png")
        return glb_to_vrm(glb, mesh.joint_names, meta)
    motion = None
    if animation:
        motion = floor_animation(model, mesh, avatar.theta, avatar.trans, avatar.fps,
                                 avatar.beta, avatar.beta_head, avatar.offsets,
                                 in_place=in_place)
        mesh = replace(mesh, extras={**mesh.extras, "animation": {
            "frame": "floor: feet on y = 0, root above the origin facing +Z in frame 0",
            "root_motion": "in place" if in_place else "on the floor plane"}})
    return write_glb(mesh, animation=motion, rig=rig, compression=compression or "none",
                     texture_format=texture_format or "png")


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


def _check_choice(what: str, value: str | None, offered: tuple[str, ...],
                  unavailable: dict[str, str]) -> None:
    """``value`` (None: the default) is one of ``offered``; one this build cannot write is
    refused with the reason ``unavailable`` gives."""
    if value in unavailable:
        usable = ", ".join(o for o in offered if o not in unavailable)
        raise ExportOptionError(f"{what} {value!r} is not offered here: {unavailable[value]}; "
                                f"use {usable}")
    if value is not None and value not in offered:
        raise ExportOptionError(f"unknown {what} {value!r}: use {', '.join(offered)}")


def _check_delivery(fmt: str, animation: bool, in_place: bool, rig: str | None,
                    compression: str | None, texture_format: str | None) -> None:
    if in_place and not animation:
        raise ExportOptionError("in_place is an option of the animation: add animation")
    _check_choice("compression", compression, COMPRESSIONS, UNAVAILABLE_COMPRESSIONS)
    _check_choice("texture format", texture_format, TEXTURE_FORMATS, UNAVAILABLE_TEXTURE_FORMATS)
    if rig is not None and rig not in PRESETS:
        raise ExportOptionError(f"unknown rig preset {rig!r}: use {', '.join(PRESETS)}")
    given = [name for name, value in (("rig", rig), ("compression", compression),
                                      ("texture_format", texture_format)) if value is not None]
    if given and fmt not in ("glb", "vrm"):
        raise ExportOptionError(f"{', '.join(given)} apply to GLB files only, not {fmt}")


def _vrm_meta(fmt: str, fields: dict | None, pose, animation: bool) -> VrmMeta | None:
    """The VRM meta of ``fields`` (None: the defaults); checks that the options go with VRM."""
    if fmt != "vrm":
        if fields:
            raise ExportOptionError(f"VRM meta fields apply to VRM files only, not {fmt}")
        return None
    if pose not in (None, "t-pose"):
        raise ExportOptionError(f"a VRM's rest pose is the T-pose, not {pose!r}")
    if animation:
        raise ExportOptionError("VRM files carry no animation: export a GLB for the motion")
    known = set(VrmMeta.__dataclass_fields__)
    unknown = sorted(set(fields or {}) - known)
    if unknown:
        raise ExportOptionError(f"unknown VRM meta fields {', '.join(unknown)}: use "
                                f"{', '.join(sorted(known))}")
    values = dict(fields or {})
    for key in ("authors", "references"):
        if isinstance(values.get(key), str):
            values[key] = tuple(a.strip() for a in values[key].split(",") if a.strip())
        elif key in values:
            values[key] = tuple(values[key])
    try:
        return VrmMeta(**values)
    except (TypeError, ValueError) as exc:
        raise ExportOptionError(str(exc)) from None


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
