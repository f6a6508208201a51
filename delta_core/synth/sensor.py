"""Kinect v2 time-of-flight depth measurement: noise, missing returns, mixed pixels, quantisation.

The axial noise is the empirical Kinect v2 model of Fankhauser et al., "Kinect v2 for Mobile
Robot Navigation: Evaluation and Modeling", ICAR 2015 (eq. for sigma_z, indoor), which adapts
the structured-light model of Nguyen, Izadi, Lovell, "Modeling Kinect Sensor Noise for Improved
3D Reconstruction and Tracking", 3DIMPVT 2012:

    sigma_z(z, theta) = 1.5 - 0.5 z + 0.3 z^2 + 0.1 z^1.5 theta^2 / (pi/2 - theta)^2   [mm, z in m]

with ``theta`` the incidence angle between the ray and the surface normal. The other effects
follow the time-of-flight principle: surfaces seen at grazing angles return too little light
(no measurement, with a rising dropout probability before the hard limit), and so do dark or
far ones (weak amplitude); a pixel whose footprint straddles a depth edge integrates both
returns and reports an amplitude-weighted in-between depth (a "flying" pixel) unless the
driver's edge filter drops it; random isolated dropouts; the working range 0.5-4.5 m; the
driver's 1 mm integer output.

Pure numpy over per-pixel sub-samples of the ideal depth: ``(H, W, S)`` arrays, ``S`` rays per
pixel footprint (``S = 1`` gives no mixed pixels).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ToFNoise:
    """Parameters of the measurement model (angles in degrees, lengths in metres)."""

    grazing_deg: float = 85.0
    """Incidence angle beyond which no light returns."""
    fade_deg: float = 72.0
    """Incidence angle from which the dropout probability rises linearly to 1 at grazing."""
    dropout_rate: float = 0.003
    """Probability of a random isolated missing pixel."""
    edge_jump_m: float = 0.04
    """Spread of a pixel's sub-sample depths that makes it a mixed pixel."""
    flying_keep: float = 0.35
    """Fraction of mixed pixels that survive the driver's edge filter (the rest read 0)."""
    min_amplitude: float = 0.015
    """Return amplitude ``reflectance cos(theta) / z^2`` (z in m) below which the dropout
    probability rises linearly to 1 at 0 (dark, far or oblique surfaces)."""
    min_range_m: float = 0.5
    max_range_m: float = 4.5
    unit_m: float = 0.001
    """Output quantisation (the driver's integer millimetres)."""


def axial_sigma_m(z_m: np.ndarray, incidence_rad: np.ndarray) -> np.ndarray:
    """Axial standard deviation (metres) at depth ``z_m`` and incidence angle (radians).

    Fankhauser et al. 2015; the angle term is clipped at 89 degrees where it diverges.
    """
    z = np.asarray(z_m, dtype=np.float64)
    theta = np.clip(np.asarray(incidence_rad, dtype=np.float64), 0.0, np.deg2rad(89.0))
    sigma_mm = 1.5 - 0.5 * z + 0.3 * z**2 + 0.1 * z**1.5 * theta**2 / (np.pi / 2 - theta) ** 2
    return sigma_mm * 1e-3


def quantise(depth_m: np.ndarray, unit_m: float) -> np.ndarray:
    """Round to the sensor's output unit, float32 metres."""
    return (np.round(depth_m / unit_m) * unit_m).astype(np.float32)


def measure_depth(z_m: np.ndarray, incidence_rad: np.ndarray, reflectance: np.ndarray,
                  rng: np.random.Generator, noise: ToFNoise = ToFNoise()) -> np.ndarray:
    """One noisy depth image (H, W) float32 metres, 0 = no measurement.

    ``z_m`` (H, W, S) ideal depth along the optical axis of each sub-sample ray (``inf`` where
    the ray hits nothing), ``incidence_rad`` (H, W, S) the angle between ray and surface normal,
    ``reflectance`` (H, W, S) the surface albedo in [0, 1] (weights the returns of a mixed pixel
    together with ``cos(theta) / z^2``).
    """
    z = np.asarray(z_m, dtype=np.float64)
    theta = np.asarray(incidence_rad, dtype=np.float64)
    returns = np.isfinite(z) & (theta < np.deg2rad(noise.grazing_deg))
    safe_z = np.where(returns, z, 1.0)
    amplitude = np.where(returns, np.asarray(reflectance) * np.cos(theta) / safe_z**2, 0.0)
    weight_sum = amplitude.sum(axis=2)
    measured = weight_sum > 0
    with np.errstate(invalid="ignore", divide="ignore"):
        mixed_z = (amplitude * safe_z).sum(axis=2) / weight_sum
        mean_theta = np.nan_to_num((amplitude * theta).sum(axis=2) / weight_sum)
    spread = np.where(returns, z, -np.inf).max(axis=2) - np.where(returns, z, np.inf).min(axis=2)
    mixed = measured & (spread > noise.edge_jump_m)
    fade = np.clip((np.rad2deg(mean_theta) - noise.fade_deg)
                   / (noise.grazing_deg - noise.fade_deg), 0.0, 1.0)
    weak = np.clip(1.0 - weight_sum / (returns.sum(axis=2) * noise.min_amplitude + 1e-12),
                   0.0, 1.0)
    measured &= rng.random(measured.shape) >= np.maximum(fade, weak)
    measured &= ~mixed | (rng.random(mixed.shape) < noise.flying_keep)
    measured &= rng.random(measured.shape) >= noise.dropout_rate
    depth = np.where(measured, mixed_z, 0.0)
    depth = depth + rng.standard_normal(depth.shape) * axial_sigma_m(depth, mean_theta)
    in_range = (depth >= noise.min_range_m) & (depth <= noise.max_range_m)
    return quantise(np.where(measured & in_range, depth, 0.0), noise.unit_m)


def ideal_depth(z_m: np.ndarray, noise: ToFNoise = ToFNoise()) -> np.ndarray:
    """The clean measurement (H, W) float32 metres: the centre ray's depth, within range,
    quantised; ``z_m`` (H, W) (``inf`` = no hit)."""
    z = np.asarray(z_m, dtype=np.float64)
    in_range = np.isfinite(z) & (z >= noise.min_range_m) & (z <= noise.max_range_m)
    return quantise(np.where(in_range, z, 0.0), noise.unit_m)
