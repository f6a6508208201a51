"""Writing an avatar's files: every kind lands, complete, under its name."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pygltflib as gl
import pytest
import trimesh

from delta_core.export.measurements import DEFINITIONS
from delta_core.export.rigged_mesh import RiggedMesh
from delta_core.io.avatar_files import AVATAR_FILES, write_avatar_files

pytestmark = pytest.mark.unit


def make_box(texture: bool = True) -> RiggedMesh:
    """A unit box on the floor, one triangle's UV per face corner, two joints (base, top)."""
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0)).apply_translation((0, 0.5, 0))
    corners = np.array([[0, 0], [1, 0], [1, 1]], np.float32)
    weights = np.stack([1 - box.vertices[:, 1], box.vertices[:, 1]], axis=1)
    return RiggedMesh(
        vertices=box.vertices.astype(np.float32), faces=box.faces.astype(np.int32),
        uvs=corners, uv_faces=np.tile(np.arange(3, dtype=np.int32), (len(box.faces), 1)),
        joint_names=("base", "top"), parents=(-1, 0),
        joints=np.array([[0, 0, 0], [0, 1, 0]], np.float32),
        skin_weights=weights.astype(np.float32),
        texture=np.full((8, 8, 3), 200, np.uint8) if texture else None)


def test_writes_every_file(tmp_path):
    mesh = make_box()
    measured = {"height": 1.23456, "waist_girth": 0.7}
    paths = write_avatar_files(tmp_path / "out", mesh, measured=measured, texture_size=16)
    assert {k: p.name for k, p in paths.items()} == AVATAR_FILES
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == sorted(AVATAR_FILES.values())
    gltf = gl.GLTF2.load(str(paths["glb"]))
    assert gltf.images and len(gltf.skins[0].joints) == 2
    assert zipfile.ZipFile(paths["obj"]).testzip() is None
    assert len(trimesh.load(paths["ply"], process=False).vertices) == len(mesh.vertices)
    report = json.loads(paths["measurements"].read_text())
    assert report["units"] == "metres" and report["values"] == {"height": 1.2346,
                                                                 "waist_girth": 0.7}
    assert report["definitions"]["height"] == DEFINITIONS["height"]


def test_without_measurements_writes_no_json(tmp_path):
    paths = write_avatar_files(tmp_path, make_box(texture=False))
    assert "measurements" not in paths and not (tmp_path / "measurements.json").exists()
