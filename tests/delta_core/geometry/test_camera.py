import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from delta_core.geometry.camera import (
    Intrinsics,
    backproject,
    backproject_pixels,
    distort,
    project,
    undistort,
)

pytestmark = pytest.mark.unit

KINECT = Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5)
# a Kinect v2 depth camera's factory distortion (libfreenect2 order: k1, k2, p1, p2, k3)
KINECT_DISTORTED = Intrinsics(fx=365.5, fy=365.5, cx=255.5, cy=211.5, k1=0.0906, k2=-0.2707,
                              p1=0.0012, p2=-0.0008, k3=0.0936)


def test_pinhole_backprojection_is_exact():
    depth = np.zeros((424, 512), np.float32)
    depth[211, 255] = 2.0  # half a pixel left/up of the principal point
    depth[0, 511] = 1.0
    points, pixels = backproject(depth, KINECT)
    assert pixels.tolist() == [[511, 0], [255, 211]]
    np.testing.assert_allclose(points[1], [-0.5 * 2 / 365.5, -0.5 * 2 / 365.5, 2.0], rtol=1e-6)
    np.testing.assert_allclose(points[0], [255.5 / 365.5, -211.5 / 365.5, 1.0], rtol=1e-6)
    assert points.dtype == np.float32


@settings(max_examples=40, deadline=None)
@given(k1=st.floats(-0.3, 0.3), k2=st.floats(-0.3, 0.3), k3=st.floats(-0.1, 0.1),
       p1=st.floats(-0.005, 0.005), p2=st.floats(-0.005, 0.005))
def test_undistort_inverts_distort(k1, k2, k3, p1, p2):
    # a real lens's radial map r -> r (1 + k1 r^2 + k2 r^4 + k3 r^6) is monotonic over the image
    r2 = np.linspace(0, 0.61, 50)
    assume(np.all(1 + 3 * k1 * r2 + 5 * k2 * r2**2 + 7 * k3 * r2**3 > 0.2))
    intr = Intrinsics(365.5, 365.5, 255.5, 211.5, k1, k2, p1, p2, k3)
    grid = np.stack(np.meshgrid(np.linspace(-0.6, 0.6, 9), np.linspace(-0.5, 0.5, 7)), -1)
    xy = grid.reshape(-1, 2)
    np.testing.assert_allclose(undistort(distort(xy, intr), intr), xy, atol=1e-9)


def test_projection_round_trip_with_distortion():
    rng = np.random.default_rng(1)
    pixels = np.stack([rng.uniform(0, 511, 500), rng.uniform(0, 423, 500)], 1)
    z = rng.uniform(0.5, 4.5, 500)
    points = backproject_pixels(pixels, z, KINECT_DISTORTED)
    np.testing.assert_allclose(points[:, 2], z, rtol=1e-6)
    np.testing.assert_allclose(project(points, KINECT_DISTORTED), pixels, atol=1e-3)
    # distortion matters: ignoring it misplaces corner pixels by many pixels
    assert np.abs(project(points, KINECT) - pixels).max() > 5


def test_points_behind_the_camera_do_not_project():
    uv = project(np.array([[0.1, 0.2, -1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), KINECT)
    assert np.isnan(uv[:2]).all()
    np.testing.assert_allclose(uv[2], [255.5, 211.5])
