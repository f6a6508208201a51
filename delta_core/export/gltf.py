"""A :class:`RiggedMesh` (and optionally an :class:`Animation`) as a binary glTF 2.0 file.

Layout of the file: nodes ``0 .. J-1`` are the joints (same order as ``mesh.joint_names``,
the skeleton as a node hierarchy); node ``J`` is the skinned mesh, at the scene root. Each
joint's local frame lies along its bone (local +Y towards its child, see
:mod:`delta_core.export.rig`), its rest ``rotation`` and ``translation`` relative to its
parent, the inverse bind matrices to match. Each joint node's ``extras`` name the joint in
the retarget presets (:mod:`delta_core.export.retarget`) and give its bone's length; with
``rig`` the nodes carry one preset's bone names instead of Delta's. One primitive with
POSITION, NORMAL, TANGENT, TEXCOORD_0, JOINTS_0, WEIGHTS_0 (the four strongest influences,
renormalised); vertices are split along UV seams. One PBR material (metallic 0, roughness 0.8)
with the texture as ``baseColorTexture`` and the normal map as ``normalTexture``, embedded as
PNG, JPEG, WebP (``EXT_texture_webp``) or KTX2 (``KHR_texture_basisu``: Basis Universal with
a full mipmap chain, ETC1S for the colour texture and UASTC with Zstandard supercompression for
the normal map, encoded by the basisu command). ``mesh.extras`` goes to ``asset.extras``.

``compression="quantize"`` stores the vertex attributes as integers (``KHR_mesh_quantization``):
normals and tangents as normalised bytes, UVs as normalised 16-bit integers (when they lie in
[0, 1]), weights as normalised bytes summing to 255. Positions stay float32: a skinned mesh
ignores its node's transform, so their dequantisation would have to be folded into the
inverse bind matrices, and Blender's importer then builds a wrong rest pose from them.
``compression="draco"`` stores the primitive as one Draco stream (``KHR_draco_mesh_compression``,
encoded by DracoPy, which may reorder the vertices): positions on a 14-bit grid, normals
10-bit, UVs 12-bit, joints, byte weights (as for ``quantize``) and float tangents as generic
attributes. ``compression="meshopt"`` is what glTF-Transform's ``meshopt`` command makes: the
vertices reordered for the GPU's vertex cache and fetch, the attributes
quantized as for ``quantize`` and the positions too, on a 14-bit grid whose scale and offset go
into the inverse bind matrices (required ``KHR_mesh_quantization``), then every vertex, index,
skin and animation buffer view compressed with meshoptimizer's codecs
(``EXT_meshopt_compression``, required: the file's second buffer is the uncompressed data's
fallback, which holds no bytes; encoded by the system's meshoptimizer library, see
:mod:`delta_core.export.meshopt`).
"""

from __future__ import annotations

import math
import struct
from typing import Any

import numpy as np
import pygltflib as gl

from delta_core import __version__
from delta_core.export import meshopt
from delta_core.export.images import (
    IMAGE_FORMATS,
    KTX2_MIME,
    image_bytes,
    ktx2_bytes,
    resized_colour,
    resized_normal_map,
)
from delta_core.export.retarget import PRESETS, joint_extras, retarget_map
from delta_core.export.rig import (
    bone_frames,
    bone_lengths,
    bone_rotations,
    inverse_bind_matrices,
    rest_locals,
)
from delta_core.export.rigged_mesh import Animation, RiggedMesh
from delta_core.export.tangents import vertex_normals, vertex_tangents

ROUGHNESS = 0.8
INFLUENCES = 4
#: Vertex-attribute encodings of :func:`write_glb`.
COMPRESSIONS = ("none", "quantize", "draco", "meshopt")
#: Texture encodings of :func:`write_glb`.
TEXTURE_FORMATS = (*IMAGE_FORMATS, "ktx2")
QUANTIZATION = "KHR_mesh_quantization"
WEBP = "EXT_texture_webp"
DRACO = "KHR_draco_mesh_compression"
MESHOPT = "EXT_meshopt_compression"
BASISU = "KHR_texture_basisu"
#: Bits of the positions' grid with ``compression="meshopt"`` (glTF-Transform's default).
POSITION_BITS = 14
#: Draco quantisation bits: positions, normals, texture coordinates.
DRACO_BITS = (14, 10, 12)


def write_glb(mesh: RiggedMesh, *, animation: Animation | None = None,
              texture_size: int | None = None, rig: str | None = None,
              compression: str = "none", texture_format: str = "png") -> bytes:
    """GLB file content of ``mesh``; ``animation`` becomes the glTF animation "recording"
    (its rotations are relative to the rest pose, so the mesh must not be baked in another
    pose: ``extras["pose"]``, when present, must be "a-pose").

    texture_size: side in pixels the texture and normal map are resampled to (square), or None
        to keep them as they are.
    rig: None (Delta's joint names) or a retarget preset (:data:`~delta_core.export.retarget.
        PRESETS`) whose bone names the joint nodes take (unmapped joints keep Delta's).
    compression: "none" (float attributes), "quantize" (``KHR_mesh_quantization``), "draco"
        (``KHR_draco_mesh_compression``) or "meshopt" (``EXT_meshopt_compression`` over
        quantized attributes).
    texture_format: "png", "jpeg", "webp" (``EXT_texture_webp``) or "ktx2"
        (``KHR_texture_basisu``); the last two are required by the file.
    """
    if animation is not None and animation.rotations.shape[1] != len(mesh.joint_names):
        raise ValueError(f"animation has {animation.rotations.shape[1]} joints, "
                         f"the mesh {len(mesh.joint_names)}")
    if animation is not None and mesh.extras.get("pose", "a-pose") != "a-pose":
        raise ValueError("an animation needs the rest (A-pose) bind pose, the mesh is baked in "
                         f"pose {mesh.extras['pose']!r}")
    if compression not in COMPRESSIONS:
        raise ValueError(f"unknown compression {compression!r}: use one of "
                         f"{', '.join(COMPRESSIONS)}")
    if texture_format not in TEXTURE_FORMATS:
        raise ValueError(f"unknown texture format {texture_format!r}: use one of "
                         f"{', '.join(TEXTURE_FORMATS)}")
    names = _node_names(mesh.joint_names, rig)
    builder = _Builder(texture_format, meshopt=compression == "meshopt")
    primitive = (_draco_primitive(builder, mesh, texture_size) if compression == "draco"
                 else _primitive(builder, mesh, texture_size,
                                 quantize=compression in ("quantize", "meshopt"),
                                 reorder=compression == "meshopt"))
    n_joints = len(mesh.joint_names)
    frames = bone_frames(mesh.joints, mesh.parents)
    nodes = _joint_nodes(mesh, frames, names)
    nodes.append(gl.Node(name="avatar", mesh=0, skin=0))
    roots = [j for j, p in enumerate(mesh.parents) if p == -1]
    ibm = inverse_bind_matrices(mesh.joints, frames) @ builder.position_transform
    gltf = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator=f"Delta {__version__}",
                       extras=_jsonable({"units": "metres", **mesh.extras,
                                         "rig": _rig_extras(rig)})),
        scene=0,
        scenes=[gl.Scene(name="avatar", nodes=[*roots, n_joints])],
        nodes=nodes,
        meshes=[gl.Mesh(name="avatar", primitives=[primitive])],
        skins=[gl.Skin(
            name="skeleton",
            joints=list(range(n_joints)),
            skeleton=roots[0] if len(roots) == 1 else None,
            inverseBindMatrices=builder.accessor(
                ibm.transpose(0, 2, 1).reshape(n_joints, 16).astype(np.float32), "MAT4"),
        )],
    )
    if animation is not None:
        gltf.animations = [_animation(builder, mesh, animation, frames)]
    blob = builder.finish(gltf)
    return glb_bytes(gltf, blob)


def glb_bytes(gltf: gl.GLTF2, blob: bytes) -> bytes:
    """The GLB container of ``gltf``'s JSON and ``blob`` as its binary chunk (buffer 0), the
    buffers as they are (pygltflib's own writer merges every buffer into the chunk, which
    a meshopt fallback buffer must not be)."""
    json_chunk = gltf.gltf_to_json(separators=(",", ":"), indent=None).encode("utf-8")
    json_chunk += b" " * (-len(json_chunk) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    length = 12 + 8 + len(json_chunk) + 8 + len(blob)
    return b"".join([b"glTF", struct.pack("<II", 2, length),
                     struct.pack("<I", len(json_chunk)), b"JSON", json_chunk,
                     struct.pack("<I", len(blob)), b"BIN\0", blob])


def _node_names(joint_names: tuple[str, ...], rig: str | None) -> list[str]:
    if rig is None:
        return list(joint_names)
    table = retarget_map(rig)
    return [table.get(name) or name for name in joint_names]


def _rig_extras(rig: str | None) -> dict[str, Any]:
    return {"names": rig or "delta", "joint_frames": "bone-aligned: local +Y to the child",
            "retarget_presets": list(PRESETS),
            "frame": "+Y up, facing +Z, standing on y = 0"}


def strongest_influences(skin_weights: np.ndarray, k: int = INFLUENCES
                         ) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` largest weights of each row of (V, J) ``skin_weights``, renormalised.

    Returns (V, k) joint indices (uint16, strongest first; index 0 where the weight is 0) and
    (V, k) float32 weights summing to 1. A row of zeros is bound to joint 0.
    """
    k_eff = min(k, skin_weights.shape[1])
    order = np.argsort(-skin_weights, axis=1, kind="stable")[:, :k_eff]
    weights = np.take_along_axis(skin_weights, order, axis=1).astype(np.float64)
    weights = np.clip(weights, 0.0, None)
    total = weights.sum(axis=1, keepdims=True)
    empty = total[:, 0] <= 0
    weights[empty] = 0.0
    weights[empty, 0] = 1.0
    weights /= weights.sum(axis=1, keepdims=True)
    indices = np.where(weights > 0, order, 0)
    pad = k - k_eff
    if pad:
        indices = np.pad(indices, ((0, 0), (0, pad)))
        weights = np.pad(weights, ((0, 0), (0, pad)))
    return indices.astype(np.uint16), weights.astype(np.float32)


def split_uv_seams(faces: np.ndarray, uv_faces: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One vertex per distinct (position, UV) corner pair, as glTF needs.

    faces, uv_faces: (F, 3). Returns ``vertex_index`` (N,) into the positions, ``uv_index``
    (N,) into the UVs and the re-indexed (F, 3) int32 faces.
    """
    pairs = np.stack([faces.ravel(), uv_faces.ravel()], axis=1)
    unique, inverse = np.unique(pairs, axis=0, return_inverse=True)
    return unique[:, 0], unique[:, 1], inverse.reshape(faces.shape).astype(np.int32)


def reorder_for_gpu(faces: np.ndarray, n_vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """Triangles reordered for the vertex cache and vertices for fetch (meshoptimizer).

    faces: (F, 3) indices into ``n_vertices`` vertices, each used. Returns the (F, 3) int32
    faces over the new vertex order and (n_vertices,) ``order``: the old index of each new
    vertex.
    """
    indices = meshopt.optimize_vertex_cache(faces.ravel(), n_vertices)
    remap, unique = meshopt.optimize_vertex_fetch_remap(indices, n_vertices)
    if unique != n_vertices:
        raise ValueError(f"{n_vertices - unique} vertices are in no triangle")
    order = np.empty(n_vertices, np.int64)
    order[remap] = np.arange(n_vertices)
    return remap[indices].reshape(faces.shape).astype(np.int32), order


def _primitive(builder: _Builder, mesh: RiggedMesh, texture_size: int | None,
               quantize: bool, reorder: bool = False) -> gl.Primitive:
    vertex_index, uv_index, faces = split_uv_seams(mesh.faces, mesh.uv_faces)
    if reorder:
        faces, order = reorder_for_gpu(faces, len(vertex_index))
        vertex_index, uv_index = vertex_index[order], uv_index[order]
    positions = mesh.vertices[vertex_index].astype(np.float32)
    normals = vertex_normals(mesh.vertices, mesh.faces)[vertex_index]
    uvs = mesh.uvs[uv_index].astype(np.float32)
    joints, weights = strongest_influences(mesh.skin_weights)
    if len(mesh.joint_names) <= 256:
        joints = joints.astype(np.uint8)
    tangents = (vertex_tangents(positions, normals, uvs, faces)
                if mesh.normal_map is not None else None)
    vertex = {"target": gl.ARRAY_BUFFER}
    if quantize:
        if reorder:  # meshopt: positions on a grid too, dequantised by the skin (see below)
            grid, builder.position_transform = quantized_positions(positions)
            position = builder.accessor(grid, "VEC3", bounds=True, **vertex)
        else:
            position = builder.accessor(positions, "VEC3", bounds=True, **vertex)
        attributes = gl.Attributes(
            POSITION=position,
            NORMAL=builder.accessor(normalised_bytes(normals), "VEC3", normalized=True,
                                    **vertex),
            WEIGHTS_0=builder.accessor(byte_weights(weights[vertex_index]), "VEC4",
                                       normalized=True, **vertex))
        gltf_uvs = _gltf_uvs(uvs)
        attributes.TEXCOORD_0 = (
            builder.accessor(np.rint(gltf_uvs * 65535).astype(np.uint16), "VEC2",
                             normalized=True, **vertex)
            if gltf_uvs.min() >= 0 and gltf_uvs.max() <= 1
            else builder.accessor(gltf_uvs, "VEC2", **vertex))
        if tangents is not None:
            attributes.TANGENT = builder.accessor(normalised_bytes(tangents), "VEC4",
                                                  normalized=True, **vertex)
        builder.extensions_required.add(QUANTIZATION)
    else:
        attributes = gl.Attributes(
            POSITION=builder.accessor(positions, "VEC3", bounds=True, **vertex),
            NORMAL=builder.accessor(normals.astype(np.float32), "VEC3", **vertex),
            TEXCOORD_0=builder.accessor(_gltf_uvs(uvs), "VEC2", **vertex),
            WEIGHTS_0=builder.accessor(weights[vertex_index], "VEC4", **vertex))
        if tangents is not None:
            attributes.TANGENT = builder.accessor(tangents, "VEC4", **vertex)
    attributes.JOINTS_0 = builder.accessor(joints[vertex_index], "VEC4", **vertex)
    index_type = np.uint16 if len(positions) < 65535 else np.uint32
    indices = builder.accessor(faces.ravel().astype(index_type), "SCALAR",
                               target=gl.ELEMENT_ARRAY_BUFFER)
    material = _material(builder, mesh, texture_size)
    return gl.Primitive(attributes=attributes, indices=indices, material=material,
                        mode=gl.TRIANGLES)


def _draco_primitive(builder: _Builder, mesh: RiggedMesh, texture_size: int | None
                     ) -> gl.Primitive:
    """The mesh's primitive as one Draco stream; its accessors have no buffer view."""
    import DracoPy  # optional: only this encoding needs it

    vertex_index, uv_index, faces = split_uv_seams(mesh.faces, mesh.uv_faces)
    positions = mesh.vertices[vertex_index].astype(np.float64)
    normals = vertex_normals(mesh.vertices, mesh.faces)[vertex_index].astype(np.float64)
    uvs = mesh.uvs[uv_index].astype(np.float32)
    joints, weights = strongest_influences(mesh.skin_weights)
    joints = joints[vertex_index]
    if len(mesh.joint_names) <= 256:
        joints = joints.astype(np.uint8)
    generic = {0: joints, 1: byte_weights(weights[vertex_index])}
    if mesh.normal_map is not None:
        generic[2] = vertex_tangents(positions.astype(np.float32), normals.astype(np.float32),
                                     uvs, faces).astype(np.float32)
    bits = dict(zip(("quantization_bits", "normal_quantization_bits",
                     "tex_coord_quantization_bits"), DRACO_BITS, strict=True))
    stream = DracoPy.encode(positions, faces.astype(np.uint32), compression_level=7,
                            preserve_order=False, normals=normals,
                            tex_coord=_gltf_uvs(uvs).astype(np.float64),
                            generic_attributes=generic, **bits)
    decoded = DracoPy.decode(stream)
    ids = {a["attribute_type"]: a["unique_id"] for a in decoded.attributes
           if a["attribute_type"] != 4}  # 0 position, 1 normal, 3 texture coordinates
    count = len(decoded.points)
    points = np.asarray(decoded.points)
    attributes = gl.Attributes(
        POSITION=builder.bare_accessor(count, gl.FLOAT, "VEC3", points.min(axis=0),
                                       points.max(axis=0)),
        NORMAL=builder.bare_accessor(count, gl.FLOAT, "VEC3"),
        TEXCOORD_0=builder.bare_accessor(count, gl.FLOAT, "VEC2"),
        JOINTS_0=builder.bare_accessor(count, _COMPONENT[joints.dtype], "VEC4"),
        WEIGHTS_0=builder.bare_accessor(count, gl.UNSIGNED_BYTE, "VEC4", normalized=True))
    semantic_ids = {"POSITION": ids[0], "NORMAL": ids[1], "TEXCOORD_0": ids[3],
                    "JOINTS_0": 0, "WEIGHTS_0": 1}
    if 2 in generic:
        attributes.TANGENT = builder.bare_accessor(count, gl.FLOAT, "VEC4")
        semantic_ids["TANGENT"] = 2
    index_type = gl.UNSIGNED_SHORT if count < 65535 else gl.UNSIGNED_INT
    indices = builder.bare_accessor(np.asarray(decoded.faces).size, index_type, "SCALAR")
    builder.extensions_required.add(DRACO)
    return gl.Primitive(attributes=attributes, indices=indices,
                        material=_material(builder, mesh, texture_size), mode=gl.TRIANGLES,
                        extensions={DRACO: {"bufferView": builder.view(stream),
                                            "attributes": semantic_ids}})


def quantized_positions(positions: np.ndarray, bits: int = POSITION_BITS
                        ) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) positions on a uniform grid of ``bits``-bit signed integers over their bounding
    cube, as glTF-Transform's ``quantize`` stores them: (N, 4) int16 (4th 0, padding) and the
    (4, 4) float64 transform from grid to metres, ``p = scale * q + offset``.

    A skinned mesh ignores its node's transform, so the transform goes into the inverse bind
    matrices (``IBM @ T``), as glTF-Transform does; the scale is the same on every axis, so
    normals keep their directions under the skin.
    """
    positions = np.asarray(positions, np.float64)
    lo, hi = positions.min(axis=0), positions.max(axis=0)
    offset = (lo + hi) / 2.0
    top = (1 << (bits - 1)) - 1
    scale = max(float((hi - lo).max()) / 2.0 / top, 1e-12)
    grid = np.zeros((len(positions), 4), np.int16)
    grid[:, :3] = np.clip(np.rint((positions - offset) / scale), -top, top)
    transform = np.eye(4)
    transform[:3, :3] *= scale
    transform[:3, 3] = offset
    return grid, transform


def normalised_bytes(vectors: np.ndarray) -> np.ndarray:
    """(N, 4) int8 of (N, 3) or (N, 4) components in [-1, 1] as normalised bytes (``round(127
    x)``); a 3-vector gets a zero 4th byte (padding for 4-byte alignment)."""
    out = np.zeros((len(vectors), 4), np.int8)
    out[:, :vectors.shape[1]] = np.clip(np.rint(np.asarray(vectors) * 127.0), -127, 127)
    return out


def byte_weights(weights: np.ndarray) -> np.ndarray:
    """(N, 4) uint8 normalised weights of (N, 4) weights that sum to 1: each row sums to
    exactly 255 (largest remainders round up)."""
    scaled = np.asarray(weights, np.float64) * 255.0
    out = np.floor(scaled)
    short = (255 - out.sum(axis=1)).astype(int)
    order = np.argsort(-(scaled - out), axis=1, kind="stable")
    for k in range(weights.shape[1]):
        out[np.arange(len(out)), order[:, k]] += k < short
    return out.astype(np.uint8)


def _gltf_uvs(uvs: np.ndarray) -> np.ndarray:
    """(N, 2) UVs with v up (origin bottom-left) -> glTF's (origin top-left), float32."""
    return np.stack([uvs[:, 0], 1.0 - uvs[:, 1]], axis=1).astype(np.float32)


def _material(builder: _Builder, mesh: RiggedMesh, texture_size: int | None) -> int:
    pbr = gl.PbrMetallicRoughness(metallicFactor=0.0, roughnessFactor=ROUGHNESS)
    material = gl.Material(name="skin", pbrMetallicRoughness=pbr, doubleSided=False)
    if mesh.texture is not None:
        image = mesh.texture if texture_size is None else resized_colour(mesh.texture,
                                                                         texture_size)
        pbr.baseColorTexture = gl.TextureInfo(index=builder.texture(image, "texture"))
    if mesh.normal_map is not None:
        image = (mesh.normal_map if texture_size is None
                 else resized_normal_map(mesh.normal_map, texture_size))
        material.normalTexture = gl.NormalMaterialTexture(
            index=builder.texture(image, "normal_map", colour=False))
    builder.materials.append(material)
    return len(builder.materials) - 1


def _joint_nodes(mesh: RiggedMesh, frames: np.ndarray, names: list[str]) -> list[gl.Node]:
    rotations, translations = rest_locals(mesh.joints, mesh.parents, frames)
    lengths = bone_lengths(mesh.joints, mesh.parents)
    nodes = []
    for j, parent in enumerate(mesh.parents):
        nodes.append(gl.Node(
            name=names[j], rotation=[float(x) for x in _unit_quaternions(rotations[j])],
            translation=[float(x) for x in translations[j]],
            extras={"delta_joint": mesh.joint_names[j], "bone_length_m": round(
                float(lengths[j]), 5), "retarget": joint_extras(mesh.joint_names[j])}))
        if parent >= 0:
            nodes[parent].children.append(j)
    return nodes


def _animation(builder: _Builder, mesh: RiggedMesh, animation: Animation,
               frames: np.ndarray) -> gl.Animation:
    t = len(animation.rotations)
    times = builder.accessor(np.arange(t, dtype=np.float32) / np.float32(animation.fps),
                             "SCALAR", bounds=True)
    rotations = bone_rotations(animation.rotations, mesh.parents, frames)
    samplers, channels = [], []
    for j in range(len(mesh.joint_names)):
        output = builder.accessor(_unit_quaternions(_continuous(rotations[:, j])), "VEC4")
        samplers.append(gl.AnimationSampler(input=times, output=output, interpolation="LINEAR"))
        channels.append(gl.AnimationChannel(
            sampler=j, target=gl.AnimationChannelTarget(node=j, path="rotation")))
    for root in (j for j, p in enumerate(mesh.parents) if p == -1):
        track = (animation.root_translation + mesh.joints[root]).astype(np.float32)
        samplers.append(gl.AnimationSampler(input=times, output=builder.accessor(track, "VEC3"),
                                            interpolation="LINEAR"))
        channels.append(gl.AnimationChannel(
            sampler=len(samplers) - 1,
            target=gl.AnimationChannelTarget(node=root, path="translation")))
    return gl.Animation(name="recording", samplers=samplers, channels=channels)


def _continuous(q: np.ndarray) -> np.ndarray:
    """(T, 4) quaternions with signs flipped so that neighbours lie in one hemisphere (linear
    interpolation between keyframes then takes the short way)."""
    q = np.array(q, np.float64)
    for k in range(1, len(q)):
        if q[k] @ q[k - 1] < 0:
            q[k] = -q[k]
    return q


def _unit_quaternions(q: np.ndarray) -> np.ndarray:
    """(..., 4) quaternions scaled to unit length, float32."""
    q = np.asarray(q, dtype=np.float64)
    return (q / np.linalg.norm(q, axis=-1, keepdims=True)).astype(np.float32)


_COMPONENT = {np.dtype(np.float32): gl.FLOAT, np.dtype(np.uint32): gl.UNSIGNED_INT,
              np.dtype(np.uint16): gl.UNSIGNED_SHORT, np.dtype(np.uint8): gl.UNSIGNED_BYTE,
              np.dtype(np.int16): gl.SHORT, np.dtype(np.int8): gl.BYTE}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class _Builder:
    """Collects the binary chunk, buffer views, accessors, images and textures of one file."""

    def __init__(self, image_format: str = "png", meshopt: bool = False) -> None:
        self.blob = bytearray()
        self.views: list[gl.BufferView] = []
        self.accessors: list[gl.Accessor] = []
        self.images: list[gl.Image] = []
        self.textures: list[gl.Texture] = []
        self.materials: list[gl.Material] = []
        self.samplers = [gl.Sampler(magFilter=gl.LINEAR, minFilter=gl.LINEAR_MIPMAP_LINEAR,
                                    wrapS=gl.REPEAT, wrapT=gl.REPEAT)]
        self.image_format = image_format
        self.extensions_required: set[str] = set()
        #: meshopt: buffer view -> (mode, element bytes, count) of the views to compress.
        self.meshopt = meshopt
        self.compress: dict[int, tuple[str, int, int]] = {}
        #: (4, 4) from the stored positions to metres (meshopt's grid), for the skin.
        self.position_transform = np.eye(4)

    def view(self, data: bytes, target: int | None = None, stride: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(self.blob),
                                        byteLength=len(data), target=target, byteStride=stride))
        self.blob.extend(data)
        return len(self.views) - 1

    def accessor(self, array: np.ndarray, kind: str, *, bounds: bool = False,
                 target: int | None = None, normalized: bool = False) -> int:
        """An accessor of ``kind`` over the rows of ``array``; rows wider than ``kind``
        (padding to 4 bytes) are stored with a byte stride."""
        array = np.ascontiguousarray(array)
        flat = array.reshape(len(array), -1)
        width = _WIDTH[kind]
        stride = flat.itemsize * flat.shape[1] if flat.shape[1] != width else None
        view = self.view(array.tobytes(), target, stride)
        accessor = gl.Accessor(bufferView=view, componentType=_COMPONENT[array.dtype],
                               count=len(array), type=kind, normalized=normalized)
        element = flat.itemsize * flat.shape[1]
        if self.meshopt and target == gl.ELEMENT_ARRAY_BUFFER:
            self.compress[view] = ("TRIANGLES", element, array.size)
        elif self.meshopt and element % 4 == 0 and element <= 256:
            self.compress[view] = ("ATTRIBUTES", element, len(array))
        if bounds:
            accessor.min = [float(x) for x in flat[:, :width].min(axis=0)]
            accessor.max = [float(x) for x in flat[:, :width].max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def bare_accessor(self, count: int, component: int, kind: str, lo=None, hi=None,
                      normalized: bool = False) -> int:
        """An accessor without a buffer view (its data are in a compressed stream)."""
        accessor = gl.Accessor(componentType=component, count=count, type=kind,
                               byteOffset=None, normalized=normalized)
        if lo is not None:
            accessor.min, accessor.max = [float(x) for x in lo], [float(x) for x in hi]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def texture(self, image: np.ndarray, name: str, colour: bool = True) -> int:
        """A texture of (H, W, 3) uint8 ``image``: sRGB colour, or linear data (``colour``
        False: a normal map)."""
        if self.image_format == "ktx2":
            data, mime = ktx2_bytes(image, colour), KTX2_MIME
        else:
            data, mime = image_bytes(image, self.image_format), IMAGE_FORMATS[
                self.image_format][1]
        self.images.append(gl.Image(name=name, mimeType=mime, bufferView=self.view(data)))
        source = len(self.images) - 1
        extension = {"webp": WEBP, "ktx2": BASISU}.get(self.image_format)
        if extension is not None:
            self.textures.append(gl.Texture(name=name, sampler=0,
                                            extensions={extension: {"source": source}}))
            self.extensions_required.add(extension)
        else:
            self.textures.append(gl.Texture(name=name, sampler=0, source=source))
        return len(self.textures) - 1

    def finish(self, gltf: gl.GLTF2) -> bytes:
        """Put the views, accessors, images and buffers into ``gltf``; returns the binary
        chunk."""
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        fallback = self._meshopt_compress() if self.compress else None
        gltf.buffers = [gl.Buffer(byteLength=len(self.blob))]
        if fallback is not None:
            gltf.buffers.append(gl.Buffer(byteLength=fallback,
                                          extensions={MESHOPT: {"fallback": True}}))
            self.extensions_required.add(MESHOPT)
        gltf.bufferViews = self.views
        gltf.accessors = self.accessors
        gltf.materials = self.materials
        if self.textures:
            gltf.images, gltf.textures, gltf.samplers = self.images, self.textures, self.samplers
        if self.extensions_required:
            gltf.extensionsUsed = sorted(self.extensions_required)
            gltf.extensionsRequired = sorted(self.extensions_required)
        return bytes(self.blob)

    def _meshopt_compress(self) -> int:
        """Compress the views of :attr:`compress` into a new binary chunk (version 0 of the
        vertex codec, version 1 of the index codec, as ``EXT_meshopt_compression`` has
        them); their buffer view moves to the fallback buffer 1. Returns its byte length."""
        blob, fallback = bytearray(), 0
        for k, view in enumerate(self.views):
            data = bytes(self.blob[view.byteOffset:view.byteOffset + view.byteLength])
            blob.extend(b"\0" * (-len(blob) % 4))
            if k not in self.compress:
                view.byteOffset = len(blob)
                blob.extend(data)
                continue
            mode, element, count = self.compress[k]
            if mode == "TRIANGLES":
                indices = np.frombuffer(data, np.uint16 if element == 2 else np.uint32)
                stream = meshopt.encode_index_buffer(indices, int(indices.max()) + 1, version=1)
            else:
                rows = np.frombuffer(data, np.uint8).reshape(count, element)
                stream = meshopt.encode_vertex_buffer(rows, version=0)
            view.extensions = {MESHOPT: {"buffer": 0, "byteOffset": len(blob),
                                         "byteLength": len(stream), "byteStride": element,
                                         "count": count, "mode": mode}}
            blob.extend(stream)
            fallback += -fallback % 4
            view.buffer, view.byteOffset = 1, fallback
            fallback += view.byteLength
        blob.extend(b"\0" * (-len(blob) % 4))
        self.blob = blob
        return fallback


def _jsonable(value: Any) -> Any:
    """``value`` with numpy arrays and scalars turned into lists and Python numbers."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
