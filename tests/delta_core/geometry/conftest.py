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


@dataclass(frozen=True)
class Cylinder:
    """A standing 'person' in the camera frame: axis at (x, z) metres, radius, height above
    the floor."""

    x: float
    z: float
    radius: float = 0.15
    height: float = 1.6


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in the camera frame between corners ``lo`` and ``hi`` (3,)."""

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]


@dataclass(frozen=True)
class People:
    intr: Intrinsics
    background: np.ndarray  # (H, W) metres
    depth: np.ndarray  # (H, W) metres
    owner: np.ndarray  # (H, W) int: index of the cylinder seen, len(cylinders) a box, -1 room


def _cylinder_depth(c: Cylinder, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    a, b, k = x * x + 1, -2 * (x * c.x + c.z), c.x**2 + c.z**2 - c.radius**2
    disc = b * b - 4 * a * k
    t = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
    on = (disc > 0) & (y * t > FLOOR_Y - c.height) & (y * t < FLOOR_Y)
    return np.where(on, t, np.inf)


def _box_depth(box: Box, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    rays = np.stack([x, y, np.ones_like(x)], axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = np.asarray(box.lo) / rays, np.asarray(box.hi) / rays
    near = np.nanmax(np.minimum(t1, t2), axis=-1)
    far = np.nanmin(np.maximum(t1, t2), axis=-1)
    return np.where((near <= far) & (near > 0), near, np.inf)


def render_people(cylinders: tuple[Cylinder, ...], boxes: tuple[Box, ...] = (),
                  width: int = 160, height: int = 120, noise_m: float = 0.002,
                  seed: int = 0) -> People:
    """The wall-and-floor room of :func:`render` with several cylinders and boxes in it."""
    intr = Intrinsics(fx=140.0, fy=140.0, cx=(width - 1) / 2, cy=(height - 1) / 2)
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    x, y = (u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy
    with np.errstate(divide="ignore"):
        floor = np.where(y > 0, FLOOR_Y / y, np.inf)
    background = np.minimum(WALL_Z, floor)
    things = [_cylinder_depth(c, x, y) for c in cylinders] + [_box_depth(b, x, y) for b in boxes]
    stack = np.stack([background, *things])
    nearest = np.argmin(stack, axis=0)
    owner = np.where(nearest == 0, -1, np.minimum(nearest - 1, len(cylinders)))
    rng = np.random.default_rng(seed)
    return People(intr, _millimetres(background + rng.normal(0, noise_m, background.shape)),
                  _millimetres(stack.min(axis=0) + rng.normal(0, noise_m, background.shape)),
                  owner)


def _millimetres(depth_m: np.ndarray) -> np.ndarray:
    """Depth rounded to whole millimetres, float32 metres (inf, beyond any wall, stays)."""
    return (np.rint(depth_m / 0.001) * 0.001).astype(np.float32)
