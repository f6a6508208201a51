"""The format's image files, encoded with Pillow: 16-bit single-channel depth PNGs in raw
units of ``depth.unit_m``, 8-bit sRGB colour as JPEG or PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

#: JPEG quality of written colour images, unless a writer asks for another.
JPEG_QUALITY = 95
#: zlib level of written PNGs: fast, for a writer that keeps up with a sensor.
PNG_COMPRESS_LEVEL = 1


def quantise_depth(depth_m: np.ndarray, unit_m: float) -> np.ndarray:
    """(H, W) metres -> raw uint16 units; NaN, <= 0 and out-of-range values become 0 (none)."""
    with np.errstate(invalid="ignore", over="ignore"):
        raw = np.rint(np.nan_to_num(depth_m, nan=0.0, posinf=0.0) / unit_m)
    raw[(raw < 0) | (raw > np.iinfo(np.uint16).max)] = 0
    return raw.astype(np.uint16)


def write_depth(path: Path, raw: np.ndarray) -> None:
    """(H, W) uint16 raw depth -> single-channel 16-bit PNG."""
    if raw.dtype != np.uint16 or raw.ndim != 2:
        raise ValueError(f"depth must be (H, W) uint16, got {raw.shape} {raw.dtype}")
    Image.fromarray(raw).save(path, format="PNG", compress_level=PNG_COMPRESS_LEVEL)


def write_color(path: Path, rgb: np.ndarray, jpeg_quality: int = JPEG_QUALITY) -> None:
    """(H, W, 3) uint8 sRGB -> JPEG (``.jpg``, ``.jpeg``) or PNG, by the suffix of ``path``."""
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"colour must be (H, W, 3) uint8, got {rgb.shape} {rgb.dtype}")
    image = Image.fromarray(rgb)
    if Path(path).suffix.lower() in (".jpg", ".jpeg"):
        image.save(path, format="JPEG", quality=jpeg_quality)
    else:
        image.save(path, format="PNG", compress_level=PNG_COMPRESS_LEVEL)
