"""Errors the operator can act on; the command prints them as one line."""


class CaptureError(Exception):
    """A problem with the capture that names what to do (install, plug in, free space)."""


class DeviceError(CaptureError):
    """A depth sensor that cannot be used: library missing, no device, stream failure."""
