"""Robust penalties written as residuals for least squares."""

from __future__ import annotations

import jax
import jax.numpy as jnp


def geman_mcclure_residual(r: jax.Array, sigma: float | jax.Array) -> jax.Array:
    """Residual ``f`` with ``f² = σ² r² / (r² + σ²)``: Geman–McClure scaled so ``f ≈ r`` for
    ``|r| ≪ σ`` and ``|f| → σ`` for outliers. ``r`` and ``sigma`` in the same unit (metres)."""
    return sigma * r * jax.lax.rsqrt(r * r + sigma * sigma)


def geman_mcclure(r: jax.Array, sigma: float | jax.Array) -> jax.Array:
    """The penalty ``ρ(r) = r² / (r² + σ²)`` itself (dimensionless, in [0, 1))."""
    return r * r / (r * r + sigma * sigma)


def squared(f: jax.Array) -> jax.Array:
    return jnp.sum(f * f)
