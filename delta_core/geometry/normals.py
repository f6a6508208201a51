"""Surface normals of an organised point grid (one 3D point per depth pixel)."""

from __future__ import annotations

import numpy as np


def _tangent(points: np.ndarray, valid: np.ndarray, axis: int, max_jump_m: float) -> np.ndarray:
    """Difference of the two neighbours along ``axis`` (0 = v, 1 = u), (H, W, 3): central where
    both are usable, one-sided where one is, zero where none (missing or across a depth jump)."""
    ahead = (slice(None), slice(1, None)) if axis else (slice(1, None), slice(None))
    behind = (slice(None), slice(None, -1)) if axis else (slice(None, -1), slice(None))
    step = points[ahead] - points[behind]
    usable = valid[ahead] & valid[behind] & (np.abs(step[..., 2]) < max_jump_m)
    step *= usable[..., None]
    tangent = np.zeros_like(points)
    tangent[behind] += step
    tangent[ahead] += step
    return tangent


def grid_normals(points: np.ndarray, valid: np.ndarray, max_jump_m: float = 0.05) -> np.ndarray:
    """Unit normals (H, W, 3) float32 of an organised grid ``points`` (H, W, 3) metres.

    Neighbours that are not ``valid`` (H, W) or across a depth jump over ``max_jump_m`` are
    not used. Normals face the camera (at the origin); where no tangent can be formed
    (isolated pixels, invalid ones) the normal points to the camera.
    """
    points = np.asarray(points, dtype=np.float32)
    du = _tangent(points, valid, 1, max_jump_m)
    dv = _tangent(points, valid, 0, max_jump_m)
    normals = np.cross(du, dv)
    length = np.sqrt(np.einsum("...i,...i->...", normals, normals))
    away = np.einsum("...i,...i->...", normals, points) > 0
    normals *= (np.where(away, -1.0, 1.0) / np.maximum(length, 1e-20))[..., None].astype(
        np.float32)
    lone = length < 1e-12
    if lone.any():
        to_camera = -points[lone]
        norm = np.linalg.norm(to_camera, axis=-1, keepdims=True)
        normals[lone] = np.where(norm > 0, to_camera / np.maximum(norm, 1e-20), (0.0, 0.0, -1.0))
    return normals
