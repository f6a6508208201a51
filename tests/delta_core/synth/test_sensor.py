import numpy as np
import pytest

from delta_core.synth.sensor import ToFNoise, axial_sigma_m, ideal_depth, measure_depth

pytestmark = pytest.mark.unit


def _plane(z: float, theta_deg: float, shape=(300, 300, 1), seed=0, noise=None):
    z_m = np.full(shape, z)
    theta = np.full(shape, np.deg2rad(theta_deg))
    return measure_depth(z_m, theta, np.full(shape, 0.5), np.random.default_rng(seed),
                         noise or ToFNoise())


def _std(depth: np.ndarray) -> float:
    return float(depth[depth > 0].std())


def test_axial_noise_matches_the_model_and_grows_with_distance():
    stds = [_std(_plane(z, 0.0)) for z in (1.0, 2.0, 3.0, 4.0)]
    assert all(a < b for a, b in zip(stds, stds[1:], strict=False))
    for z, s in zip((1.0, 2.0, 3.0, 4.0), stds, strict=True):
        expected = np.sqrt(axial_sigma_m(z, 0.0) ** 2 + 1e-6 / 12)  # + quantisation
        assert s == pytest.approx(expected, rel=0.1)


def test_axial_noise_grows_with_incidence_angle():
    stds = [_std(_plane(2.0, a)) for a in (0.0, 40.0, 60.0, 70.0)]
    assert all(a < b for a, b in zip(stds, stds[1:], strict=False))


def test_no_return_at_grazing_angles_and_fading_before():
    assert not _plane(2.0, 86.0).any()
    fading = (_plane(2.0, 78.0) > 0).mean()
    assert 0.05 < fading < 0.9
    assert (_plane(2.0, 30.0) > 0).mean() > 0.99


def test_output_is_quantised_to_millimetres():
    depth = _plane(2.345678, 20.0).astype(np.float64)
    mm = depth * 1000.0
    assert np.allclose(mm, np.round(mm), atol=1e-3)


def test_random_dropouts_at_the_set_rate():
    noise = ToFNoise(dropout_rate=0.05)
    missing = (_plane(2.0, 0.0, noise=noise) == 0).mean()
    assert missing == pytest.approx(0.05, abs=0.01)


def test_mixed_pixels_at_depth_edges_lie_between_the_surfaces():
    z = np.empty((200, 200, 4))
    z[..., :2], z[..., 2:] = 1.5, 3.0
    noise = ToFNoise(dropout_rate=0.0)
    depth = measure_depth(z, np.zeros_like(z), np.full(z.shape, 0.5), np.random.default_rng(1),
                          noise)
    kept = depth[depth > 0]
    assert len(kept) / depth.size == pytest.approx(noise.flying_keep, abs=0.03)
    assert (kept > 1.6).all() and (kept < 2.9).all()  # in between, nearer the brighter one
    assert np.median(kept) < 2.25


def test_out_of_range_reads_zero():
    assert not _plane(5.0, 0.0).any()
    assert not _plane(0.3, 0.0).any()


def test_ideal_depth_is_exact_up_to_quantisation():
    z = np.array([[1.2344, np.inf], [4.6, 2.0]])
    assert np.allclose(ideal_depth(z), [[1.234, 0.0], [0.0, 2.0]], atol=1e-6)


def test_same_seed_same_noise():
    assert np.array_equal(_plane(2.0, 10.0, seed=3), _plane(2.0, 10.0, seed=3))
    assert not np.array_equal(_plane(2.0, 10.0, seed=3), _plane(2.0, 10.0, seed=4))


def test_weak_returns_from_dark_far_surfaces_drop_out():
    shape = (200, 200, 1)
    z, theta = np.full(shape, 4.2), np.zeros(shape)
    dark = measure_depth(z, theta, np.full(shape, 0.15), np.random.default_rng(0))
    bright = measure_depth(z, theta, np.full(shape, 0.9), np.random.default_rng(0))
    assert (dark == 0).mean() > 0.3
    assert (bright == 0).mean() < 0.01
