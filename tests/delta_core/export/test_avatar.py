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
