"""Export with the download options, on the real Delta model (skips without model files)."""

from __future__ import annotations

import io
import zipfile
from dataclasses import replace

import numpy as np
import pygltflib as gl
import pytest
import trimesh
from scipy.ndimage import gaussian_filter

from delta_core.errors import DeltaError
from delta_core.export.avatar import ExportOptionError, FittedAvatar, export_avatar, measure_avatar
from delta_core.export.measurements import DEFINITIONS
from delta_core.stages.displacement import closest_points

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def model(female_model):
    return female_model


@pytest.fixture(scope="module")
def avatar(model) -> FittedAvatar:
    rng = np.random.default_rng(7)
    joints = len(model.joint_names)
    displacement = gaussian_filter(rng.normal(size=(128, 128)), 4.0)
    return FittedAvatar(
        beta=np.array([0.5, -0.3]), beta_head=None, offsets=None,
        theta=rng.normal(0, 0.2, (3, joints, 3)), trans=rng.normal(0, 0.1, (3, 3)), fps=15.0,
        texture=rng.integers(0, 256, (128, 128, 3), dtype=np.uint8),
        displacement=0.002 * displacement / np.abs(displacement).max())


def test_glb_with_animation_and_texture_size(model, avatar, gltf_validate):
    glb = export_avatar(model, avatar, "glb", lod=2, texture_size=512, animation=True)
    report = gltf_validate(glb)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    sizes = {(r["image"]["width"], r["image"]["height"]) for r in report["info"]["resources"]
             if "image" in r}
    assert sizes == {(512, 512)}
    gltf = gl.GLTF2.load_from_bytes(glb)
    assert gltf.materials[0].normalTexture is not None
    assert gltf.accessors[gltf.animations[0].samplers[0].input].max == [pytest.approx(2 / 15)]


def test_frame_pose_obj_and_ply(model, avatar, gltf_validate):
    glb = export_avatar(model, avatar, pose=1)
    assert gltf_validate(glb)["issues"]["numErrors"] == 0
    assert gl.GLTF2.load_from_bytes(glb).asset.extras["pose"] == "custom"
    obj = export_avatar(model, avatar, "obj", pose="t-pose", texture_size=512)
    with zipfile.ZipFile(io.BytesIO(obj)) as archive:
        assert {"avatar.obj", "avatar.mtl", "avatar_texture.png", "avatar_normal.png"} <= set(
            archive.namelist())
    ply = trimesh.load(io.BytesIO(export_avatar(model, avatar, "ply")), file_type="ply",
                       process=False)
    assert len(ply.vertices) == model.fine.template.shape[0]
    assert ply.visual.vertex_colors[:, :3].std() > 10  # sampled from the random texture


@pytest.mark.parametrize("options, message", [
    (dict(fmt="fbx"), "unknown format"), (dict(lod=0), "level of detail 0"),
    (dict(texture_size=300), "texture size 300"), (dict(pose="sitting"), "unknown pose"),
    (dict(pose=3), "frame 3 does not exist"), (dict(fmt="ply", animation=True), "only in GLB"),
    (dict(pose="t-pose", animation=True), "needs the a-pose"),
    (dict(subdivisions=3), "3 subdivisions"), (dict(subdivisions=1, lod=2), "use lod 1")])
def test_bad_options_are_refused_with_a_reason(model, avatar, options, message):
    with pytest.raises(ExportOptionError, match=message) as caught:
        export_avatar(model, avatar, **options)
    assert isinstance(caught.value, DeltaError)


def test_subdivided_glb_carries_the_displacement_in_its_vertices(model, avatar,
                                                                  gltf_validate):
    plain = trimesh.load(io.BytesIO(export_avatar(model, avatar, "ply")), file_type="ply",
                         process=False)
    glb = export_avatar(model, avatar, "glb", subdivisions=1, animation=True)
    report = gltf_validate(glb)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    gltf = gl.GLTF2.load_from_bytes(glb)
    assert gltf.materials[0].normalTexture is None  # D is in the geometry instead
    assert gltf.asset.extras["subdivisions"] == 1
    fine = trimesh.load(io.BytesIO(export_avatar(model, avatar, "ply", subdivisions=1)),
                        file_type="ply", process=False)
    assert len(fine.faces) == 4 * len(plain.faces)
    _, _, closest = closest_points(np.asarray(fine.vertices), np.asarray(plain.vertices),
                                   np.asarray(plain.faces))
    moved = np.linalg.norm(np.asarray(fine.vertices) - closest, axis=1)
    assert 0.001 < moved.max() <= 0.0021  # the map's ±2 mm, along the normal
    with pytest.raises(ExportOptionError, match="has none"):
        export_avatar(model, replace(avatar, displacement=None), subdivisions=1)


def test_measure_avatar(model, avatar):
    values = measure_avatar(model, avatar)
    assert set(values) == set(DEFINITIONS)
    assert 1.4 < values["height"] < 2.0 and 0.5 < values["waist_girth"] < values["hip_girth"]


def test_animation_stands_on_the_floor_at_the_origin_facing_z(model, gltf_validate, skin_glb,
                                                               tilted_walk):
    walker = tilted_walk(model)
    glb = export_avatar(model, walker, animation=True)
    assert gltf_validate(glb)["issues"]["numErrors"] == 0
    bind = skin_glb(glb, None)
    first = skin_glb(glb, 0)  # the camera's tilt and the first frame's turn are undone
    np.testing.assert_allclose(first, bind, atol=1e-4)
    assert bind[:, 1].min() == pytest.approx(0.0, abs=1e-6)
    for frame in (1, 2):
        posed = skin_glb(glb, frame)
        assert posed[:, 1].min() == pytest.approx(0.0, abs=1e-4)
    gltf = gl.GLTF2.load_from_bytes(glb)
    hips = next(c for c in gltf.animations[0].channels if c.target.path == "translation")
    track = read_track(gltf, gltf.animations[0].samplers[hips.sampler].output)
    np.testing.assert_allclose(track[0][[0, 2]], 0.0, atol=1e-6)
    np.testing.assert_allclose(track[:, 1], track[0, 1], atol=1e-5)  # level walk
    assert np.linalg.norm(track[-1] - track[0]) == pytest.approx(0.2, abs=1e-4)
    in_place = gl.GLTF2.load_from_bytes(export_avatar(model, walker, animation=True,
                                                      in_place=True))
    hips = next(c for c in in_place.animations[0].channels if c.target.path == "translation")
    still = read_track(in_place, in_place.animations[0].samplers[hips.sampler].output)
    np.testing.assert_allclose(still[:, [0, 2]], 0.0, atol=1e-6)
    np.testing.assert_allclose(still[:, 1], track[:, 1], atol=1e-6)


def read_track(gltf: gl.GLTF2, accessor: int) -> np.ndarray:
    a = gltf.accessors[accessor]
    view = gltf.bufferViews[a.bufferView]
    return np.frombuffer(gltf.binary_blob(), np.float32, a.count * 3,
                         view.byteOffset).reshape(-1, 3)


def test_rig_joints_point_along_the_bones_with_no_zero_length(model, avatar):
    from scipy.spatial.transform import Rotation

    gltf = gl.GLTF2.load_from_bytes(export_avatar(model, avatar, rig="unity"))
    joints = gltf.skins[0].joints
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}

    def world(i):
        n = gltf.nodes[i]
        m = np.eye(4)
        m[:3, :3] = Rotation.from_quat(n.rotation).as_matrix()
        m[:3, 3] = n.translation
        return world(parent[i]) @ m if i in parent else m

    worlds = {j: world(j) for j in joints}
    for j in joints:
        extras = gltf.nodes[j].extras
        assert extras["bone_length_m"] > 0.01, extras["delta_joint"]
        children = [c for c in gltf.nodes[j].children
                    if np.linalg.norm(worlds[c][:3, 3] - worlds[j][:3, 3]) > 1e-4]
        if children:  # local +Y points at one of its children
            directions = [worlds[c][:3, 3] - worlds[j][:3, 3] for c in children]
            cosines = [d @ worlds[j][:3, 1] / np.linalg.norm(d) for d in directions]
            assert max(cosines) > 0.9999, extras["delta_joint"]
    names = [gltf.nodes[j].name for j in joints]
    assert {"Hips", "LeftUpperLeg", "LeftLowerArm", "Head"} <= set(names)


def test_web_preset_is_small_and_valid(model, avatar, gltf_validate, ktx2_info):
    plain = export_avatar(model, avatar, texture_size=1024)
    web = export_avatar(model, avatar, preset="web", animation=True)
    report = gltf_validate(web)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    gltf = gl.GLTF2.load_from_bytes(web)
    assert set(gltf.extensionsRequired) == {"EXT_meshopt_compression", "KHR_mesh_quantization",
                                            "KHR_texture_basisu"}
    blob = gltf.binary_blob()
    for image in gltf.images:
        view = gltf.bufferViews[image.bufferView]
        info = ktx2_info(blob[view.byteOffset:view.byteOffset + view.byteLength])
        assert (image.mimeType, info["width"], info["height"]) == ("image/ktx2", 1024, 1024)
    assert len(web) < 0.6 * len(plain)
    # options given explicitly win over the preset's
    webp = gl.GLTF2.load_from_bytes(export_avatar(model, avatar, preset="web",
                                                  texture_format="webp", texture_size=512))
    assert set(webp.extensionsRequired) == {"EXT_meshopt_compression", "KHR_mesh_quantization",
                                            "EXT_texture_webp"}


@pytest.mark.parametrize("options, message", [
    (dict(compression="zip"), "unknown compression"),
    (dict(texture_format="gif"), "unknown texture format"), (dict(rig="fbx"), "unknown rig"),
    (dict(in_place=True), "add animation"), (dict(fmt="obj", rig="mixamo"), "GLB files only"),
    (dict(preset="tiny"), "unknown preset")])
def test_bad_delivery_options_are_refused(model, avatar, options, message):
    with pytest.raises(ExportOptionError, match=message):
        export_avatar(model, avatar, **options)


def test_an_encoding_without_its_library_is_refused_with_the_reason(model, avatar, monkeypatch):
    from delta_core.export import avatar as module

    monkeypatch.setitem(module.UNAVAILABLE_COMPRESSIONS, "meshopt", "no meshoptimizer library")
    monkeypatch.setitem(module.UNAVAILABLE_TEXTURE_FORMATS, "ktx2", "no basisu command")
    with pytest.raises(ExportOptionError, match="not offered here: no meshoptimizer library"):
        export_avatar(model, avatar, compression="meshopt")
    with pytest.raises(ExportOptionError, match="not offered here: no basisu command; use png, "
                       "jpeg, webp$"):
        export_avatar(model, avatar, preset="web", compression="quantize")
