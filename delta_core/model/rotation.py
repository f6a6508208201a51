"""Axis-angle rotations with NaN-safe gradients at zero angle (the "double where" shim)."""

from __future__ import annotations

import jax.numpy as jnp

_SMALL = 1e-8


def axis_angle_to_matrix(aa: jnp.ndarray) -> jnp.ndarray:
    """Rodrigues: ``aa (...,3)`` axis * angle in radians -> rotation matrices ``(...,3,3)``.

    Near zero angle the coefficients use their Taylor series, and the square root only ever
    sees a safe argument, so values and derivatives of all orders are finite at ``aa = 0``.
    """
    theta2 = jnp.sum(aa * aa, axis=-1)
    small = theta2 < _SMALL
    safe2 = jnp.where(small, 1.0, theta2)
    theta = jnp.sqrt(safe2)
    a = jnp.where(small, 1.0 - theta2 / 6.0 + theta2**2 / 120.0, jnp.sin(theta) / theta)
    b = jnp.where(small, 0.5 - theta2 / 24.0 + theta2**2 / 720.0, (1.0 - jnp.cos(theta)) / safe2)
    x, y, z = aa[..., 0], aa[..., 1], aa[..., 2]
    zero = jnp.zeros_like(x)
    k = jnp.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(aa.shape[:-1] + (3, 3))
    eye = jnp.eye(3, dtype=aa.dtype)
    return eye + a[..., None, None] * k + b[..., None, None] * (k @ k)
