"""A software preview of body shapes: shaded point-splat renders tiled into one image (numpy)."""

from __future__ import annotations

import numpy as np


def surface_points(verts: np.ndarray, normals: np.ndarray, faces: np.ndarray,
                   steps: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """Points and interpolated normals on a regular barycentric grid of each face:
    ``(F * (steps+1)(steps+2)/2, 3)`` each."""
    grid = np.array([(i, j, steps - i - j) for i in range(steps + 1)
                     for j in range(steps + 1 - i)], dtype=np.float64) / steps  # (G,3)
    pts = np.einsum("gk,fkc->fgc", grid, verts[faces]).reshape(-1, 3)
    nrm = np.einsum("gk,fkc->fgc", grid, normals[faces]).reshape(-1, 3)
    return pts, nrm / np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)


def render_front(verts: np.ndarray, normals: np.ndarray, height_px: int,
                 extent: tuple[float, float, float, float]) -> np.ndarray:
    """Orthographic front view (looking along -Z) of points ``verts (P,3)`` with ``normals
    (P,3)`` (dense, see :func:`surface_points`); ``extent`` = (xmin, xmax, ymin, ymax) metres.
    Returns a grey image ``(H,W)`` in [0,1], background 1."""
    xmin, xmax, ymin, ymax = extent
    scale = (height_px - 1) / (ymax - ymin)
    width = int(np.ceil((xmax - xmin) * scale)) + 1
    col = np.round((verts[:, 0] - xmin) * scale).astype(int)
    row = np.round((ymax - verts[:, 1]) * scale).astype(int)
    light = np.array([0.3, 0.4, 1.0]) / np.linalg.norm([0.3, 0.4, 1.0])
    shade = 0.15 + 0.8 * np.clip(normals @ light, 0.0, 1.0)
    image = np.ones((height_px, width))
    front = np.flatnonzero(normals[:, 2] > 0.0)  # back-facing points are never visible
    order = front[np.argsort(verts[front, 2], kind="stable")]  # far to near: nearest last
    r, c, s = row[order], col[order], shade[order]
    ok = (r >= 0) & (r < height_px) & (c >= 0) & (c < width)
    image[r[ok], c[ok]] = s[ok]
    return image


def tile(rows: list[list[np.ndarray]], pad: int = 8) -> np.ndarray:
    """Tile grey images ``rows[i][j] (H,Wj)`` (same H) into one image, white padding."""
    lines = []
    for images in rows:
        h = images[0].shape[0]
        parts = []
        for im in images:
            parts += [im, np.ones((h, pad))]
        lines += [np.concatenate(parts[:-1], axis=1), None]
    width = max(line.shape[1] for line in lines if line is not None)
    out = []
    for line in lines[:-1]:
        if line is None:
            out.append(np.ones((pad, width)))
        else:
            out.append(np.pad(line, ((0, 0), (0, width - line.shape[1])), constant_values=1.0))
    return np.concatenate(out, axis=0)
