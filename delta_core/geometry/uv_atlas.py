"""Which surface point each texel of a square texture covers, and seam padding.

Texture convention of the model (OpenGL, as glTF): ``uv`` in [0, 1], v up; texel row 0 is at
v = 1, column 0 at u = 0; the texel centre of (row i, column j) is ((j + ½)/T, 1 − (i + ½)/T).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt


@dataclass(frozen=True)
class UvAtlas:
    """A ``(T, T)`` texture laid over a mesh: ``face (T,T)`` the triangle each texel centre
    falls in (-1 outside every UV triangle), ``bary (T,T,3)`` its barycentric weights (rows
    sum to 1)."""

    face: np.ndarray
    bary: np.ndarray

    @property
    def size(self) -> int:
        return int(self.face.shape[0])

    @property
    def covered(self) -> np.ndarray:
        """(T, T) bool: texels inside a UV triangle."""
        return self.face >= 0

    def surface_points(self, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
        """(N, 3) points of the covered texels (row-major order) on ``vertices (V,3)``."""
        ok = self.covered
        corners = np.asarray(vertices)[np.asarray(faces)[self.face[ok]]]  # (N,3,3)
        return np.einsum("nk,nkc->nc", self.bary[ok], corners)


def uv_atlas(uvs: np.ndarray, uv_faces: np.ndarray, size: int) -> UvAtlas:
    """Rasterise the UV layout ``uvs (Vt,2)``, ``uv_faces (F,3)`` at ``size``² texel centres
    (one ray per texel cast at the flat layout with open3d)."""
    import open3d as o3d

    flat = np.concatenate([np.asarray(uvs, np.float32), np.zeros((len(uvs), 1), np.float32)], 1)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(flat)),
                        o3d.core.Tensor(np.ascontiguousarray(uv_faces, np.uint32)))
    c = (np.arange(size, dtype=np.float32) + 0.5) / size
    u, v = np.meshgrid(c, 1.0 - c)
    rays = np.zeros((u.size, 6), np.float32)
    rays[:, 0], rays[:, 1], rays[:, 2], rays[:, 5] = u.ravel(), v.ravel(), 1.0, -1.0
    out = scene.cast_rays(o3d.core.Tensor(rays))
    ids = out["primitive_ids"].numpy().astype(np.int64)
    hit = ids != o3d.t.geometry.RaycastingScene.INVALID_ID
    b = out["primitive_uvs"].numpy()
    bary = np.stack([1.0 - b[:, 0] - b[:, 1], b[:, 0], b[:, 1]], axis=1)
    bary[~hit] = 0.0
    return UvAtlas(np.where(hit, ids, -1).reshape(size, size),
                   bary.astype(np.float32).reshape(size, size, 3))


def pad_seams(image: np.ndarray, filled: np.ndarray) -> np.ndarray:
    """Copy into every texel with ``filled (T,T) == False`` the value of the nearest filled
    texel, so bilinear and mipmapped lookups across UV seams see no background colour.
    ``image (T,T,...)``; returns a new array."""
    if filled.all() or not filled.any():
        return image.copy()
    _, (rows, cols) = distance_transform_edt(~filled, return_indices=True)
    return image[rows, cols]


def sample_uv(image: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear lookup of ``image (T,T',...)`` at ``uv (N,2)`` in [0,1] (v up, texel centres
    as in the module docstring, clamped at the border) -> (N,...) float64."""
    height, width = image.shape[:2]
    x = np.clip(uv[:, 0] * width - 0.5, 0, width - 1)
    y = np.clip((1.0 - uv[:, 1]) * height - 0.5, 0, height - 1)
    x0, y0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    x1, y1 = np.minimum(x0 + 1, width - 1), np.minimum(y0 + 1, height - 1)
    extra = (None,) * (np.ndim(image) - 2)
    fx, fy = (x - x0)[(slice(None), *extra)], (y - y0)[(slice(None), *extra)]
    img = np.asarray(image, dtype=np.float64)
    top = img[y0, x0] * (1 - fx) + img[y0, x1] * fx
    bottom = img[y1, x0] * (1 - fx) + img[y1, x1] * fx
    return top * (1 - fy) + bottom * fy
