"""``libfreenect2``: Kinect v2 through ``pylibfreenect2`` (built against libfreenect2).

Depth is libfreenect2's undistorted depth (512x424, float mm) and colour its registration of
the 1920x1080 image onto those pixels, so both share the IR camera's intrinsics and the
depth-to-colour transform is the identity; the device's own IR and colour camera
parameters are kept in the manifest's ``device`` entry.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
from delta_recording import Intrinsics

from delta_capture.devices.base import Calibration, DeviceInfo, Frame
from delta_capture.errors import DeviceError
from delta_capture.frames import Clock, bgrx_to_rgb, millimetres_to_raw

DEPTH_SIZE = (512, 424)
INSTALL_HINT = ("the libfreenect2 backend needs pylibfreenect2: build and install libfreenect2 "
                "(https://github.com/OpenKinect/libfreenect2), then `pip install pylibfreenect2` "
                "with LIBFREENECT2_INSTALL_PREFIX set to where it went")
_IR_FIELDS = ("fx", "fy", "cx", "cy", "k1", "k2", "k3", "p1", "p2")


def freenect2_calibration(ir_params: Any) -> Calibration:
    """Calibration of the undistorted, registered streams from libfreenect2's IR parameters."""
    ir = Intrinsics(fx=float(ir_params.fx), fy=float(ir_params.fy), cx=float(ir_params.cx),
                    cy=float(ir_params.cy))
    return Calibration(DEPTH_SIZE, ir, 0.001, DEPTH_SIZE, ir)


def freenect2_frame(t_ms: float, undistorted_mm: np.ndarray, registered_bgrx: np.ndarray
                    ) -> Frame:
    """libfreenect2's undistorted depth (424, 512) float mm and registered colour (424, 512,
    4) BGRX -> a :class:`Frame` (raw depth in 1 mm units, RGB)."""
    return Frame(t_ms, millimetres_to_raw(undistorted_mm), bgrx_to_rgb(registered_bgrx))


class Freenect2Device:
    """The Kinect v2 with serial ``source`` (or the first one)."""

    def __init__(self, source: str | None = None):
        try:
            import pylibfreenect2 as fn2
        except ImportError:
            raise DeviceError(INSTALL_HINT) from None
        self._fn2 = fn2
        self._ctx = fn2.Freenect2()
        if self._ctx.enumerateDevices() == 0:
            raise DeviceError("no Kinect v2 found: plug it into a USB 3 port and power it")
        serial = source or self._ctx.getDeviceSerialNumber(0)
        pipeline = self._pipeline(fn2)
        self._dev = self._ctx.openDevice(serial, pipeline=pipeline)
        if self._dev is None:
            raise DeviceError(f"cannot open the Kinect v2 {serial!r} (in use, or no USB "
                              "permission: install libfreenect2's udev rules)")
        types = fn2.FrameType.Color | fn2.FrameType.Ir | fn2.FrameType.Depth
        self._listener = fn2.SyncMultiFrameListener(types)
        self._dev.setColorFrameListener(self._listener)
        self._dev.setIrAndDepthFrameListener(self._listener)
        self._dev.start()
        ir, color = self._dev.getIrCameraParams(), self._dev.getColorCameraParams()
        self._registration = fn2.Registration(ir, color)
        self._undistorted = fn2.Frame(*DEPTH_SIZE, 4)
        self._registered = fn2.Frame(*DEPTH_SIZE, 4)
        serial_text = serial.decode() if isinstance(serial, bytes) else str(serial)
        self.info = DeviceInfo(
            kind="kinect-v2", driver=f"libfreenect2 ({type(pipeline).__name__})",
            serial=serial_text, fps=30.0, calibration=freenect2_calibration(ir),
            extra={"ir_params": {k: float(getattr(ir, k)) for k in _IR_FIELDS},
                   "color_params": {k: float(getattr(color, k))
                                    for k in ("fx", "fy", "cx", "cy")},
                   "registered": True})
        self._clock = Clock(units_ms=0.1)  # libfreenect2 stamps are 0.1 ms ticks
        self._open = True

    @staticmethod
    def _pipeline(fn2: Any) -> Any:
        for name in ("CudaPacketPipeline", "OpenCLPacketPipeline", "OpenGLPacketPipeline"):
            try:
                return getattr(fn2, name)()
            except Exception:  # not built with that back end, or no GPU
                continue
        return fn2.CpuPacketPipeline()

    def _next(self) -> Frame:
        frames = self._listener.waitForNewFrame()
        try:
            color, depth = frames["color"], frames["depth"]
            self._registration.apply(color, depth, self._undistorted, self._registered)
            return freenect2_frame(self._clock(depth.timestamp),
                                   self._undistorted.asarray(np.float32),
                                   self._registered.asarray(np.uint8))
        finally:
            self._listener.release(frames)

    def background(self) -> Frame:
        return self._next()

    def frames(self) -> Iterator[Frame]:
        while self._open:
            yield self._next()

    def close(self) -> None:
        if self._open:
            self._open = False
            self._dev.stop()
            self._dev.close()
