"""Shape and pose priors as whitened residuals: energy = sum of squares (squared Mahalanobis)."""

from __future__ import annotations

import jax
import jax.numpy as jnp

from delta_core.model.body import PosePrior


def shape_prior_residuals(beta: jax.Array) -> jax.Array:
    """Residuals (K,) of ``beta (K,)``: the shape dirs are scaled by their standard deviations,
    so the coefficients are already whitened."""
    return beta


def _pose_vector(prior: PosePrior, theta: jax.Array) -> jax.Array:
    return theta[jnp.asarray(prior.joint_index)].reshape(-1)


def pose_prior_residuals(prior: PosePrior, theta: jax.Array) -> jax.Array:
    """Whitened residuals (D,) ``L.T @ (x - mean)`` of the non-root joints of ``theta (J,3)``."""
    d = _pose_vector(prior, theta) - prior.mean.astype(theta.dtype)
    return prior.precision_cholesky.astype(theta.dtype).T @ d


def joint_limit_residuals(prior: PosePrior, theta: jax.Array) -> jax.Array:
    """Residuals (D,) radians by which ``theta (J,3)`` leaves ``[lower, upper]``; 0 inside."""
    x = _pose_vector(prior, theta)
    return jax.nn.relu(prior.lower - x) - jax.nn.relu(x - prior.upper)
