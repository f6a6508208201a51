"""Per-point colour: project depth-camera points into the colour camera and sample its image;
conversions between 8-bit sRGB and linear light."""

from __future__ import annotations

import numpy as np

from delta_core.geometry.camera import StereoRig, project, to_color_camera

#: A point is hidden in the colour view when another point lies this much nearer (metres)
#: on the same z-buffer cell.
OCCLUSION_TOLERANCE_M = 0.02


def sample_colors(points: np.ndarray, image: np.ndarray,
                  rig: StereoRig) -> tuple[np.ndarray, np.ndarray]:
    """Colours of depth-camera points (N, 3) metres from the colour image (Hc, Wc, 3) uint8.

    Returns ``colors`` (N, 3) uint8 (nearest pixel; 0 where not seen) and ``seen`` (N,) bool:
    the point projects inside the image and is not hidden behind other ``points`` (a z-buffer
    at the scale of one depth pixel in the colour image handles the two cameras' parallax).
    """
    n = len(points)
    colors = np.zeros((n, 3), dtype=np.uint8)
    if n == 0:
        return colors, np.zeros(0, dtype=bool)
    in_color = to_color_camera(points, rig)
    uv = project(in_color, rig.color)
    width, height = rig.color_size
    with np.errstate(invalid="ignore"):
        seen = ((in_color[:, 2] > 0) & (uv[:, 0] > -0.5) & (uv[:, 0] < width - 0.5)
                & (uv[:, 1] > -0.5) & (uv[:, 1] < height - 0.5))
    idx = np.flatnonzero(seen)
    u = np.rint(uv[idx, 0]).astype(np.int64)
    v = np.rint(uv[idx, 1]).astype(np.int64)
    z = in_color[idx, 2]
    # one z-buffer cell ~ the footprint of one depth pixel in the colour image
    cell = max(1, int(np.floor(rig.color.fx / rig.depth.fx)))
    cells = (v // cell) * (width // cell + 1) + u // cell
    nearest = np.full((height // cell + 1) * (width // cell + 1), np.inf)
    np.minimum.at(nearest, cells, z)
    visible = z <= nearest[cells] + OCCLUSION_TOLERANCE_M
    seen[idx[~visible]] = False
    colors[idx[visible]] = image[v[visible], u[visible]]
    return colors, seen


def to_srgb8(linear: np.ndarray) -> np.ndarray:
    """Linear intensities in [0, 1] -> 8-bit sRGB (same shape), via a 16-bit lookup table."""
    return _SRGB_LUT[np.round(np.clip(linear, 0.0, 1.0) * 65535.0).astype(np.uint16)]


def _srgb_lut() -> np.ndarray:
    c = np.linspace(0.0, 1.0, 65536)
    srgb = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)
    return np.round(srgb * 255.0).astype(np.uint8)


_SRGB_LUT = _srgb_lut()


def _linear(c: np.ndarray) -> np.ndarray:
    """sRGB in [0, 1] -> linear intensities (the IEC 61966-2-1 curve), float64."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


#: The linear intensity of each 8-bit sRGB value (a lookup instead of a power per pixel).
_LINEAR_LUT = _linear(np.arange(256, dtype=np.float64) / 255.0)


def from_srgb8(srgb: np.ndarray) -> np.ndarray:
    """8-bit sRGB -> linear intensities in [0, 1] float64 (same shape)."""
    srgb = np.asarray(srgb)
    if srgb.dtype == np.uint8:
        return _LINEAR_LUT[srgb]
    return _linear(np.asarray(srgb, dtype=np.float64) / 255.0)
