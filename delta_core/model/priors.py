"""Shape and pose priors as whitened residuals: energy = sum of squares (squared Mahalanobis)."""

from __future__ import annotations

from collections.abc import Sequence

import jax
import jax.numpy as jnp

from delta_core.model.body import DeltaModel, PosePrior

#: Joints the fitting stages keep at their rest rotation: hands, fingers and toes. A Kinect
#: depth pixel is ~5 mm at 2 m, so a finger is a few mixed pixels wide, and the CMU pose
#: prior's hand data are sparse (its means put the finger bases at ~60°, the thumbs at ~90°):
#: fitted freely, these joints follow the prior, not the person.
FROZEN_JOINTS = ("LThumb", "LeftFingerBase", "LeftHandFinger1", "RThumb", "RightFingerBase",
                 "RightHandFinger1", "LeftToeBase", "RightToeBase", "LeftHand", "RightHand")


#: Joints whose vertices get no personalised offsets: the hand and fingers, whose pose is not
#: fitted, so unposing the alignments through the rest rotation would bake a curled finger
#: into the shape. (The toes' pose is not fitted either, but a standing person's toes stay
#: near rest, and the soles set the body's height.)
UNSHAPED_JOINTS = tuple(n for n in FROZEN_JOINTS if "Toe" not in n)


def shaped_share(model: DeltaModel, unshaped: Sequence[str] = UNSHAPED_JOINTS) -> jax.Array:
    """Per fine vertex (V,), the share of its skinning on joints not in ``unshaped``: 1 on the
    body, 0 on the fingers; it confines and weighs the personalised offsets."""
    idx = [model.joint_names.index(n) for n in unshaped if n in model.joint_names]
    return 1.0 - model.fine.skin_weights[:, jnp.asarray(idx, jnp.int32)].sum(axis=1)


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
