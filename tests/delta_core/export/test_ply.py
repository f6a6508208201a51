"""PLY: loads in trimesh with the given or texture-sampled vertex colours."""

from __future__ import annotations

import io

import numpy as np
import pytest
import trimesh

from delta_core.export.ply import texture_at_vertices, write_ply

pytestmark = pytest.mark.unit


def load_ply(data: bytes) -> trimesh.Trimesh:
    return trimesh.load(io.BytesIO(data), file_type="ply", process=False)


def test_ply_loads_with_the_given_colours(make_arm):
    mesh = make_arm()
    colours = np.random.default_rng(1).integers(0, 256, (len(mesh.vertices), 3), dtype=np.uint8)
    loaded = load_ply(write_ply(mesh, colours))
    np.testing.assert_allclose(loaded.vertices, mesh.vertices, atol=1e-6)
    np.testing.assert_array_equal(loaded.faces, mesh.faces)
    np.testing.assert_array_equal(loaded.visual.vertex_colors[:, :3], colours)


def test_ply_samples_the_texture_at_the_uvs(make_arm):
    mesh = make_arm()
    loaded = load_ply(write_ply(mesh))
    colours = loaded.visual.vertex_colors[:, :3].astype(int)
    # the test texture's red grows with u, green with image row (v down), blue is 128
    np.testing.assert_array_equal(colours, texture_at_vertices(mesh))
    assert np.all(colours[:, 2] == 128)
    first_ring, last_ring = slice(0, 16), slice(len(mesh.vertices) - 16, None)
    assert np.all(colours[first_ring, 1] > 240) and np.all(colours[last_ring, 1] < 15)
    assert colours[1:16, 0].tolist() == sorted(colours[1:16, 0].tolist())


def test_ply_without_texture_or_colours_has_none(make_arm):
    data = write_ply(make_arm(texture=False))
    assert b"red" not in data.split(b"end_header")[0]
    with pytest.raises(ValueError, match="vertex_colors"):
        write_ply(make_arm(), np.zeros((3, 3), np.uint8))
