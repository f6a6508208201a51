"""A software preview of body shapes: shaded point-splat renders tiled into one image (numpy)."""

from __future__ import annotations

import numpy as np


def render_front(verts: np.ndarray, normals: np.ndarray, height_px: int,
                 extent: tuple[float, float, float, float]) -> np.ndarray:
    """Orthographic front view (looking along -Z) of ``verts (V,3)`` with ``normals (V,3)``;
    ``extent`` = (xmin, xmax, ymin, ymax) metres. Returns a grey image ``(H,W)`` in [0,1],
    background 1."""
    xmin, xmax, ymin, ymax = extent
    scale = (height_px - 1) / (ymax - ymin)
    width = int(np.ceil((xmax - xmin) * scale)) + 1
    col = np.round((verts[:, 0] - xmin) * scale).astype(int)
    row = np.round((ymax - verts[:, 1]) * scale).astype(int)
    light = np.array([0.3, 0.4, 1.0]) / np.linalg.norm([0.3, 0.4, 1.0])
    shade = 0.15 + 0.8 * np.clip(normals @ light, 0.0, 1.0)
    image = np.ones((height_px, width))
    depth = np.full((height_px, width), -np.inf)
    order = np.argsort(verts[:, 2], kind="stable")  # far to near: nearer writes last
    for dr in (0, 1):
        for dc in (0, 1):
            r, c = row[order] + dr, col[order] + dc
            ok = (r >= 0) & (r < height_px) & (c >= 0) & (c < width)
            r, c, z, s = r[ok], c[ok], verts[order, 2][ok], shade[order][ok]
            nearer = z >= depth[r, c]
            image[r[nearer], c[nearer]] = s[nearer]
            depth[r[nearer], c[nearer]] = z[nearer]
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
