"""``replay``: a recording folder played as a device, at its frame rate (tests, demos, kiosks
without a sensor). Its calibration is the recording's; images are read back with Pillow."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
from delta_recording import MANIFEST_NAME, ImagePair, parse_manifest
from PIL import Image

from delta_capture.devices.base import Calibration, DeviceInfo, Frame
from delta_capture.errors import DeviceError


def _read_depth(path: Path) -> np.ndarray:
    """A 16-bit depth PNG -> (H, W) uint16 raw units."""
    with Image.open(path) as image:
        raw = np.asarray(image)
    return raw if raw.dtype == np.uint16 else raw.astype(np.uint16)  # Pillow may give int32


def _read_color(path: Path) -> np.ndarray:
    """A colour image -> (H, W, 3) uint8 RGB."""
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


class ReplayDevice:
    """Plays the recording folder ``source``: frames come when their ``t_ms`` is due
    (``clock`` and ``sleep`` in seconds, replaceable in tests)."""

    def __init__(self, source: Path, *, clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], None] = time.sleep):
        self.root = Path(source)
        if not self.root.is_dir():
            raise DeviceError(f"replay needs a recording folder; {source} is not one "
                              f"(unpack an archive first)")
        if not (self.root / MANIFEST_NAME).is_file():
            raise DeviceError(f"cannot replay {source}: no {MANIFEST_NAME} (not a recording "
                              "folder)")
        try:
            self.manifest = parse_manifest((self.root / MANIFEST_NAME).read_bytes())
        except (OSError, ValueError) as exc:
            raise DeviceError(f"cannot replay {source}: {exc}") from None
        m = self.manifest
        if not (m.has_color and m.has_background):
            raise DeviceError(f"cannot replay {source}: it has no "
                              f"{'colour' if not m.has_color else 'background shot'} (format "
                              f"1.1; a capture device gives both)")
        calibration = Calibration(
            depth_size=m.depth_size, depth=m.depth.intrinsics, depth_unit_m=m.depth.unit_m,
            color_size=m.color_size, color=m.color.intrinsics,
            rotation=tuple(tuple(r) for r in m.depth_to_color.rotation),
            translation_m=tuple(m.depth_to_color.translation_m))
        self.info = DeviceInfo(
            kind=m.device.kind, driver="delta-capture replay", serial=m.device.serial,
            fps=m.fps, calibration=calibration, extra={"replay_of": self.root.name})
        self.subject_sex = m.subject.sex
        self._clock, self._sleep = clock, sleep
        self._closed = False

    def _frame(self, t_ms: float, pair: ImagePair) -> Frame:
        return Frame(t_ms, _read_depth(self.root / pair.depth),
                     _read_color(self.root / pair.color))

    def background(self) -> Frame:
        return self._frame(0.0, self.manifest.background[0])

    def frames(self) -> Iterator[Frame]:
        entries = self.manifest.frames
        t0, start = entries[0].t_ms, self._clock()
        for entry in entries:
            if self._closed:
                return
            t = entry.t_ms - t0
            due = start + t / 1000.0 - self._clock()
            if due > 0:
                self._sleep(due)
            yield self._frame(t, entry)

    def close(self) -> None:
        self._closed = True
