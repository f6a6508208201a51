"""Depth quantisation and the Pillow encoders: 16-bit single-channel depth PNGs, 8-bit RGB
JPEG or PNG colour."""

from pathlib import Path

import numpy as np
import pytest
from delta_recording.images import quantise_depth, write_color, write_depth
from PIL import Image

pytestmark = pytest.mark.unit


def test_quantise_rounds_and_marks_what_is_not_a_depth_as_none():
    depth = np.array([[1.2346, 0.0, np.nan], [np.inf, -np.inf, -1.0], [65.535, 65.536, 70.0]],
                     np.float32)
    raw = quantise_depth(depth, 0.001)
    assert raw.dtype == np.uint16
    assert raw.tolist() == [[1235, 0, 0], [0, 0, 0], [65535, 0, 0]]
    assert quantise_depth(np.array([[1.23456]]), 0.0001).tolist() == [[12346]]


def test_depth_png_is_16_bit_grey_with_the_raw_values(tmp_path: Path):
    raw = np.array([[0, 1, 255], [256, 40000, 65535]], np.uint16)
    write_depth(tmp_path / "d.png", raw)
    with Image.open(tmp_path / "d.png") as image:
        assert image.format == "PNG" and image.mode in ("I;16", "I")
        np.testing.assert_array_equal(np.asarray(image).astype(np.uint16), raw)
    with pytest.raises(ValueError, match="uint16"):
        write_depth(tmp_path / "x.png", raw.astype(np.int32))


@pytest.mark.parametrize(("suffix", "fmt"), [(".jpg", "JPEG"), (".jpeg", "JPEG"), (".png", "PNG")])
def test_colour_format_follows_the_suffix(tmp_path: Path, suffix, fmt):
    rgb = np.random.default_rng(0).integers(0, 256, (8, 10, 3), dtype=np.uint8)
    write_color(tmp_path / f"c{suffix}", rgb)
    with Image.open(tmp_path / f"c{suffix}") as image:
        assert image.format == fmt and image.mode == "RGB" and image.size == (10, 8)
        if fmt == "PNG":
            np.testing.assert_array_equal(np.asarray(image), rgb)


def test_colour_must_be_8_bit_rgb(tmp_path: Path):
    with pytest.raises(ValueError, match=r"\(H, W, 3\) uint8"):
        write_color(tmp_path / "c.png", np.zeros((4, 4, 4), np.uint8))
    with pytest.raises(ValueError, match=r"\(H, W, 3\) uint8"):
        write_color(tmp_path / "c.png", np.zeros((4, 4, 3), np.float32))
