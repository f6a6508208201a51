"""E_cpl (paper Eq. 8): an alignment is coupled to the posed model through its edge vectors.

Edge vectors are translation-invariant, so the coupling lets an alignment slide as a whole
while keeping its local shape close to the model's; with a weight per edge it is limited to,
e.g., the edges of triangles visible in a frame.
"""

from __future__ import annotations

import jax
import numpy as np


def mesh_edges(faces: np.ndarray) -> np.ndarray:
    """Unique undirected edges (E, 2), int32, of triangles ``faces (F, 3)``, sorted."""
    f = np.asarray(faces)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    return np.unique(np.sort(e, axis=1), axis=0).astype(np.int32)


def coupling_residuals(alignment: jax.Array, model: jax.Array, edges: jax.Array,
                       weights: jax.Array | None = None) -> jax.Array:
    """Edge-vector differences ``(T_j − T_i) − (M_j − M_i)`` per edge, metres, (E·3,).

    alignment (V, 3) and model (V, 3) vertices of the same topology, edges (E, 2),
    weights (E,) optional per-edge factors (e.g. 0 for edges of invisible triangles).
    """
    a = alignment[edges[:, 1]] - alignment[edges[:, 0]]
    m = model[edges[:, 1]] - model[edges[:, 0]]
    r = a - m
    if weights is not None:
        r = r * weights[:, None]
    return r.reshape(-1)
