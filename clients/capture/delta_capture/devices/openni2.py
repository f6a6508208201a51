"""``openni2``: OpenNI2 sensors (Asus Xtion, Orbbec, PrimeSense; Kinect through OpenNI2
drivers) and ``.oni`` files played as devices, through the ``openni`` Python bindings over
the OpenNI2 library (Debian: ``libopenni2-0``).

Depth is registered to the colour camera when the device can (then both share the colour
camera's intrinsics, scaled to each image); otherwise each camera's intrinsics come from its
fields of view and the depth-to-colour offset is PrimeSense's nominal 2.5 cm baseline.
"""

from __future__ import annotations

import hashlib
import math
import os
import sysconfig
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from delta_capture.devices.base import Calibration, DeviceInfo, Frame
from delta_capture.errors import DeviceError
from delta_capture.frames import (
    Clock,
    Pairer,
    intrinsics_from_fov,
    openni_depth,
    openni_rgb,
)

LIBRARY = "libOpenNI2.so"
#: PrimeSense's nominal IR-to-RGB camera offset along x, metres (unregistered streams only).
NOMINAL_BASELINE_M = -0.025
#: PrimeSense's nominal fields of view (h, v) in radians, for streams that do not report them.
NOMINAL_DEPTH_FOV = (math.radians(58.5), math.radians(45.6))
NOMINAL_COLOR_FOV = (math.radians(62.0), math.radians(48.6))
#: Streams silent this long mean an unplugged sensor (or the end of an ``.oni`` file).
FRAME_TIMEOUT_S = 2.0
PIXEL_FORMAT_DEPTH_1_MM, PIXEL_FORMAT_RGB888 = 100, 200
INSTALL_HINT = ("install the OpenNI2 library (Debian/Ubuntu: apt-get install libopenni2-0) or "
                "set OPENNI2_REDIST to the folder holding libOpenNI2.so")


def openni_calibration(depth_size: tuple[int, int], depth_fov: tuple[float, float],
                       color_size: tuple[int, int], color_fov: tuple[float, float],
                       unit_m: float, registered: bool) -> Calibration:
    """Calibration from OpenNI2's stream sizes (pixels) and fields of view (h, v radians)."""
    color = intrinsics_from_fov(*color_size, *color_fov)
    if registered:  # depth warped into the colour camera: same camera, own image size
        depth = intrinsics_from_fov(*depth_size, *color_fov)
        return Calibration(depth_size, depth, unit_m, color_size, color)
    depth = intrinsics_from_fov(*depth_size, *depth_fov)
    return Calibration(depth_size, depth, unit_m, color_size, color,
                       translation_m=(NOMINAL_BASELINE_M, 0.0, 0.0))


def search_dirs(environ: dict[str, str] | None = None) -> list[Path]:
    """Where the OpenNI2 library may be: ``$OPENNI2_REDIST64``, ``$OPENNI2_REDIST``, then the
    system's library folders."""
    environ = dict(os.environ if environ is None else environ)
    found = [environ[k] for k in ("OPENNI2_REDIST64", "OPENNI2_REDIST") if k in environ]
    multiarch = sysconfig.get_config_var("MULTIARCH") or ""
    return [Path(p) for p in (*found, f"/usr/lib/{multiarch}", "/usr/lib", "/usr/local/lib")]


def library_dir(search: list[Path] | None = None) -> str:
    """A folder holding ``libOpenNI2.so`` with its ``OpenNI2/Drivers`` beside it, as the
    bindings need it, from the folders ``search`` (default :func:`search_dirs`). Debian's
    runtime package has only ``libOpenNI2.so.0``: then a folder of links to it and its
    drivers is made (and reused) in the temporary folder."""
    search = search_dirs() if search is None else search
    for folder in search:
        if (folder / LIBRARY).is_file():
            return str(folder)
    for folder in search:
        if (folder / (LIBRARY + ".0")).is_file() and (folder / "OpenNI2" / "Drivers").is_dir():
            tag = hashlib.sha256(str(folder.resolve()).encode()).hexdigest()[:12]
            shim = Path(tempfile.gettempdir()) / f"delta-capture-openni2-{os.getuid()}-{tag}"
            shim.mkdir(mode=0o700, exist_ok=True)
            for name, target in ((LIBRARY, folder / (LIBRARY + ".0")),
                                 ("OpenNI2", folder / "OpenNI2")):
                link = shim / name
                if not (link.is_symlink() and link.readlink() == target):
                    link.unlink(missing_ok=True)
                    link.symlink_to(target)
            return str(shim)
    raise DeviceError(f"the OpenNI2 library is not installed: {INSTALL_HINT}")


def _first_line(exc: Exception) -> str:
    args = [a.decode() if isinstance(a, bytes) else str(a) for a in exc.args if a]
    text = " ".join(a for a in args if not a.startswith("OniStatus.")) or str(exc)
    return text.strip().splitlines()[0]


class OpenNI2Device:
    """The first OpenNI2 device, the one at URI ``source``, or the ``.oni`` file ``source``."""

    def __init__(self, source: str | None = None):
        try:
            from openni import openni2
            from openni.utils import InitializationError, OpenNIError
        except ImportError:
            raise DeviceError("the openni2 backend needs the OpenNI2 Python bindings: "
                              "pip install 'delta-capture[openni2]' (the openni package)") \
                from None
        self._openni2 = openni2
        try:
            openni2.initialize(library_dir())
        except InitializationError as exc:
            raise DeviceError(f"the OpenNI2 library could not be loaded ({_first_line(exc)}); "
                              f"{INSTALL_HINT}") from None
        is_file = bool(source) and str(source).endswith(".oni")
        if is_file and not Path(str(source)).is_file():
            raise DeviceError(f"no such OpenNI2 recording: {source}")
        try:
            self._dev = openni2.Device(str(source).encode() if source else None)
        except OpenNIError as exc:
            if not is_file and not openni2.Device.enumerate_uris():
                raise DeviceError("no OpenNI2 device found: plug in the sensor (Asus Xtion, "
                                  "Orbbec, PrimeSense) and check that this user may open it "
                                  "(udev rules)") from None
            raise DeviceError(f"cannot open the OpenNI2 device {source or ''}: "
                              f"{_first_line(exc)}") from None
        self._depth = self._dev.create_depth_stream()
        self._color = self._dev.create_color_stream()
        if self._depth is None or self._color is None:
            self._dev.close()
            raise DeviceError("the OpenNI2 device lacks a depth or a colour sensor")
        if is_file and self._dev.playback is not None:
            self._dev.playback.set_repeat_enabled(False)
        for stream, fmt in ((self._depth, PIXEL_FORMAT_DEPTH_1_MM),
                            (self._color, PIXEL_FORMAT_RGB888)):
            self._try(stream.configure_mode, 640, 480, 30, fmt)
            self._try(stream.set_mirroring_enabled, False)
        registration = openni2.IMAGE_REGISTRATION_DEPTH_TO_COLOR
        registered = bool(self._try(self._dev.is_image_registration_mode_supported,
                                    registration))
        if registered:
            registered = self._try(self._dev.set_image_registration_mode, registration) \
                is not False
        self._try(self._dev.set_depth_color_sync_enabled, True)
        self._depth.start()
        self._color.start()
        depth_mode, color_mode = self._depth.get_video_mode(), self._color.get_video_mode()
        unit_m = {100: 0.001, 101: 0.0001}.get(int(depth_mode.pixelFormat), 0.001)
        depth_fov, color_fov = self._fov(self._depth), self._fov(self._color)
        calibration = openni_calibration(
            (depth_mode.resolutionX, depth_mode.resolutionY), depth_fov or NOMINAL_DEPTH_FOV,
            (color_mode.resolutionX, color_mode.resolutionY), color_fov or NOMINAL_COLOR_FOV,
            unit_m, registered)
        info = self._dev.get_device_info()
        self.info = DeviceInfo(
            kind="openni2", driver=f"OpenNI {'.'.join(map(str, self._version()))}",
            serial=info.uri.decode(errors="replace"), fps=float(depth_mode.fps or 30),
            calibration=calibration,
            extra={"vendor": info.vendor.decode(errors="replace"),
                   "name": info.name.decode(errors="replace"), "registered": registered,
                   "fov": "reported" if depth_fov and color_fov else "nominal"})
        self._is_file = is_file
        self._stream: Iterator[Frame] | None = None

    @staticmethod
    def _try(fn, *args: Any) -> Any:
        """Settings a device or file may not support: ``False`` when refused."""
        try:
            result = fn(*args)
        except Exception:  # the bindings raise OpenNIError or plain status errors
            return False
        return True if result is None else result

    @classmethod
    def _fov(cls, stream) -> tuple[float, float] | None:
        """The stream's (h, v) field of view in radians; None when it does not say."""
        fov = cls._try(stream.get_horizontal_fov), cls._try(stream.get_vertical_fov)
        return fov if all(isinstance(f, float) and f > 0 for f in fov) else None

    def _version(self) -> tuple[int, int, int]:
        v = self._openni2.get_version()
        return v.major, v.minor, v.maintenance

    def _read(self) -> Iterator[Frame]:
        pairer = Pairer(max_gap_ms=1000.0 / self.info.fps)
        clock = Clock(units_ms=0.001)  # OpenNI2 stamps are microseconds
        streams = [self._depth, self._color]
        while True:
            ready = self._openni2.wait_for_any_stream(streams, FRAME_TIMEOUT_S)
            if ready is None:
                if self._is_file:
                    for p in pairer.flush():
                        yield Frame(p.t_ms, p.depth, p.color)
                    return
                raise DeviceError(f"the OpenNI2 sensor sent no frames for {FRAME_TIMEOUT_S} s; "
                                  "check its cable and power")
            f = ready.read_frame()
            t = clock(f.timestamp)
            if ready is self._depth:
                raw, _ = openni_depth(f.get_buffer_as_uint8(), f.width, f.height, f.stride,
                                      int(f.videoMode.pixelFormat))
                pairs = pairer.push_depth(t, raw)
            else:
                pairs = pairer.push_color(t, openni_rgb(f.get_buffer_as_uint8(), f.width,
                                                        f.height, f.stride))
            for p in pairs:
                yield Frame(p.t_ms, p.depth, p.color)

    def _frames(self) -> Iterator[Frame]:
        if self._stream is None:
            self._stream = self._read()
        return self._stream

    def background(self) -> Frame:
        try:
            return next(self._frames())
        except StopIteration:
            raise DeviceError("the OpenNI2 recording has no frames") from None

    def frames(self) -> Iterator[Frame]:
        yield from self._frames()

    def close(self) -> None:
        """Release the last frame (the reading generator holds it), stop and destroy the
        streams, then close the device (OpenNI2 crashes destroying a stream of a closed
        device, or a frame of a destroyed stream)."""
        if self._stream is not None:
            self._stream.close()
            self._stream = None
        for stream in (self._depth, self._color):
            self._try(stream.stop)
            self._try(stream.close)
        self._try(self._dev.close)
