"""Reposing points through a surface correspondence: the paper's Δ and Δ⁻¹ (Sec. 4, Eq. 9).

A point ``v`` near a mesh is written in the orthonormal frame of the triangle that holds its
closest point ``x``: that triangle's corners, ``x``'s barycentric weights and ``v − x`` in the
triangle's frame. Mapping it onto another mesh of the same topology (another pose or shape)
puts it at the same barycentric point of the same triangle with the same local offset in that
triangle's frame there. A triangle's frame is built from its own corners only — tangent along
its first edge (corner 0 → 1), normal from the counter-clockwise winding (outward), bitangent
their cross product — so a triangle has the same frame in every mesh up to how it is rotated
there. Pure JAX, jit-able; positions in metres, any frame (source and target may differ).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp


def _unit(v: jax.Array) -> jax.Array:
    """Rows of ``v (..., 3)`` scaled to unit length (NaN-safe: zero rows stay zero)."""
    n2 = jnp.sum(v * v, axis=-1, keepdims=True)
    ok = n2 > 1e-30
    return jnp.where(ok, v * jax.lax.rsqrt(jnp.where(ok, n2, 1.0)), 0.0)


def triangle_frames(corners: jax.Array) -> jax.Array:
    """Orthonormal frames (N, 3, 3) of triangles ``corners (N, 3, 3)`` (corner, xyz): rows are
    the tangent (first edge), bitangent and outward normal."""
    e1 = corners[:, 1] - corners[:, 0]
    normal = _unit(jnp.cross(e1, corners[:, 2] - corners[:, 0]))
    tangent = _unit(e1 - normal * jnp.sum(e1 * normal, axis=-1, keepdims=True))
    return jnp.stack([tangent, jnp.cross(normal, tangent), normal], axis=1)


def surface_coordinates(points: jax.Array, vertex_ids: jax.Array, bary: jax.Array,
                        vertices: jax.Array) -> jax.Array:
    """Δ: ``points (N, 3)`` as local offsets (N, 3) (tangent, bitangent, normal) from their
    anchors, the barycentric points ``bary (N, 3)`` of triangles ``vertex_ids (N, 3)`` of
    ``vertices (V, 3)``."""
    corners = vertices[vertex_ids]
    anchor = jnp.einsum("nk,nkc->nc", bary, corners)
    return jnp.einsum("nab,nb->na", triangle_frames(corners), points - anchor)


def from_surface_coordinates(local: jax.Array, vertex_ids: jax.Array, bary: jax.Array,
                             vertices: jax.Array) -> jax.Array:
    """Δ⁻¹: local offsets ``local (N, 3)`` at triangles ``vertex_ids (N, 3)``, ``bary (N, 3)``
    of ``vertices (V, 3)`` -> points (N, 3)."""
    corners = vertices[vertex_ids]
    anchor = jnp.einsum("nk,nkc->nc", bary, corners)
    return anchor + jnp.einsum("nba,nb->na", triangle_frames(corners), local)


def repose(points: jax.Array, vertex_ids: jax.Array, bary: jax.Array, source: jax.Array,
           target: jax.Array) -> jax.Array:
    """``Δ⁻¹(Δ(v, source), target)`` for ``points (N, 3)`` near mesh ``source (V, 3)`` with
    their closest points at ``vertex_ids (N, 3)``, ``bary (N, 3)``; ``target (V, 3)`` is the
    same topology elsewhere (e.g. the body in the reference pose) -> (N, 3)."""
    local = surface_coordinates(points, vertex_ids, bary, source)
    return from_surface_coordinates(local, vertex_ids, bary, target)
