"""The synthetic room and where the sensor stands in it.

Room frame: metres, +Y up, floor at y = 0, the subject's spot at the origin facing +Z, i.e.
the model frame of the body. The sensor stands on the +Z side looking back at the subject
(along -Z, slightly down); its depth camera frame is OpenCV's (x right, y down, z forward).
The room is a floor, a back wall behind the subject with a checkerboard poster, a side wall on
the left and a cabinet in front of it, each with a procedural albedo. Other people stand at
``OTHER_SPOTS``; the subject may hold a box (:func:`held_box`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from delta_core.geometry.camera import Intrinsics
from delta_core.synth.render import TriMesh

#: Depth cameras by name: the Kinect v2's, and one with pixels 1.47 times as tall as wide (no
#: depth sensor has them).
DEPTH_CAMERAS = {"kinect-v2": Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5),
                 "nonsquare": Intrinsics(fx=365.5, fy=365.5 / 1.47, cx=255.5, cy=211.5)}
#: Background shots: the empty room, all zeros, the room from another camera pose
#: (``STALE_PLACEMENT``), the room with the subject in it, none (format 1.1).
BACKGROUNDS = ("clean", "empty", "stale", "occupied", "none")


@dataclass(frozen=True)
class Rigid:
    """``x -> rotation @ x + translation``; ``rotation (3,3)``, ``translation (3,)`` metres."""

    rotation: np.ndarray
    translation: np.ndarray

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Transform points (..., 3)."""
        return np.asarray(points) @ self.rotation.T + self.translation

    def inverse(self) -> Rigid:
        return Rigid(self.rotation.T, -self.rotation.T @ self.translation)


@dataclass(frozen=True)
class SensorPlacement:
    """The depth camera in the room: ``height_m`` above the floor, ``distance_m`` from the
    subject's spot along +Z and ``lateral_m`` along +X, looking along -Z pitched down by
    ``pitch_deg``."""

    height_m: float = 1.0
    distance_m: float = 2.2
    pitch_deg: float = 4.0
    lateral_m: float = 0.0

    def camera_from_room(self) -> Rigid:
        """Room frame -> depth-camera frame."""
        p = np.deg2rad(self.pitch_deg)
        rows = np.array([[1.0, 0.0, 0.0],
                         [0.0, -np.cos(p), np.sin(p)],
                         [0.0, -np.sin(p), -np.cos(p)]])
        centre = np.array([self.lateral_m, self.height_m, self.distance_m])
        return Rigid(rows, -rows @ centre)

    @property
    def light_room(self) -> np.ndarray:
        """A point light above and to the right of the sensor, room frame (3,)."""
        return np.array([self.lateral_m + 0.6, self.height_m + 1.2, self.distance_m + 0.3])


#: The camera of a stale background shot: moved and tilted (another session, a bumped tripod).
STALE_PLACEMENT = SensorPlacement(height_m=1.25, distance_m=2.7, pitch_deg=9.0, lateral_m=-0.4)
#: Where other people stand (room frame x, z metres), in order, facing the sensor.
OTHER_SPOTS = ((1.45, -0.5), (-1.0, -0.1), (0.75, -0.8))
#: The held box: size (width, height, depth) metres, its centre ahead of the subject's root
#: joint and above it (metres).
BOX_SIZE_M = (0.35, 0.25, 0.2)
BOX_AHEAD_M = 0.5
BOX_RAISE_M = 0.3


@dataclass(frozen=True)
class Surface:
    """One room surface: its mesh (room frame) and the name of its procedural material."""

    name: str
    mesh: TriMesh


def _quad(corners: ArrayLike) -> TriMesh:
    """A planar quad from 4 corners in order (4,3)."""
    return TriMesh(np.asarray(corners, dtype=np.float64), np.array([[0, 1, 2], [0, 2, 3]]))


def _box(lo: np.ndarray, hi: np.ndarray) -> TriMesh:
    """An axis-aligned closed box between corners ``lo`` and ``hi`` (3,)."""
    x = np.array([[lo[0], hi[0]][i] for i in (0, 1, 1, 0, 0, 1, 1, 0)])
    y = np.array([[lo[1], hi[1]][i] for i in (0, 0, 1, 1, 0, 0, 1, 1)])
    z = np.array([[lo[2], hi[2]][i] for i in (0, 0, 0, 0, 1, 1, 1, 1)])
    faces = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                      [3, 7, 6], [3, 6, 2], [0, 4, 7], [0, 7, 3], [1, 2, 6], [1, 6, 5]])
    return TriMesh(np.stack([x, y, z], axis=1), faces)


def held_box(root_joint: np.ndarray, facing: np.ndarray) -> TriMesh:
    """The box the subject holds (room frame): ``BOX_AHEAD_M`` ahead of ``root_joint`` (3,)
    along the horizontal ``facing`` (3,) direction, ``BOX_RAISE_M`` above it, turned with it."""
    forward = np.array([facing[0], 0.0, facing[2]])
    forward /= np.linalg.norm(forward)
    side = np.cross([0.0, 1.0, 0.0], forward)
    half = np.asarray(BOX_SIZE_M) / 2
    unit = _box(-half, half)
    axes = np.stack([side, [0.0, 1.0, 0.0], forward], axis=1)
    centre = np.asarray(root_joint) + BOX_AHEAD_M * forward + [0.0, BOX_RAISE_M, 0.0]
    return TriMesh(unit.vertices @ axes.T + centre, unit.faces)


@dataclass(frozen=True)
class RoomLayout:
    """Sizes in metres (room frame)."""

    back_wall_z: float = -1.0
    side_wall_x: float = -1.9
    right_x: float = 3.5
    front_z: float = 3.5
    height: float = 2.7
    cabinet_lo: tuple[float, float, float] = (-1.75, 0.0, -0.95)
    cabinet_hi: tuple[float, float, float] = (-1.05, 0.75, -0.45)
    poster_centre: tuple[float, float] = (0.75, 1.35)
    poster_size: float = 0.5


def room_surfaces(layout: RoomLayout = RoomLayout()) -> tuple[Surface, ...]:
    """The room's surfaces in the room frame: floor, back wall, side wall, cabinet."""
    lx, rx, bz, fz, h = (layout.side_wall_x, layout.right_x, layout.back_wall_z,
                         layout.front_z, layout.height)
    return (
        Surface("floor", _quad([[lx, 0, bz], [lx, 0, fz], [rx, 0, fz], [rx, 0, bz]])),
        Surface("back_wall", _quad([[lx, 0, bz], [rx, 0, bz], [rx, h, bz], [lx, h, bz]])),
        Surface("side_wall", _quad([[lx, 0, bz], [lx, h, bz], [lx, h, fz], [lx, 0, fz]])),
        Surface("cabinet", _box(np.array(layout.cabinet_lo), np.array(layout.cabinet_hi))),
    )


def _hash_noise(cells: np.ndarray, salt: int) -> np.ndarray:
    """A fixed pseudo-random value in [0, 1) per integer cell (N,) (no global state)."""
    h = (cells.astype(np.int64) * 73856093 + salt * 19349663) & 0x7FFFFFFF
    h = (h ^ (h >> 13)) * 1274126177 & 0x7FFFFFFF
    return (h & 0xFFFF) / 65536.0


def room_albedo(name: str, points: np.ndarray, layout: RoomLayout = RoomLayout()) -> np.ndarray:
    """Linear albedo (N,3) in [0,1] of surface ``name`` at room-frame ``points (N,3)``."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    n = len(points)
    if name == "floor":  # oak planks along z, 0.18 m wide, with grain
        plank = np.floor((x - layout.side_wall_x) / 0.18)
        shade = 0.75 + 0.35 * _hash_noise(plank, 1)
        grain = 0.9 + 0.1 * np.sin(z * 60.0 + 7.0 * _hash_noise(plank, 2))
        seam = np.where(np.abs(((x - layout.side_wall_x) / 0.18) % 1.0 - 0.5) > 0.48, 0.5, 1.0)
        return np.array([0.36, 0.2, 0.09]) * (shade * grain * seam)[:, None]
    if name == "back_wall":
        albedo = np.tile([0.55, 0.52, 0.46], (n, 1))
        cx, cy = layout.poster_centre
        half = layout.poster_size / 2
        inside = (np.abs(x - cx) < half) & (np.abs(y - cy) < half)
        checker = (np.floor((x - cx) / 0.0625) + np.floor((y - cy) / 0.0625)) % 2
        albedo[inside] = np.where(checker[inside, None] > 0, 0.03, 0.8)
        albedo[y < 0.1] = [0.8, 0.8, 0.78]  # skirting board
        return albedo
    if name == "side_wall":
        return np.tile([0.5, 0.5, 0.47], (n, 1))
    if name == "cabinet":
        return np.tile([0.06, 0.25, 0.05], (n, 1))
    raise ValueError(f"unknown room surface {name!r}")
