"""Depth frames of a simple mannequin, built with numpy for the guidance tests: legs, trunk,
neck and head as cylinders and a sphere, arms as capsules (away from the body, against it,
or raised), in front of a wall with a floor, seen by a Kinect v2-like camera 1 m above the
floor. Points sampled densely on the surfaces are projected and kept nearest per pixel."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from delta_recording import Intrinsics

SIZE = (424, 512)  # (H, W)
KINECT = Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5)
CAMERA_HEIGHT_M = 1.0
WALL_M = 4.5
SPACING_M = 0.004


@dataclass(frozen=True)
class Person:
    """``yaw_deg`` 0 facing the camera, positive turned to their left; ``distance_m`` from
    the camera to the body's axis; ``x_m`` to the camera's right; ``arms`` "away",
    "against" or "raised"; ``scale`` of the body (1: 1.75 m)."""

    yaw_deg: float = 0.0
    distance_m: float = 2.0
    x_m: float = 0.0
    arms: str = "away"
    scale: float = 1.0


def _cylinder(centre_xz, radii, y0, y1, spacing=SPACING_M):
    """Points (n, 3) on an elliptic cylinder's side: body frame (x left, y up, z forward)."""
    a, b = radii
    n_around = max(8, int(2 * np.pi * max(a, b) / spacing))
    n_up = max(2, int((y1 - y0) / spacing))
    t, y = np.meshgrid(np.linspace(0, 2 * np.pi, n_around, endpoint=False),
                       np.linspace(y0, y1, n_up))
    return np.stack([centre_xz[0] + a * np.cos(t), y, centre_xz[1] + b * np.sin(t)],
                    -1).reshape(-1, 3)


def _sphere(centre, r, spacing=SPACING_M):
    n = max(50, int(4 * np.pi * r * r / spacing ** 2))
    k = np.arange(n) + 0.5
    phi, theta = np.arccos(1 - 2 * k / n), np.pi * (1 + 5 ** 0.5) * k
    return np.asarray(centre) + r * np.stack([np.cos(theta) * np.sin(phi), np.cos(phi),
                                              np.sin(theta) * np.sin(phi)], -1)


def _capsule(p0, p1, r, spacing=SPACING_M):
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = p1 - p0
    length = float(np.linalg.norm(axis))
    d = axis / length
    e1 = np.cross(d, [0.0, 0.0, 1.0] if abs(d[2]) < 0.9 else [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    t, s = np.meshgrid(np.linspace(0, 2 * np.pi, max(8, int(2 * np.pi * r / spacing)),
                                   endpoint=False),
                       np.linspace(0, length, max(2, int(length / spacing))))
    side = (p0 + s[..., None] * d + r * (np.cos(t)[..., None] * e1
                                         + np.sin(t)[..., None] * e2)).reshape(-1, 3)
    return np.concatenate([side, _sphere(p1, r, spacing)])


def body_points(arms: str = "away", scale: float = 1.0) -> np.ndarray:
    """The mannequin's surface points (n, 3), body frame, metres."""
    parts = [_cylinder((0.1, 0.0), (0.07, 0.07), 0.0, 0.86),
             _cylinder((-0.1, 0.0), (0.07, 0.07), 0.0, 0.86),
             _cylinder((0.0, 0.0), (0.17, 0.11), 0.84, 1.46),
             _cylinder((0.0, 0.0), (0.055, 0.055), 1.44, 1.52),
             _sphere((0.0, 1.62, 0.0), 0.11)]
    for side in (1.0, -1.0):
        shoulder = np.array([side * 0.2, 1.42, 0.0])
        hand = {"away": shoulder + 0.68 * np.array([side * np.sin(np.radians(35)),
                                                    -np.cos(np.radians(35)), 0.0]),
                "against": np.array([side * 0.22, 0.78, 0.0]),
                "raised": shoulder + np.array([side * 0.15, 0.62, 0.0])}[arms]
        parts.append(_capsule(shoulder, hand, 0.045))
    return np.concatenate(parts) * scale


def _place(points: np.ndarray, person: Person) -> np.ndarray:
    """Body frame -> camera frame (x right, y down, z forward)."""
    psi = np.radians(person.yaw_deg)
    x = points[:, 0] * np.cos(psi) + points[:, 2] * np.sin(psi)
    z = -points[:, 0] * np.sin(psi) + points[:, 2] * np.cos(psi)
    return np.stack([person.x_m + x, CAMERA_HEIGHT_M - points[:, 1], person.distance_m - z],
                    -1)


def background(size=SIZE, intr=KINECT) -> np.ndarray:
    """The empty room's depth (H, W) metres: a wall, the floor in front of it."""
    h, w = size
    v = np.arange(h)[:, None]
    ray_y = (v - intr.cy) / intr.fy
    floor = np.where(ray_y > 1e-6, CAMERA_HEIGHT_M / np.maximum(ray_y, 1e-6), np.inf)
    return np.broadcast_to(np.minimum(floor, WALL_M), (h, w)).astype(np.float32)


_CACHE: dict[tuple[str, float], np.ndarray] = {}


def frame(*people: Person, size=SIZE, intr=KINECT, noise_m: float = 0.0,
          seed: int = 0) -> np.ndarray:
    """A depth frame (H, W) float32 metres of ``people`` in the room (0 where nothing)."""
    depth = background(size, intr).copy()
    h, w = size
    flat = depth.ravel()
    for person in people:
        key = (person.arms, person.scale)
        if key not in _CACHE:
            _CACHE[key] = body_points(person.arms, person.scale)
        p = _place(_CACHE[key], person)
        p = p[p[:, 2] > 0.1]
        u = np.round(p[:, 0] / p[:, 2] * intr.fx + intr.cx).astype(int)
        v = np.round(p[:, 1] / p[:, 2] * intr.fy + intr.cy).astype(int)
        ok = (u >= 0) & (u < w) & (v >= 0) & (v < h)
        np.minimum.at(flat, v[ok] * w + u[ok], p[ok, 2].astype(np.float32))
    if noise_m:
        depth = depth + np.random.default_rng(seed).normal(0, noise_m, depth.shape)
    return depth.astype(np.float32)
