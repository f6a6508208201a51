"""MakeHuman asset readers on small files written by the test."""

from __future__ import annotations

import gzip
import json

import numpy as np
import pytest

from delta_core.errors import AssetError
from delta_core.io import makehuman

pytestmark = pytest.mark.unit


def _write_obj(path, groups):
    lines = ["# test"]
    verts = np.arange(8 * 3, dtype=float).reshape(8, 3)
    lines += [f"v {x} {y} {z}" for x, y, z in verts]
    lines += [f"vt {u} {v}" for u, v in np.linspace(0, 1, 16).reshape(8, 2)]
    for name, faces in groups.items():
        lines.append(f"g {name}")
        lines += ["f " + " ".join(f"{i + 1}/{i + 1}" for i in f) for f in faces]
    path.write_text("\n".join(lines) + "\n")
    return verts


def test_read_obj_groups_polygons_and_converts_to_metres(tmp_path):
    verts = _write_obj(tmp_path / "base.obj", {"body": [[0, 1, 2, 3], [1, 2, 4]],
                                               "helper-x": [[5, 6, 7]]})
    obj = makehuman.read_obj(tmp_path / "base.obj")
    np.testing.assert_allclose(obj.vertices, verts * 0.1)
    np.testing.assert_array_equal(obj.group_faces["body"], [[0, 1, 2, 3], [1, 2, 4, 4]])
    np.testing.assert_array_equal(obj.group_uv_faces["helper-x"], [[5, 6, 7, 7]])
    assert obj.uvs.shape == (8, 2)


def test_triangulate_splits_quads_and_drops_degenerate_halves():
    quads = np.array([[0, 1, 2, 3], [4, 5, 6, 6]])
    tri, uv = makehuman._triangulate(quads, quads + 10)
    np.testing.assert_array_equal(tri, [[0, 1, 2], [0, 2, 3], [4, 5, 6]])
    np.testing.assert_array_equal(uv, tri + 10)


def test_read_target_is_sparse_in_metres(tmp_path):
    path = tmp_path / "t.target.gz"
    with gzip.open(path, "wt") as f:
        f.write("# comment\n3 0.5 -1 2\n7 .1 .2 .3\n")
    t = makehuman.read_target(path)
    np.testing.assert_array_equal(t.index, [3, 7])
    np.testing.assert_allclose(t.offsets, [[0.05, -0.1, 0.2], [0.01, 0.02, 0.03]])
    empty = tmp_path / "e.target.gz"
    with gzip.open(empty, "wt") as f:
        f.write("")
    assert makehuman.read_target(empty).offsets.shape == (0, 3)


def test_read_rig_converts_blender_positions_to_the_model_frame(tmp_path):
    rig = {"Hips": {"parent": "", "head": {"default_position": [1.0, -2.0, 3.0]},
                    "tail": {"default_position": [0.0, 0.0, 1.0]}}}
    (tmp_path / "rig.json").write_text(json.dumps(rig))
    out = makehuman.read_rig(tmp_path / "rig.json")
    # Blender (x, y, z) with -Y forward and Z up -> model (x, z, -y)
    np.testing.assert_allclose(out["Hips"]["head"]["default_position"], [1.0, 3.0, 2.0])


def test_read_vertex_groups_expands_ranges(tmp_path):
    (tmp_path / "g.json").write_text(json.dumps({"body": [[0, 2], [5, 6]]}))
    np.testing.assert_array_equal(makehuman.read_vertex_groups(tmp_path / "g.json")["body"],
                                  [0, 1, 2, 5, 6])


def test_uv_labels_take_the_nearest_palette_colour():
    image = np.zeros((4, 4, 3), np.uint8)
    image[:2, :, :] = [90, 86, 250]  # top half: head-ish (anti-aliased)
    colors = {"body": np.array([0, 0, 0], np.uint8), "head": np.array([90, 86, 255], np.uint8)}
    labels = makehuman.uv_labels(np.array([[0.1, 0.9], [0.6, 0.1]]), image, colors)
    assert labels == ["head", "body"]


def test_missing_asset_names_the_file(tmp_path):
    with pytest.raises(AssetError, match="base.obj"):
        makehuman.read_obj(tmp_path / "base.obj")
