"""The texture map U (paper Sec. 4, stage 2): per texel, a blend of the colour frames.

Every covered texel of the model's UV layout is a point on each frame's surface (an alignment
T^t or the posed model). Where that point is seen by the colour camera (in front of it, inside
the image, not hidden by the rest of the body), the frame contributes the colour at its
projection, weighted by ``cos(angle between normal and viewing ray) ** power`` (views below
``min_cos`` are dropped: at grazing angles a pixel smears over the surface). Colours are
blended in linear light and stored as 8-bit sRGB, the glTF base-colour convention. Texels no
frame saw, and those outside the UV charts, are filled from the nearest blended texel, so no
seam or hole shows background colour. Where the depth frame is given, a view also has to agree
with it: the texel point, seen from the depth camera, must lie within ``depth_tolerance_m`` of
the measured depth (so a misregistered silhouette does not paint the background onto the
body). Positions in the colour camera's frame, metres.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import jax
import jax.numpy as jnp
import numpy as np

from delta_core.geometry.camera import Intrinsics, project
from delta_core.geometry.color import from_srgb8, to_srgb8
from delta_core.geometry.uv_atlas import UvAtlas, pad_seams
from delta_core.model import vertex_normals


@dataclass(frozen=True)
class TextureSettings:
    """Blending: weight ``cos ** power`` for ``cos >= min_cos``; a texel point is hidden when
    the body surface lies more than ``occlusion_m`` in front of it along the viewing ray."""

    size: int = 2048
    power: float = 2.0
    min_cos: float = 0.3
    occlusion_m: float = 0.004
    depth_tolerance_m: float = 0.02


@dataclass(frozen=True)
class DepthCheck:
    """A frame's measured depth ``depth_m (H,W)`` (0 = no return) with the depth camera's
    ``intr`` and the colour-to-depth transform ``X_d = rotation @ X_c + translation``."""

    depth_m: np.ndarray
    intr: Intrinsics
    rotation: np.ndarray
    translation: np.ndarray

    def agrees(self, points_colour: np.ndarray, tolerance_m: float) -> np.ndarray:
        """(N,) bool: the points (colour-camera frame) lie near the measured surface."""
        pts = points_colour @ self.rotation.T + self.translation
        uv = np.rint(project(pts, self.intr))
        h, w = self.depth_m.shape
        ok = np.isfinite(uv).all(1)
        u = np.where(ok, uv[:, 0], -1).astype(np.int64)
        v = np.where(ok, uv[:, 1], -1).astype(np.int64)
        ok &= (u >= 0) & (u < w) & (v >= 0) & (v < h)
        z = np.zeros(len(pts))
        z[ok] = self.depth_m[v[ok], u[ok]]
        return ok & (z > 0) & (np.abs(z - pts[:, 2]) < tolerance_m)


@dataclass(frozen=True)
class TextureMap:
    """``srgb (T,T,3)`` uint8 texture; ``weight (T,T)`` summed blend weights (0: no frame saw
    the texel, filled from its neighbours)."""

    srgb: np.ndarray
    weight: np.ndarray


def blend_weights(cos_view: np.ndarray, settings: TextureSettings) -> np.ndarray:
    """Weights (N,) of views with ``cos_view (N,)`` between surface normal and the ray to
    the camera."""
    c = np.asarray(cos_view, np.float64)
    return np.where(c >= settings.min_cos, np.clip(c, 0.0, 1.0) ** settings.power, 0.0)


def bilinear(image: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Bilinear lookup of ``image (H,W,C)`` at pixel coordinates ``xy (N,2)`` (x right, y
    down, (0,0) the centre of the top-left pixel), clamped at the border -> (N,C) float64."""
    h, w = image.shape[:2]
    x = np.clip(xy[:, 0], 0, w - 1)
    y = np.clip(xy[:, 1], 0, h - 1)
    x0 = np.minimum(np.floor(x).astype(np.int64), w - 2)
    y0 = np.minimum(np.floor(y).astype(np.int64), h - 2)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    img = np.asarray(image, np.float64)
    top = img[y0, x0] * (1 - fx) + img[y0, x0 + 1] * fx
    bottom = img[y0 + 1, x0] * (1 - fx) + img[y0 + 1, x0 + 1] * fx
    return top * (1 - fy) + bottom * fy


def view_contributions(points: np.ndarray, normals: np.ndarray, vertices: np.ndarray,
                       faces: np.ndarray, image_linear: np.ndarray, intr: Intrinsics,
                       settings: TextureSettings, depth: DepthCheck | None = None
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Colours (N,3) linear and weights (N,) of surface ``points (N,3)`` with unit
    ``normals (N,3)`` seen by a camera at the origin with ``intr``; ``vertices``/``faces`` the
    whole surface (occluder), ``image_linear (H,W,3)`` the frame in linear light, ``depth``
    the frame's depth to agree with."""
    import open3d as o3d

    dist = np.linalg.norm(points, axis=1)
    to_cam = -points / np.maximum(dist, 1e-9)[:, None]
    weights = blend_weights((normals * to_cam).sum(axis=1), settings)
    xy = project(points, intr)
    h, w = image_linear.shape[:2]
    inside = ((points[:, 2] > 0) & (xy[:, 0] >= 0) & (xy[:, 0] <= w - 1) & (xy[:, 1] >= 0)
              & (xy[:, 1] <= h - 1))
    weights = np.where(inside, weights, 0.0)
    if depth is not None:
        cand = np.flatnonzero(weights > 0)
        weights[cand[~depth.agrees(points[cand], settings.depth_tolerance_m)]] = 0.0
    cand = np.flatnonzero(weights > 0)
    colours = np.zeros((len(points), 3))
    if len(cand) == 0:
        return colours, weights
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, np.uint32)))
    rays = np.zeros((len(cand), 6), np.float32)
    rays[:, 3:] = -to_cam[cand]
    t_hit = scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    hidden = t_hit < dist[cand] - settings.occlusion_m
    weights[cand[hidden]] = 0.0
    seen = cand[~hidden]
    colours[seen] = bilinear(image_linear, xy[seen])
    return colours, weights


def blend_texture(atlas: UvAtlas, faces: np.ndarray,
                  frames: Iterable[tuple[np.ndarray, np.ndarray, DepthCheck | None]],
                  intr: Intrinsics, settings: TextureSettings = TextureSettings()) -> TextureMap:
    """Blend ``frames``: the surface's ``vertices (V,3)`` in the colour camera's frame, that
    frame's colour image ``(H,W,3)`` uint8 sRGB and its depth check (or None)."""
    ok = atlas.covered
    face_ids, bary = atlas.face[ok], atlas.bary[ok]
    total = np.zeros((len(face_ids), 3))
    weight = np.zeros(len(face_ids))
    for vertices, image, depth in frames:
        texels, colours, w = frame_contribution(vertices, image, depth, face_ids, bary, faces,
                                                intr, settings)
        total[texels] += colours * w[:, None]
        weight[texels] += w
    return finish_blend(atlas, total, weight)


#: Vertex normals, compiled once per mesh size (eager JAX would dispatch op by op).
_vertex_normals = jax.jit(vertex_normals)

#: A triangle whose three corners' normals all point this far away from the camera (cosine)
#: holds no texel a view can see: a texel's normal is a blend of its corners', and the view
#: direction changes by far less than this across a triangle.
_BACK_FACING_COS = -0.1


def frame_contribution(vertices: np.ndarray, image: np.ndarray, depth: DepthCheck | None,
                       face_ids: np.ndarray, bary: np.ndarray, faces: np.ndarray,
                       intr: Intrinsics, settings: TextureSettings
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One frame's part of a blend over texels ``face_ids (N,)``, ``bary (N,3)`` (a UV
    atlas's covered texels): the positions (n,) of the texels on triangles facing the camera
    (the others get no weight), their colours (n,3) linear and weights (n,). ``vertices
    (V,3)`` colour-camera frame, ``image (H,W,3)`` uint8 sRGB, ``depth`` its check or None.
    Frames' contributions add up (weighted colour sums and weights), so a blend can be
    split over frames and summed."""
    v = np.asarray(vertices, np.float64)
    vn = np.asarray(_vertex_normals(jnp.asarray(v, jnp.float32), jnp.asarray(faces)),
                    np.float64)
    to_cam = -v / np.maximum(np.linalg.norm(v, axis=1), 1e-9)[:, None]
    facing = np.einsum("vc,vc->v", vn, to_cam) > _BACK_FACING_COS
    texels = np.flatnonzero(facing[faces].any(axis=1)[face_ids])
    tri = faces[face_ids[texels]]                                  # (n,3)
    b = bary[texels].astype(np.float64)
    points = sum(b[:, k, None] * v[tri[:, k]] for k in range(3))
    normals = sum(b[:, k, None] * vn[tri[:, k]] for k in range(3))
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    colours, w = view_contributions(points, normals, v, faces, from_srgb8(image), intr,
                                    settings, depth)
    return texels, colours, w


def finish_blend(atlas: UvAtlas, total: np.ndarray, weight: np.ndarray) -> TextureMap:
    """The texture of summed contributions over ``atlas``'s covered texels: ``total (N,3)``
    weighted linear colours and ``weight (N,)`` (see :func:`frame_contribution`)."""
    ok = atlas.covered
    size = atlas.size
    linear = np.zeros((size, size, 3))
    seen = np.zeros((size, size), bool)
    linear[ok] = total / np.maximum(weight, 1e-12)[:, None]
    seen[ok] = weight > 0
    texture = to_srgb8(pad_seams(linear, seen)) if seen.any() else np.zeros((size, size, 3),
                                                                          np.uint8)
    w_map = np.zeros((size, size))
    w_map[ok] = weight
    return TextureMap(texture, w_map)
