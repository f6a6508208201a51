"""Pinhole cameras with OpenCV's distortion model (``k1, k2, p1, p2, k3``).

Conventions (``docs/recording-format.md``): x right, y down, z forward, pixel (0, 0) is the
centre of the top-left pixel; depth is z along the optical axis, in metres. The depth camera's
frame is the world frame; ``StereoRig`` maps it into the colour camera. :class:`Intrinsics` is
the recording format's (``delta_recording``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from delta_recording import Intrinsics

__all__ = ["Intrinsics", "StereoRig", "backproject", "backproject_pixels", "distort",
           "pixel_rays", "project", "to_color_camera", "undistort"]

#: Newton steps of :func:`undistort`; converges to float64 precision for real lenses.
UNDISTORT_STEPS = 8


@dataclass(frozen=True)
class StereoRig:
    """Depth and colour cameras: ``X_color = rotation @ X_depth + translation_m``.

    ``rotation`` (3, 3), ``translation_m`` (3,) metres, ``color_size`` (width, height) pixels.
    """

    depth: Intrinsics
    color: Intrinsics
    color_size: tuple[int, int]
    rotation: np.ndarray
    translation_m: np.ndarray


def distort(xy: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """Apply the distortion to normalised image coordinates ``xy`` (N, 2) -> (N, 2)."""
    x, y = xy[:, 0], xy[:, 1]
    r2 = x * x + y * y
    radial = 1.0 + r2 * (intr.k1 + r2 * (intr.k2 + r2 * intr.k3))
    xd = x * radial + 2.0 * intr.p1 * x * y + intr.p2 * (r2 + 2.0 * x * x)
    yd = y * radial + intr.p1 * (r2 + 2.0 * y * y) + 2.0 * intr.p2 * x * y
    return np.stack([xd, yd], axis=1)


def undistort(xy_d: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """Invert :func:`distort` by Newton's method: distorted (N, 2) -> normalised (N, 2)."""
    xy_d = np.asarray(xy_d, dtype=np.float64)
    if not intr.distorted:
        return xy_d
    k1, k2, k3, p1, p2 = intr.k1, intr.k2, intr.k3, intr.p1, intr.p2
    x, y = xy_d[:, 0].copy(), xy_d[:, 1].copy()
    for _ in range(UNDISTORT_STEPS):
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        d_radial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2)  # d radial / d r2
        ex = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) - xy_d[:, 0]
        ey = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y - xy_d[:, 1]
        jxx = radial + 2.0 * x * x * d_radial + 2.0 * p1 * y + 6.0 * p2 * x
        jyy = radial + 2.0 * y * y * d_radial + 6.0 * p1 * y + 2.0 * p2 * x
        jxy = 2.0 * x * y * d_radial + 2.0 * p1 * x + 2.0 * p2 * y
        det = jxx * jyy - jxy * jxy
        x = x - (jyy * ex - jxy * ey) / det
        y = y - (jxx * ey - jxy * ex) / det
    return np.stack([x, y], axis=1)


def pixel_rays(pixels: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """Rays through pixel coordinates ``pixels`` (N, 2) (u, v): (N, 3) float64 with z = 1."""
    pixels = np.asarray(pixels, dtype=np.float64)
    xy_d = np.stack([(pixels[:, 0] - intr.cx) / intr.fx, (pixels[:, 1] - intr.cy) / intr.fy], 1)
    xy = undistort(xy_d, intr)
    return np.concatenate([xy, np.ones((len(xy), 1))], axis=1)


def backproject_pixels(pixels: np.ndarray, z_m: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """Points (N, 3) float32 in metres at depths ``z_m`` (N,) along the rays of ``pixels``."""
    return (pixel_rays(pixels, intr) * np.asarray(z_m, dtype=np.float64)[:, None]).astype(
        np.float32
    )


def backproject(depth_m: np.ndarray, intr: Intrinsics) -> tuple[np.ndarray, np.ndarray]:
    """Valid pixels of a depth image (H, W) metres (0 = none) as points in the camera frame.

    Returns ``points`` (N, 3) float32 metres and ``pixels`` (N, 2) int (u, v), row-major order.
    """
    v, u = np.nonzero(depth_m > 0)
    pixels = np.stack([u, v], axis=1)
    return backproject_pixels(pixels, depth_m[v, u], intr), pixels


def project(points: np.ndarray, intr: Intrinsics) -> np.ndarray:
    """Pixel coordinates (N, 2) float64 (u, v) of camera-frame points (N, 3), with distortion.

    Points at or behind the camera (z <= 0) come back as NaN.
    """
    points = np.asarray(points, dtype=np.float64)
    z = points[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        xy = np.where((z > 0)[:, None], points[:, :2] / z[:, None], np.nan)
    if intr.distorted:
        xy = distort(xy, intr)
    return np.stack([intr.fx * xy[:, 0] + intr.cx, intr.fy * xy[:, 1] + intr.cy], axis=1)


def to_color_camera(points: np.ndarray, rig: StereoRig) -> np.ndarray:
    """Depth-camera points (N, 3) metres -> colour-camera points (N, 3) float64 metres."""
    return np.asarray(points, dtype=np.float64) @ np.asarray(rig.rotation).T + rig.translation_m
