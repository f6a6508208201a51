"""Texture images for the export formats: resizing and in-memory PNG, JPEG and WebP encoding
(Pillow)."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image

from delta_core.io import basisu


def png_bytes(image: np.ndarray) -> bytes:
    """PNG file content of an (H, W, 3) uint8 RGB image (row 0 = top)."""
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image), mode="RGB").save(out, format="PNG")
    return out.getvalue()


#: Texture format -> (Pillow format, MIME type).
IMAGE_FORMATS = {"png": ("PNG", "image/png"), "jpeg": ("JPEG", "image/jpeg"),
                 "webp": ("WEBP", "image/webp")}
#: Quality of the lossy formats (JPEG, WebP), 0-100.
LOSSY_QUALITY = 90


def image_bytes(image: np.ndarray, fmt: str = "png") -> bytes:
    """File content of an (H, W, 3) uint8 RGB image (row 0 = top) as ``fmt`` (a key of
    :data:`IMAGE_FORMATS`); JPEG and WebP are lossy at :data:`LOSSY_QUALITY`."""
    if fmt not in IMAGE_FORMATS:
        raise ValueError(f"unknown image format {fmt!r}: use one of {', '.join(IMAGE_FORMATS)}")
    if fmt == "png":
        return png_bytes(image)
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image), mode="RGB").save(
        out, format=IMAGE_FORMATS[fmt][0], quality=LOSSY_QUALITY)
    return out.getvalue()


def resized_colour(image: np.ndarray, size: int) -> np.ndarray:
    """(size, size, 3) uint8 resampling (Lanczos) of an (H, W, 3) uint8 colour map."""
    if image.shape[:2] == (size, size):
        return image
    resized = Image.fromarray(image, mode="RGB").resize((size, size), Image.Resampling.LANCZOS)
    return np.asarray(resized)


def resized_normal_map(normal_map: np.ndarray, size: int) -> np.ndarray:
    """(size, size, 3) uint8 resampling of an (H, W, 3) uint8 tangent-space normal map.

    The decoded vectors are resampled per channel (bilinear) and renormalised, so that
    averaging does not shorten them.
    """
    if normal_map.shape[:2] == (size, size):
        return normal_map
    vectors = normal_map.astype(np.float32) / 127.5 - 1.0
    channels = [np.asarray(Image.fromarray(vectors[..., c], mode="F")
                           .resize((size, size), Image.Resampling.BILINEAR))
                for c in range(3)]
    resampled = np.stack(channels, axis=-1)
    resampled /= np.maximum(np.linalg.norm(resampled, axis=-1, keepdims=True), 1e-12)
    return encode_normals(resampled)


def encode_normals(normals: np.ndarray) -> np.ndarray:
    """(..., 3) unit vectors -> (..., 3) uint8 normal-map texels: ``round((n + 1) * 127.5)``."""
    return np.clip(np.rint((normals + 1.0) * 127.5), 0, 255).astype(np.uint8)


#: MIME type of a KTX2 texture (``KHR_texture_basisu``).
KTX2_MIME = "image/ktx2"
#: ``basisu`` options of :func:`ktx2_bytes`: ETC1S at quality 128 of 255 for colour
#: (glTF-Transform's default), sRGB; UASTC with rate-distortion optimisation and Zstandard
#: supercompression for data (normal maps: ETC1S blurs them), linear. Both with a full mipmap
#: chain, on one thread.
KTX2_COLOUR = ("-q", "128", "-comp_level", "2")
KTX2_DATA = ("-uastc", "-uastc_level", "1", "-uastc_rdo_l", "1.0", "-ktx2_zstandard_level", "18",
             "-linear")
KTX2_COMMON = ("-mipmap", "-no_multithreading", "-no_alpha")


def ktx2_bytes(image: np.ndarray, colour: bool = True) -> bytes:
    """KTX2 file content (Basis Universal, a full mipmap chain, row 0 = top as glTF reads it)
    of an (H, W, 3) uint8 RGB image: ETC1S in sRGB for a colour map, or UASTC, linear, for a
    data map such as a normal map (``colour`` False). Encoded by the ``basisu`` command
    (:mod:`delta_core.io.basisu`)."""
    png = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image, np.uint8), "RGB").save(png, "PNG",
                                                                        compress_level=1)
    settings = KTX2_COLOUR if colour else KTX2_DATA
    return basisu.encode_ktx2(png.getvalue(), [*settings, *KTX2_COMMON])
