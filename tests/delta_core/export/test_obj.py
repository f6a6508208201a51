"""OBJ zip: loads in trimesh with its texture, keeps the topology and the UVs."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest
import trimesh

from delta_core.export.obj import MTL_NAME, OBJ_NAME, TEXTURE_NAME, write_obj_zip

pytestmark = pytest.mark.unit


def load_obj_zip(data: bytes) -> trimesh.Trimesh:
    """The zip as trimesh opens archives: the OBJ, with the MTL and PNGs resolved inside."""
    scene = trimesh.load(io.BytesIO(data), file_type="zip", process=False, maintain_order=True)
    (mesh,) = scene.geometry.values()
    return mesh


def test_obj_zip_holds_obj_mtl_and_pngs(make_arm):
    with zipfile.ZipFile(io.BytesIO(write_obj_zip(make_arm()))) as archive:
        names = set(archive.namelist())
        mtl = archive.read(MTL_NAME).decode()
    assert names == {OBJ_NAME, MTL_NAME, TEXTURE_NAME, "avatar_normal.png"}
    assert f"map_Kd {TEXTURE_NAME}" in mtl


def test_obj_zip_loads_in_trimesh_with_the_texture(make_arm):
    mesh = make_arm()
    loaded = load_obj_zip(write_obj_zip(mesh))
    assert len(loaded.faces) == len(mesh.faces)
    image = np.asarray(loaded.visual.material.image.convert("RGB"))
    np.testing.assert_array_equal(image, mesh.texture)
    # the test tube's v runs along x (0 .. 0.6 m)
    np.testing.assert_allclose(loaded.visual.uv[:, 1], loaded.vertices[:, 0] / 0.6, atol=1e-5)
    assert loaded.vertices.min(axis=0)[0] == 0.0 and loaded.vertices.max(axis=0)[0] > 0.59


def test_obj_without_texture_has_no_map(make_arm):
    data = write_obj_zip(make_arm(texture=False, normal_map=False))
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        assert set(archive.namelist()) == {OBJ_NAME, MTL_NAME}
        assert "map_Kd" not in archive.read(MTL_NAME).decode()
    assert len(load_obj_zip(data).faces) == 768
