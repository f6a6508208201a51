"""Texture images for the export formats: resizing and in-memory PNG, JPEG and WebP encoding
(Pillow)."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image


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
#: Basis Universal settings of :func:`ktx2_bytes` (alktx2's quality 1-100, effort 0-10): ETC1S
#: at quality 50 for colour (glTF-Transform's default, 128 of 255); UASTC with rate-distortion
#: optimisation and Zstandard supercompression for data (normal maps: ETC1S blurs them).
KTX2_COLOUR = {"codec": "etc1s", "quality": 50, "effort": 2}
KTX2_DATA = {"codec": "uastc", "quality": 80, "effort": 1, "uastc_rdo_lambda": 1.0,
             "zstd_supercompression_level": 18}


def ktx2_bytes(image: np.ndarray, colour: bool = True) -> bytes:
    """KTX2 file content (Basis Universal, a full mipmap chain, row 0 = top as glTF reads it)
    of an (H, W, 3) uint8 RGB image: ETC1S in sRGB for a colour map, or UASTC, linear, for a
    data map such as a normal map (``colour`` False). Encoded by alktx2, on one thread."""
    import alktx2  # optional: only KTX2 textures need it

    height, width = image.shape[:2]
    rgba = np.concatenate([np.ascontiguousarray(image, np.uint8),
                           np.full((height, width, 1), 255, np.uint8)], axis=-1)
    settings = KTX2_COLOUR if colour else KTX2_DATA
    return alktx2.encode_raw_rgba_to_ktx2(rgba.tobytes(), width, height, srgb=colour,
                                          linear=not colour, mipmaps=True, threads=1,
                                          check_for_alpha=True, **settings)
