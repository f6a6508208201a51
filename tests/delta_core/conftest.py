"""Meshes built by code for the core's tests."""

from __future__ import annotations

import numpy as np


def uv_plane(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A flat 1 m square in z = 0 (normal +z) as an n x n vertex grid: vertices (n², 3),
    counter-clockwise faces (2(n-1)², 3) and UVs (n², 2) = (x, y)."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    vertices = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1)
    i = np.arange(n - 1)
    a = (i[None, :] + n * i[:, None]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + n + 1], 1),
                            np.stack([a, a + n + 1, a + n], 1)])
    return vertices, faces, vertices[:, :2].copy()
