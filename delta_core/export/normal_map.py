"""Displacement map -> tangent-space normal map (OpenGL/glTF convention), for ``normalTexture``.

A displacement ``d`` along the surface normal ``N`` moves a point ``P`` to ``P + d N``. With
the tangent ``T`` along increasing u and the bitangent ``B`` along increasing v (v up, as in
:class:`~delta_core.export.rigged_mesh.RiggedMesh`), and ``a``, ``b`` the metres per unit of
u and v, the displaced normal is, to first order,
``N - (dd/du / a) T - (dd/dv / b) B``; its (T, B, N) components are the normal map's
(red, green, blue), encoded as ``(n + 1) / 2``. Green = +v = up in the image is the OpenGL and
glTF convention (DirectX maps flip green).
"""

from __future__ import annotations

import numpy as np

from delta_core.export.images import encode_normals


def normal_map_from_displacement(displacement: np.ndarray, metres_per_u: float | np.ndarray,
                                 metres_per_v: float | np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 tangent-space normal map of an (H, W) displacement map.

    displacement: metres along the outward normal, over the UV square (row 0 = top = v 1,
        column 0 = u 0); NaN marks texels outside the UV charts, which get the flat normal.
    metres_per_u, metres_per_v: surface length of one unit of u and of v (scalars, or (H, W)
        maps), e.g. from :func:`uv_scale`.
    """
    d = np.asarray(displacement, dtype=np.float64)
    h, w = d.shape
    dd_du = np.gradient(d, axis=1) * w  # per unit of u
    dd_dv = -np.gradient(d, axis=0) * h  # rows go down, v goes up
    n = np.stack([-dd_du / metres_per_u, -dd_dv / metres_per_v, np.ones_like(d)], axis=-1)
    n[~np.isfinite(n).all(axis=-1)] = (0.0, 0.0, 1.0)
    return encode_normals(n / np.linalg.norm(n, axis=-1, keepdims=True))


def uv_scale(vertices: np.ndarray, faces: np.ndarray, uvs: np.ndarray, uv_faces: np.ndarray
             ) -> tuple[float, float]:
    """(metres per unit of u, metres per unit of v): the lengths of dP/du and dP/dv averaged
    over the triangles weighted by their area. vertices (V, 3) metres, faces (F, 3), uvs
    (Vt, 2), uv_faces (F, 3); triangles with degenerate UVs are skipped."""
    p = np.asarray(vertices, np.float64)[faces]
    t = np.asarray(uvs, np.float64)[uv_faces]
    edges = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]], axis=2)  # (F, 3, 2)
    uv_edges = np.stack([t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]], axis=2)  # (F, 2, 2)
    ok = np.abs(np.linalg.det(uv_edges)) > 1e-12
    jacobian = edges[ok] @ np.linalg.inv(uv_edges[ok])  # (F, 3, 2): columns dP/du, dP/dv
    area = 0.5 * np.linalg.norm(np.cross(edges[ok, :, 0], edges[ok, :, 1]), axis=1)
    lengths = np.linalg.norm(jacobian, axis=1)  # (F, 2)
    su, sv = (area[:, None] * lengths).sum(axis=0) / area.sum()
    return float(su), float(sv)
