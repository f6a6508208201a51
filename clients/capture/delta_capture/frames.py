"""Frame conversion from what depth sensors deliver to what a recording holds.

Depth images are kept as raw 16-bit units with their size in metres (``unit_m``): OpenNI2
delivers 1 mm or 100 µm units, libfreenect2 float millimetres. Camera intrinsics are the
format's (``delta_recording.Intrinsics``). Time stamps are milliseconds since the first frame
of a capture. Depth and colour arrive as separate streams; :class:`Pairer` matches each depth
frame with the colour frame nearest in time.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np
from delta_recording import Intrinsics, quantise_depth

#: OpenNI2 depth pixel formats (``OniPixelFormat`` values) -> metres per raw unit.
OPENNI_DEPTH_UNITS_M = {100: 0.001, 101: 0.0001}


def intrinsics_from_fov(width: int, height: int, hfov_rad: float,
                        vfov_rad: float) -> Intrinsics:
    """An undistorted camera of ``width`` x ``height`` pixels with these full fields of view
    (OpenNI2 reports only those); principal point at the image centre."""
    return Intrinsics(fx=width / (2.0 * math.tan(hfov_rad / 2.0)),
                      fy=height / (2.0 * math.tan(vfov_rad / 2.0)),
                      cx=(width - 1) / 2.0, cy=(height - 1) / 2.0)


def _rows(buffer: Any, height: int, stride: int, row_bytes: int) -> np.ndarray:
    data = np.frombuffer(buffer, dtype=np.uint8, count=height * stride)
    return data.reshape(height, stride)[:, :row_bytes]


def openni_depth(buffer: Any, width: int, height: int, stride: int, pixel_format: int
                 ) -> tuple[np.ndarray, float]:
    """An OpenNI2 depth frame (rows of ``stride`` bytes) -> (raw (height, width) uint16,
    metres per unit)."""
    if pixel_format not in OPENNI_DEPTH_UNITS_M:
        raise ValueError(f"OpenNI2 depth pixel format {pixel_format} is not 1 mm or 100 um")
    rows = _rows(buffer, height, stride, 2 * width)
    return rows.copy().view("<u2").astype(np.uint16), OPENNI_DEPTH_UNITS_M[pixel_format]


def openni_rgb(buffer: Any, width: int, height: int, stride: int) -> np.ndarray:
    """An OpenNI2 RGB888 frame (rows of ``stride`` bytes) -> (height, width, 3) uint8."""
    return _rows(buffer, height, stride, 3 * width).reshape(height, width, 3).copy()


def millimetres_to_raw(depth_mm: np.ndarray, unit_m: float = 0.001) -> np.ndarray:
    """Float depth in millimetres (libfreenect2; 0, NaN, inf: none) -> raw uint16 units of
    ``unit_m``; values beyond the 16-bit range become 0 (none)."""
    return quantise_depth(np.asarray(depth_mm, np.float64) * 0.001, unit_m)


def bgrx_to_rgb(image: np.ndarray) -> np.ndarray:
    """libfreenect2's (H, W, 4) BGRX uint8 (or its (H, W) uint32 view) -> (H, W, 3) RGB."""
    image = np.asarray(image)
    if image.ndim == 2:
        image = image.view(np.uint8).reshape(*image.shape, 4)
    return np.ascontiguousarray(image[..., 2::-1])


class Clock:
    """Device time stamps (``units_ms`` milliseconds per tick) -> ms since the first one."""

    def __init__(self, units_ms: float):
        self.units_ms = units_ms
        self._first: int | None = None

    def __call__(self, stamp: int) -> float:
        if self._first is None:
            self._first = stamp
        return (stamp - self._first) * self.units_ms


@dataclass(frozen=True)
class Pair:
    """A depth frame and the colour frame nearest to it in time; ``t_ms`` is the depth's,
    ``gap_ms`` how far the colour frame was from it."""

    t_ms: float
    depth: Any
    color: Any
    gap_ms: float


class Pairer:
    """Match depth frames with the nearest colour frame in time, as frames stream in.

    Each pushed depth frame comes out as one :class:`Pair` once a colour frame at or after its
    time has arrived (or the stream ended, :meth:`flush`), paired with whichever of the colour
    frames just before and just after it is nearer; depth frames with no colour frame within
    ``max_gap_ms`` are dropped (``dropped`` counts them). Both streams must be in time order.
    """

    def __init__(self, max_gap_ms: float):
        self.max_gap_ms = max_gap_ms
        self._depth: deque[tuple[float, Any]] = deque()
        self._color: deque[tuple[float, Any]] = deque()
        self.dropped = 0

    def push_depth(self, t_ms: float, depth: Any) -> list[Pair]:
        self._depth.append((t_ms, depth))
        return self._resolve(final=False)

    def push_color(self, t_ms: float, color: Any) -> list[Pair]:
        self._color.append((t_ms, color))
        return self._resolve(final=False)

    def flush(self) -> list[Pair]:
        """The pairs still waiting for a later colour frame (end of the streams)."""
        return self._resolve(final=True)

    def _resolve(self, final: bool) -> list[Pair]:
        out = []
        while self._depth:
            t, depth = self._depth[0]
            while len(self._color) > 1 and self._color[1][0] <= t:
                self._color.popleft()  # keep only the last colour frame at or before t
            near = list(self._color)[:2]
            if not final and not any(c[0] >= t for c in near):
                break
            self._depth.popleft()
            best = min(near, key=lambda c: abs(c[0] - t), default=None)
            if best is None or abs(best[0] - t) > self.max_gap_ms:
                self.dropped += 1
            else:
                out.append(Pair(t, depth, best[1], abs(best[0] - t)))
        while len(self._color) > 1 and not self._depth:
            self._color.popleft()  # nothing waits: the latest colour frame is enough
        return out

def pair_by_timestamp(depth_t_ms: list[float], color_t_ms: list[float],
                      max_gap_ms: float) -> list[tuple[int, int]]:
    """(depth index, colour index) of the nearest colour frame for each depth frame within
    ``max_gap_ms``; both lists in time order."""
    pairer = Pairer(max_gap_ms)
    events = sorted([(t, 1, i) for i, t in enumerate(depth_t_ms)]
                    + [(t, 0, j) for j, t in enumerate(color_t_ms)])
    pairs: list[Pair] = []
    for t, is_depth, k in events:  # colour before depth at equal times
        pairs += pairer.push_depth(t, k) if is_depth else pairer.push_color(t, k)
    pairs += pairer.flush()
    return [(p.depth, p.color) for p in pairs]
