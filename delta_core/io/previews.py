"""Preview drawing: colour-mapped depth, thumbnails and a recording's contact sheet.

Used by ``delta inspect --sheet`` and by the gateway's ``/preview.jpg``; images are (H, W, 3)
uint8 arrays, depth in metres.
"""

from __future__ import annotations

import numpy as np

from delta_core.io.recording import Recording

#: Depth colour map anchors (near -> far), a perceptually ordered blue-green-yellow ramp.
_RAMP = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]],
                 dtype=np.float64)


def colorize_depth(depth_m: np.ndarray, near_m: float, far_m: float) -> np.ndarray:
    """(H, W) metres -> (H, W, 3) uint8: near blue to far yellow, black where unmeasured."""
    t = np.clip((depth_m - near_m) / max(far_m - near_m, 1e-6), 0, 1) * (len(_RAMP) - 1)
    knots = np.arange(len(_RAMP))
    rgb = np.stack([np.interp(t, knots, _RAMP[:, c]) for c in range(3)], axis=-1)
    rgb[depth_m <= 0] = 0
    return rgb.astype(np.uint8)


def thumbnail(rgb: np.ndarray, width: int) -> np.ndarray:
    """Shrink (H, W, 3) uint8 by an integer box filter to at most ``width`` pixels wide."""
    factor = max(1, -(-rgb.shape[1] // width))
    h, w = rgb.shape[0] // factor * factor, rgb.shape[1] // factor * factor
    blocks = rgb[:h, :w].reshape(h // factor, factor, w // factor, factor, 3)
    return blocks.mean(axis=(1, 3)).round().astype(np.uint8)


def contact_sheet(tiles: list[tuple[np.ndarray, np.ndarray]], columns: int = 2) -> np.ndarray:
    """Lay out (depth tile, colour tile) pairs side by side, ``columns`` pairs per row."""
    height = max(max(d.shape[0], c.shape[0]) for d, c in tiles)
    cells = []
    for depth, color in tiles:
        cell = np.zeros((height, depth.shape[1] + color.shape[1], 3), np.uint8)
        cell[:depth.shape[0], :depth.shape[1]] = depth
        cell[:color.shape[0], depth.shape[1]:] = color
        cells.append(cell)
    while len(cells) % columns:
        cells.append(np.zeros_like(cells[0]))
    rows = [np.concatenate(cells[k:k + columns], axis=1) for k in range(0, len(cells), columns)]
    return np.concatenate(rows, axis=0)


def recording_sheet(rec: Recording, frames: int, tile_width: int | None = None) -> np.ndarray:
    """``frames`` evenly spaced frames of ``rec``, colour-mapped depth beside colour, the depth
    range shared by all tiles; each tile ``tile_width`` pixels wide (None: the depth image's
    width)."""
    picks = np.unique(np.linspace(0, len(rec) - 1, min(frames, len(rec))).round().astype(int))
    depths = [rec.depth_m(int(i)) for i in picks]
    measured = np.concatenate([d[d > 0].ravel() for d in depths])
    near, far = (float(measured.min()), float(measured.max())) if measured.size else (0.0, 1.0)
    width = tile_width or depths[0].shape[1]
    def colour(i: int, depth_tile: np.ndarray) -> np.ndarray:  # black without colour
        image = rec.color(i)
        return np.zeros_like(depth_tile) if image is None else thumbnail(image, width)

    tiles = []
    for d, i in zip(depths, picks, strict=True):
        tile = thumbnail(colorize_depth(d, near, far), width)
        tiles.append((tile, colour(int(i), tile)))
    return contact_sheet(tiles)
