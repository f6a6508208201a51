"""Forward-pass and Jacobian times of the Delta body model, after jit, on the default device.

    .venv/bin/python benchmarks/bench_model.py [--sex female] [--repeat 50]

Per resolution, for 1 and 64 frames (vmap): shape + pose forward (``rest_vertices`` ->
``pose_vertices``), and the Jacobian of the posed vertices w.r.t. (beta, theta, trans) with
``jax.jacfwd``. Prints the median wall time per call in milliseconds.
"""

from __future__ import annotations

import argparse
import time

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.io.model_file import load_model
from delta_core.model import pose_vertices, rest_vertices


def median_ms(fn, args, repeat: int) -> float:
    jax.block_until_ready(fn(*args))  # compile
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        jax.block_until_ready(fn(*args))
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sex", default="female", choices=("female", "male"))
    parser.add_argument("--repeat", type=int, default=50)
    args = parser.parse_args()
    model = load_model(args.sex)
    device = jax.devices()[0]
    print(f"device: {device.device_kind} ({jax.default_backend()}), jax {jax.__version__}")
    for label, body in (("res-1 (fine)", model.fine), ("res-2 (coarse)", model.coarse)):
        k = body.shape_dirs.shape[2]
        n_j = body.joint_regressor.shape[0]

        def forward(beta, theta, trans, body=body):
            return pose_vertices(body, rest_vertices(body, beta), theta, trans)[0]

        def jacobian(beta, theta, trans, forward=forward):
            return jax.jacfwd(forward, argnums=(0, 1, 2))(beta, theta, trans)

        for frames in (1, 64):
            beta = jnp.zeros(k)
            theta = jnp.asarray(np.random.default_rng(0).normal(0, 0.2, (frames, n_j, 3)),
                                jnp.float32)
            trans = jnp.zeros((frames, 3))
            fwd = jax.jit(jax.vmap(forward, in_axes=(None, 0, 0)))
            jac = jax.jit(jax.vmap(jacobian, in_axes=(None, 0, 0)))
            t_f = median_ms(fwd, (beta, theta, trans), args.repeat)
            t_j = median_ms(jac, (beta, theta, trans), max(3, args.repeat // 10))
            v = body.template.shape[0]
            print(f"{label:15s} V={v:5d} frames={frames:3d}  forward {t_f:9.3f} ms   "
                  f"jacobian {t_j:10.2f} ms")


if __name__ == "__main__":
    main()
