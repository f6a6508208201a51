"""Texture images: PNG round trip, resampling of colour and normal maps."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from delta_core.export.images import (
    encode_normals,
    png_bytes,
    resized_colour,
    resized_normal_map,
)

pytestmark = pytest.mark.unit


def test_png_round_trip():
    image = np.random.default_rng(0).integers(0, 256, (9, 13, 3), dtype=np.uint8)
    np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(png_bytes(image)))), image)


def test_resized_colour_keeps_a_gradient():
    gradient = np.tile(np.linspace(0, 255, 64).astype(np.uint8)[None, :, None], (32, 1, 3))
    small = resized_colour(gradient, 16)
    assert small.shape == (16, 16, 3)
    assert np.all(np.diff(small[8, :, 0].astype(int)) >= 0)
    assert resized_colour(small, 16) is small


def test_resized_normal_map_stays_unit_length():
    rng = np.random.default_rng(1)
    n = rng.normal(size=(64, 64, 3))
    n[..., 2] = np.abs(n[..., 2]) + 1.0
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    small = resized_normal_map(encode_normals(n), 16).astype(np.float64) / 127.5 - 1.0
    assert small.shape == (16, 16, 3)
    np.testing.assert_allclose(np.linalg.norm(small, axis=-1), 1.0, atol=0.02)
    flat = encode_normals(np.array([0.0, 0.0, 1.0]))
    np.testing.assert_array_equal(flat, [128, 128, 255])
