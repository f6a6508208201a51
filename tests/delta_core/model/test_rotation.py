"""Rodrigues' formula: agreement with scipy, orthonormality, finite derivatives at zero."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from delta_core.model import axis_angle_to_matrix

pytestmark = pytest.mark.unit

vectors = st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3)


@settings(max_examples=40, deadline=None)
@given(vectors)
def test_matches_scipy_and_is_a_rotation(v):
    with jax.enable_x64(True):
        r = np.asarray(axis_angle_to_matrix(jnp.asarray(v, jnp.float64)))
    np.testing.assert_allclose(r, Rotation.from_rotvec(np.array(v)).as_matrix(), atol=1e-9)
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-9)


def test_derivatives_at_zero_are_finite_and_give_the_hat_map(x64):
    jac = jax.jacfwd(axis_angle_to_matrix)(jnp.zeros(3))
    hess = jax.jacfwd(jax.jacrev(lambda a: axis_angle_to_matrix(a).sum()))(jnp.zeros(3))
    assert np.all(np.isfinite(jac)) and np.all(np.isfinite(hess))
    hat_x = np.array([[0, 0, 0], [0, 0, -1], [0, 1, 0]])
    np.testing.assert_allclose(jac[..., 0], hat_x, atol=1e-12)


def test_small_angle_branch_is_continuous(x64):
    a = jnp.array([1e-4, -2e-5, 3e-5])
    r_small = axis_angle_to_matrix(a)
    np.testing.assert_allclose(r_small, Rotation.from_rotvec(np.array(a)).as_matrix(),
                               atol=1e-15)
