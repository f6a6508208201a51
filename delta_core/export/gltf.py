"""A :class:`RiggedMesh` (and optionally an :class:`Animation`) as a binary glTF 2.0 file.

Layout of the file: nodes ``0 .. J-1`` are the joints (same order and names as
``mesh.joint_names``, the skeleton as a node hierarchy, each with its bind offset from its
parent as ``translation``); node ``J`` is the skinned mesh, at the scene root. One primitive
with POSITION, NORMAL, TANGENT, TEXCOORD_0, JOINTS_0, WEIGHTS_0 (the four strongest
influences, renormalised); vertices are split along UV seams. One PBR material (metallic 0,
roughness 0.8) with the texture as ``baseColorTexture`` and the normal map as
``normalTexture``, embedded as PNG. ``mesh.extras`` goes to ``asset.extras``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pygltflib as gl

from delta_core import __version__
from delta_core.export.images import png_bytes, resized_colour, resized_normal_map
from delta_core.export.rigged_mesh import Animation, RiggedMesh
from delta_core.export.tangents import vertex_normals, vertex_tangents

ROUGHNESS = 0.8
INFLUENCES = 4


def write_glb(mesh: RiggedMesh, *, animation: Animation | None = None,
              texture_size: int | None = None) -> bytes:
    """GLB file content of ``mesh``; ``animation`` becomes the glTF animation "recording"
    (its rotations are relative to the rest pose, so the mesh must not be baked in another
    pose: ``extras["pose"]``, when present, must be "a-pose").

    texture_size: side in pixels the texture and normal map are resampled to (square), or None
    to keep them as they are.
    """
    if animation is not None and animation.rotations.shape[1] != len(mesh.joint_names):
        raise ValueError(f"animation has {animation.rotations.shape[1]} joints, "
                         f"the mesh {len(mesh.joint_names)}")
    if animation is not None and mesh.extras.get("pose", "a-pose") != "a-pose":
        raise ValueError("an animation needs the rest (A-pose) bind pose, the mesh is baked in "
                         f"pose {mesh.extras['pose']!r}")
    builder = _Builder()
    primitive = _primitive(builder, mesh, texture_size)
    n_joints = len(mesh.joint_names)
    nodes = _joint_nodes(mesh)
    nodes.append(gl.Node(name="avatar", mesh=0, skin=0))
    roots = [j for j, p in enumerate(mesh.parents) if p == -1]
    gltf = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator=f"Delta {__version__}",
                       extras=_jsonable({"units": "metres", **mesh.extras})),
        scene=0,
        scenes=[gl.Scene(name="avatar", nodes=[*roots, n_joints])],
        nodes=nodes,
        meshes=[gl.Mesh(name="avatar", primitives=[primitive])],
        skins=[gl.Skin(
            name="skeleton",
            joints=list(range(n_joints)),
            skeleton=roots[0] if len(roots) == 1 else None,
            inverseBindMatrices=builder.accessor(_inverse_bind_matrices(mesh.joints), "MAT4"),
        )],
    )
    if animation is not None:
        gltf.animations = [_animation(builder, mesh, animation)]
    builder.finish(gltf)
    return b"".join(gltf.save_to_bytes())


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


def _primitive(builder: _Builder, mesh: RiggedMesh, texture_size: int | None) -> gl.Primitive:
    vertex_index, uv_index, faces = split_uv_seams(mesh.faces, mesh.uv_faces)
    positions = mesh.vertices[vertex_index].astype(np.float32)
    normals = vertex_normals(mesh.vertices, mesh.faces)[vertex_index]
    uvs = mesh.uvs[uv_index].astype(np.float32)
    joints, weights = strongest_influences(mesh.skin_weights)
    if len(mesh.joint_names) <= 256:
        joints = joints.astype(np.uint8)
    attributes = gl.Attributes(
        POSITION=builder.accessor(positions, "VEC3", bounds=True, target=gl.ARRAY_BUFFER),
        NORMAL=builder.accessor(normals, "VEC3", target=gl.ARRAY_BUFFER),
        TEXCOORD_0=builder.accessor(_gltf_uvs(uvs), "VEC2", target=gl.ARRAY_BUFFER),
        JOINTS_0=builder.accessor(joints[vertex_index], "VEC4", target=gl.ARRAY_BUFFER),
        WEIGHTS_0=builder.accessor(weights[vertex_index], "VEC4", target=gl.ARRAY_BUFFER),
    )
    if mesh.normal_map is not None:
        attributes.TANGENT = builder.accessor(
            vertex_tangents(positions, normals, uvs, faces), "VEC4", target=gl.ARRAY_BUFFER)
    index_type = np.uint16 if len(positions) < 65535 else np.uint32
    indices = builder.accessor(faces.ravel().astype(index_type), "SCALAR",
                               target=gl.ELEMENT_ARRAY_BUFFER)
    material = _material(builder, mesh, texture_size)
    return gl.Primitive(attributes=attributes, indices=indices, material=material,
                        mode=gl.TRIANGLES)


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
            index=builder.texture(image, "normal_map"))
    builder.materials.append(material)
    return len(builder.materials) - 1


def _joint_nodes(mesh: RiggedMesh) -> list[gl.Node]:
    joints = mesh.joints.astype(np.float64)
    nodes = [gl.Node(name=name) for name in mesh.joint_names]
    for j, parent in enumerate(mesh.parents):
        offset = joints[j] - (joints[parent] if parent >= 0 else 0.0)
        nodes[j].translation = [float(x) for x in offset]
        if parent >= 0:
            nodes[parent].children.append(j)
    return nodes


def _inverse_bind_matrices(joints: np.ndarray) -> np.ndarray:
    """(J, 16) column-major inverses of the joints' bind transforms (pure translations)."""
    matrices = np.tile(np.eye(4, dtype=np.float32), (len(joints), 1, 1))
    matrices[:, :3, 3] = -joints
    return matrices.transpose(0, 2, 1).reshape(len(joints), 16)


def _animation(builder: _Builder, mesh: RiggedMesh, animation: Animation) -> gl.Animation:
    t = len(animation.rotations)
    times = builder.accessor(np.arange(t, dtype=np.float32) / np.float32(animation.fps),
                             "SCALAR", bounds=True)
    samplers, channels = [], []
    for j in range(len(mesh.joint_names)):
        output = builder.accessor(_unit_quaternions(animation.rotations[:, j]), "VEC4")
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


def _unit_quaternions(q: np.ndarray) -> np.ndarray:
    """(..., 4) quaternions scaled to unit length, float32."""
    q = np.asarray(q, dtype=np.float64)
    return (q / np.linalg.norm(q, axis=-1, keepdims=True)).astype(np.float32)


_COMPONENT = {np.dtype(np.float32): gl.FLOAT, np.dtype(np.uint32): gl.UNSIGNED_INT,
              np.dtype(np.uint16): gl.UNSIGNED_SHORT, np.dtype(np.uint8): gl.UNSIGNED_BYTE}


class _Builder:
    """Collects the binary chunk, buffer views, accessors, images and textures of one file."""

    def __init__(self) -> None:
        self.blob = bytearray()
        self.views: list[gl.BufferView] = []
        self.accessors: list[gl.Accessor] = []
        self.images: list[gl.Image] = []
        self.textures: list[gl.Texture] = []
        self.materials: list[gl.Material] = []
        self.samplers = [gl.Sampler(magFilter=gl.LINEAR, minFilter=gl.LINEAR_MIPMAP_LINEAR,
                                    wrapS=gl.REPEAT, wrapT=gl.REPEAT)]

    def view(self, data: bytes, target: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(self.blob),
                                        byteLength=len(data), target=target))
        self.blob.extend(data)
        return len(self.views) - 1

    def accessor(self, array: np.ndarray, kind: str, *, bounds: bool = False,
                 target: int | None = None) -> int:
        array = np.ascontiguousarray(array)
        accessor = gl.Accessor(bufferView=self.view(array.tobytes(), target),
                               componentType=_COMPONENT[array.dtype], count=len(array),
                               type=kind)
        if bounds:
            flat = array.reshape(len(array), -1)
            accessor.min = [float(x) for x in flat.min(axis=0)]
            accessor.max = [float(x) for x in flat.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def texture(self, image: np.ndarray, name: str) -> int:
        self.images.append(gl.Image(name=name, mimeType="image/png",
                                    bufferView=self.view(png_bytes(image))))
        self.textures.append(gl.Texture(name=name, sampler=0, source=len(self.images) - 1))
        return len(self.textures) - 1

    def finish(self, gltf: gl.GLTF2) -> None:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        gltf.buffers = [gl.Buffer(byteLength=len(self.blob))]
        gltf.bufferViews = self.views
        gltf.accessors = self.accessors
        gltf.materials = self.materials
        if self.textures:
            gltf.images, gltf.textures, gltf.samplers = self.images, self.textures, self.samplers
        gltf.set_binary_blob(bytes(self.blob))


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
