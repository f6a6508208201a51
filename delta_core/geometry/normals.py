"""Surface normals of an organised point grid (one 3D point per depth pixel)."""

from __future__ import annotations

import numpy as np


def grid_normals(points: np.ndarray, valid: np.ndarray, max_jump_m: float = 0.05) -> np.ndarray:
    """Unit normals (N, 3) float32 at the ``valid`` (H, W) pixels of ``points`` (H, W, 3) metres,
    in row-major order (that of ``np.nonzero(valid)``).

    Tangents are central differences of the neighbours, one-sided where a neighbour is not
    valid or lies across a depth jump over ``max_jump_m``. Normals face the camera (at the
    origin); where no tangent can be formed (isolated pixels) the normal points to the camera.
    """
    height, width = valid.shape
    v, u = np.nonzero(valid)
    centre = points[v, u].astype(np.float32)

    def neighbour(dv: int, du: int) -> np.ndarray:
        vv, uu = v + dv, u + du
        inside = (vv >= 0) & (vv < height) & (uu >= 0) & (uu < width)
        vv, uu = np.clip(vv, 0, height - 1), np.clip(uu, 0, width - 1)
        other = points[vv, uu]
        usable = inside & valid[vv, uu] & (np.abs(other[:, 2] - centre[:, 2]) < max_jump_m)
        return np.where(usable[:, None], other, centre)

    du = neighbour(0, 1) - neighbour(0, -1)
    dv = neighbour(1, 0) - neighbour(-1, 0)
    normals = np.cross(du, dv).astype(np.float32)
    length = np.sqrt(np.einsum("ij,ij->i", normals, normals))
    sign = np.where(np.einsum("ij,ij->i", normals, centre) > 0, -1.0, 1.0)
    normals *= (sign / np.maximum(length, 1e-20))[:, None].astype(np.float32)
    lone = length < 1e-12
    if lone.any():
        to_camera = -centre[lone]
        norm = np.linalg.norm(to_camera, axis=1, keepdims=True)
        normals[lone] = np.where(norm > 0, to_camera / np.maximum(norm, 1e-20), (0.0, 0.0, -1.0))
    return normals
