"""Shape and pose priors: finite, zero and minimal at their means; the committed CMU prior."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.io.model_file import load_pose_prior
from delta_core.model import joint_limit_residuals, pose_prior_residuals, shape_prior_residuals

from .conftest import toy_model

pytestmark = pytest.mark.unit


def test_shape_prior_is_squared_mahalanobis_minimal_at_zero(x64):
    beta = jnp.array([1.0, -2.0, 0.5])
    assert float(jnp.sum(shape_prior_residuals(beta) ** 2)) == pytest.approx(5.25)
    assert float(jnp.sum(shape_prior_residuals(jnp.zeros(3)) ** 2)) == 0.0


def _theta_at_mean(prior, n_joints):
    theta = jnp.zeros((n_joints, 3))
    return theta.at[jnp.asarray(prior.joint_index)].set(prior.mean.reshape(-1, 3))


def test_pose_prior_energy_is_zero_with_zero_gradient_at_the_mean(x64):
    prior = toy_model().pose_prior
    theta = _theta_at_mean(prior, 3)
    energy = lambda th: jnp.sum(pose_prior_residuals(prior, th) ** 2)  # noqa: E731
    assert float(energy(theta)) == pytest.approx(0.0, abs=1e-20)
    np.testing.assert_allclose(jax.grad(energy)(theta), 0.0, atol=1e-12)
    rng = np.random.default_rng(0)
    for _ in range(5):
        assert float(energy(theta + rng.normal(0, 0.1, theta.shape))) > 0.0


def test_pose_prior_ignores_the_root(x64):
    prior = toy_model().pose_prior
    theta = _theta_at_mean(prior, 3)
    moved = theta.at[0].set(jnp.array([1.0, 2.0, 3.0]))
    np.testing.assert_allclose(pose_prior_residuals(prior, moved),
                               pose_prior_residuals(prior, theta), atol=1e-12)


def test_joint_limits_are_zero_inside_and_grow_outside(x64):
    prior = toy_model().pose_prior
    theta = jnp.zeros((3, 3))
    np.testing.assert_allclose(joint_limit_residuals(prior, theta), 0.0)
    out = joint_limit_residuals(prior, theta.at[1, 0].set(1.5))
    assert float(jnp.abs(out).sum()) == pytest.approx(0.5)


def test_committed_cmu_prior_is_finite_positive_definite_and_minimal_at_mean():
    prior = load_pose_prior()
    d = prior.mean.shape[0]
    assert d == 3 * len(prior.joint_index) == 90 and 0 not in prior.joint_index
    chol = np.asarray(prior.precision_cholesky, np.float64)
    assert np.all(np.isfinite(chol)) and np.all(np.isfinite(np.asarray(prior.mean)))
    assert np.all(np.diag(chol) > 0) and np.allclose(np.triu(chol, 1), 0.0)
    assert np.all(np.asarray(prior.lower) < np.asarray(prior.mean))
    assert np.all(np.asarray(prior.mean) < np.asarray(prior.upper))
    theta = _theta_at_mean(prior, 31)
    e0 = float(jnp.sum(pose_prior_residuals(prior, theta) ** 2))
    e1 = float(jnp.sum(pose_prior_residuals(prior, theta.at[5].add(0.2)) ** 2))
    assert e0 < 1e-6 < e1
