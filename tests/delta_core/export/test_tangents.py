"""Tangent frames: direction of u, handedness from v, fallbacks for degenerate input."""

from __future__ import annotations

import numpy as np
import pytest

from delta_core.export.tangents import vertex_normals, vertex_tangents

pytestmark = pytest.mark.unit

QUAD = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)  # in z = 0
FACES = np.array([[0, 1, 2], [0, 2, 3]])


@pytest.mark.parametrize("flip_v, handedness", [(False, 1.0), (True, -1.0)])
def test_quad_tangent_is_u_and_handedness_follows_v(flip_v, handedness):
    uvs = QUAD[:, :2].copy()
    if flip_v:
        uvs[:, 1] = 1 - uvs[:, 1]  # mirrored texture: the bitangent points along -y
    normals = vertex_normals(QUAD, FACES)
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (4, 1)), atol=1e-7)
    tangents = vertex_tangents(QUAD, normals, uvs, FACES)
    np.testing.assert_allclose(tangents, np.tile([1, 0, 0, handedness], (4, 1)), atol=1e-6)


def test_rotated_uvs_rotate_the_tangent():
    angle = np.deg2rad(30)
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    uvs = QUAD[:, :2] @ rot.T  # u now increases along (cos 30, -sin 30) in x-y
    tangents = vertex_tangents(QUAD, vertex_normals(QUAD, FACES), uvs, FACES)
    np.testing.assert_allclose(tangents[:, :3], np.tile([np.cos(angle), -np.sin(angle), 0],
                                                        (4, 1)), atol=1e-6)


def test_degenerate_uvs_and_unused_vertices_get_valid_frames():
    vertices = np.concatenate([QUAD, [[5, 5, 5]]]).astype(np.float32)  # vertex 4 is unused
    normals = vertex_normals(vertices, FACES)
    np.testing.assert_allclose(normals[4], [0, 1, 0])
    tangents = vertex_tangents(vertices, normals, np.zeros((5, 2)), FACES)
    np.testing.assert_allclose(np.linalg.norm(tangents[:, :3], axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(np.sum(tangents[:, :3] * normals, axis=1), 0.0, atol=1e-6)
    assert set(tangents[:, 3]) <= {-1.0, 1.0}
