"""The kiosk capture uploader of Delta: device backends (OpenNI2, libfreenect2, replay), the
guided capture (written by ``delta_recording``'s writer), and a local queue sent resumably to
the service."""

__version__ = "0.1.0"
