"""Background subtraction of depth frames against the recording's background shot, and the
check that the shot can be trusted.

A pixel is foreground when it is measured and nearer than the background by more than a
tolerance that grows with the background's local noise (time-of-flight noise grows with
distance and incidence angle: a far floor seen at a grazing angle is much noisier than a wall
at 2 m). Then the sensor's flying pixels (mixed depths at depth edges, with no depth-consistent
neighbours) and small specks are removed. The floor under the feet is at the background
shot's depth, so it stays background; the lowest few centimetres of the soles go with it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.ndimage as ndi

from delta_core.geometry.camera import Intrinsics, pixel_rays

#: Window (pixels) of the robust local-noise estimate of the background.
NOISE_WINDOW_PX = 7
#: Foreground must be nearer than the background by this many noise deviations.
NOISE_SIGMAS = 4.0
#: Background holes are filled from the nearest value within this window (pixels).
FILL_WINDOW_PX = 5
#: Two neighbouring pixels lie on one surface when their depths differ by less than this
#: (metres) plus this fraction of the depth.
SURFACE_JUMP_M = 0.03
SURFACE_JUMP_REL = 0.01
#: A foreground pixel needs this many depth-consistent 8-neighbours (else: flying pixel).
MIN_SUPPORT = 3
#: Foreground components smaller than this many pixels, or than this fraction of the
#: largest one, are dropped as specks.
MIN_COMPONENT_PX = 64
MIN_COMPONENT_FRACTION = 0.01
#: A usable background shot measures at least this share of the pixels the frames measure.
MIN_COVERED_SHARE = 0.8
#: Shot and frames agree at a pixel when the frames' farthest depth is within this many metres
#: plus this fraction of the depth of the shot's.
AGREE_M = 0.05
AGREE_REL = 0.02
#: A usable shot agrees with the frames' farthest depth on at least this share of the pixels
#: both measure (the rest is the person where they never moved away, and noise).
MIN_AGREE_SHARE = 0.5
#: ... and the frames see past it (farther than the shot) on at most this share, counting only
#: pixels whose 3x3 neighbourhood is all past it (single pixels are noise and mixed pixels): a
#: shot of the same place from the same pose is never in front of what the frames see.
MAX_BEHIND_SHARE = 0.01


@dataclass(frozen=True)
class BackgroundModel:
    """What frame-by-frame subtraction needs from the background shot, computed once.

    ``depth_m`` (H, W) float32: background depth with small holes filled, ``inf`` where the
    background has no return; ``noise_m`` (H, W) float32: its local noise deviation;
    ``measured`` (H, W) bool: pixels the background shot itself measured; ``rays`` (H, W, 3)
    float32: undistorted ray (z = 1) of every depth pixel.
    """

    depth_m: np.ndarray
    noise_m: np.ndarray
    measured: np.ndarray
    rays: np.ndarray


def pixel_ray_grid(width: int, height: int, intr: Intrinsics) -> np.ndarray:
    """Undistorted rays (z = 1) of every pixel: (H, W, 3) float32."""
    v, u = np.mgrid[0:height, 0:width]
    pixels = np.stack([u.ravel(), v.ravel()], axis=1)
    return pixel_rays(pixels, intr).astype(np.float32).reshape(height, width, 3)


def background_model(background_depth_m: np.ndarray, intr: Intrinsics) -> BackgroundModel:
    """Build the :class:`BackgroundModel` of a background depth image (H, W) metres, 0 = none."""
    bg = np.asarray(background_depth_m, dtype=np.float32)
    measured = bg > 0
    nearest = ndi.grey_erosion(np.where(measured, bg, np.inf), size=FILL_WINDOW_PX)
    filled = np.where(measured, bg, nearest).astype(np.float32)
    step = np.zeros_like(bg)
    both = measured[:, 1:] & measured[:, :-1]
    step[:, 1:] = np.where(both, np.abs(bg[:, 1:] - bg[:, :-1]), 0.0)
    # median |difference of two neighbours| -> deviation of one pixel (Gaussian: 1.4826 / sqrt 2)
    noise = ndi.median_filter(step, size=NOISE_WINDOW_PX) * np.float32(1.4826 / np.sqrt(2.0))
    height, width = bg.shape
    return BackgroundModel(filled, noise.astype(np.float32), measured,
                           pixel_ray_grid(width, height, intr))


def no_background_model(width: int, height: int, intr: Intrinsics) -> BackgroundModel:
    """The :class:`BackgroundModel` of no background shot: nothing measured, ``inf`` deep."""
    shape = (height, width)
    return BackgroundModel(np.full(shape, np.inf, np.float32), np.zeros(shape, np.float32),
                           np.zeros(shape, bool), pixel_ray_grid(width, height, intr))


def same_surface_limit_m(depth_m: np.ndarray) -> np.ndarray:
    """Largest depth step (metres, same shape) between neighbours on one surface."""
    return SURFACE_JUMP_M + SURFACE_JUMP_REL * depth_m


def surface_support(depth_m: np.ndarray) -> np.ndarray:
    """Number of measured 8-neighbours on the same surface as each pixel of a depth image
    (H, W) metres, 0 = none: (H, W) int8."""
    padded = np.pad(depth_m, 1)
    height, width = depth_m.shape
    limit = same_surface_limit_m(depth_m)
    count = np.zeros(depth_m.shape, dtype=np.int8)
    for dv in (-1, 0, 1):
        for du in (-1, 0, 1):
            if dv or du:
                other = padded[1 + dv:1 + dv + height, 1 + du:1 + du + width]
                count += (other > 0) & (np.abs(other - depth_m) < limit)
    return count


def at_background(depth_m: np.ndarray, model: BackgroundModel,
                  tolerance_m: float = 0.05) -> np.ndarray:
    """Pixels (H, W) bool of a depth frame (H, W) metres measured at the background's depth:
    not nearer than the background by more than ``tolerance_m`` (raised to ``NOISE_SIGMAS``
    deviations of the difference where the background is noisier)."""
    threshold = np.maximum(np.float32(tolerance_m),
                           np.float32(NOISE_SIGMAS * np.sqrt(2.0)) * model.noise_m)
    return (depth_m > 0) & (depth_m >= model.depth_m - threshold)


def foreground_mask(depth_m: np.ndarray, model: BackgroundModel,
                    tolerance_m: float = 0.05) -> np.ndarray:
    """Pixels (H, W) bool of a depth frame (H, W) metres that belong to the person: measured
    and not :func:`at_background`, less flying pixels and specks."""
    mask = (depth_m > 0) & ~at_background(depth_m, model, tolerance_m)
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    if len(rows) == 0:
        return mask
    box = (slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1))
    inner = mask[box]
    inner &= surface_support(np.where(inner, depth_m[box], 0.0)) >= MIN_SUPPORT
    labels, count = ndi.label(inner, structure=np.ones((3, 3), dtype=bool))
    sizes = np.bincount(labels.ravel(), minlength=count + 1)
    sizes[0] = 0
    keep = sizes >= max(MIN_COMPONENT_PX, MIN_COMPONENT_FRACTION * sizes.max())
    mask[box] = keep[labels]
    return mask


@dataclass(frozen=True)
class BackgroundCheck:
    """Whether a background shot can segment the frames, and why.

    ``covered``: share of the pixels the frames measure that the shot measures too;
    ``agree``: share of the pixels both measure where the shot is at the frames' farthest
    depth; ``behind``: share where the frames see past the shot (all 0 without a shot).
    """

    usable: bool
    reason: str
    covered: float = 0.0
    agree: float = 0.0
    behind: float = 0.0


def check_background(background_depth_m: np.ndarray | None,
                     depth_frames_m: np.ndarray) -> BackgroundCheck:
    """Check a background depth image (H, W) metres (0 = none; ``None``: no shot) against the
    recording's depth frames (F, H, W) metres: present, not empty, and of the same place from
    the same pose (compared with the frames' per-pixel farthest depth, where the person is
    gone in some frame)."""
    if background_depth_m is None:
        return BackgroundCheck(False, "there is no background shot")
    bg = np.asarray(background_depth_m, dtype=np.float32)
    far = np.asarray(depth_frames_m, dtype=np.float32).max(axis=0)
    seen = far > 0
    if not seen.any():
        return BackgroundCheck(False, "the frames measure no depth")
    both = seen & (bg > 0)
    covered = both.sum() / seen.sum()
    if covered < MIN_COVERED_SHARE:
        return BackgroundCheck(False, f"the background shot is empty or nearly: it measures "
                                      f"{covered:.0%} of the pixels the frames measure",
                               float(covered))
    step = np.where(both, far - bg, 0.0)
    limit = AGREE_M + AGREE_REL * bg
    agree = float(np.mean((np.abs(step) < limit)[both]))
    behind = float(ndi.binary_opening(both & (step >= limit), np.ones((3, 3), bool)).sum()
                   / both.sum())
    check = BackgroundCheck(True, f"the background shot matches the frames ({agree:.0%} of "
                                  f"the pixels agree)", float(covered), agree, behind)
    if agree < MIN_AGREE_SHARE:
        return replace(check, usable=False,
                       reason=f"the background shot is of another scene or camera pose: the "
                              f"frames agree with it on {agree:.0%} of the pixels")
    if behind > MAX_BEHIND_SHARE:
        return replace(check, usable=False,
                       reason=f"the frames see past the background shot on {behind:.1%} of the "
                              f"pixels: something in it is gone (someone in the shot?) or the "
                              f"camera moved")
    return check
