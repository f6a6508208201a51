"""E_vel (paper Eq. 5): smooth pose changes inside an interval."""

from __future__ import annotations

import jax


def velocity_residuals(theta: jax.Array) -> jax.Array:
    """``2θⁱ − θⁱ⁻¹ − θⁱ⁺¹`` for the inner frames of an interval.

    theta: (T, ...) per-frame parameters, T >= 3 -> (T-2, ...) residuals.
    """
    return 2.0 * theta[1:-1] - theta[:-2] - theta[2:]
