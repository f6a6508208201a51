import jax.numpy as jnp
import numpy as np
import pytest
import trimesh

from delta_core.objectives.coupling import coupling_residuals, mesh_edges

pytestmark = pytest.mark.unit


def test_edges_of_a_mesh_are_unique_and_complete():
    mesh = trimesh.creation.icosphere(subdivisions=1)
    edges = mesh_edges(mesh.faces)
    assert len(edges) == len(mesh.edges_unique)
    assert {tuple(e) for e in edges} == {tuple(sorted(e)) for e in mesh.edges_unique}


def test_coupling_is_zero_for_a_translated_copy_and_grows_with_deformation():
    mesh = trimesh.creation.icosphere(subdivisions=1)
    v = jnp.asarray(mesh.vertices, jnp.float32)
    edges = jnp.asarray(mesh_edges(mesh.faces))
    assert np.abs(coupling_residuals(v + jnp.array([0.3, -1.0, 2.0]), v, edges)).max() < 1e-6
    bumped = v.at[0].add(jnp.array([0.0, 0.0, 0.01]))
    r = np.asarray(coupling_residuals(bumped, v, edges)).reshape(-1, 3)
    touching = np.any(np.asarray(edges) == 0, axis=1)
    assert np.allclose(np.abs(r[touching, 2]), 0.01, atol=1e-6)
    assert np.abs(r[~touching]).max() < 1e-7
    w = jnp.where(jnp.asarray(touching), 0.0, 1.0)
    assert np.abs(coupling_residuals(bumped, v, edges, w)).max() < 1e-7
