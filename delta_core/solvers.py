"""Nonlinear least squares behind one small interface.

Every solver call of the fitting stages goes through :func:`least_squares`, so the backend
can be replaced here alone (optimistix would fit the same signature). Dense problems use
jaxopt's Levenberg–Marquardt with a materialised Jacobian. Large ones (free-form meshes) use
our matrix-free Levenberg–Marquardt below: jaxopt's matrix-free variant re-linearises the
residuals in every conjugate-gradient product, evaluates both branches of its accept/reject
step and has no preconditioner, which made stage 2's alignment solves 2–4× slower at equal
cost. Parameters are any pytree of arrays; they are flattened for the backend.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
from jax.flatten_util import ravel_pytree

Params = Any
ResidualFn = Callable[[Params, Any], jax.Array]
#: Optional Jacobian of the residuals with respect to the *flattened* parameters:
#: ``jac_fn(flat_params (n,), args) -> (m, n)``. Default: forward-mode autodiff.
JacobianFn = Callable[[jax.Array, Any], jax.Array]
#: Optional (approximate) diagonal of JᵀJ for the matrix-free solver's Jacobi preconditioner:
#: ``precondition_fn(flat_params (n,), args) -> (n,)``, non-negative.
DiagonalFn = Callable[[jax.Array, Any], jax.Array]
#: Optional normal equations of the residuals at the *flattened* parameters, for problems
#: whose Jacobian has a structure (blocks) that makes JᵀJ cheaper to assemble than to
#: multiply out: ``normal_fn(flat_params (n,), args) -> (cost (), JᵀJ (n,n), Jᵀr (n,))``.
NormalFn = Callable[[jax.Array, Any], tuple[jax.Array, jax.Array, jax.Array]]


@dataclass(frozen=True)
class LeastSquaresSettings:
    """Solver settings (hashable, so they can be static under ``jit``)."""

    max_iter: int = 20
    tol: float = 1e-6          # stop when the gradient's L2 norm is below this
    damping: float = 1e-3      # initial LM damping, relative to max(diag(JᵀJ))
    #: Matrix-free steps: (JᵀJ + λI)δ = −Jᵀr by (Jacobi-preconditioned) conjugate gradients
    #: on Jacobian-vector products, for problems with many parameters (e.g. free-form
    #: meshes); ``jac_fn`` unused.
    matrix_free: bool = False
    cg_iterations: int = 50    # most conjugate-gradient iterations per step when matrix-free
    cg_tol: float = 1e-3       # ... stopping at this residual, relative to the right-hand side


class Solution(NamedTuple):
    params: Params             # same pytree structure as the initial parameters
    cost: jax.Array            # 0.5 * sum(residuals²) at ``params``
    iterations: jax.Array      # LM iterations taken
    gradient_norm: jax.Array   # ‖Jᵀr‖ at ``params``


def least_squares(residual_fn: ResidualFn, params0: Params, args: Any = None, *,
                  settings: LeastSquaresSettings = LeastSquaresSettings(),
                  jac_fn: JacobianFn | None = None,
                  precondition_fn: DiagonalFn | None = None,
                  normal_fn: NormalFn | None = None) -> Solution:
    """Minimise ``0.5 * ||residual_fn(params, args)||²`` from ``params0``.

    Jit-compatible: call it inside ``jax.jit`` with ``settings`` static. Failures do not raise;
    the caller reads ``cost`` and ``gradient_norm``. ``jac_fn`` serves the dense solver,
    ``precondition_fn`` the matrix-free one; ``normal_fn`` (dense problems) replaces the
    Jacobian: the steps solve its normal equations (:func:`_normal_lm`).
    """
    import jaxopt  # imported here: the one place that knows the backend

    flat0, unravel = ravel_pytree(params0)

    def flat_residuals(flat: jax.Array, args: Any) -> jax.Array:
        return residual_fn(unravel(flat), args)

    if settings.matrix_free:
        flat, cost, iterations, grad_norm = _matrix_free_lm(flat_residuals, flat0, args,
                                                            settings, precondition_fn)
        return Solution(unravel(flat), cost, iterations, grad_norm)

    if normal_fn is not None:
        flat, cost, iterations, grad_norm = _normal_lm(flat_residuals, normal_fn, flat0, args,
                                                       settings)
        return Solution(unravel(flat), cost, iterations, grad_norm)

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


def _normal_lm(fun: Callable[[jax.Array, Any], jax.Array], normal_fn: NormalFn,
               x0: jax.Array, args: Any, s: LeastSquaresSettings
               ) -> tuple[jax.Array, jax.Array, jax.Array, jax.Array]:
    """Levenberg–Marquardt on the caller's normal equations (JᵀJ, Jᵀr).

    The same iteration as jaxopt's dense solver (damping λI from ``damping · max diag(JᵀJ)``,
    Nielsen's update, stop at ``max_iter`` or ‖Jᵀr‖ ≤ ``tol``), but a rejected step costs one
    residual evaluation: the normal equations are assembled again only where a step is
    accepted (``lax.cond``), and the Jacobian itself is never held. Returns (x, cost,
    iterations, ‖Jᵀr‖ at x)."""
    dtype = x0.dtype
    eye = jnp.eye(x0.size, dtype=dtype)

    def cost_of(x):
        r = fun(x, args)
        return 0.5 * jnp.sum(r * r)

    def step(state):
        x, f, h, g, lam, nu, it = state
        factor = jax.scipy.linalg.cho_factor(h + lam * eye)
        delta = jax.scipy.linalg.cho_solve(factor, -g)
        predicted = -(jnp.vdot(g, delta) + 0.5 * jnp.vdot(delta, h @ delta))
        x_new = x + delta
        f_new = cost_of(x_new)
        rho = (f - f_new) / jnp.where(predicted > 0, predicted, jnp.inf)
        ok = (rho > 0) & jnp.isfinite(f_new) & jnp.all(jnp.isfinite(delta))
        f, h, g = jax.lax.cond(ok, lambda: normal_fn(x_new, args), lambda: (f, h, g))
        x = jnp.where(ok, x_new, x)
        lam = jnp.where(ok, lam * jnp.maximum(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3),
                        lam * nu)
        nu = jnp.where(ok, 2.0, 2.0 * nu)
        return x, f.astype(dtype), h, g, lam, nu, it + 1

    def running(state):
        return (state[6] < s.max_iter) & (jnp.linalg.norm(state[3]) > s.tol)

    f0, h0, g0 = normal_fn(x0, args)
    lam0 = (s.damping * jnp.max(jnp.diag(h0))).astype(dtype)
    state = (x0, f0.astype(dtype), h0, g0, lam0, jnp.asarray(2.0, dtype), jnp.asarray(0))
    x, f, _, g, _, _, it = jax.lax.while_loop(running, step, state)
    return x, f, it, jnp.linalg.norm(g)


def _matrix_free_lm(fun: Callable[[jax.Array, Any], jax.Array], x0: jax.Array, args: Any,
                    s: LeastSquaresSettings, diagonal: DiagonalFn | None
                    ) -> tuple[jax.Array, jax.Array, jax.Array, jax.Array]:
    """Levenberg–Marquardt with matrix-free, Jacobi-preconditioned CG steps.

    Each iteration linearises the residuals once (``jax.linearize``) and reuses that
    linearisation for every product of the step's CG solve, and evaluates only the
    candidate's residuals for the gain ratio; damping λI with Nielsen's update (jaxopt's
    rule). Returns (x, cost, iterations, ‖Jᵀr‖ at x)."""
    def residuals(x):
        return fun(x, args)

    def cost_of(r):
        return 0.5 * jnp.sum(r * r)

    def gradient(x):
        r, vjp = jax.vjp(residuals, x)
        return vjp(r)[0]

    def linearised(x):
        r, lin = jax.linearize(residuals, x)
        return r, lin, jax.linear_transpose(lin, x)

    def jtj_diagonal(x, linear=None):
        """diag(JᵀJ) at x: the caller's, else Hutchinson's E[z ⊙ JᵀJz] from 4 ±1 probes
        (on ``linear``, the step's (lin, lin_t), when given)."""
        if diagonal is not None:
            return diagonal(x, args)
        lin, lin_t = linear if linear is not None else linearised(x)[1:]
        z = jax.random.rademacher(jax.random.PRNGKey(0), (4, x.size), x.dtype)
        return jnp.abs(jnp.mean(jax.vmap(lambda v: v * lin_t(lin(v))[0])(z), 0))

    def step(state):
        x, f, lam, nu, it, _, delta0 = state
        r, lin, lin_t = linearised(x)
        g = lin_t(r)[0]
        pre = 1.0 / (jtj_diagonal(x, (lin, lin_t)) + lam)
        delta, _ = jax.scipy.sparse.linalg.cg(
            lambda v: lin_t(lin(v))[0] + lam * v, -g, x0=delta0, tol=s.cg_tol,
            maxiter=s.cg_iterations, M=lambda v: pre * v)
        jd = lin(delta)
        predicted = -(jnp.vdot(g, delta) + 0.5 * jnp.vdot(jd, jd))
        f_new = cost_of(residuals(x + delta))
        rho = (f - f_new) / jnp.where(predicted > 0, predicted, jnp.inf)
        ok = (rho > 0) & jnp.isfinite(f_new)
        x = jnp.where(ok, x + delta, x)
        lam = jnp.where(ok, lam * jnp.maximum(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3),
                        lam * nu)
        nu = jnp.where(ok, 2.0, 2.0 * nu)
        return (x, jnp.where(ok, f_new, f), lam, nu, it + 1, jnp.linalg.norm(g),
                jnp.where(ok, delta, jnp.zeros_like(delta)))

    def running(state):
        return (state[4] < s.max_iter) & (state[5] > s.tol)

    dtype = x0.dtype
    lam0 = s.damping * jnp.max(jtj_diagonal(x0))
    state = (x0, cost_of(residuals(x0)), lam0.astype(dtype), jnp.asarray(2.0, dtype),
             jnp.asarray(0), jnp.asarray(jnp.inf, dtype), jnp.zeros_like(x0))
    x, f, _, _, it, _, _ = jax.lax.while_loop(running, step, state)
    return x, f, it, jnp.linalg.norm(gradient(x))


def solution_cost(residual_fn: ResidualFn, params: Params, args: Any = None) -> jax.Array:
    """``0.5 * sum(residuals²)`` at ``params``: the objective the solver minimises."""
    r = residual_fn(params, args)
    return 0.5 * jnp.sum(r * r)
