"""Per-vertex normals and tangent frames of a triangle mesh, for tangent-space normal maps.

Tangents follow MikkTSpace's recipe (without its vertex splitting): each triangle's tangent
(direction of increasing u) and bitangent (direction of increasing v, UVs with v up) are
normalised, summed at its corners weighted by the corner angle, then orthogonalised against
the vertex normal (Gram-Schmidt). The handedness ``w`` is chosen so that
``cross(normal, tangent) * w`` points along the summed bitangent: the glTF definition.
"""

from __future__ import annotations

import numpy as np


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals, (V, 3) float32, for (V, 3) vertices, (F, 3) faces.

    A vertex used by no face (or by degenerate faces only) gets +Y.
    """
    v = vertices.astype(np.float64)
    tri = v[faces]
    face_n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # length = 2 * area
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, faces[:, k], face_n)
    unit, zero = _unit(n)
    unit[zero] = (0.0, 1.0, 0.0)
    return unit.astype(np.float32)


def vertex_tangents(vertices: np.ndarray, normals: np.ndarray, uvs: np.ndarray,
                    faces: np.ndarray) -> np.ndarray:
    """(V, 4) float32 unit tangents with handedness ``w = ±1`` (glTF ``TANGENT``).

    vertices (V, 3), normals (V, 3) unit, uvs (V, 2) per vertex (v up), faces (F, 3). Where the
    UVs give no direction the tangent is any unit vector perpendicular to the normal.
    """
    p = vertices.astype(np.float64)[faces]  # (F, 3, 3)
    t = uvs.astype(np.float64)[faces]  # (F, 3, 2)
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    d1, d2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
    # solve [e1 e2] = [T B] [d1 d2] per face; directions only, so the determinant's sign is
    # all that matters (a zero determinant gives zero vectors, dropped below)
    sign = np.sign(d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1])[:, None]
    face_t, _ = _unit((e1 * d2[:, 1:] - e2 * d1[:, 1:]) * sign)
    face_b, _ = _unit((e2 * d1[:, :1] - e1 * d2[:, :1]) * sign)
    angles = _corner_angles(p)  # (F, 3)
    tan = np.zeros((len(vertices), 3))
    bit = np.zeros((len(vertices), 3))
    for k in range(3):
        np.add.at(tan, faces[:, k], face_t * angles[:, k:k + 1])
        np.add.at(bit, faces[:, k], face_b * angles[:, k:k + 1])
    n = normals.astype(np.float64)
    tan -= n * np.sum(n * tan, axis=1, keepdims=True)
    tan, zero = _unit(tan)
    tan[zero] = _perpendicular(n[zero])
    w = np.where(np.sum(np.cross(n, tan) * bit, axis=1) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, w[:, None]], axis=1).astype(np.float32)


def _corner_angles(tri: np.ndarray) -> np.ndarray:
    """(F, 3) interior angles in radians of (F, 3, 3) triangles."""
    out = np.empty(tri.shape[:2])
    for k in range(3):
        a, _ = _unit(tri[:, (k + 1) % 3] - tri[:, k])
        b, _ = _unit(tri[:, (k + 2) % 3] - tri[:, k])
        out[:, k] = np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0))
    return out


def _unit(vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of (N, 3) ``vectors`` scaled to unit length (zero rows stay zero), and the (N,)
    mask of the zero rows."""
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    zero = length[:, 0] < 1e-12
    return vectors / np.where(zero[:, None], 1.0, length), zero


def _perpendicular(normals: np.ndarray) -> np.ndarray:
    """(N, 3) unit vectors perpendicular to (N, 3) unit ``normals``."""
    axis = np.where(np.abs(normals[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    perp = axis - normals * np.sum(normals * axis, axis=1, keepdims=True)
    return perp / np.linalg.norm(perp, axis=1, keepdims=True)
