"""Per-vertex normals and tangent frames of a triangle mesh, for tangent-space normal maps.

Tangents follow MikkTSpace's recipe (without its vertex splitting): each triangle's tangent
(direction of increasing u) and bitangent (direction of increasing v, UVs with v up) are
normalised, summed at its corners weighted by the corner angle, then orthogonalised against
the vertex normal (Gram-Schmidt). The handedness ``w`` is chosen so that
``cross(normal, tangent) * w`` points along the summed bitangent: the glTF definition.
"""

from __future__ import annotations

import numpy as np

_TINY = 1e-20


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
    return _unit_or(n, np.array([0.0, 1.0, 0.0])).astype(np.float32)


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
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    inv = np.where(np.abs(det) > _TINY, 1.0 / np.where(det == 0, 1, det), 0.0)[:, None]
    face_t = _unit_or((e1 * d2[:, 1:] - e2 * d1[:, 1:]) * inv, np.zeros(3))
    face_b = _unit_or((e2 * d1[:, :1] - e1 * d2[:, :1]) * inv, np.zeros(3))
    angles = _corner_angles(p)  # (F, 3)
    tan = np.zeros((len(vertices), 3))
    bit = np.zeros((len(vertices), 3))
    for k in range(3):
        np.add.at(tan, faces[:, k], face_t * angles[:, k:k + 1])
        np.add.at(bit, faces[:, k], face_b * angles[:, k:k + 1])
    n = normals.astype(np.float64)
    tan -= n * np.sum(n * tan, axis=1, keepdims=True)
    tan = _unit_or(tan, None, fallback_normals=n)
    w = np.where(np.sum(np.cross(n, tan) * bit, axis=1) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, w[:, None]], axis=1).astype(np.float32)


def _corner_angles(tri: np.ndarray) -> np.ndarray:
    """(F, 3) interior angles in radians of (F, 3, 3) triangles."""
    out = np.empty(tri.shape[:2])
    for k in range(3):
        a = _unit_or(tri[:, (k + 1) % 3] - tri[:, k], np.zeros(3))
        b = _unit_or(tri[:, (k + 2) % 3] - tri[:, k], np.zeros(3))
        out[:, k] = np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0))
    return out


def _unit_or(vectors: np.ndarray, default: np.ndarray | None,
             fallback_normals: np.ndarray | None = None) -> np.ndarray:
    """Rows of ``vectors`` normalised; zero rows become ``default`` or, given
    ``fallback_normals``, a unit vector perpendicular to the row's normal."""
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    unit = vectors / np.maximum(length, _TINY)
    bad = length[:, 0] < 1e-12
    if not bad.any():
        return unit
    if fallback_normals is None:
        unit[bad] = default
        return unit
    n = fallback_normals[bad]
    axis = np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    perp = axis - n * np.sum(n * axis, axis=1, keepdims=True)
    unit[bad] = perp / np.linalg.norm(perp, axis=1, keepdims=True)
    return unit
