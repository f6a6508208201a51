import pytest

from delta_core.geometry.sensor_checks import check_intrinsics

pytestmark = pytest.mark.unit


@pytest.mark.parametrize(("size", "intrinsics"), [
    ((512, 424), (365.5, 365.5, 255.5, 211.5)),  # Kinect v2
    ((640, 480), (383.0, 383.0, 320.1, 241.6)),  # RealSense D435 at 640x480
])
def test_depth_sensors_pass(size, intrinsics):
    check = check_intrinsics(*size, *intrinsics)
    assert check.ok and check.refusals == () and check.warnings == ()
    assert 60 < check.fov_deg < 90


def test_non_square_pixels_are_refused():
    check = check_intrinsics(512, 424, 365.5, 365.5 / 1.47, 255.5, 211.5)
    assert not check.ok
    assert check.refusals == ("non-square pixels: fx/fy = 1.47 (depth sensors have 1; are "
                              "these another image size's intrinsics?)",)


@pytest.mark.parametrize(("fx", "fov"), [(1060.0, "27 degree"), (100.0, "137 degree")])
def test_an_implausible_field_of_view_is_refused(fx, fov):
    check = check_intrinsics(512, 424, fx, fx, 255.5, 211.5)
    assert not check.ok and fov in check.refusals[0] and "40-120 degrees" in check.refusals[0]


def test_an_off_centre_principal_point_is_warned_about():
    check = check_intrinsics(512, 424, 365.5, 365.5, 400.0, 211.5)
    assert check.ok and "28% of the width" in check.warnings[0]
    assert check_intrinsics(512, 424, 365.5, 365.5, 300.0, 211.5).warnings == ()


def test_focal_lengths_must_be_positive():
    assert not check_intrinsics(512, 424, 0.0, 365.5, 255.5, 211.5).ok
