"""Correspondences for the geometric term E_S (paper Eq. 4), outside the jit.

For each data point: the closest point on the part of the posed model surface that the depth
camera sees, competing with the background cloud P_bg (a point closer to the background than
to the visible model explains nothing about the body and gets weight 0). Visibility is the set
of triangles hit by rays through the depth image's pixels (first hit), so back-facing and
occluded triangles are excluded. Also the reverse direction (visible model points to their
nearest data point) and free space (visible model points the camera saw past, to the
silhouette). Geometry via open3d's ``RaycastingScene``; all positions in the depth camera's
frame, metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

from delta_core.geometry.camera import pixel_rays, project
from delta_core.geometry.free_space import FreeSpace


@dataclass(frozen=True)
class PinholeGrid:
    """Rays of a pinhole camera at the origin looking down +z: (H', W', 3) unit directions."""

    directions: np.ndarray

    @staticmethod
    def from_intrinsics(fx: float, fy: float, cx: float, cy: float, width: int, height: int,
                        stride: int = 2) -> PinholeGrid:
        u, v = np.meshgrid(np.arange(0, width, stride), np.arange(0, height, stride))
        d = np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u, dtype=float)], -1)
        return PinholeGrid((d / np.linalg.norm(d, axis=-1, keepdims=True)).astype(np.float32))


@dataclass(frozen=True)
class Correspondences:
    """Matches of N data points (padded to a fixed N) to model triangles.

    vertex_ids: (N,3) int32 vertices of the matched triangle; bary: (N,3) float32 barycentric
    weights; targets: (N,3) data points; weights: (N,) 1 for a used match, 0 for padding,
    background-explained or too-far points; distances: (N,) closest-point distance (m);
    normals: (N,3) unit normals of the matched triangles (outward for counter-clockwise faces).
    """

    vertex_ids: np.ndarray
    bary: np.ndarray
    targets: np.ndarray
    weights: np.ndarray
    distances: np.ndarray
    normals: np.ndarray

    FIELDS = ("vertex_ids", "bary", "targets", "weights", "distances", "normals")


def _scene(vertices: np.ndarray, faces: np.ndarray) -> o3d.t.geometry.RaycastingScene:
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, np.uint32)))
    return scene


def visible_faces(vertices: np.ndarray, faces: np.ndarray, grid: PinholeGrid) -> np.ndarray:
    """Indices of the triangles first hit by a ray of ``grid`` (camera at the origin)."""
    d = grid.directions.reshape(-1, 3)
    rays = np.concatenate([np.zeros_like(d), d], axis=1)
    hit = _scene(vertices, faces).cast_rays(o3d.core.Tensor(rays))["primitive_ids"].numpy()
    hit = hit[hit != o3d.t.geometry.RaycastingScene.INVALID_ID]
    return np.unique(hit.astype(np.int64))


def visible_vertices(vertices: np.ndarray, faces: np.ndarray,
                     tolerance_m: float = 0.01) -> np.ndarray:
    """(V,) bool: the vertices (camera frame, metres) that the mesh does not hide from a
    camera at the origin: the ray towards each first meets the mesh within ``tolerance_m`` of
    it. Per vertex, unlike :func:`visible_faces`, so small triangles no pixel ray hits count."""
    dist = np.linalg.norm(vertices, axis=1)
    d = vertices / np.maximum(dist, 1e-9)[:, None]
    rays = np.concatenate([np.zeros_like(d), d], axis=1).astype(np.float32)
    hit = _scene(vertices, faces).cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    return hit >= dist - tolerance_m


def match(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray,
          grid: PinholeGrid | None, *, background: cKDTree | None = None,
          max_distance: float = 0.25, visible_only: bool = True,
          face_ids: np.ndarray | None = None) -> Correspondences:
    """Closest visible-surface point for each of ``points`` (N,3); see the module docstring.

    ``face_ids``: the visible faces when already known (else computed from ``grid``)."""
    n = len(points)
    if face_ids is None:
        face_ids = (visible_faces(vertices, faces, grid) if visible_only
                    else np.arange(len(faces)))
    if n == 0 or len(face_ids) == 0:
        z = np.zeros((n, 3), np.float32)
        return Correspondences(np.zeros((n, 3), np.int32), z, points.astype(np.float32),
                               np.zeros(n, np.float32), np.full(n, np.inf, np.float32), z)
    sub = faces[face_ids]
    out = _scene(vertices, sub).compute_closest_points(
        o3d.core.Tensor(np.ascontiguousarray(points, np.float32)))
    prim = out["primitive_ids"].numpy().astype(np.int64)
    uv = out["primitive_uvs"].numpy()
    closest = out["points"].numpy()
    dist = np.linalg.norm(closest - points, axis=1)
    bary = np.stack([1.0 - uv[:, 0] - uv[:, 1], uv[:, 0], uv[:, 1]], axis=1)
    weights = (dist < max_distance).astype(np.float32)
    if background is not None and background.n > 0:
        d_bg, _ = background.query(points, distance_upper_bound=max_distance)
        weights[d_bg < dist] = 0.0
    return Correspondences(sub[prim].astype(np.int32), bary.astype(np.float32),
                           points.astype(np.float32), weights, dist.astype(np.float32),
                           out["primitive_normals"].numpy().astype(np.float32))


def _at_vertices(ids: np.ndarray, targets: np.ndarray, weights: np.ndarray,
                 distances: np.ndarray, normals: np.ndarray) -> Correspondences:
    """Matches at the model vertices ``ids`` (N,) (a triangle's corner, barycentric (1, 0, 0))."""
    one_hot = np.zeros((len(ids), 3), np.float32)
    one_hot[:, 0] = 1.0
    return Correspondences(np.repeat(ids[:, None], 3, axis=1).astype(np.int32), one_hot,
                           targets.astype(np.float32), weights.astype(np.float32),
                           distances.astype(np.float32), normals.astype(np.float32))


def match_model_to_data(vertices: np.ndarray, faces: np.ndarray, face_ids: np.ndarray,
                        data: cKDTree, data_normals: np.ndarray, size: int,
                        rng: np.random.Generator, *, background: cKDTree | None = None,
                        max_distance: float = 0.1) -> Correspondences:
    """The reverse direction: up to ``size`` visible model vertices, each matched to its
    nearest data point (target) with that point's normal. Penalises model parts the camera
    would see where it saw nothing (e.g. a limb in free space in front of the body); a vertex
    nearer to the background than to the person gets weight 0."""
    ids = np.unique(faces[face_ids])
    if len(ids) > size:
        ids = np.sort(rng.choice(ids, size, replace=False))
    v = vertices[ids]
    dist, nearest = data.query(v, distance_upper_bound=max_distance)
    found = np.isfinite(dist)
    nearest = np.where(found, nearest, 0)
    weights = found.astype(np.float32)
    if background is not None and background.n > 0:
        d_bg, _ = background.query(v, distance_upper_bound=max_distance)
        weights[d_bg < dist] = 0.0
    return _at_vertices(ids, data.data[nearest], weights, np.where(found, dist, np.inf),
                        data_normals[nearest])


def match_free_space(vertices: np.ndarray, faces: np.ndarray, face_ids: np.ndarray,
                     free: FreeSpace, size: int, rng: np.random.Generator, *,
                     margin_m: float = 0.03,
                     vertex_mask: np.ndarray | None = None) -> Correspondences:
    """Visible model vertices that the camera saw past (:mod:`delta_core.geometry.free_space`):
    a vertex projecting onto a pixel whose depth was measured more than ``margin_m`` behind it
    is matched to the silhouette, the point at its depth half a pixel from the nearest pixel
    not seen past, towards the vertex; ``normals`` the unit direction from the vertex to that
    point, so the point-to-plane residual is the distance past the silhouette. Up to ``size``
    such vertices (a random subset of more); ``vertex_mask`` (V,) bool: the vertices that may
    be matched (default all)."""
    ids = np.unique(faces[face_ids])
    if vertex_mask is not None:
        ids = ids[vertex_mask[ids]]
    v = vertices[ids]
    uv = project(v, free.intrinsics)
    height, width = free.seen_m.shape
    col = np.rint(uv[:, 0]) - free.origin[0]
    row = np.rint(uv[:, 1]) - free.origin[1]
    inside = np.isfinite(uv).all(axis=1) & (col >= 0) & (col < width) & (row >= 0) & (row < height)
    ids, v, uv = ids[inside], v[inside], uv[inside]
    row, col = row[inside].astype(np.int64), col[inside].astype(np.int64)
    past = free.seen_m[row, col] > v[:, 2] + margin_m
    if past.sum() > size:
        past[np.flatnonzero(past)[rng.permutation(past.sum())[size:]]] = False
    ids, v, uv, row, col = ids[past], v[past], uv[past], row[past], col[past]
    edge = free.nearest[row, col][:, ::-1] + np.asarray(free.origin)  # (u, v) pixel centres
    away = uv - edge
    edge = edge + 0.5 * away / np.maximum(np.linalg.norm(away, axis=1, keepdims=True), 1e-9)
    targets = pixel_rays(edge, free.intrinsics) * v[:, 2:3]
    step = targets - v
    dist = np.linalg.norm(step, axis=1)
    return _at_vertices(ids, targets, np.ones(len(ids)), dist,
                        step / np.maximum(dist, 1e-9)[:, None])


def no_matches() -> Correspondences:
    """No rows (pads to all-zero weights)."""
    z = np.zeros((0, 3), np.float32)
    return Correspondences(np.zeros((0, 3), np.int32), z, z, np.zeros(0, np.float32),
                           np.zeros(0, np.float32), z)


def concat(a: Correspondences, b: Correspondences) -> Correspondences:
    return Correspondences(*(np.concatenate([getattr(a, f), getattr(b, f)])
                             for f in Correspondences.FIELDS))


def pad(c: Correspondences, size: int, rng: np.random.Generator) -> Correspondences:
    """Exactly ``size`` rows: a random subset if larger, zero-weight padding if smaller."""
    n = len(c.targets)
    if n >= size:
        keep = np.sort(rng.choice(n, size, replace=False))
        return Correspondences(*(getattr(c, f)[keep] for f in Correspondences.FIELDS))
    extra = size - n

    def grow(a: np.ndarray, fill: float) -> np.ndarray:
        return np.concatenate([a, np.full((extra, *a.shape[1:]), fill, a.dtype)])

    return Correspondences(grow(c.vertex_ids, 0), grow(c.bary, 1.0 / 3.0), grow(c.targets, 0.0),
                           grow(c.weights, 0.0), grow(c.distances, np.inf),
                           grow(c.normals, 0.0))
