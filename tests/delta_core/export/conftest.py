"""Synthetic avatars built by code, and the Khronos glTF-Validator run with node."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pygltflib as gl
import pytest
from PIL import Image
from scipy.spatial.transform import Rotation

from delta_core.export.rigged_mesh import RiggedMesh

REPO = Path(__file__).resolve().parents[3]
VALIDATOR = REPO / "tools" / "gltf-validator"


def tube(radius: float, length: float, rings: int, segments: int
         ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """An open cylinder along +X from x = 0 to ``length``: vertices (rings*segments, 3), faces,
    UVs with a seam column ((segments+1)*rings, 2) (u around, v along) and uv_faces."""
    x = np.linspace(0.0, length, rings)
    a = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    xx, aa = np.meshgrid(x, a, indexing="ij")
    vertices = np.stack([xx, radius * np.cos(aa), radius * np.sin(aa)], -1).reshape(-1, 3)
    uu, vv = np.meshgrid(np.arange(segments + 1) / segments, x / length, indexing="xy")
    uvs = np.stack([uu, vv], -1).reshape(-1, 2)
    faces, uv_faces = [], []
    for r in range(rings - 1):
        for s in range(segments):
            a0, a1 = r * segments + s, r * segments + (s + 1) % segments
            b0, b1 = a0 + segments, a1 + segments
            t0, t1 = r * (segments + 1) + s, r * (segments + 1) + s + 1
            u0, u1 = t0 + segments + 1, t1 + segments + 1
            faces += [[a0, b0, b1], [a0, b1, a1]]
            uv_faces += [[t0, u0, u1], [t0, u1, t1]]
    return (vertices.astype(np.float32), np.array(faces, np.int32), uvs.astype(np.float32),
            np.array(uv_faces, np.int32))


_DTYPES = {gl.FLOAT: np.float32, gl.UNSIGNED_INT: np.uint32, gl.UNSIGNED_SHORT: np.uint16,
           gl.UNSIGNED_BYTE: np.uint8, gl.SHORT: np.int16, gl.BYTE: np.int8}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def _read_accessor(gltf: gl.GLTF2, index: int) -> np.ndarray:
    """An accessor's elements (strided views followed; normalised integers as floats, by the
    glTF rules)."""
    accessor = gltf.accessors[index]
    view = gltf.bufferViews[accessor.bufferView]
    blob = gltf.binary_blob()
    dtype = np.dtype(_DTYPES[accessor.componentType])
    width = _WIDTH[accessor.type]
    stride = view.byteStride or dtype.itemsize * width
    start = view.byteOffset + (accessor.byteOffset or 0)
    data = np.ndarray((accessor.count, width), dtype, buffer=blob, offset=start,
                      strides=(stride, dtype.itemsize)).copy()
    if accessor.normalized:
        limit = float(np.iinfo(dtype).max)
        data = np.maximum(data.astype(np.float64) / limit, -1.0)
    return data if width > 1 else data[:, 0]


def _local_matrix(node: gl.Node, rotation=None, translation=None) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(rotation if rotation is not None
                                   else (node.rotation or [0, 0, 0, 1])).as_matrix()
    m[:3, 3] = translation if translation is not None else (node.translation or [0, 0, 0])
    return m


def _skin_glb(glb: bytes, frame: int | None) -> np.ndarray:
    """Vertices of the file's mesh posed by the glTF skinning equations, from the file alone:
    joint matrix = world(joint) @ inverseBindMatrix, vertex = sum_k w_k joint_matrix_k @ p.
    ``frame`` picks the animation's keyframe, None keeps the nodes' own transforms."""
    gltf = gl.GLTF2.load_from_bytes(glb)
    prim = gltf.meshes[0].primitives[0]
    positions = _read_accessor(gltf, prim.attributes.POSITION).astype(np.float64)
    joints = _read_accessor(gltf, prim.attributes.JOINTS_0).astype(int)
    weights = _read_accessor(gltf, prim.attributes.WEIGHTS_0).astype(np.float64)
    skin = gltf.skins[0]
    ibm = _read_accessor(gltf, skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)
    animated: dict[tuple[int, str], np.ndarray] = {}
    if frame is not None:
        anim = gltf.animations[0]
        for channel in anim.channels:
            values = _read_accessor(gltf, anim.samplers[channel.sampler].output)
            animated[(channel.target.node, channel.target.path)] = values[frame]
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}
    world: dict[int, np.ndarray] = {}

    def world_of(i: int) -> np.ndarray:
        if i not in world:
            local = _local_matrix(gltf.nodes[i], animated.get((i, "rotation")),
                                 animated.get((i, "translation")))
            world[i] = world_of(parent[i]) @ local if i in parent else local
        return world[i]

    joint_matrices = np.stack([world_of(j) @ ibm[k] for k, j in enumerate(skin.joints)])
    homogeneous = np.concatenate([positions, np.ones((len(positions), 1))], axis=1)
    blended = np.einsum("vk,vkab->vab", weights, joint_matrices[joints])
    return np.einsum("vab,vb->va", blended, homogeneous)[:, :3]


@pytest.fixture(scope="session")
def read_accessor() -> Callable[[gl.GLTF2, int], np.ndarray]:
    """``read_accessor(gltf, index)``: an accessor's data as a numpy array."""
    return _read_accessor


@pytest.fixture(scope="session")
def skin_glb() -> Callable[[bytes, int | None], np.ndarray]:
    """``skin_glb(glb, frame)``: the file's mesh posed by the glTF skinning equations."""
    return _skin_glb


@pytest.fixture()
def make_arm() -> Callable[..., RiggedMesh]:
    """Factory of a 3-bone "arm": a tube along +X (0.6 m, radius 4 cm) with joints at x = 0,
    0.25, 0.5 m, weights blended linearly over 10 cm around each inner joint."""

    def make(*, texture: bool = True, normal_map: bool = True, rings: int = 25,
             segments: int = 16) -> RiggedMesh:
        vertices, faces, uvs, uv_faces = tube(0.04, 0.6, rings, segments)
        joints = np.array([[0, 0, 0], [0.25, 0, 0], [0.5, 0, 0]], np.float32)
        x = vertices[:, 0]
        w1 = np.clip((x - 0.20) / 0.10, 0, 1)  # from joint 0 to joint 1 around x = 0.25
        w2 = np.clip((x - 0.45) / 0.10, 0, 1)
        weights = np.stack([1 - w1, w1 * (1 - w2), w2], -1).astype(np.float32)
        h, w = 32, 64
        yy, xx = np.mgrid[0:h, 0:w]
        colour = np.stack([xx * 255 // (w - 1), yy * 255 // (h - 1), np.full_like(xx, 128)],
                          -1).astype(np.uint8)
        tilt = np.stack([np.full((h, w), 0.2), np.zeros((h, w)), np.full((h, w), 0.98)], -1)
        normals = np.rint((tilt / np.linalg.norm(tilt, axis=-1, keepdims=True) + 1) * 127.5)
        return RiggedMesh(
            vertices=vertices, faces=faces, uvs=uvs, uv_faces=uv_faces,
            joint_names=("upper_arm", "forearm", "hand"), parents=(-1, 0, 1), joints=joints,
            skin_weights=weights, texture=colour if texture else None,
            normal_map=normals.astype(np.uint8) if normal_map else None,
            extras={"sex": "female", "beta": np.arange(3, dtype=np.float32), "units": "metres"},
        )

    return make


@pytest.fixture(scope="session")
def gltf_validate(tmp_path_factory: pytest.TempPathFactory) -> Callable[[bytes], dict]:
    """Run the Khronos glTF-Validator (``tools/gltf-validator``) on GLB bytes; returns its
    report. Skips when node is absent; fails when ``npm ci`` was not run there."""
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed: the Khronos glTF-Validator cannot run")
    if not (VALIDATOR / "node_modules" / "gltf-validator").is_dir():
        pytest.fail(f"gltf-validator is not installed: run `npm ci` in {VALIDATOR} "
                    "(`bash deploy/setup.sh test` does)")
    folder = tmp_path_factory.mktemp("glb")
    count = iter(range(1 << 30))

    def validate(glb: bytes) -> dict:
        path = folder / f"avatar{next(count)}.glb"
        path.write_bytes(glb)
        run = subprocess.run([node, str(VALIDATOR / "validate.js"), str(path)],
                             capture_output=True, text=True, timeout=120)
        if run.returncode not in (0, 1):
            raise RuntimeError(f"validator failed: {run.stderr.strip()}")
        return json.loads(run.stdout)[0]

    return validate


def _ktx2_info(data: bytes) -> dict:
    """What a KTX2 file's header and data format descriptor say: ``width``, ``height``,
    ``levels``, ``srgb`` (the DFD's transfer function), ``codec`` ("etc1s" or "uastc", its
    colour model) and ``supercompression`` (0 none, 1 BasisLZ, 2 Zstandard)."""
    assert data[:12] == b"\xabKTX 20\xbb\r\n\x1a\n"
    (_, _, width, height, _, _, _, levels, scheme, dfd_offset) = struct.unpack_from(
        "<10I", data, 12)
    model, _, transfer = struct.unpack_from("<3B", data, dfd_offset + 12)
    return {"width": width, "height": height, "levels": levels, "srgb": transfer == 2,
            "codec": {163: "etc1s", 166: "uastc"}.get(model, str(model)),
            "supercompression": scheme}


@pytest.fixture(scope="session")
def ktx2_info() -> Callable[[bytes], dict]:
    return _ktx2_info


@pytest.fixture()
def ktx2_decode(tmp_path: Path) -> Callable[[bytes], np.ndarray]:
    """Decodes a KTX2 file's top level to (H, W, 3) uint8 RGB with basisu's transcoder (to BC7,
    as a desktop GPU would take it); skips without the basisu command."""
    from delta_core.io.basisu import BASISU, MISSING

    if BASISU is None:
        pytest.skip(MISSING)

    def decode(data: bytes) -> np.ndarray:
        (tmp_path / "t.ktx2").write_bytes(data)
        subprocess.run([BASISU, "-unpack", "-no_status_output", "-file", "t.ktx2"],
                       cwd=tmp_path, check=True, capture_output=True, timeout=120)
        png = tmp_path / "t_unpacked_rgb_BC7_RGBA_0_0_0000.png"
        return np.asarray(Image.open(png).convert("RGB"))

    return decode


def _tilted_walk(model, frames: int = 3):
    """The rest pose turning about the body's up axis and walking 20 cm along +X, seen by a
    camera tilted by 6° from 2.2 m (the model's y-up frame of the camera)."""
    from delta_core.export.avatar import FittedAvatar

    theta = np.zeros((frames, len(model.joint_names), 3))
    tilt = Rotation.from_euler("x", 6, degrees=True)
    theta[:, 0] = [(tilt * Rotation.from_euler("y", 30 + 20 * t, degrees=True)).as_rotvec()
                   for t in range(frames)]
    walk = np.linspace(0.0, 0.2, frames)[:, None] * [1.0, 0.0, 0.0]
    trans = tilt.apply(walk) + [0.3, -0.75, -2.2]
    return FittedAvatar(beta=np.array([0.5, -0.3]), beta_head=None, offsets=None,
                        theta=theta, trans=trans, fps=15.0)


@pytest.fixture(scope="session")
def tilted_walk() -> Callable[..., object]:
    """``tilted_walk(model, frames=3)``: a :class:`~delta_core.export.avatar.FittedAvatar` in
    the rest pose, turning and walking 20 cm, seen by a camera tilted by 6° from 2.2 m."""
    return _tilted_walk
