"""Frame conversion: depth units, colour layouts, fields of view, time stamps and pairing."""

import math

import numpy as np
import pytest
from delta_capture.frames import (
    Clock,
    bgrx_to_rgb,
    intrinsics_from_fov,
    millimetres_to_raw,
    openni_depth,
    openni_rgb,
    pair_by_timestamp,
)
from hypothesis import given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.unit


def test_openni_depth_keeps_raw_units_and_skips_row_padding():
    rng = np.random.default_rng(0)
    depth = rng.integers(0, 9000, (4, 5), dtype=np.uint16)
    stride = 5 * 2 + 6  # padded rows
    rows = np.zeros((4, stride), np.uint8)
    rows[:, :10] = depth.astype("<u2").view(np.uint8).reshape(4, 10)
    raw, unit = openni_depth(rows.tobytes(), 5, 4, stride, 100)
    assert unit == 0.001 and raw.dtype == np.uint16
    np.testing.assert_array_equal(raw, depth)
    _, unit = openni_depth(rows.tobytes(), 5, 4, stride, 101)
    assert unit == 0.0001
    with pytest.raises(ValueError, match="pixel format"):
        openni_depth(rows.tobytes(), 5, 4, stride, 200)


def test_openni_rgb_reads_packed_triplets():
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    rows = np.zeros((2, 12), np.uint8)
    rows[:, :9] = rgb.reshape(2, 9)
    np.testing.assert_array_equal(openni_rgb(rows.tobytes(), 3, 2, 12), rgb)


def test_millimetres_to_raw_rounds_and_marks_invalid_as_zero():
    mm = np.array([[0.0, 1499.6, np.nan], [np.inf, -3.0, 70000.0]], np.float32)
    np.testing.assert_array_equal(millimetres_to_raw(mm), [[0, 1500, 0], [0, 0, 0]])
    np.testing.assert_array_equal(millimetres_to_raw(np.array([1234.56]), unit_m=0.0001),
                                  [12346])


def test_bgrx_to_rgb_from_bytes_and_from_packed_words():
    bgrx = np.array([[[10, 20, 30, 0], [1, 2, 3, 255]]], np.uint8)
    np.testing.assert_array_equal(bgrx_to_rgb(bgrx), [[[30, 20, 10], [3, 2, 1]]])
    words = bgrx.reshape(1, 8).view(np.uint32)
    np.testing.assert_array_equal(bgrx_to_rgb(words), [[[30, 20, 10], [3, 2, 1]]])


def test_intrinsics_from_fov_reprojects_the_image_edge_at_half_the_fov():
    intr = intrinsics_from_fov(640, 480, math.radians(58.5), math.radians(45.6))
    assert intr.cx == 319.5 and intr.cy == 239.5
    assert math.degrees(2 * math.atan(320 / intr.fx)) == pytest.approx(58.5)
    assert math.degrees(2 * math.atan(240 / intr.fy)) == pytest.approx(45.6)
    assert intr.fx == pytest.approx(571, abs=1)


def test_clock_counts_from_the_first_stamp_in_ms():
    clock = Clock(units_ms=0.001)  # microseconds
    assert [clock(s) for s in (5_000_000, 5_033_000, 5_066_500)] == [0.0, 33.0, 66.5]


def test_pairing_picks_the_nearest_colour_and_drops_lonely_depth():
    depth = [0.0, 33.3, 66.7, 100.0, 133.3]
    color = [4.0, 30.0, 70.0, 160.0]
    assert pair_by_timestamp(depth, color, max_gap_ms=16.0) == [(0, 0), (1, 1), (2, 2)]
    assert pair_by_timestamp(depth, color, max_gap_ms=40.0) == [(0, 0), (1, 1), (2, 2),
                                                                 (3, 2), (4, 3)]
    assert pair_by_timestamp(depth, [], max_gap_ms=40.0) == []


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 5000), min_size=1, max_size=40),
       st.lists(st.floats(0, 5000), min_size=1, max_size=40), st.floats(1, 200))
def test_pairing_matches_brute_force_nearest(depth, color, gap):
    depth, color = sorted(depth), sorted(color)
    pairs = pair_by_timestamp(depth, color, gap)
    expected = []
    for i, t in enumerate(depth):
        best = min(abs(c - t) for c in color)
        if best <= gap:
            expected.append(i)
    assert [i for i, _ in pairs] == expected
    for i, j in pairs:
        assert abs(color[j] - depth[i]) == min(abs(c - depth[i]) for c in color)
