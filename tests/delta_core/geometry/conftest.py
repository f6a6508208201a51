"""An analytic test scene: a wall, a floor and a standing cylinder ('person') seen by a
small depth camera, with known surfaces so that segmentation and back-projection can be scored."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from delta_core.geometry.camera import Intrinsics, StereoRig

WALL_Z = 4.0  # metres
FLOOR_Y = 1.0  # camera 1 m above the floor (y down)
PERSON_Z, PERSON_R, PERSON_TOP = 2.6, 0.15, -0.6  # cylinder axis at x = 0, z = 2.6


@dataclass(frozen=True)
class Scene:
    intr: Intrinsics
    rig: StereoRig
    background: np.ndarray  # (H, W) metres
    depth: np.ndarray  # (H, W) metres, with the person
    person: np.ndarray  # (H, W) bool, true person pixels
    color: np.ndarray  # (Hc, Wc, 3) uint8


def person_distance(points: np.ndarray) -> np.ndarray:
    """Distance (N,) of points (N, 3) to the cylinder's side surface."""
    return np.abs(np.hypot(points[:, 0], points[:, 2] - PERSON_Z) - PERSON_R)


def render(width: int = 160, height: int = 120, noise_m: float = 0.002,
           flying: bool = True, seed: int = 0) -> Scene:
    intr = Intrinsics(fx=140.0, fy=140.0, cx=(width - 1) / 2, cy=(height - 1) / 2)
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    x, y = (u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy
    with np.errstate(divide="ignore"):
        floor = np.where(y > 0, FLOOR_Y / y, np.inf)
    background = np.minimum(WALL_Z, floor)
    # ray (x, y, 1) t hits x^2 t^2 + (t - z0)^2 = r^2
    a, b, c = x * x + 1, -2 * PERSON_Z, PERSON_Z**2 - PERSON_R**2
    disc = b * b - 4 * a * c
    t = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
    person = (disc > 0) & (y * t > PERSON_TOP) & (y * t < FLOOR_Y) & (t < background)
    depth = np.where(person, t, background)
    rng = np.random.default_rng(seed)
    noisy_bg = background + rng.normal(0, noise_m, background.shape)
    depth = depth + rng.normal(0, noise_m, depth.shape)
    if flying:  # mixed pixels just outside the silhouette's left and right edges
        edge = person[:, 1:] & ~person[:, :-1]
        mix = rng.uniform(0.2, 0.8, edge.shape)
        left = depth[:, 1:] * mix + depth[:, :-1] * (1 - mix)
        depth[:, :-1] = np.where(edge, left, depth[:, :-1])
    quant = np.float64(0.001)
    background_q = (np.rint(noisy_bg / quant) * quant).astype(np.float32)
    depth_q = (np.rint(depth / quant) * quant).astype(np.float32)
    rig = StereoRig(depth=intr, color=Intrinsics(fx=280.0, fy=280.0, cx=159.5, cy=119.5),
                    color_size=(320, 240), rotation=np.eye(3),
                    translation_m=np.array([0.052, 0.0, 0.0]))
    color = np.zeros((240, 320, 3), dtype=np.uint8)
    color[:, :, 0] = 200
    return Scene(intr, rig, background_q, depth_q, person, color)


@pytest.fixture(scope="module")
def scene() -> Scene:
    return render()
