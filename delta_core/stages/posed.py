"""The fine model posed per frame, whole mesh, in the depth camera's frame.

Camera frame as in stage 1 (x right, y down, z forward, metres): posed model points are
``MODEL_TO_CAMERA @ pose_vertices(...) + trans``. Shape: β (K,), β_head (Kh,) and an optional
personalised rest-shape field ``offsets (V,3)``; poses ``theta (T,J,3)`` axis-angles and
``trans (T,3)``.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.model import DeltaModel, pose_vertices, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA


def _rest(model: DeltaModel, beta, beta_head, offsets) -> jax.Array:
    return rest_vertices(model.fine, jnp.asarray(beta), jnp.asarray(beta_head),
                         None if offsets is None else jnp.asarray(offsets))


def posed_model(model: DeltaModel, beta, beta_head, offsets, theta, trans) -> jax.Array:
    """Camera-frame vertices (T,V,3) of the fine model with shape (β, β_head, offsets or None)
    in the poses ``theta (T,J,3)``, ``trans (T,3)``."""
    rest = _rest(model, beta, beta_head, offsets)
    cam = jnp.asarray(MODEL_TO_CAMERA, rest.dtype)

    def one(th, tr):
        return pose_vertices(model.fine, rest, th, jnp.zeros(3, rest.dtype))[0] @ cam.T + tr

    return jax.vmap(one)(jnp.asarray(theta), jnp.asarray(trans))


def camera_joints(model: DeltaModel, beta, beta_head, offsets, theta, trans) -> np.ndarray:
    """Camera-frame joints (T,J,3) of the model with shape (β, β_head, offsets or None) in the
    poses ``theta (T,J,3)``, ``trans (T,3)``."""
    rest = _rest(model, beta, beta_head, offsets)
    cam = jnp.asarray(MODEL_TO_CAMERA, jnp.float32)
    joints = jax.vmap(lambda th: pose_vertices(model.fine, rest, th, jnp.zeros(3))[1])(
        jnp.asarray(theta))
    return np.asarray(joints @ cam.T) + np.asarray(trans)[:, None, :]
