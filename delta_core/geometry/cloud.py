"""One frame's point clouds: the person's points P^t and the nearby background points P_bg.

Bogo et al. (ICCV 2015), Sec. 3: each depth frame gives a point cloud P^t; the background
shot gives P_bg, which competes with the body model's surface when data points are explained
(background points near the person, such as the floor under the feet, absorb the depth
points that the segmentation leaves at the contact).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from delta_core.geometry.background import (
    BackgroundModel,
    at_background,
    background_model,
    foreground_mask,
    no_background_model,
)
from delta_core.geometry.camera import StereoRig
from delta_core.geometry.color import sample_colors
from delta_core.geometry.free_space import FreeSpace, free_space
from delta_core.geometry.normals import grid_normals

#: Background points within this distance (metres) of the person's bounding box are kept.
BACKGROUND_MARGIN_M = 0.15


class HasRig(Protocol):
    """Anything that describes the two cameras, such as a recording's ``Manifest``."""

    @property
    def rig(self) -> StereoRig: ...


@dataclass(frozen=True)
class FrameCloud:
    """The person's points and the background points near them, in the depth camera's frame.

    ``points`` (N, 3) float32 metres; ``normals`` (N, 3) float32 unit, facing the camera;
    ``colors`` (N, 3) uint8 sRGB (0 where not seen); ``color_valid`` (N,) bool: the point is
    seen by the colour camera (inside its image, not hidden); ``pixels`` (N, 2) int32 (u, v)
    depth pixel of each point; ``background_points`` (M, 3) float32 metres (the paper's P_bg);
    ``free_space`` where the camera saw past the person, when asked for (else ``None``).
    """

    points: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    color_valid: np.ndarray
    pixels: np.ndarray
    background_points: np.ndarray
    free_space: FreeSpace | None = None

    def __len__(self) -> int:
        return len(self.points)


def _subsample(n: int, max_points: int | None, rng: np.random.Generator) -> np.ndarray:
    """Indices of at most ``max_points`` of ``n`` items, uniformly at random, in order."""
    if max_points is None or n <= max_points:
        return np.arange(n)
    return np.sort(rng.choice(n, size=max_points, replace=False))


def _near_background(model: BackgroundModel, lo: np.ndarray, hi: np.ndarray,
                     box: tuple[slice, slice]) -> np.ndarray:
    """Measured background points (M, 3) in the image ``box`` within [lo, hi] (3D box)."""
    depth = model.depth_m[box]
    v, u = np.nonzero(model.measured[box] & (depth >= lo[2]) & (depth <= hi[2]))
    points = model.rays[box][v, u] * depth[v, u, None]
    return points[np.all((points >= lo) & (points <= hi), axis=1)].astype(np.float32)


def frame_cloud(depth_m: np.ndarray, color: np.ndarray | None,
                background_depth_m: np.ndarray | BackgroundModel | None,
                manifest: HasRig | StereoRig, *, tolerance_m: float = 0.05,
                max_points: int | None = None, seed: int = 0, with_free_space: bool = False,
                mask: np.ndarray | None = None) -> FrameCloud:
    """Segment one depth frame (H, W) metres against the background and build its clouds.

    ``color`` (Hc, Wc, 3) uint8 or ``None`` (no colours). ``background_depth_m`` is the
    background depth (H, W) metres or, to save its set-up on every frame, its
    :func:`~delta_core.geometry.background.background_model`; ``None`` when there is no usable
    shot (no background points, no free space). ``manifest`` gives the cameras (a ``Manifest``
    or a ``StereoRig``). ``max_points`` caps each cloud by uniform random subsampling
    (deterministic per ``seed``). ``with_free_space``: also record the pixels seen past the
    person in the box around them (:mod:`delta_core.geometry.free_space`). ``mask`` (H, W)
    bool: the person's pixels when already known (such as
    :func:`~delta_core.geometry.person.find_subject`'s), instead of background subtraction;
    required without a background.
    """
    rig = manifest if isinstance(manifest, StereoRig) else manifest.rig
    depth_m = np.asarray(depth_m, dtype=np.float32)
    if background_depth_m is None and mask is None:
        raise ValueError("frame_cloud needs a background or a mask")
    if isinstance(background_depth_m, BackgroundModel):
        model = background_depth_m
    elif background_depth_m is None:
        model = no_background_model(depth_m.shape[1], depth_m.shape[0], rig.depth)
    else:
        model = background_model(background_depth_m, rig.depth)
    mask = (foreground_mask(depth_m, model, tolerance_m) if mask is None
            else np.asarray(mask, dtype=bool) & (depth_m > 0))
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if len(rows) == 0:
        empty = np.zeros((0, 3), dtype=np.float32)
        return FrameCloud(empty, empty, np.zeros((0, 3), np.uint8), np.zeros(0, bool),
                          np.zeros((0, 2), np.int32), empty)
    crop = (slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1))
    grid = model.rays[crop] * np.where(mask[crop], depth_m[crop], 0.0)[..., None]
    normals = grid_normals(grid, mask[crop])
    v, u = np.nonzero(mask[crop])
    points = grid[v, u]
    pixels = np.stack([u + cols[0], v + rows[0]], axis=1).astype(np.int32)

    # background near the person: an image box widened by the margin at the nearest depth
    margin_px = int(np.ceil(BACKGROUND_MARGIN_M * rig.depth.fx / max(points[:, 2].min(), 0.1)))
    height, width = depth_m.shape
    wide = (slice(max(rows[0] - margin_px, 0), min(rows[-1] + 1 + margin_px, height)),
            slice(max(cols[0] - margin_px, 0), min(cols[-1] + 1 + margin_px, width)))
    background = _near_background(model, points.min(0) - BACKGROUND_MARGIN_M,
                                  points.max(0) + BACKGROUND_MARGIN_M, wide)

    if color is None:
        colors, seen = np.zeros((len(points), 3), np.uint8), np.zeros(len(points), bool)
    else:  # before subsampling: every point occludes in the colour camera's z-buffer
        colors, seen = sample_colors(points, color, rig)
    rng = np.random.default_rng(seed)
    keep = _subsample(len(points), max_points, rng)
    background = background[_subsample(len(background), max_points, rng)]
    return FrameCloud(points[keep].astype(np.float32), normals[keep], colors[keep], seen[keep],
                      pixels[keep], background,
                      free_space(depth_m, at_background(depth_m, model, tolerance_m), wide,
                                 rig.depth) if with_free_space else None)
