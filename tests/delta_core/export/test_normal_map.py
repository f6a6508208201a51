"""Normal maps from known displacements: a sinusoid, a bump, masked texels; UV scale."""

from __future__ import annotations

import numpy as np
import pytest

from delta_core.export.normal_map import normal_map_from_displacement, uv_scale

pytestmark = pytest.mark.unit

QUANTUM = 1.0 / 127.5  # one step of the 8-bit encoding


def decode(normal_map: np.ndarray) -> np.ndarray:
    return normal_map.astype(np.float64) / 127.5 - 1.0


def test_sinusoid_along_u_tilts_normals_by_its_slope():
    h, w, amplitude, waves, su = 16, 256, 0.005, 2, 0.25  # 5 mm ripples, 0.25 m per unit u
    u = (np.arange(w) + 0.5) / w
    displacement = np.tile(amplitude * np.sin(2 * np.pi * waves * u), (h, 1))
    n = decode(normal_map_from_displacement(displacement, su, 0.5))
    slope = amplitude * 2 * np.pi * waves * np.cos(2 * np.pi * waves * u) / su
    expected = np.stack([-slope, np.zeros(w), np.ones(w)], axis=1)
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    # interior columns (central differences), every row alike
    np.testing.assert_allclose(n[:, 1:-1], np.broadcast_to(expected[1:-1], (h, w - 2, 3)),
                               atol=1.5 * QUANTUM)
    assert abs(slope).max() > 0.2  # the tilt is well above the quantisation


def test_bump_tilts_normals_away_from_its_centre_with_green_up():
    h = w = 64
    rows, cols = np.mgrid[0:h, 0:w]
    bump = 0.003 * np.exp(-((rows - 32) ** 2 + (cols - 32) ** 2) / (2 * 6.0 ** 2))
    n = decode(normal_map_from_displacement(bump, 0.2, 0.2))
    assert n[24, 32, 1] > 0.05  # above the centre (image up = +v): tilts up, green > 128
    assert n[40, 32, 1] < -0.05
    assert n[32, 40, 0] > 0.05 and n[32, 24, 0] < -0.05  # right of centre = +u: red > 128
    np.testing.assert_allclose(n[32, 32], [0, 0, 1], atol=QUANTUM)


def test_flat_and_masked_texels_get_the_flat_normal():
    displacement = np.zeros((8, 8))
    displacement[:, :4] = np.nan
    encoded = normal_map_from_displacement(displacement, 0.1, 0.1)
    assert encoded.dtype == np.uint8 and encoded.shape == (8, 8, 3)
    np.testing.assert_array_equal(encoded.reshape(-1, 3), np.tile([128, 128, 255], (64, 1)))


def test_scale_map_per_texel():
    displacement = np.tile(np.linspace(0.0, 0.01, 32), (4, 1))  # 1 cm over the u range
    scale = np.full((4, 32), 0.1)
    scale[:, 16:] = 0.4  # the right half is stretched 4 times over the surface
    n = decode(normal_map_from_displacement(displacement, scale, 0.1))
    left, right = -n[0, 8, 0] / n[0, 8, 2], -n[0, 24, 0] / n[0, 24, 2]
    assert left == pytest.approx(0.1, abs=0.01) and right == pytest.approx(0.025, abs=0.01)


def test_uv_scale_of_the_test_tube(make_arm):
    mesh = make_arm()
    su, sv = uv_scale(mesh.vertices, mesh.faces, mesh.uvs, mesh.uv_faces)
    around = 16 * 2 * 0.04 * np.sin(np.pi / 16)  # the 16-gon's perimeter
    assert su == pytest.approx(around, rel=1e-4)
    assert sv == pytest.approx(0.6, rel=1e-4)
