import numpy as np
import pytest

from delta_core.synth.texture import INK, Outfit, paint, texel_surface

pytestmark = pytest.mark.unit

NAMES = ("Hips", "Spine", "LeftUpLeg", "LeftLeg", "RightLeg", "Neck", "Head", "LeftArm",
         "RightArm")
#: A 1 m wide, 2 m tall "body" in the x-y plane, facing +z, laid out as the whole UV square.
N = 41


def _sheet():
    x, y = np.meshgrid(np.linspace(0, 1, N), np.linspace(0, 2, N))
    verts = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    uvs = np.stack([x.ravel(), y.ravel() / 2], axis=1)
    i = np.arange(N - 1)
    a = (i[:, None] * N + i[None, :]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + N + 1], 1), np.stack([a, a + N + 1, a + N], 1)])
    bone = np.select([verts[:, 1] > 1.75, verts[:, 1] > 1.1, verts[:, 1] > 0.7], [6, 1, 0], 2)
    weights = np.eye(len(NAMES))[bone]
    normals = np.tile([0.0, 0.0, 1.0], (len(verts), 1))
    return verts, faces, uvs, weights, normals


def test_texels_map_onto_the_surface_they_cover():
    verts, faces, uvs, weights, normals = _sheet()
    surface = texel_surface(uvs, faces, verts, normals, faces, weights, 64)
    centres = (np.arange(64) + 0.5) / 64
    assert (surface.bone >= 0).all()
    assert np.allclose(surface.points[0, :, 0], centres, atol=1e-6)  # u -> x
    assert np.allclose(surface.points[:, 0, 1], 2 * (1 - centres), atol=1e-6)  # row 0 is v = 1
    assert surface.bone[0, 0] == NAMES.index("Head") and surface.bone[-1, 0] == 2
    assert np.allclose(surface.normals[..., 2], 1.0)


def test_paint_dresses_the_body_and_stamps_it():
    verts, faces, uvs, weights, normals = _sheet()
    surface = texel_surface(uvs, faces, verts, normals, faces, weights, 128)
    joints = np.array([[0.5, y, 0.0] for y in (0.9, 1.2, 0.85, 0.45, 0.45, 1.6, 1.7, 1.5, 1.5)])
    joints[7:, 0] = [1.0, 0.0]  # shoulders at the sheet's edges
    outfit = Outfit(skin=np.array([0.5, 0.35, 0.25]), top=np.array([0.5, 0.0, 0.0]),
                    bottom=np.array([0.0, 0.0, 0.5]), hair=np.array([0.1, 0.05, 0.0]),
                    top_hem_m=0.1, shorts_cover=0.5)
    image = paint(surface, joints, NAMES, outfit, np.random.default_rng(0), n_stamps=30)
    assert image.shape == (128, 128, 3) and image.min() >= 0 and image.max() <= 1
    y = surface.points[..., 1]
    torso = (y > 1.1) & (y < 1.5)
    pelvis = (y > 0.75) & (y < 0.95)
    assert np.isclose(image[torso], outfit.top, atol=1e-6).all(1).mean() > 0.8
    assert np.isclose(image[pelvis], outfit.bottom, atol=1e-6).all(1).mean() > 0.8
    ink = np.isclose(image, INK, atol=1e-6).all(axis=2)
    assert 0.003 < ink.mean() < 0.2
    again = paint(surface, joints, NAMES, outfit, np.random.default_rng(0), n_stamps=30)
    assert np.array_equal(image, again)
