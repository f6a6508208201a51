import jax
import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.solvers import LeastSquaresSettings, least_squares

pytestmark = pytest.mark.unit


def rosenbrock(p, args):
    a, b = args
    return jnp.stack([a - p["x"], jnp.sqrt(b) * (p["y"] - p["x"] ** 2)])


def test_rosenbrock_converges_with_pytree_params():
    sol = least_squares(rosenbrock, {"x": jnp.array(-1.2), "y": jnp.array(1.0)}, (1.0, 100.0),
                        settings=LeastSquaresSettings(max_iter=200, tol=1e-10))
    np.testing.assert_allclose([sol.params["x"], sol.params["y"]], [1.0, 1.0], atol=1e-4)
    assert float(sol.cost) < 1e-8


def test_custom_jacobian_is_used_and_agrees():
    calls = []

    def jac(flat, args):
        calls.append(1)
        return jax.jacfwd(lambda f: rosenbrock({"x": f[0], "y": f[1]}, args))(flat)

    sol = least_squares(rosenbrock, {"x": jnp.array(-1.2), "y": jnp.array(1.0)}, (1.0, 100.0),
                        settings=LeastSquaresSettings(max_iter=200, tol=1e-10), jac_fn=jac)
    assert calls  # traced at least once
    np.testing.assert_allclose(float(sol.params["x"]), 1.0, atol=1e-4)


def _normal_equations(flat, args):
    r = rosenbrock({"x": flat[0], "y": flat[1]}, args)
    j = jax.jacfwd(lambda f: rosenbrock({"x": f[0], "y": f[1]}, args))(flat)
    return 0.5 * jnp.sum(r * r), j.T @ j, j.T @ r


def test_normal_equations_steps_take_the_dense_solvers_path():
    """Steps on the caller's JᵀJ, Jᵀr reach the minimum from the same start in as many
    iterations as the dense solver with a materialised Jacobian, at the same cost."""
    settings = LeastSquaresSettings(max_iter=200, tol=1e-10)
    start = {"x": jnp.array(-1.2), "y": jnp.array(1.0)}
    dense = least_squares(rosenbrock, start, (1.0, 100.0), settings=settings)
    normal = jax.jit(lambda p: least_squares(rosenbrock, p, (1.0, 100.0), settings=settings,
                                             normal_fn=_normal_equations))(start)
    np.testing.assert_allclose([normal.params["x"], normal.params["y"]], [1.0, 1.0], atol=1e-4)
    assert float(normal.cost) < 1e-8
    assert abs(int(normal.iterations) - int(dense.iterations)) <= 2
    short = LeastSquaresSettings(max_iter=3, tol=1e-10)
    three = least_squares(rosenbrock, start, (1.0, 100.0), settings=short,
                          normal_fn=_normal_equations)
    assert int(three.iterations) == 3 and float(three.cost) < float(
        0.5 * jnp.sum(rosenbrock(start, (1.0, 100.0)) ** 2))


def test_linear_problem_solved_under_jit():
    rng = np.random.default_rng(0)
    A = jnp.asarray(rng.normal(size=(30, 5)))
    x_true = jnp.arange(5.0)
    b = A @ x_true

    @jax.jit
    def solve(b):
        return least_squares(lambda x, args: A @ x - args, jnp.zeros(5), b).params

    np.testing.assert_allclose(solve(b), x_true, atol=1e-4)


def test_matrix_free_steps_solve_a_large_sparse_problem():
    # a 1-D membrane: smoothness between neighbours plus a few anchored values (2,000 unknowns)
    n = 2000
    anchors = jnp.array([0, 700, 1999])
    values = jnp.array([0.0, 1.0, -1.0])

    def residuals(x, args):
        return jnp.concatenate([10.0 * (x[anchors] - values), x[1:] - x[:-1]])

    settings = LeastSquaresSettings(max_iter=30, matrix_free=True, cg_iterations=400, tol=1e-9)
    sol = jax.jit(lambda x: least_squares(residuals, x, settings=settings))(jnp.zeros(n))
    x = np.asarray(sol.params)
    np.testing.assert_allclose(x[[0, 700, 1999]], [0.0, 1.0, -1.0], atol=0.02)
    assert np.all(np.diff(x[:700]) >= -1e-4) and np.all(np.diff(x[700:]) <= 1e-4)


def test_matrix_free_steps_use_the_jacobi_preconditioner():
    # badly scaled independent residuals: with the exact diagonal of JᵀJ one preconditioned
    # CG iteration per step solves each Gauss–Newton system; plain CG needs one per scale
    scales = jnp.logspace(-2, 2, 50)
    target = jnp.linspace(-1.0, 1.0, 50)

    def residuals(x, args):
        return scales * (x - target)

    settings = LeastSquaresSettings(max_iter=3, matrix_free=True, cg_iterations=1, tol=0.0,
                                    damping=1e-12)
    with_diagonal = least_squares(residuals, jnp.zeros(50), settings=settings,
                                  precondition_fn=lambda x, args: scales**2)
    plain = least_squares(residuals, jnp.zeros(50), settings=settings,
                          precondition_fn=lambda x, args: jnp.ones(50))
    np.testing.assert_allclose(with_diagonal.params, target, atol=1e-4)
    assert np.abs(np.asarray(plain.params) - np.asarray(target)).max() > 0.1
