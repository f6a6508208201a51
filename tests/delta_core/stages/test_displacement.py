import numpy as np
import pytest

from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.stages.displacement import (
    agreement,
    displacement_map,
    garrote,
    pad_charts,
    pooled_offsets,
)
from tests.delta_core.conftest import uv_plane

pytestmark = pytest.mark.unit


def bump(xy: np.ndarray) -> np.ndarray:
    """A 4 mm Gaussian bump of 8 cm radius at (0.4, 0.6) and a 2 mm dent at (0.7, 0.3)."""
    d1 = ((xy - [0.4, 0.6]) ** 2).sum(-1)
    d2 = ((xy - [0.7, 0.3]) ** 2).sum(-1)
    return 0.004 * np.exp(-0.5 * d1 / 0.08**2) - 0.002 * np.exp(-0.5 * d2 / 0.05**2)


def test_median_along_the_normal_recovers_a_known_bump():
    rng = np.random.default_rng(0)
    vertices, faces, uvs = uv_plane(21)
    size = 64
    xy = rng.uniform(0, 1, size=(400_000, 2))
    noise = rng.normal(0, 0.001, len(xy))
    noise[rng.random(len(xy)) < 0.05] = 0.2  # outliers far off the surface: ignored
    points = np.concatenate([xy, (bump(xy) + noise)[:, None]], axis=1)
    atlas = uv_atlas(uvs, faces, size)
    d, stats = displacement_map(points, vertices, faces, uvs, faces, atlas)
    assert d.shape == (size, size) and d.dtype == np.float32
    centres = (np.arange(size) + 0.5) / size
    u, v = np.meshgrid(centres, 1.0 - centres)  # row 0 = v 1
    truth = bump(np.stack([u, v], -1))
    error = np.abs(d - truth)
    # detail below the threshold (~4.6 standard errors: 0.5 mm here) is given up for noise
    assert error.max() < 0.0008 and np.sqrt(np.mean(error**2)) < 0.0002
    assert np.abs(d[np.abs(truth) < 1e-6]).max() < 1e-4  # flat where the surface is
    assert abs(d[np.unravel_index(np.argmax(truth), truth.shape)] - 0.004) < 0.0004
    assert stats["measured_share"] == 1.0 and stats["points_used"] < 0.96 * len(points)

    # scaled by the shaped share: none where it is 0 (the plane's right half), as is where 1
    share = (vertices[:, 0] < 0.5 - 1e-9).astype(float)
    confined, _ = displacement_map(points, vertices, faces, uvs, faces, atlas, share=share)
    assert np.abs(d[:, u[0] > 0.5]).max() > 1e-3 and np.abs(confined[:, u[0] > 0.5]).max() == 0
    left = u[0] < 0.45
    np.testing.assert_allclose(confined[:, left], d[:, left], atol=1e-7)

    # with a floor: every offset shrunk towards 0 by it, the bump's top kept, its foot gone
    floored, stats = displacement_map(points, vertices, faces, uvs, faces, atlas, floor_m=0.001)
    inside = atlas.covered
    np.testing.assert_allclose(floored[inside],
                               np.sign(d[inside]) * np.maximum(np.abs(d[inside]) - 0.001, 0),
                               atol=1e-7)
    assert abs(floored[np.unravel_index(np.argmax(truth), truth.shape)] - 0.003) < 0.0004
    assert (floored[np.abs(truth) < 0.0008] == 0).all()
    assert stats["displaced_share"] < np.mean(d[inside] != 0)


def test_noise_alone_gives_no_displacement_and_sparse_data_pools_wider():
    # a flat surface seen through 2 mm noise, ~2 points per texel: nothing to find
    rng = np.random.default_rng(2)
    vertices, faces, uvs = uv_plane(21)
    xy = rng.uniform(0, 1, size=(8_000, 2))
    points = np.c_[xy, rng.normal(0, 0.002, len(xy))]
    atlas = uv_atlas(uvs, faces, 64)
    d, stats = displacement_map(points, vertices, faces, uvs, faces, atlas)
    assert np.abs(d[atlas.covered]).max() < 1e-4  # the plain texel median: ~2 mm
    assert stats["single_texel_share"] == 0.0
    assert stats["offset_spread_mm"] == pytest.approx(2.0, rel=0.15)


def test_pooling_picks_the_finest_scale_with_enough_points():
    inside = np.ones((32, 32), bool)
    texel = np.concatenate([np.repeat(np.arange(16), 40),          # dense: 40 per texel
                            np.arange(16 * 32, 32 * 32)])          # sparse: one per texel
    offsets = np.where(texel < 16, 0.001, -0.002).astype(float)
    mean, n, spread, scale = pooled_offsets(texel, offsets, inside, min_points=16)
    assert (scale.ravel()[:16] == 0).all() and np.allclose(mean.ravel()[:16], 0.001)
    assert (scale[16:] > 0).all() and (n[20:30, 2:30] >= 16).all()  # away from the border
    assert np.allclose(mean[24:, :], -0.002, atol=1e-5)  # far from the dense row


def test_garrote_keeps_large_values_nearly_unbiased_and_zeroes_noise():
    errors = np.full(4, 0.001)
    lam = 0.001 * np.sqrt(2 * np.log(1000))  # 3.7 mm
    out = garrote(np.array([0.0005, -0.003, 0.02, -0.02]), errors, 1000)
    assert out[0] == 0.0 and out[1] == 0.0  # below the threshold
    assert out[2] == pytest.approx(0.02 - lam**2 / 0.02) and out[3] == -out[2]
    assert abs(out[2] - 0.02) < 0.1 * 0.02


def test_padding_stays_near_the_charts():
    uvs = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    texels = uv_atlas(uvs, np.array([[0, 1, 2]]), 16)
    values = np.where(texels.covered, 1.0, np.nan)
    padded = pad_charts(values, texels.covered, 1)
    ring = ~texels.covered & np.isfinite(padded)
    assert ring.any() and np.allclose(padded[ring], 1.0)
    assert np.isnan(padded[~texels.covered & ~ring]).all()


def test_what_only_some_frames_show_is_dropped_by_the_split_half_agreement():
    """A bump every frame sees is kept; a 3 mm shift of one patch in the odd frames only (a
    bias of some frames' alignments) is dropped when the frames are known, not otherwise."""
    rng = np.random.default_rng(4)
    vertices, faces, uvs = uv_plane(21)
    size = 64
    xy = rng.uniform(0, 1, size=(400_000, 2))
    even = rng.random(len(xy)) < 0.5
    biased = ~even & (np.abs(xy - [0.7, 0.7]).max(1) < 0.1)
    z = 0.004 * np.exp(-0.5 * ((xy - [0.3, 0.3]) ** 2).sum(-1) / 0.08**2) + 0.003 * biased
    points = np.c_[xy, z + rng.normal(0, 0.001, len(xy))]
    atlas = uv_atlas(uvs, faces, size)
    alone, _ = displacement_map(points, vertices, faces, uvs, faces, atlas)
    split, stats = displacement_map(points, vertices, faces, uvs, faces, atlas, even=even)
    centres = (np.arange(size) + 0.5) / size
    u, v = np.meshgrid(centres, 1.0 - centres)
    patch = (np.abs(u - 0.7) < 0.08) & (np.abs(v - 0.7) < 0.08)
    peak = (np.abs(u - 0.3) < 0.02) & (np.abs(v - 0.3) < 0.02)
    assert alone[patch].mean() > 0.001                   # half the frames' shift, kept
    assert np.abs(split[patch]).max() == 0.0
    assert np.abs(split[peak] - 0.004).max() < 0.0008    # the bump, kept
    assert 0.0 < stats["displaced_share"] < 0.5


def test_agreement_keeps_the_smaller_of_two_offsets_of_one_sign():
    a = np.array([0.002, 0.001, -0.003, 0.002, 0.0, np.nan])
    b = np.array([0.001, 0.004, -0.001, -0.002, 0.001, 0.001])
    np.testing.assert_array_equal(agreement(a, b), [0.001, 0.001, -0.001, 0.0, 0.0, np.nan])
