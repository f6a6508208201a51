"""The ``delta-recording`` format (``docs/recording-format.md``), defined once: the manifest
schema, camera intrinsics, depth quantisation, the writer and ``.tar`` packing. Light (numpy,
Pillow, pydantic) for the capture kiosk; the fitting core adds the reader."""

from delta_recording.camera import Intrinsics
from delta_recording.errors import RecordingFormatError
from delta_recording.images import quantise_depth
from delta_recording.manifest import (
    FORMAT,
    GROUND_TRUTH_DIR,
    MANIFEST_NAME,
    MAX_IMAGE_SIDE,
    MINOR_VERSION,
    VERSION,
    ColorStream,
    DepthStream,
    DepthToColor,
    Device,
    FrameEntry,
    ImagePair,
    Manifest,
    ManifestHead,
    ManifestLimits,
    Subject,
    check_bounds,
    parse_manifest,
    relative_path,
)
from delta_recording.pack import pack_tar
from delta_recording.writer import RecordingWriter

__all__ = [
    "FORMAT",
    "GROUND_TRUTH_DIR",
    "MANIFEST_NAME",
    "MAX_IMAGE_SIDE",
    "MINOR_VERSION",
    "VERSION",
    "ColorStream",
    "DepthStream",
    "DepthToColor",
    "Device",
    "FrameEntry",
    "ImagePair",
    "Intrinsics",
    "Manifest",
    "ManifestHead",
    "ManifestLimits",
    "RecordingFormatError",
    "RecordingWriter",
    "Subject",
    "check_bounds",
    "pack_tar",
    "parse_manifest",
    "quantise_depth",
    "relative_path",
]
