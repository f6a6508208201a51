"""Ray-cast rendering of triangle meshes through pinhole cameras (open3d ``RaycastingScene``).

Rays leave a camera with directions of unit z in that camera's frame, so the hit distance is
the depth along the optical axis. Meshes and rays are given in the depth camera's frame
(OpenCV: x right, y down, z forward, metres); the colour camera is reached through its
``StereoRig`` transform. Surface attributes (texture coordinates, vertex normals) are looked
up from the hit triangle and its barycentric coordinates.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from delta_core.geometry.camera import Intrinsics, pixel_rays


@dataclass(frozen=True)
class TriMesh:
    """A triangle mesh: ``vertices (V,3)`` metres, ``faces (F,3)`` int."""

    vertices: np.ndarray
    faces: np.ndarray


@dataclass(frozen=True)
class Hits:
    """What each of N rays hit.

    ``z (N,)`` depth along the casting camera's optical axis (``inf`` = nothing), ``mesh (N,)``
    index into the cast meshes (-1 = nothing), ``triangle (N,)``, ``bary (N,2)`` (the point is
    ``(1-u-v) a + u b + v c``), ``normal (N,3)`` unit face normal turned towards the ray origin,
    ``points (N,3)`` in the depth camera's frame, ``cos_incidence (N,)`` between ray and normal.
    """

    z: np.ndarray
    mesh: np.ndarray
    triangle: np.ndarray
    bary: np.ndarray
    normal: np.ndarray
    points: np.ndarray
    cos_incidence: np.ndarray


def pixel_grid_rays(intr: Intrinsics, width: int, height: int, supersample: int = 1) -> np.ndarray:
    """Ray directions (H, W, S, 3) with z = 1 through each pixel; ``S = supersample**2`` rays
    on a regular grid over the pixel footprint (``supersample = 1``: the pixel centre)."""
    offsets = (np.arange(supersample) + 0.5) / supersample - 0.5
    ou, ov = np.meshgrid(offsets, offsets)
    u, v = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    pu = u[:, :, None] + ou.ravel()[None, None, :]
    pv = v[:, :, None] + ov.ravel()[None, None, :]
    rays = pixel_rays(np.stack([pu.ravel(), pv.ravel()], axis=1), intr)
    return rays.reshape(height, width, supersample * supersample, 3)


def cast(meshes: Sequence[TriMesh], origin: np.ndarray, directions: np.ndarray) -> Hits:
    """Cast rays from ``origin`` (3,) or (N,3) along ``directions (N,3)`` against ``meshes``.

    With directions of unit z in a camera's frame the hit parameter ``z`` is that camera's depth.
    Float32 throughout (open3d's precision).
    """
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    buffers = [(np.ascontiguousarray(m.vertices, dtype=np.float32),
                np.ascontiguousarray(m.faces, dtype=np.uint32)) for m in meshes]  # kept alive
    for vertices, faces in buffers:
        scene.add_triangles(o3d.core.Tensor.from_numpy(vertices),
                            o3d.core.Tensor.from_numpy(faces))
    directions = np.asarray(directions, dtype=np.float32)
    origin = np.asarray(origin, dtype=np.float32)
    rays = np.empty((len(directions), 6), dtype=np.float32)
    rays[:, :3] = origin
    rays[:, 3:] = directions
    out = scene.cast_rays(o3d.core.Tensor.from_numpy(rays))
    t = out["t_hit"].numpy()
    geometry = out["geometry_ids"].numpy()
    hit = geometry != scene.INVALID_ID
    normal = out["primitive_normals"].numpy()
    inv_length = 1.0 / np.sqrt(np.einsum("ij,ij->i", directions, directions))
    facing = np.einsum("ij,ij->i", normal, directions) * inv_length
    normal[facing > 0] *= -1.0
    points = origin + directions * np.where(hit, t, 0.0)[:, None]
    return Hits(z=np.where(hit, t, np.inf).astype(np.float32),
                mesh=np.where(hit, geometry.astype(np.int64), -1),
                triangle=np.where(hit, out["primitive_ids"].numpy(), 0).astype(np.int64),
                bary=out["primitive_uvs"].numpy(), normal=normal, points=points,
                cos_incidence=np.where(hit, np.abs(facing), 0.0).astype(np.float32))


def interpolate(values: np.ndarray, faces: np.ndarray, triangle: np.ndarray,
                bary: np.ndarray) -> np.ndarray:
    """Per-corner attribute ``values (V,k)`` indexed by ``faces (F,3)`` at hits -> (N,k)."""
    corners = values[faces[triangle]]  # (N,3,k)
    w = np.stack([1.0 - bary[:, 0] - bary[:, 1], bary[:, 0], bary[:, 1]], axis=1)
    return np.einsum("nc,nck->nk", w, corners)


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit area-weighted vertex normals (V,3) of ``vertices (V,3)``, ``faces (F,3)`` (CCW out)."""
    import trimesh

    return np.asarray(trimesh.Trimesh(vertices, faces, process=False).vertex_normals)


def lambert(albedo: np.ndarray, normal: np.ndarray, points: np.ndarray, light: np.ndarray,
            ambient: float = 0.35) -> np.ndarray:
    """Linear radiance (N,3) of ``albedo (N,3)`` lit by a point ``light (3,)`` plus ambient;
    ``normal (N,3)`` unit, ``points (N,3)`` metres, both in one frame."""
    to_light = light - points
    to_light /= np.maximum(np.linalg.norm(to_light, axis=1, keepdims=True), 1e-9)
    diffuse = np.clip(np.einsum("ij,ij->i", normal, to_light), 0.0, None)
    return albedo * (ambient + (1.0 - ambient) * diffuse)[:, None]
