"""``replay``: a recording folder played as a device, at its frame rate (tests, demos, kiosks
without a sensor). Its calibration is the recording's."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from delta_capture.devices.base import Calibration, DeviceInfo, Frame
from delta_capture.errors import DeviceError
from delta_capture.frames import Intrinsics
from delta_capture.recording import read_color, read_depth_png, read_manifest


def _intrinsics(d: dict[str, Any]) -> Intrinsics:
    return Intrinsics(**{k: float(d.get(k, 0.0)) for k in ("fx", "fy", "cx", "cy", "k1", "k2",
                                                           "p1", "p2", "k3")})


class ReplayDevice:
    """Plays the recording folder ``source``: frames come when their ``t_ms`` is due
    (``clock`` and ``sleep`` in seconds, replaceable in tests)."""

    def __init__(self, source: Path, *, clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], None] = time.sleep):
        self.root = Path(source)
        if not self.root.is_dir():
            raise DeviceError(f"replay needs a recording folder; {source} is not one "
                              f"(unpack an archive first)")
        try:
            self.manifest = read_manifest(self.root)
        except (OSError, ValueError) as exc:
            raise DeviceError(f"cannot replay {source}: {exc}") from None
        m = self.manifest
        d2c = m.get("depth_to_color") or {}
        calibration = Calibration(
            depth_size=(m["depth"]["width"], m["depth"]["height"]),
            depth=_intrinsics(m["depth"]["intrinsics"]), depth_unit_m=m["depth"]["unit_m"],
            color_size=(m["color"]["width"], m["color"]["height"]),
            color=_intrinsics(m["color"]["intrinsics"]),
            rotation=tuple(tuple(map(float, r)) for r in d2c.get("rotation", ((1, 0, 0),
                                                                             (0, 1, 0),
                                                                             (0, 0, 1)))),
            translation_m=tuple(map(float, d2c.get("translation_m", (0, 0, 0)))))
        source_device = m.get("device") or {}
        self.info = DeviceInfo(
            kind=source_device.get("kind", "replay"), driver="delta-capture replay",
            serial=source_device.get("serial"), fps=float(m.get("fps", 30.0)),
            calibration=calibration, extra={"replay_of": self.root.name})
        self.subject_sex = (m.get("subject") or {}).get("sex")
        self._clock, self._sleep = clock, sleep
        self._closed = False

    def background(self) -> Frame:
        pair = self.manifest["background"][0]
        return Frame(0.0, read_depth_png(self.root, pair["depth"]),
                     read_color(self.root, pair["color"]))

    def frames(self) -> Iterator[Frame]:
        entries = self.manifest["frames"]
        if not entries:
            return
        t0, start = entries[0]["t_ms"], self._clock()
        for entry in entries:
            if self._closed:
                return
            t = entry["t_ms"] - t0
            due = start + t / 1000.0 - self._clock()
            if due > 0:
                self._sleep(due)
            yield Frame(t, read_depth_png(self.root, entry["depth"]),
                        read_color(self.root, entry["color"]))

    def close(self) -> None:
        self._closed = True
