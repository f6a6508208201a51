"""Nonlinear least squares behind one small interface.

Every solver call of the fitting stages goes through :func:`least_squares`, so the backend
(jaxopt's Levenberg–Marquardt today; optimistix would fit the same signature) can be replaced
here alone. Parameters are any pytree of arrays; they are flattened for the backend.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
from jax.flatten_util import ravel_pytree

Params = Any
ResidualFn = Callable[[Params, Any], jax.Array]
#: Optional Jacobian of the residuals with respect to the *flattened* parameters:
#: ``jac_fn(flat_params (n,), args) -> (m, n)``. Default: forward-mode autodiff.
JacobianFn = Callable[[jax.Array, Any], jax.Array]


@dataclass(frozen=True)
class LeastSquaresSettings:
    """Solver settings (hashable, so they can be static under ``jit``)."""

    max_iter: int = 20
    tol: float = 1e-6          # stop when the gradient's L2 norm is below this
    damping: float = 1e-3      # initial LM damping, relative to max(diag(JᵀJ))
    #: Matrix-free steps: (JᵀJ + λI)δ = Jᵀr by conjugate gradients on Jacobian-vector
    #: products, for problems with many parameters (e.g. free-form meshes); ``jac_fn`` unused.
    matrix_free: bool = False
    cg_iterations: int = 50    # conjugate-gradient iterations per step when matrix-free


class Solution(NamedTuple):
    params: Params             # same pytree structure as the initial parameters
    cost: jax.Array            # 0.5 * sum(residuals²) at ``params``
    iterations: jax.Array      # LM iterations taken
    gradient_norm: jax.Array   # ‖Jᵀr‖ at ``params``


def least_squares(residual_fn: ResidualFn, params0: Params, args: Any = None, *,
                  settings: LeastSquaresSettings = LeastSquaresSettings(),
                  jac_fn: JacobianFn | None = None) -> Solution:
    """Minimise ``0.5 * ||residual_fn(params, args)||²`` from ``params0``.

    Jit-compatible: call it inside ``jax.jit`` with ``settings`` static. Failures do not raise;
    the caller reads ``cost`` and ``gradient_norm``.
    """
    import jaxopt  # imported here: the one place that knows the backend

    flat0, unravel = ravel_pytree(params0)

    def flat_residuals(flat: jax.Array, args: Any) -> jax.Array:
        return residual_fn(unravel(flat), args)

    if settings.matrix_free:
        cg = partial(jaxopt.linear_solve.solve_cg, maxiter=settings.cg_iterations)
        solver = jaxopt.LevenbergMarquardt(
            residual_fun=flat_residuals, materialize_jac=False, solver=cg,
            maxiter=settings.max_iter, tol=settings.tol, damping_parameter=settings.damping,
            implicit_diff=False, jit=True)
        # jaxopt 0.8.5 takes diag(JᵀJ), for the initial damping only, by one JᵀJ product per
        # unit vector (an n×n identity: impossible for large n); estimate it from a few random
        # ±1 probes instead (Hutchinson: E[z ⊙ JᵀJz] = diag(JᵀJ)).
        def jtj_diag(params, *a, **kw):
            z = jax.random.rademacher(jax.random.PRNGKey(0), (4, params.size), params.dtype)
            return jnp.mean(jax.vmap(lambda v: v * solver._jtj_op(params, v, *a, **kw))(z), 0)

        solver._jtj_diag_op = jtj_diag
        flat, state = solver.run(flat0, args)
        return Solution(unravel(flat), state.value, state.iter_num, state.error)

    if jac_fn is None:
        def jac_fn(flat: jax.Array, args: Any) -> jax.Array:
            return jax.jacfwd(flat_residuals)(flat, args)

    solver = jaxopt.LevenbergMarquardt(
        residual_fun=flat_residuals, jac_fun=jac_fn, materialize_jac=True,
        solver="cholesky", maxiter=settings.max_iter, tol=settings.tol,
        damping_parameter=settings.damping, implicit_diff=False, jit=True)
    # jaxopt 0.8.5 ignores ``jac_fun`` when ``materialize_jac=True`` (it always builds its own
    # jacfwd in ``__post_init__``); set the attribute it reads so a structured Jacobian is used.
    solver._jac_fun = jac_fn
    flat, state = solver.run(flat0, args)
    return Solution(unravel(flat), state.value, state.iter_num, state.error)


def solution_cost(residual_fn: ResidualFn, params: Params, args: Any = None) -> jax.Array:
    """``0.5 * sum(residuals²)`` at ``params``: the objective the solver minimises."""
    r = residual_fn(params, args)
    return 0.5 * jnp.sum(r * r)
