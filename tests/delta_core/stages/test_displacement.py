import numpy as np
import pytest

from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.stages.displacement import (
    displacement_map,
    fill_charts,
    pad_charts,
    texel_medians,
    window_median,
)

pytestmark = pytest.mark.unit


def plane(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A flat 1 m square in z = 0 (normal +z) as an n x n grid; UVs = (x, y)."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    vertices = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1)
    i = np.arange(n - 1)
    a = (i[None, :] + n * i[:, None]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + n + 1], 1), np.stack([a, a + n + 1, a + n], 1)])
    return vertices, faces, vertices[:, :2].copy()


def bump(xy: np.ndarray) -> np.ndarray:
    """A 4 mm Gaussian bump of 8 cm radius at (0.4, 0.6) and a 2 mm dent at (0.7, 0.3)."""
    d1 = ((xy - [0.4, 0.6]) ** 2).sum(-1)
    d2 = ((xy - [0.7, 0.3]) ** 2).sum(-1)
    return 0.004 * np.exp(-0.5 * d1 / 0.08**2) - 0.002 * np.exp(-0.5 * d2 / 0.05**2)


def test_median_along_the_normal_recovers_a_known_bump():
    rng = np.random.default_rng(0)
    vertices, faces, uvs = plane(21)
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
    assert np.abs(d - truth).max() < 0.0006
    assert abs(d[np.unravel_index(np.argmax(truth), truth.shape)] - 0.004) < 0.0004
    assert stats["measured_share"] == 1.0 and stats["points_used"] < 0.96 * len(points)


def test_texel_medians_match_numpy():
    rng = np.random.default_rng(1)
    index = rng.integers(0, 7, 500)
    values = rng.normal(size=500)
    median, counts = texel_medians(index, values, 9)
    for k in range(7):
        assert median[k] == pytest.approx(np.median(values[index == k]))
        assert counts[k] == (index == k).sum()
    assert np.isnan(median[7:]).all() and (counts[7:] == 0).all()


def test_filling_and_padding_stay_inside_the_charts():
    uvs = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    texels = uv_atlas(uvs, np.array([[0, 1, 2]]), 16)
    values = np.full((16, 16), np.nan)
    values[15, 0], values[15, 10] = 1.0, 3.0  # two measured texels of the bottom row
    filled = fill_charts(values, texels.covered)
    assert np.isnan(filled[~texels.covered]).all()
    assert np.isfinite(filled[texels.covered]).all()
    row = filled[15, :11]
    assert np.all(np.diff(row) > 0) and 1.0 < row[5] < 3.0  # smooth between them
    assert np.all(np.abs(filled[texels.covered]) <= 3.0)
    padded = pad_charts(filled, texels.covered, 1)
    ring = ~texels.covered & np.isfinite(padded)
    assert ring.any() and np.isnan(padded[~texels.covered & ~ring]).all()
    no_data = fill_charts(np.full((16, 16), np.nan), texels.covered)
    assert np.allclose(no_data[texels.covered], 0.0)


def test_pooling_removes_a_lone_outlier_texel_and_keeps_holes_apart():
    values = np.full((12, 12), 0.001)
    values[5, 5] = 0.05  # one texel of a wild median
    values[:, 9:] = np.nan  # no data there
    pooled = window_median(values, 5)
    assert np.allclose(pooled[:, :8], 0.001)
    assert np.isfinite(pooled[:, 9:11]).all() and np.isnan(pooled[:, 11]).all()
    assert np.array_equal(window_median(values, 1), values, equal_nan=True)
