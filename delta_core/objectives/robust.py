"""Robust penalties written as residuals for least squares."""

from __future__ import annotations

import jax


def geman_mcclure_residual(r: jax.Array, sigma: float | jax.Array) -> jax.Array:
    """Residual ``f`` with ``f² = σ² r² / (r² + σ²)``: Geman–McClure scaled so ``f ≈ r`` for
    ``|r| ≪ σ`` and ``|f| → σ`` for outliers. ``r`` and ``sigma`` in the same unit (metres)."""
    return sigma * r * jax.lax.rsqrt(r * r + sigma * sigma)
