"""The displacement map baked into geometry: the mesh subdivided and each vertex moved along
its normal by D — the optional high-resolution alternative to the GLB's normal map.

Subdivision is linear (each triangle into four at its edge midpoints, ``levels`` times), so
the undisplaced surface is exactly the input's and D, measured against the flat triangles of
the input mesh, applies as measured. New vertices interpolate the corner normals (the input's
area-weighted vertex normals, renormalised) and any per-vertex attributes (e.g. skin weights);
UVs are subdivided on their own corner layout, so seams stay seams. A vertex on a seam has one
UV per side; it moves by the mean of D over them. D is read bilinearly at texel centres
(:func:`delta_core.geometry.uv_atlas.sample_uv`), NaN (outside the padded charts) as 0.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import trimesh

from delta_core.export.rigged_mesh import RiggedMesh
from delta_core.geometry.uv_atlas import sample_uv


def displaced_surface(vertices: np.ndarray, faces: np.ndarray, uvs: np.ndarray,
                      uv_faces: np.ndarray, displacement: np.ndarray, levels: int = 1,
                      attributes: dict[str, np.ndarray] | None = None
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                 dict[str, np.ndarray]]:
    """``vertices (V, 3)`` metres, ``faces (F, 3)``, ``uvs (Vt, 2)``, ``uv_faces (F, 3)``
    subdivided ``levels`` times and displaced by ``displacement (H, W)`` metres along the
    normal -> vertices (V', 3), faces (4^levels F, 3), uvs (Vt', 2), uv_faces (4^levels F, 3)
    and ``attributes`` (name -> (V, ...) per-vertex arrays) interpolated to (V', ...)."""
    if levels < 0:
        raise ValueError(f"levels must be >= 0, got {levels}")
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    uv, uf = np.asarray(uvs, np.float64), np.asarray(uv_faces, np.int64)
    attrs = {"normal": trimesh.Trimesh(v, f, process=False).vertex_normals,
             **{k: np.asarray(a, np.float64) for k, a in (attributes or {}).items()}}
    for _ in range(levels):
        v, f, attrs = trimesh.remesh.subdivide(v, f, vertex_attributes=attrs)
        uv, uf = trimesh.remesh.subdivide(uv, uf)
    normal = np.array(attrs.pop("normal"))
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    corner = np.nan_to_num(sample_uv(displacement, uv[uf.reshape(-1)]))
    total = np.bincount(f.reshape(-1), corner, len(v))
    count = np.bincount(f.reshape(-1), None, len(v))
    d = total / np.maximum(count, 1)
    return v + d[:, None] * normal, f, uv, uf, attrs


def displaced_rigged_mesh(mesh: RiggedMesh, displacement: np.ndarray, levels: int
                          ) -> RiggedMesh:
    """``mesh`` subdivided ``levels`` times with ``displacement (H, W)`` (metres, over its
    UVs) baked into the vertices; skin weights interpolated; no normal map (D is in the
    geometry now)."""
    v, f, uv, uf, attrs = displaced_surface(mesh.vertices, mesh.faces, mesh.uvs, mesh.uv_faces,
                                            displacement, levels,
                                            attributes={"skin": mesh.skin_weights})
    return replace(mesh, vertices=v.astype(np.float32), faces=f.astype(np.int32),
                   uvs=uv.astype(np.float32), uv_faces=uf.astype(np.int32),
                   skin_weights=attrs["skin"].astype(np.float32), normal_map=None,
                   extras={**mesh.extras, "subdivisions": levels})
