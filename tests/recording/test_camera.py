"""Intrinsics: the distortion flag and the camera of a downsampled image."""

import dataclasses

import numpy as np
import pytest
from delta_recording import Intrinsics

pytestmark = pytest.mark.unit

KINECT = Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5)


def pixel(intr, point):
    return np.array([intr.fx * point[0] / point[2] + intr.cx,
                     intr.fy * point[1] / point[2] + intr.cy])


def test_downsampled_keeps_pixel_centres():
    half = KINECT.downsampled(2)
    assert (half.fx, half.fy, half.cx, half.cy) == (182.75, 182.75, 127.5, 105.5)
    # the centre of a 512x424 image is the centre of its 256x212 half
    assert (half.cx, half.cy) == ((256 - 1) / 2, (212 - 1) / 2)
    for point in ([0.3, -0.2, 2.0], [-1.0, 0.7, 3.5]):
        u = pixel(KINECT, point)  # full-resolution pixel; its block's centre in the half image
        np.testing.assert_allclose(pixel(half, point), (u + 0.5) / 2 - 0.5)
    assert KINECT.downsampled(1) == KINECT


def test_downsampled_keeps_the_distortion():
    lens = Intrinsics(365.5, 365.5, 255.5, 211.5, k1=0.09, k2=-0.27, p1=0.001, p2=-0.0008,
                      k3=0.09)
    quarter = lens.downsampled(4)
    assert quarter.distorted and (quarter.k1, quarter.k2, quarter.p1, quarter.p2, quarter.k3) \
        == (lens.k1, lens.k2, lens.p1, lens.p2, lens.k3)
    assert quarter.fx == pytest.approx(91.375)


def test_distorted_is_any_non_zero_coefficient():
    assert not KINECT.distorted
    for name in ("k1", "k2", "p1", "p2", "k3"):
        assert dataclasses.replace(KINECT, **{name: 1e-6}).distorted


def test_intrinsics_are_frozen_values():
    with pytest.raises(dataclasses.FrozenInstanceError):
        KINECT.fx = 1.0  # type: ignore[misc]
    assert Intrinsics(365.5, 365.5, 255.5, 211.5) == KINECT
