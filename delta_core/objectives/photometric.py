"""E_U (paper Eq. 7): contrast-normalised difference between a colour frame and the image of
the textured mesh rendered over the background image.

The renderer is differentiable in the way nvdiffrast is: which triangle covers each pixel is
decided outside the jit by ray casting (:func:`rasterise`); inside, each covered pixel's ray
is intersected with its triangle (Möller–Trumbore), so the barycentrics, the interpolated UV
and the texture lookup are smooth functions of the vertex positions and of the texture. This
gives exact gradients of E_U inside triangles (shifts of the texture on the surface, which is
what aligns frames photometrically) and none from silhouette changes (the depth term E_S
handles those). Γ is a ratio of Gaussians, ``G_σ1 * I / (G_σ2 * I + ε)``, applied per channel
to both images, which cancels smooth shading. Camera at the origin, OpenCV axes (x right,
y down, z forward), metres; pixel (0, 0) is the centre of the top-left pixel; images linear
RGB in [0, 1]; textures in the model's UV layout (row 0 at v = 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import jax
import jax.numpy as jnp
import numpy as np


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class PixelRaster:
    """The P pixels (padded) a mesh covers in an ``(height, width)`` image: ``rows (P,)``,
    ``cols (P,)`` int32, ``face (P,)`` the covering triangle, ``valid (P,)`` 1.0 or 0.0 for
    padding."""

    rows: jax.Array
    cols: jax.Array
    face: jax.Array
    valid: jax.Array
    height: int = field(metadata=dict(static=True))
    width: int = field(metadata=dict(static=True))


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class Camera:
    """Pinhole intrinsics ``(fx, fy, cx, cy)`` in pixels of the image being compared."""

    fx: jax.Array
    fy: jax.Array
    cx: jax.Array
    cy: jax.Array


def rasterise(vertices: np.ndarray, faces: np.ndarray, camera: Camera, height: int,
              width: int) -> PixelRaster:
    """Cast one ray per pixel at ``vertices (V,3)``/``faces (F,3)`` (numpy, outside the jit);
    every covered pixel, row-major."""
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, np.uint32)))
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    d = np.stack([(cols - float(camera.cx)) / float(camera.fx),
                  (rows - float(camera.cy)) / float(camera.fy), np.ones(cols.shape)], -1)
    rays = np.concatenate([np.zeros((d.size // 3, 3)), d.reshape(-1, 3)], 1).astype(np.float32)
    ids = scene.cast_rays(o3d.core.Tensor(rays))["primitive_ids"].numpy().astype(np.int64)
    hit = np.flatnonzero(ids != o3d.t.geometry.RaycastingScene.INVALID_ID)
    return PixelRaster(jnp.asarray(hit // width, jnp.int32), jnp.asarray(hit % width, jnp.int32),
                       jnp.asarray(ids[hit], jnp.int32), jnp.ones(len(hit), jnp.float32),
                       height, width)


def pixel_barycentrics(vertices: jax.Array, faces: jax.Array, raster: PixelRaster,
                       camera: Camera) -> jax.Array:
    """(P,3) barycentric weights where each pixel's ray meets its triangle (perspective
    correct, differentiable in ``vertices (V,3)``)."""
    tri = vertices[faces[raster.face]]  # (P,3,3)
    a, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    d = jnp.stack([(raster.cols - camera.cx) / camera.fx, (raster.rows - camera.cy) / camera.fy,
                   jnp.ones(raster.cols.shape)], -1).astype(vertices.dtype)
    p = jnp.cross(d, e2)
    det = jnp.sum(e1 * p, -1)
    det = jnp.where(jnp.abs(det) < 1e-12, 1e-12, det)
    s = -a
    u = jnp.sum(s * p, -1) / det
    v = jnp.sum(d * jnp.cross(s, e1), -1) / det
    return jnp.stack([1.0 - u - v, u, v], -1)


def sample_texture(texture: jax.Array, uv: jax.Array) -> jax.Array:
    """Bilinear lookup of ``texture (T,T,C)`` at ``uv (P,2)`` (v up), clamped -> (P,C)."""
    size_v, size_u = texture.shape[:2]
    x = uv[:, 0] * size_u - 0.5
    y = (1.0 - uv[:, 1]) * size_v - 0.5
    return jnp.stack([jax.scipy.ndimage.map_coordinates(texture[..., c], [y, x], order=1,
                                                        mode="nearest")
                      for c in range(texture.shape[2])], -1)


def render(vertices: jax.Array, faces: jax.Array, uv_corners: jax.Array, texture: jax.Array,
           raster: PixelRaster, camera: Camera, background: jax.Array) -> jax.Array:
    """``background (H,W,3)`` with the covered pixels replaced by the textured mesh.

    uv_corners (F,3,2) the UV of each triangle corner; texture (T,T,3) linear RGB."""
    bary = pixel_barycentrics(vertices, faces, raster, camera)
    uv = jnp.einsum("pk,pkc->pc", bary, uv_corners[raster.face])
    colour = sample_texture(texture, uv)
    keep = raster.valid[:, None]
    rows = jnp.where(raster.valid > 0, raster.rows, 0)
    cols = jnp.where(raster.valid > 0, raster.cols, 0)
    base = background[rows, cols]
    return background.at[rows, cols].set(keep * colour + (1 - keep) * base)


def _gaussian_kernel(sigma: float) -> np.ndarray:
    radius = max(1, int(np.ceil(3 * sigma)))
    x = np.arange(-radius, radius + 1, dtype=np.float64)
    k = np.exp(-0.5 * (x / sigma) ** 2)
    return (k / k.sum()).astype(np.float32)


def gaussian_blur(image: jax.Array, sigma: float) -> jax.Array:
    """Separable Gaussian blur of ``image (H,W,C)`` (σ in pixels, edges replicated)."""
    k = jnp.asarray(_gaussian_kernel(sigma), image.dtype)
    r = (k.shape[0] - 1) // 2
    x = jnp.pad(image, ((r, r), (r, r), (0, 0)), mode="edge")
    x = jnp.moveaxis(x, -1, 0)[:, None]  # (C,1,H,W)
    x = jax.lax.conv_general_dilated(x, k[None, None, :, None], (1, 1), "VALID")
    x = jax.lax.conv_general_dilated(x, k[None, None, None, :], (1, 1), "VALID")
    return jnp.moveaxis(x[:, 0], 0, -1)


def ratio_of_gaussians(image: jax.Array, sigma_small: float = 1.0, sigma_large: float = 4.0,
                       eps: float = 0.02) -> jax.Array:
    """Γ(I) = G_σ1 * I / (G_σ2 * I + ε), per channel, ``image (H,W,C)`` linear in [0, 1]."""
    return gaussian_blur(image, sigma_small) / (gaussian_blur(image, sigma_large) + eps)


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class PhotometricFrame:
    """One frame for E_U: ``observed (H,W,3)`` and ``background (H,W,3)`` linear images, the
    precomputed ``observed_rog = Γ(observed)``, ``mask (H,W)`` weights of the pixels compared
    (1 near the body, 0 elsewhere), the ``raster`` and ``camera`` of that image."""

    observed_rog: jax.Array
    background: jax.Array
    mask: jax.Array
    raster: PixelRaster
    camera: Camera


def photometric_residuals(vertices: jax.Array, faces: jax.Array, uv_corners: jax.Array,
                          texture: jax.Array, frame: PhotometricFrame) -> jax.Array:
    """``mask · (Γ(I) − Γ(Ĩ))`` over all pixels and channels, (H·W·3,); its squared norm is
    E_U. vertices (V,3) in the camera's frame."""
    rendered = render(vertices, faces, uv_corners, texture, frame.raster, frame.camera,
                      frame.background)
    return ((frame.observed_rog - ratio_of_gaussians(rendered)) * frame.mask[..., None]
            ).reshape(-1)


def downsample(image: np.ndarray, factor: int) -> np.ndarray:
    """Average ``factor``² pixel blocks of ``image (H,W,C)`` (numpy; edges cropped)."""
    if factor == 1:
        return np.asarray(image)
    h, w = (image.shape[0] // factor) * factor, (image.shape[1] // factor) * factor
    x = np.asarray(image[:h, :w], np.float64)
    return x.reshape(h // factor, factor, w // factor, factor, -1).mean(axis=(1, 3))
