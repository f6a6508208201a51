import jax
import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.objectives.photometric import (
    Camera,
    PhotometricFrame,
    downsample,
    photometric_residuals,
    pixel_barycentrics,
    rasterise,
    ratio_of_gaussians,
    render,
)

pytestmark = pytest.mark.unit
CAM = Camera(jnp.float32(60.0), jnp.float32(60.0), jnp.float32(31.5), jnp.float32(23.5))
H, W = 48, 64


def textured_plane(rng):
    """A 0.4 m square plane 1 m in front of the camera, tilted, with a random smooth texture."""
    n = 6
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    uv = np.c_[u.ravel(), v.ravel()]
    verts = np.c_[(uv[:, 0] - 0.5) * 0.4, (0.5 - uv[:, 1]) * 0.4, np.full(n * n, 1.0)]
    verts[:, 2] += 0.2 * verts[:, 0]  # tilt
    faces = []
    for i in range(n - 1):
        for j in range(n - 1):
            a = i * n + j
            faces += [[a, a + n, a + 1], [a + 1, a + n, a + n + 1]]
    faces = np.asarray(faces)
    tex = rng.uniform(0.1, 0.9, (16, 16, 3))
    tex = np.kron(tex, np.ones((4, 4, 1)))  # 64² blocky texture: strong gradients
    return verts.astype(np.float32), faces, uv.astype(np.float32), tex.astype(np.float32)


def test_barycentrics_reproduce_the_pixel_ray_and_lie_inside_triangles():
    verts, faces, _, _ = textured_plane(np.random.default_rng(0))
    raster = rasterise(verts, faces, CAM, H, W)
    bary = np.asarray(pixel_barycentrics(jnp.asarray(verts), jnp.asarray(faces), raster, CAM))
    assert bary.min() > -1e-4 and np.allclose(bary.sum(1), 1, atol=1e-5)
    pts = np.einsum("pk,pkc->pc", bary, verts[faces[np.asarray(raster.face)]])
    proj = pts[:, :2] / pts[:, 2:] * 60.0 + [31.5, 23.5]
    assert np.abs(proj - np.c_[raster.cols, raster.rows]).max() < 1e-3


def test_photometric_gradient_matches_finite_differences():
    jax.config.update("jax_enable_x64", True)
    try:
        rng = np.random.default_rng(1)
        verts, faces, uv, tex = textured_plane(rng)
        f64 = np.float64
        cam = Camera(*(jnp.asarray(f64(c)) for c in (60.0, 60.0, 31.5, 23.5)))
        raster = rasterise(verts, faces, cam, H, W)
        uv_corners = jnp.asarray(uv[faces], f64)
        bg = jnp.asarray(rng.uniform(0, 1, (H, W, 3)))
        observed = render(jnp.asarray(verts, f64) + 0.003, jnp.asarray(faces), uv_corners,
                          jnp.asarray(tex, f64), raster, cam, bg)
        frame = PhotometricFrame(ratio_of_gaussians(observed), bg, jnp.ones((H, W)), raster,
                                 cam)

        def energy(v):
            r = photometric_residuals(v, jnp.asarray(faces), uv_corners, jnp.asarray(tex, f64),
                                      frame)
            return jnp.sum(r * r)

        v0 = jnp.asarray(verts, f64)
        grad = np.asarray(jax.grad(energy)(v0))
        assert np.abs(grad).max() > 1e-3  # the texture does pull on the vertices
        for k in rng.choice(len(verts), 6, replace=False):
            for c in range(3):
                e = np.zeros(verts.shape)
                e[k, c] = 1e-6
                fd = (energy(v0 + e) - energy(v0 - e)) / 2e-6
                assert abs(fd - grad[k, c]) <= 1e-4 * max(1.0, abs(fd))
    finally:
        jax.config.update("jax_enable_x64", False)


def test_ratio_of_gaussians_cancels_smooth_shading():
    rng = np.random.default_rng(2)
    albedo = jnp.asarray(np.kron(rng.uniform(0.2, 0.8, (12, 16, 3)), np.ones((4, 4, 1))),
                         jnp.float32)
    shading = jnp.asarray(np.linspace(0.4, 1.0, W)[None, :, None] * np.ones((H, 1, 1)),
                          jnp.float32)
    a = ratio_of_gaussians(albedo, eps=1e-6)
    b = ratio_of_gaussians(albedo * shading, eps=1e-6)
    inner = (slice(8, -8), slice(8, -8))
    assert float(jnp.abs(a - b)[inner].mean()) < 0.02
    assert float(jnp.abs(albedo - albedo * shading)[inner].mean()) > 0.1


def test_downsample_averages_blocks():
    img = np.arange(16, dtype=float).reshape(4, 4, 1)
    assert downsample(img, 2)[..., 0].tolist() == [[2.5, 4.5], [10.5, 12.5]]
