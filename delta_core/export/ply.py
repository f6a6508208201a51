"""A mesh as a binary PLY with per-vertex colours (written by trimesh)."""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.ndimage import map_coordinates

from delta_core.export.rigged_mesh import RiggedMesh


def write_ply(mesh: RiggedMesh, vertex_colors: np.ndarray | None = None) -> bytes:
    """Binary little-endian PLY of the bind-pose mesh: positions, normals, faces and RGB
    colours.

    vertex_colors: (V, 3) uint8; None samples the texture at each vertex's UV (bilinear, the
    first corner's UV where a seam gives a vertex several), or writes no colours when the mesh
    has no texture.
    """
    if vertex_colors is None and mesh.texture is not None:
        vertex_colors = texture_at_vertices(mesh)
    if vertex_colors is not None and np.shape(vertex_colors) != (len(mesh.vertices), 3):
        raise ValueError(f"vertex_colors must be ({len(mesh.vertices)}, 3), "
                         f"got {np.shape(vertex_colors)}")
    tri = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False,
                          vertex_colors=None if vertex_colors is None
                          else np.asarray(vertex_colors, np.uint8))
    return trimesh.exchange.ply.export_ply(tri, encoding="binary", vertex_normal=True)


def texture_at_vertices(mesh: RiggedMesh) -> np.ndarray:
    """(V, 3) uint8 texture colours at each vertex's UV (bilinear); needs ``mesh.texture``.

    UVs are v-up (row 0 of the image is v = 1); a vertex no face uses gets the colour at UV 0.
    """
    if mesh.texture is None:
        raise ValueError("the mesh has no texture to sample")
    used, first_corner = np.unique(mesh.faces.ravel(), return_index=True)
    uv_of_vertex = np.zeros(len(mesh.vertices), dtype=np.int64)
    uv_of_vertex[used] = mesh.uv_faces.ravel()[first_corner]
    uv = mesh.uvs[uv_of_vertex].astype(np.float64)
    h, w = mesh.texture.shape[:2]
    rows = (1.0 - uv[:, 1]) * h - 0.5
    cols = uv[:, 0] * w - 0.5
    channels = [map_coordinates(mesh.texture[..., c].astype(np.float64), [rows, cols],
                                order=1, mode="nearest") for c in range(3)]
    return np.clip(np.rint(np.stack(channels, axis=1)), 0, 255).astype(np.uint8)
