"""Texture blending on scenes whose answer is known."""

import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.geometry.camera import Intrinsics
from delta_core.geometry.color import from_srgb8, to_srgb8
from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.objectives.photometric import Camera, rasterise, render
from delta_core.stages.texture_map import TextureSettings, blend_texture, blend_weights

pytestmark = pytest.mark.unit
INTR = Intrinsics(200.0, 200.0, 63.5, 47.5)
CAM = Camera(*(jnp.float32(x) for x in (200.0, 200.0, 63.5, 47.5)))
H, W = 96, 128


def plane(n: int = 8, size: float = 0.3):
    """A square grid in the x-y plane through the origin, facing -z, UVs = its layout."""
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    uv = np.c_[u.ravel(), v.ravel()]
    verts = np.c_[(uv[:, 0] - 0.5) * size, (0.5 - uv[:, 1]) * size, np.zeros(n * n)]
    faces = []
    for i in range(n - 1):
        for j in range(n - 1):
            a = i * n + j
            faces += [[a, a + 1, a + n], [a + 1, a + n + 1, a + n]]
    return verts, np.asarray(faces), uv


def seen_from(verts: np.ndarray, angle_deg: float, distance: float = 1.0) -> np.ndarray:
    """The plane turned by ``angle_deg`` about the vertical, ``distance`` in front."""
    a = np.radians(angle_deg)
    rot = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    return verts @ rot.T + [0.0, 0.0, distance]


def test_plane_normals_face_the_camera():
    verts, faces, _ = plane()
    v = seen_from(verts, 0.0)
    n = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    assert (n[:, 2] < 0).all()


def test_weights_follow_the_viewing_angle_and_drop_grazing_views():
    s = TextureSettings(power=2.0, min_cos=0.3)
    w = blend_weights(np.cos(np.radians([0.0, 60.0, 80.0])), s)
    np.testing.assert_allclose(w, [1.0, 0.25, 0.0], atol=1e-12)


def test_plane_seen_from_known_angles_blends_by_those_weights():
    verts, faces, uv = plane()
    atlas = uv_atlas(uv, faces, 16)
    red, blue, green = (np.full((H, W, 3), c, np.uint8) for c in
                        ([200, 40, 40], [40, 40, 200], [40, 200, 40]))
    frames = [(seen_from(verts, 0.0), red, None), (seen_from(verts, 60.0), blue, None),
              (seen_from(verts, 80.0), green, None)]   # cos 80° < min_cos: ignored
    tex = blend_texture(atlas, faces, frames, INTR, TextureSettings(size=16))
    # texels near the plane's centre are seen in all three views
    centre = tex.srgb[6:10, 6:10].reshape(-1, 3)
    lin = (1.0 * from_srgb8(np.array([200, 40, 40])) + 0.25 * from_srgb8(np.array([40, 40, 200])))
    expect = to_srgb8(lin / 1.25)
    assert np.abs(centre.astype(int) - expect.astype(int)).max() <= 2
    np.testing.assert_allclose(tex.weight[6:10, 6:10], 1.25, atol=0.03)


def test_a_textured_plane_is_recovered_from_its_own_renderings():
    verts, faces, uv = plane(12)
    rng = np.random.default_rng(0)
    truth = np.kron(rng.uniform(0.05, 0.95, (8, 8, 3)), np.ones((8, 8, 1)))  # 64² blocks
    atlas = uv_atlas(uv, faces, 64)
    frames = []
    for angle in (-30.0, 0.0, 25.0):
        v = seen_from(verts, angle, 0.8)
        raster = rasterise(v, faces, CAM, H, W)
        img = render(jnp.asarray(v, jnp.float32), jnp.asarray(faces),
                     jnp.asarray(uv[faces], jnp.float32), jnp.asarray(truth, jnp.float32),
                     raster, CAM, jnp.zeros((H, W, 3)))
        frames.append((v, to_srgb8(np.asarray(img)), None))
    tex = blend_texture(atlas, faces, frames, INTR, TextureSettings(size=64))
    got = from_srgb8(tex.srgb)
    # away from block edges (where resampling blurs) the blend returns the painted colours
    inner = np.zeros((64, 64), bool)
    for k in range(8):
        for m in range(8):
            inner[8 * k + 2: 8 * k + 6, 8 * m + 2: 8 * m + 6] = True
    inner &= tex.weight > 0
    assert inner.sum() > 0.9 * 64 * 16  # nearly every block centre is seen
    assert np.abs(got[inner] - truth[inner]).mean() < 0.02


def test_views_that_disagree_with_the_measured_depth_are_dropped():
    from delta_core.stages.texture_map import DepthCheck

    verts, faces, uv = plane()
    v = seen_from(verts, 0.0)
    depth = np.full((H, W), 1.0)
    depth[:, : W // 2] = 2.5  # the left half of the image saw the wall behind
    check = DepthCheck(depth, INTR, np.eye(3), np.zeros(3))
    pts = np.array([[0.05, 0.0, 1.0], [-0.05, 0.0, 1.0], [0.05, 0.0, 1.05]])
    assert check.agrees(pts, 0.02).tolist() == [True, False, False]
    atlas = uv_atlas(uv, faces, 16)
    red = np.full((H, W, 3), (200, 40, 40), np.uint8)
    tex = blend_texture(atlas, faces, [(v, red, check)], INTR, TextureSettings(size=16))
    assert (tex.weight[:, :6] == 0).all() and (tex.weight[:, 10:] > 0).all()


def test_a_frame_adds_only_texels_on_triangles_facing_it_with_every_seen_texel_kept():
    """A frame's contribution leaves out the texels of triangles turned away from the camera
    (the back of a closed box), and gives the others exactly the colours and weights of
    :func:`view_contributions` over every texel; contributions of two views add up to the
    blend of both."""
    from delta_core.model import vertex_normals
    from delta_core.stages.texture_map import (
        finish_blend,
        frame_contribution,
        view_contributions,
    )

    verts, faces, uv = plane(6, 0.2)
    front = seen_from(verts, 20.0, 0.8)
    back = seen_from(verts, 20.0, 0.9)  # a twin plane behind, wound to face away
    mesh = np.concatenate([front, back])
    both = np.concatenate([faces, faces[:, ::-1] + len(verts)])
    atlas = uv_atlas(np.concatenate([uv * [0.5, 1.0], uv * [0.5, 1.0] + [0.5, 0.0]]), both, 32)
    ok = atlas.covered
    face_ids, bary = atlas.face[ok], atlas.bary[ok]
    image = np.random.default_rng(1).integers(0, 255, (H, W, 3), dtype=np.uint8)
    s = TextureSettings(size=32)
    texels, colours, w = frame_contribution(mesh, image, None, face_ids, bary, both, INTR, s)
    assert len(texels) < len(face_ids)
    assert (face_ids[texels] < len(faces)).all()          # the front plane's texels only
    vn = np.asarray(vertex_normals(jnp.asarray(mesh, jnp.float32), jnp.asarray(both)))
    corners = both[face_ids]
    pts = np.einsum("nk,nkc->nc", bary, mesh[corners])
    nrm = np.einsum("nk,nkc->nc", bary, vn[corners])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    all_c, all_w = view_contributions(pts, nrm, mesh, both, from_srgb8(image), INTR, s)
    assert all_w[np.setdiff1d(np.arange(len(face_ids)), texels)].max() == 0.0
    np.testing.assert_allclose(w, all_w[texels], atol=1e-6)
    np.testing.assert_allclose(colours, all_c[texels], atol=1e-6)
    other = seen_from(verts, -30.0, 0.8)
    mesh2 = np.concatenate([other, seen_from(verts, -30.0, 0.9)])
    t2, c2, w2 = frame_contribution(mesh2, image, None, face_ids, bary, both, INTR, s)
    total, weight = np.zeros((len(face_ids), 3)), np.zeros(len(face_ids))
    for t, c, ww in ((texels, colours, w), (t2, c2, w2)):
        total[t] += c * ww[:, None]
        weight[t] += ww
    summed = finish_blend(atlas, total, weight)
    blended = blend_texture(atlas, both, [(mesh, image, None), (mesh2, image, None)], INTR, s)
    np.testing.assert_array_equal(summed.srgb, blended.srgb)
