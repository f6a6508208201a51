"""Device backends by name: ``openni2``, ``libfreenect2``, ``replay``."""

from __future__ import annotations

from delta_capture.devices.base import Calibration, Device, DeviceInfo, Frame

BACKENDS = ("openni2", "libfreenect2", "replay")

__all__ = ["BACKENDS", "Calibration", "Device", "DeviceInfo", "Frame", "open_device"]


def open_device(kind: str, source: str | None = None) -> Device:
    """Open the backend ``kind``: ``source`` is a recording folder (replay), a device URI or
    ``.oni`` file (openni2) or a serial number (libfreenect2). Raises
    :class:`~delta_capture.errors.DeviceError` naming what to install or plug in."""
    if kind == "replay":
        from delta_capture.devices.replay import ReplayDevice
        from delta_capture.errors import DeviceError

        if not source:
            raise DeviceError("--device replay needs a recording folder to play")
        return ReplayDevice(source)
    if kind == "openni2":
        from delta_capture.devices.openni2 import OpenNI2Device

        return OpenNI2Device(source)
    if kind == "libfreenect2":
        from delta_capture.devices.freenect2 import Freenect2Device

        return Freenect2Device(source)
    raise ValueError(f"unknown device {kind!r} (use {', '.join(BACKENDS)})")
