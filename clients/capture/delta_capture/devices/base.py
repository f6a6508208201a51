"""What every device backend offers: its calibration and a stream of paired frames."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from typing import Any, Protocol

import numpy as np
from delta_recording import Intrinsics

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


@dataclass(frozen=True)
class Calibration:
    """Image sizes (width, height) in pixels, intrinsics, metres per raw depth unit, and the
    depth-to-colour transform ``X_color = rotation @ X_depth + translation_m``."""

    depth_size: tuple[int, int]
    depth: Intrinsics
    depth_unit_m: float
    color_size: tuple[int, int]
    color: Intrinsics
    rotation: tuple[tuple[float, ...], ...] = IDENTITY
    translation_m: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class DeviceInfo:
    """A device as the manifest names it: ``kind`` (kinect-v2, openni2, ...), driver,
    serial, nominal frame rate and calibration; ``extra`` keys go into ``device`` too."""

    kind: str
    driver: str
    serial: str | None
    fps: float
    calibration: Calibration
    extra: dict[str, Any] = field(default_factory=dict)

    def manifest_head(self, sex: str | None) -> dict[str, Any]:
        """The recording manifest without background and frames."""
        c = self.calibration
        return {
            "device": {"kind": self.kind, "driver": self.driver, "serial": self.serial,
                       **self.extra},
            "subject": {"sex": sex} if sex else {},
            "fps": self.fps,
            "depth": {"width": c.depth_size[0], "height": c.depth_size[1],
                      "unit_m": c.depth_unit_m, "intrinsics": asdict(c.depth)},
            "color": {"width": c.color_size[0], "height": c.color_size[1],
                      "intrinsics": asdict(c.color)},
            "depth_to_color": {"rotation": [list(r) for r in c.rotation],
                               "translation_m": list(c.translation_m)}}


@dataclass(frozen=True)
class Frame:
    """A paired frame: ``t_ms`` since the stream started, raw depth (H, W) uint16 in the
    calibration's units, colour (Hc, Wc, 3) uint8 RGB."""

    t_ms: float
    depth: np.ndarray
    color: np.ndarray


class Device(Protocol):
    """A depth sensor (or a recording played as one). ``background`` is one frame of the
    empty scene, taken when called (a replay returns its recording's); ``frames`` streams
    paired frames at the device's rate until closed or, for a replay, the end."""

    info: DeviceInfo

    def background(self) -> Frame: ...

    def frames(self) -> Iterator[Frame]: ...

    def close(self) -> None: ...
