"""Baking D into a subdivided mesh: the undisplaced surface is kept, D moves vertices along
the normal as measured at their UVs, attributes and UV seams follow the subdivision."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from delta_core.export.displaced import displaced_surface
from delta_core.stages.displacement import closest_points
from tests.delta_core.conftest import uv_plane

pytestmark = pytest.mark.unit


def test_zero_displacement_keeps_the_surface_and_splits_each_face_in_four_per_level():
    sphere = trimesh.creation.icosphere(2)
    uvs = np.c_[sphere.vertices[:, 0] * 0.5 + 0.5, sphere.vertices[:, 1] * 0.5 + 0.5]
    v, f, uv, uf, _ = displaced_surface(sphere.vertices, sphere.faces, uvs, sphere.faces,
                                        np.zeros((32, 32)), levels=2)
    assert len(f) == 16 * len(sphere.faces) and len(uf) == len(f)
    tri, bary, closest = closest_points(v[f[:, 0]], sphere.vertices, sphere.faces)
    # every new vertex lies on the original flat triangles (float32 ray casting)...
    assert np.linalg.norm(closest - v[f[:, 0]], axis=1).max() < 1e-6
    # ...and each corner's UV is the same barycentric point of its parent as its position
    expect = np.einsum("nk,nkc->nc", bary, uvs[sphere.faces[tri]])
    assert np.abs(uv[uf[:, 0]] - expect).max() < 1e-5


def test_displacement_moves_vertices_along_the_normal_by_the_map_at_their_uv():
    vertices, faces, uvs = uv_plane(5)
    size = 64
    centres = (np.arange(size) + 0.5) / size
    u = np.tile(centres, (size, 1))
    d_map = 0.004 * u  # 4 mm per unit u, rising to the right
    v, f, uv, uf, attrs = displaced_surface(vertices, faces, uvs, faces, d_map, levels=1,
                                            attributes={"weight": np.c_[uvs[:, 0],
                                                                       1 - uvs[:, 0]]})
    inside = (v[:, 0] > 0.6 / size) & (v[:, 0] < 1 - 0.6 / size)  # away from the clamped edge
    np.testing.assert_allclose(v[inside, 2], 0.004 * v[inside, 0], atol=1e-6)
    assert len(v) == 81 and attrs["weight"].shape == (81, 2)
    np.testing.assert_allclose(attrs["weight"].sum(1), 1.0)
    np.testing.assert_allclose(attrs["weight"][:, 0], v[:, 0], atol=1e-12)  # interpolated


def test_a_vertex_on_a_uv_seam_moves_by_the_mean_of_its_sides():
    # two triangles sharing an edge, each with its own UV island: D is 2 mm on the left
    # island and 4 mm on the right one, so the shared edge's vertices move 3 mm
    vertices = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    uvs = np.array([[0.05, 0.05], [0.45, 0.05], [0.45, 0.45],           # face 0: left island
                    [0.55, 0.05], [0.95, 0.45], [0.55, 0.45]])          # face 1: right island
    uv_faces = np.array([[0, 1, 2], [3, 4, 5]])
    d_map = np.where(np.arange(64)[None, :] < 32, 0.002, 0.004) * np.ones((64, 1))
    v, *_ = displaced_surface(vertices, faces, uvs, uv_faces, d_map, levels=0)
    assert v[1, 2] == pytest.approx(0.002) and v[3, 2] == pytest.approx(0.004)
    assert v[0, 2] == pytest.approx(0.003) and v[2, 2] == pytest.approx(0.003)
