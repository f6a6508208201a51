"""GLB writer: Khronos validation, round trips through pygltflib and trimesh, glTF skinning."""

from __future__ import annotations

import importlib.util
import io

import numpy as np
import pygltflib as gl
import pytest
import trimesh
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from delta_core.export import meshopt
from delta_core.export.gltf import byte_weights, split_uv_seams, strongest_influences, write_glb
from delta_core.export.rigged_mesh import Animation

pytestmark = pytest.mark.unit

def bend_animation(frames: int = 5, degrees: float = 90.0, shift=(0.0, 0.0, 0.0)) -> Animation:
    """The forearm (joint 1) bending about +Z from 0 to ``degrees``, the root moving by
    ``shift`` over the frames."""
    rotations = np.tile([0.0, 0.0, 0.0, 1.0], (frames, 3, 1))
    angles = np.linspace(0.0, degrees, frames)[:, None]
    rotations[:, 1] = Rotation.from_euler("z", angles, degrees=True).as_quat()
    translation = np.linspace(0.0, 1.0, frames)[:, None] * np.asarray(shift)
    return Animation(fps=30.0, rotations=rotations, root_translation=translation)


@pytest.mark.parametrize("texture, normal_map, size", [
    (True, True, None), (True, True, 16), (False, False, None), (True, False, None)])
def test_glb_passes_the_khronos_validator(make_arm, gltf_validate, texture, normal_map, size):
    mesh = make_arm(texture=texture, normal_map=normal_map)
    report = gltf_validate(write_glb(mesh, animation=bend_animation(), texture_size=size))
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    assert report["issues"]["numWarnings"] == 0, report["issues"]["messages"]
    assert report["info"]["hasSkins"] and report["info"]["animationCount"] == 1
    assert report["info"]["maxInfluences"] == 4
    assert report["info"]["hasTextures"] == texture


def test_validator_reports_errors_it_is_given(make_arm, gltf_validate):
    """Negative control: a file with weights that do not sum to 1 is rejected."""
    gltf = gl.GLTF2.load_from_bytes(write_glb(make_arm()))
    accessor = gltf.accessors[gltf.meshes[0].primitives[0].attributes.WEIGHTS_0]
    view = gltf.bufferViews[accessor.bufferView]
    blob = bytearray(gltf.binary_blob())
    weights = np.frombuffer(blob, np.float32, accessor.count * 4, view.byteOffset).copy()
    blob[view.byteOffset:view.byteOffset + weights.nbytes] = (weights * 0.5).tobytes()
    gltf.set_binary_blob(bytes(blob))
    report = gltf_validate(b"".join(gltf.save_to_bytes()))
    assert report["issues"]["numErrors"] > 0


def test_round_trip_through_pygltflib(make_arm, read_accessor):
    mesh = make_arm()
    gltf = gl.GLTF2.load_from_bytes(write_glb(mesh))
    prim = gltf.meshes[0].primitives[0]
    positions = read_accessor(gltf, prim.attributes.POSITION)
    vertex_index, uv_index, faces = split_uv_seams(mesh.faces, mesh.uv_faces)
    np.testing.assert_allclose(positions, mesh.vertices[vertex_index])
    np.testing.assert_array_equal(read_accessor(gltf, prim.indices).reshape(-1, 3), faces)
    uvs = read_accessor(gltf, prim.attributes.TEXCOORD_0)
    np.testing.assert_allclose(uvs[:, 1], 1.0 - mesh.uvs[uv_index, 1], atol=1e-6)
    weights = read_accessor(gltf, prim.attributes.WEIGHTS_0)
    assert weights.shape == (len(positions), 4)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-6)
    assert [gltf.nodes[j].name for j in gltf.skins[0].joints] == list(mesh.joint_names)
    assert gltf.asset.generator.startswith("Delta ")
    assert gltf.asset.extras["sex"] == "female" and gltf.asset.extras["beta"] == [0.0, 1.0, 2.0]
    material = gltf.materials[0]
    assert material.pbrMetallicRoughness.metallicFactor == 0.0
    assert material.pbrMetallicRoughness.roughnessFactor == pytest.approx(0.8)
    assert material.normalTexture is not None and prim.attributes.TANGENT is not None
    # vertices on the seam are duplicated once per side, nothing else
    assert len(positions) == len(mesh.vertices) + 25


def test_tangents_follow_u_and_handedness_follows_v(make_arm, read_accessor):
    gltf = gl.GLTF2.load_from_bytes(write_glb(make_arm()))
    prim = gltf.meshes[0].primitives[0]
    p = read_accessor(gltf, prim.attributes.POSITION)
    n = read_accessor(gltf, prim.attributes.NORMAL)
    t = read_accessor(gltf, prim.attributes.TANGENT)
    # u runs around the tube (+angle about +X), v along +X
    around = np.stack([np.zeros(len(p)), -p[:, 2], p[:, 1]], axis=1) / 0.04
    np.testing.assert_allclose(np.linalg.norm(t[:, :3], axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(np.sum(t[:, :3] * n, axis=1), 0.0, atol=1e-5)
    assert np.all(np.sum(t[:, :3] * around, axis=1) > 0.95)
    bitangent = np.cross(n, t[:, :3]) * t[:, 3:]
    assert np.all(bitangent[:, 0] > 0.95)


def test_loads_in_trimesh_with_the_same_vertex_count(make_arm):
    mesh = make_arm()
    scene = trimesh.load(io.BytesIO(write_glb(mesh)), file_type="glb", process=False)
    loaded = next(iter(scene.geometry.values()))
    vertex_index, _, faces = split_uv_seams(mesh.faces, mesh.uv_faces)
    assert len(loaded.vertices) == len(vertex_index)
    assert len(loaded.faces) == len(faces)
    np.testing.assert_allclose(loaded.vertices, mesh.vertices[vertex_index], atol=1e-6)


def test_bind_pose_skin_is_identity(make_arm, skin_glb):
    mesh = make_arm()
    glb = write_glb(mesh)
    vertex_index, _, _ = split_uv_seams(mesh.faces, mesh.uv_faces)
    np.testing.assert_allclose(skin_glb(glb, None), mesh.vertices[vertex_index], atol=1e-6)


def test_animation_bends_the_forearm_about_its_joint(make_arm, skin_glb, read_accessor):
    mesh = make_arm()
    shift = np.array([0.1, -0.2, 0.3])
    glb = write_glb(mesh, animation=bend_animation(shift=shift))
    vertex_index, _, _ = split_uv_seams(mesh.faces, mesh.uv_faces)
    rest = mesh.vertices[vertex_index].astype(np.float64)
    posed = skin_glb(glb, frame=4)  # 90 degrees about +Z, root moved by ``shift``
    upper = rest[:, 0] <= 0.2
    np.testing.assert_allclose(posed[upper], rest[upper] + shift, atol=1e-6)
    lower = rest[:, 0] >= 0.3  # forearm and hand follow joint 1 rigidly
    elbow = mesh.joints[1].astype(np.float64)
    expected = elbow + (rest[lower] - elbow) @ Rotation.from_euler("z", 90, degrees=True
                                                                   ).as_matrix().T + shift
    np.testing.assert_allclose(posed[lower], expected, atol=1e-5)
    gltf = gl.GLTF2.load_from_bytes(glb)
    times = read_accessor(gltf, gltf.animations[0].samplers[0].input)
    np.testing.assert_allclose(np.diff(times), 1 / 30.0, rtol=1e-5)


def test_strongest_influences_keeps_four_renormalised():
    rng = np.random.default_rng(0)
    dense = rng.random((50, 7)).astype(np.float32)
    dense /= dense.sum(axis=1, keepdims=True)
    joints, weights = strongest_influences(dense)
    assert joints.shape == weights.shape == (50, 4)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-6)
    top = np.sort(dense, axis=1)[:, ::-1][:, :4]
    np.testing.assert_allclose(weights, top / top.sum(axis=1, keepdims=True), rtol=1e-5)
    np.testing.assert_array_equal(np.take_along_axis(dense, joints.astype(int), 1), top)


def test_strongest_influences_of_few_joints_pads_with_zero_weights():
    joints, weights = strongest_influences(np.array([[0.0, 1.0], [0.0, 0.0]], np.float32))
    np.testing.assert_array_equal(joints, [[1, 0, 0, 0], [0, 0, 0, 0]])
    np.testing.assert_array_equal(weights, [[1, 0, 0, 0], [1, 0, 0, 0]])



HAS_DRACO = importlib.util.find_spec("DracoPy") is not None
DRACO = pytest.param("draco", marks=pytest.mark.skipif(not HAS_DRACO,
                                                       reason="DracoPy is not installed"))


@pytest.mark.parametrize("compression", ["none", "quantize", DRACO, "meshopt"])
@pytest.mark.parametrize("texture_format", ["png", "jpeg", "webp", "ktx2"])
def test_every_delivery_option_passes_the_khronos_validator(make_arm, gltf_validate,
                                                            compression, texture_format):
    glb = write_glb(make_arm(), animation=bend_animation(), compression=compression,
                    texture_format=texture_format)
    report = gltf_validate(glb)
    messages = report["issues"]["messages"]
    assert report["issues"]["numErrors"] == 0, messages
    # the validator cannot decode a Draco or meshopt stream, nor read KTX2 (its released
    # versions do not know KHR_texture_basisu), and says so (an info); of KTX2 images it
    # also warns that it does not know their MIME type and format (the KTX2 test below
    # checks them)
    warnings = {(m["code"], m["pointer"].split("/")[1]) for m in messages if m["severity"] == 1}
    assert warnings == ({("VALUE_NOT_IN_LIST", "images"), ("IMAGE_UNRECOGNIZED_FORMAT", "images")}
                        if texture_format == "ktx2" else set()), messages
    unchecked = {m["message"].rsplit(" ", 1)[-1] for m in messages
                 if m["code"] == "UNSUPPORTED_EXTENSION"}
    undecoded = {"draco": {"'KHR_draco_mesh_compression'."},
                 "meshopt": {"'EXT_meshopt_compression'."}}.get(compression, set())
    assert unchecked == undecoded | ({"'KHR_texture_basisu'."} if texture_format == "ktx2"
                                     else set()), unchecked
    mimes = {r["mimeType"] for r in report["info"]["resources"] if "mimeType" in r
             and r["pointer"].startswith("/images")}
    assert mimes == (set() if texture_format == "ktx2" else {f"image/{texture_format}"})
    gltf = gl.GLTF2.load_from_bytes(glb)
    required = set(gltf.extensionsRequired or [])
    assert ("KHR_mesh_quantization" in required) == (compression in ("quantize", "meshopt"))
    assert ("EXT_meshopt_compression" in required) == (compression == "meshopt")
    assert ("EXT_texture_webp" in required) == (texture_format == "webp")
    assert ("KHR_texture_basisu" in required) == (texture_format == "ktx2")


def test_quantized_file_skins_like_the_float_one_and_is_smaller(make_arm, skin_glb,
                                                                 read_accessor):
    mesh = make_arm(rings=60, segments=48)
    plain = write_glb(mesh, animation=bend_animation(shift=(0.1, 0.2, 0.0)))
    small = write_glb(mesh, animation=bend_animation(shift=(0.1, 0.2, 0.0)),
                      compression="quantize")
    np.testing.assert_allclose(skin_glb(small, None), skin_glb(plain, None), atol=1e-6)
    for frame in (2, 4):  # bent: byte weights (within 1/510 each) move blended points a bit
        np.testing.assert_allclose(skin_glb(small, frame), skin_glb(plain, frame), atol=2e-4)
    gltf = gl.GLTF2.load_from_bytes(small)
    attributes = gltf.meshes[0].primitives[0].attributes
    weights = read_accessor(gltf, attributes.WEIGHTS_0)
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-9)
    normals = read_accessor(gltf, attributes.NORMAL)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=0.01)
    vertex_bytes = sum(gltf.bufferViews[gltf.accessors[a].bufferView].byteLength
                       for a in (attributes.POSITION, attributes.NORMAL, attributes.TANGENT,
                                 attributes.TEXCOORD_0, attributes.WEIGHTS_0))
    assert vertex_bytes == gltf.accessors[attributes.POSITION].count * (12 + 4 + 4 + 4 + 4)
    assert len(small) < 0.7 * len(plain)


def test_byte_weights_sum_to_255_and_stay_close():
    rng = np.random.default_rng(1)
    weights = rng.dirichlet(np.ones(4), 1000)
    stored = byte_weights(weights)
    assert np.all(stored.sum(axis=1, dtype=int) == 255)
    assert np.abs(stored / 255.0 - weights).max() <= 1 / 255


def test_unknown_encodings_are_refused(make_arm):
    with pytest.raises(ValueError, match="unknown compression"):
        write_glb(make_arm(), compression="zip")
    with pytest.raises(ValueError, match="unknown texture format"):
        write_glb(make_arm(), texture_format="gif")


@pytest.mark.skipif(not HAS_DRACO, reason="DracoPy is not installed")
def test_draco_stream_decodes_to_the_mesh(make_arm, read_accessor):
    import DracoPy

    mesh = make_arm(rings=40, segments=24)
    plain = gl.GLTF2.load_from_bytes(write_glb(mesh))
    glb = write_glb(mesh, compression="draco")
    gltf = gl.GLTF2.load_from_bytes(glb)
    prim = gltf.meshes[0].primitives[0]
    draco = prim.extensions["KHR_draco_mesh_compression"]
    view = gltf.bufferViews[draco["bufferView"]]
    decoded = DracoPy.decode(gltf.binary_blob()[view.byteOffset:view.byteOffset
                                                 + view.byteLength])
    by_id = {a["unique_id"]: np.asarray(a["data"]) for a in decoded.attributes}
    ids = draco["attributes"]
    want = plain.meshes[0].primitives[0].attributes
    # Draco may reorder the vertices: match each decoded one to the nearest original (by
    # position and UV: seam vertices share a position)
    original = np.hstack([read_accessor(plain, want.POSITION),
                          read_accessor(plain, want.TEXCOORD_0)])
    _, match = cKDTree(original).query(np.hstack([by_id[ids["POSITION"]],
                                                 by_id[ids["TEXCOORD_0"]]]))
    np.testing.assert_allclose(by_id[ids["POSITION"]], original[match, :3],
                               atol=1e-4)  # 14-bit grid over 0.6 m
    joints = read_accessor(plain, want.JOINTS_0)
    np.testing.assert_array_equal(by_id[ids["JOINTS_0"]], joints[match])
    np.testing.assert_allclose(by_id[ids["WEIGHTS_0"]] / 255.0,
                               read_accessor(plain, want.WEIGHTS_0)[match], atol=1 / 255)
    np.testing.assert_allclose(by_id[ids["TEXCOORD_0"]],
                               read_accessor(plain, want.TEXCOORD_0)[match], atol=1e-3)
    faces = np.asarray(decoded.faces)
    assert gltf.accessors[prim.indices].count == faces.size == (
        plain.accessors[plain.meshes[0].primitives[0].indices].count)
    assert gltf.accessors[prim.attributes.POSITION].bufferView is None
    assert gltf.accessors[prim.attributes.POSITION].count == len(decoded.points)
    assert len(glb) < 0.6 * len(b"".join(plain.save_to_bytes()))


def meshopt_decoded(glb: bytes) -> bytes:
    """The GLB with every ``EXT_meshopt_compression`` view decoded (meshoptimizer's decoders)
    into the binary chunk, the extension and the fallback buffer gone: what a loader sees."""
    gltf = gl.GLTF2.load_from_bytes(glb)
    blob = bytearray(gltf.binary_blob())
    for view in gltf.bufferViews:
        ext = (view.extensions or {}).pop("EXT_meshopt_compression", None)
        if ext is None:
            continue
        stream = bytes(blob[ext["byteOffset"]:ext["byteOffset"] + ext["byteLength"]])
        if ext["mode"] == "TRIANGLES":
            data = meshopt.decode_index_buffer(stream, ext["count"], ext["byteStride"]).tobytes()
        else:
            data = meshopt.decode_vertex_buffer(stream, ext["count"], ext["byteStride"]).tobytes()
        assert len(data) == view.byteLength
        blob.extend(b"\0" * (-len(blob) % 4))
        view.buffer, view.byteOffset = 0, len(blob)
        blob.extend(data)
    gltf.buffers = gltf.buffers[:1]
    gltf.extensionsUsed.remove("EXT_meshopt_compression")
    gltf.extensionsRequired.remove("EXT_meshopt_compression")
    gltf.set_binary_blob(bytes(blob))
    return b"".join(gltf.save_to_bytes())


def test_meshopt_file_decodes_to_the_quantized_mesh_reordered_and_is_smaller(
        make_arm, skin_glb, read_accessor):
    mesh = make_arm(rings=60, segments=48)
    animation = bend_animation(shift=(0.1, 0.2, 0.0))
    quantized = write_glb(mesh, animation=animation, compression="quantize")
    packed = write_glb(mesh, animation=animation, compression="meshopt")
    gltf = gl.GLTF2.load_from_bytes(packed)
    assert gltf.buffers[1].extensions == {"EXT_meshopt_compression": {"fallback": True}}
    assert gltf.buffers[1].uri is None
    decoded = meshopt_decoded(packed)
    plain, unpacked = gl.GLTF2.load_from_bytes(quantized), gl.GLTF2.load_from_bytes(decoded)
    prim, other = plain.meshes[0].primitives[0], unpacked.meshes[0].primitives[0]
    # positions on a 14-bit grid (int16), dequantised by the inverse bind matrices
    grid = read_accessor(unpacked, other.attributes.POSITION)
    assert grid.dtype == np.int16 and np.abs(grid).max() == 8191
    # the same skinned mesh in another vertex order: match the vertices by position and UV
    step = 0.6 / 16382
    key = [np.hstack([skin_glb(glb, None), read_accessor(g, p.attributes.TEXCOORD_0)])
           for glb, g, p in ((quantized, plain, prim), (decoded, unpacked, other))]
    distance, match = cKDTree(key[0]).query(key[1])
    assert distance.max() < step and len(set(match)) == len(match) == len(key[0])
    for frame in (None, 2, 4):
        np.testing.assert_allclose(skin_glb(decoded, frame), skin_glb(quantized, frame)[match],
                                   atol=step)
    for name in ("NORMAL", "TANGENT", "JOINTS_0", "WEIGHTS_0"):
        np.testing.assert_array_equal(read_accessor(unpacked, getattr(other.attributes, name)),
                                      read_accessor(plain, getattr(prim.attributes, name))[match])
    faces = {tuple(sorted(match[f])) for f in read_accessor(unpacked, other.indices).reshape(-1, 3)}
    assert faces == {tuple(sorted(f)) for f in read_accessor(plain, prim.indices).reshape(-1, 3)}
    assert len(packed) < 0.5 * len(quantized)


def test_ktx2_textures_are_basis_universal_with_mipmaps_and_decode_close(
        make_arm, ktx2_info, ktx2_decode):
    mesh = make_arm()
    gltf = gl.GLTF2.load_from_bytes(write_glb(mesh, texture_format="ktx2"))
    blob = gltf.binary_blob()
    material = gltf.materials[0]
    slots = {"colour": (material.pbrMetallicRoughness.baseColorTexture.index, mesh.texture),
             "normal": (material.normalTexture.index, mesh.normal_map)}
    for slot, (texture, original) in slots.items():
        source = gltf.textures[texture].extensions["KHR_texture_basisu"]["source"]
        assert gltf.textures[texture].source is None
        image = gltf.images[source]
        assert image.mimeType == "image/ktx2"
        view = gltf.bufferViews[image.bufferView]
        data = blob[view.byteOffset:view.byteOffset + view.byteLength]
        info = ktx2_info(data)
        height, width = original.shape[:2]
        assert (info["width"], info["height"]) == (width, height)
        assert info["levels"] == 1 + int(np.log2(max(width, height)))
        assert info["srgb"] == (slot == "colour")
        assert (info["codec"], info["supercompression"]) == (
            ("etc1s", 1) if slot == "colour" else ("uastc", 2))
        decoded = ktx2_decode(data).astype(np.float64)
        assert np.abs(decoded - original).mean() < (8 if slot == "colour" else 4)
