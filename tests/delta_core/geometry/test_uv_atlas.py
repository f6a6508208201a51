import numpy as np
import pytest

from delta_core.geometry.uv_atlas import pad_seams, sample_uv, uv_atlas

pytestmark = pytest.mark.unit


def test_texels_of_a_two_triangle_layout_map_back_to_their_uv():
    # the left half of the UV square as two triangles; the right half is outside the layout
    uvs = np.array([[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [0.0, 1.0]])
    uv_faces = np.array([[0, 1, 2], [0, 2, 3]])
    atlas = uv_atlas(uvs, uv_faces, 16)
    assert atlas.covered[:, :8].all() and not atlas.covered[:, 8:].any()
    assert np.allclose(atlas.bary[atlas.covered].sum(1), 1.0, atol=1e-5)
    # interpolating the uvs at the texels gives the texel centres back
    uv = atlas.surface_points(np.c_[uvs, np.zeros(4)], uv_faces)[:, :2]
    rows, cols = np.nonzero(atlas.covered)
    expect = np.c_[(cols + 0.5) / 16, 1 - (rows + 0.5) / 16]
    assert np.abs(uv - expect).max() < 1e-5


def test_pad_seams_fills_empty_texels_from_the_nearest_filled_one():
    img = np.zeros((4, 4, 3))
    filled = np.zeros((4, 4), bool)
    img[0, 0], filled[0, 0] = (1, 0, 0), True
    img[3, 3], filled[3, 3] = (0, 0, 1), True
    out = pad_seams(img, filled)
    assert (out[0, 1] == (1, 0, 0)).all() and (out[3, 2] == (0, 0, 1)).all()
    assert (out[filled] == img[filled]).all()


def test_texture_lookup_is_bilinear_with_v_up():
    image = np.arange(16, dtype=np.float64).reshape(4, 4, 1)
    centre_top_left = np.array([[0.125, 0.875]])  # texel row 0 is v = 1
    assert sample_uv(image, centre_top_left)[0, 0] == pytest.approx(0.0)
    between = np.array([[0.25, 0.875]])
    assert sample_uv(image, between)[0, 0] == pytest.approx(0.5)
    gray = np.arange(16, dtype=np.float64).reshape(4, 4)  # a map without channels
    assert sample_uv(gray, between)[0] == pytest.approx(0.5)
