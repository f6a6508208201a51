"""Image files through OpenImageIO: 16-bit depth PNGs and 8-bit sRGB JPEG/PNG colour images.

Headers are read and checked against the expected size and pixel type before any pixel is
decoded, so a file that declares a huge image is refused without allocating it. Every problem
raises :class:`~delta_core.errors.RecordingError` naming the file and the rule it breaks.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

from delta_core.errors import RecordingError

#: JPEG quality of written colour images.
JPEG_QUALITY = 95


@dataclass(frozen=True)
class ImageHeader:
    """What a file declares: size in pixels, channel count and pixel type (e.g. ``uint16``)."""

    width: int
    height: int
    channels: int
    pixel_type: str


def _one_line(message: str) -> str:
    """OpenImageIO's multi-line error text as one line."""
    return "; ".join(line.strip() for line in message.splitlines() if line.strip())


def _open(path: Path, label: str) -> oiio.ImageInput:
    if not path.is_file():
        raise RecordingError(f"{label}: missing image (every listed file must exist)")
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        reason = _one_line(oiio.geterror()) or "unknown format"
        raise RecordingError(f"{label}: unreadable image ({reason})")
    return inp


def _header(inp: oiio.ImageInput) -> ImageHeader:
    spec = inp.spec()
    return ImageHeader(spec.width, spec.height, spec.nchannels, str(spec.format))


def read_header(path: Path, label: str | None = None) -> ImageHeader:
    """The header of an image file, without decoding pixels. ``label`` names it in errors."""
    inp = _open(path, label or str(path))
    try:
        return _header(inp)
    finally:
        inp.close()


def check_depth_header(header: ImageHeader, size: tuple[int, int], label: str) -> None:
    """Depth images are single-channel 16-bit of the declared ``size`` (width, height)."""
    if header.channels != 1 or header.pixel_type != "uint16":
        raise RecordingError(f"{label}: depth image must be single-channel 16-bit, found "
                             f"{header.channels} channel(s) of {header.pixel_type}")
    _check_size(header, size, label, "depth")


def check_color_header(header: ImageHeader, size: tuple[int, int], label: str) -> None:
    """Colour images are 8-bit grey, RGB or RGBA of the declared ``size`` (width, height)."""
    if header.channels not in (1, 3, 4) or header.pixel_type != "uint8":
        raise RecordingError(f"{label}: colour image must be 8-bit RGB, found "
                             f"{header.channels} channel(s) of {header.pixel_type}")
    _check_size(header, size, label, "colour")


def _check_size(header: ImageHeader, size: tuple[int, int], label: str, kind: str) -> None:
    if (header.width, header.height) != tuple(size):
        raise RecordingError(f"{label}: {kind} image is {header.width}x{header.height}, the "
                             f"manifest declares {size[0]}x{size[1]}")


def _decode(inp: oiio.ImageInput, channels: int, pixel_type: str, label: str) -> np.ndarray:
    pixels = inp.read_image(0, 0, 0, channels, pixel_type)
    error = _one_line(inp.geterror())
    if pixels is None or error:
        raise RecordingError(f"{label}: unreadable or truncated image ({error or 'no pixels'})")
    return pixels


def read_depth(path: Path, size: tuple[int, int], label: str | None = None) -> np.ndarray:
    """Raw 16-bit depth image of ``size`` (width, height) -> (H, W) uint16."""
    label = label or str(path)
    inp = _open(path, label)
    try:
        check_depth_header(_header(inp), size, label)
        return _decode(inp, 1, "uint16", label)[:, :, 0]
    finally:
        inp.close()


def read_color(path: Path, size: tuple[int, int], label: str | None = None) -> np.ndarray:
    """8-bit sRGB image of ``size`` (width, height) -> (H, W, 3) uint8 (grey is replicated)."""
    return _read_rgb(path, label or str(path), size)


def read_texture(path: Path) -> np.ndarray:
    """An 8-bit RGB image of any size (a texture map) -> (H, W, 3) uint8."""
    return _read_rgb(path, str(path), None)


def _read_rgb(path: Path, label: str, size: tuple[int, int] | None) -> np.ndarray:
    inp = _open(path, label)
    try:
        header = _header(inp)
        if size is not None:
            check_color_header(header, size, label)
        pixels = _decode(inp, header.channels, "uint8", label)
    finally:
        inp.close()
    if header.channels == 1:
        return np.repeat(pixels, 3, axis=2)
    return np.ascontiguousarray(pixels[:, :, :3])


def _write(path: Path, pixels: np.ndarray, pixel_type: str, attributes: dict[str, object]) -> None:
    height, width = pixels.shape[:2]
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        raise RecordingError(f"{path}: cannot write this image type ({_one_line(oiio.geterror())})")
    spec = oiio.ImageSpec(width, height, channels, pixel_type)
    for key, value in attributes.items():
        spec.attribute(key, value)
    ok = out.open(str(path), spec) and out.write_image(
        np.ascontiguousarray(pixels.reshape(height, width, channels))
    )
    error = _one_line(out.geterror())
    out.close()
    if not ok:
        raise RecordingError(f"{path}: could not write image ({error})")


def write_depth(path: Path, depth: np.ndarray) -> None:
    """Write (H, W) uint16 raw depth as a 16-bit single-channel PNG."""
    if depth.dtype != np.uint16 or depth.ndim != 2:
        raise ValueError(f"depth must be (H, W) uint16, got {depth.shape} {depth.dtype}")
    _write(path, depth, "uint16", {})


def write_color(path: Path, rgb: np.ndarray) -> None:
    """Write (H, W, 3) uint8 sRGB as JPEG or PNG (by the suffix of ``path``)."""
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"colour must be (H, W, 3) uint8, got {rgb.shape} {rgb.dtype}")
    attributes: dict[str, object] = {"oiio:ColorSpace": "sRGB"}
    if path.suffix.lower() in (".jpg", ".jpeg"):
        attributes["Compression"] = f"jpeg:{JPEG_QUALITY}"
    _write(path, rgb, "uint8", attributes)
