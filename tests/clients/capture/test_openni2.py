"""The OpenNI2 backend: calibration from fields of view, and the real library (Debian's
``libopenni2-0`` through the ``openni`` bindings): no sensor plugged in is reported, and its
``Dummy`` test device streams through the kiosk flow into a valid recording."""

import importlib.util
import math
import subprocess
import sys
from pathlib import Path

import pytest
from delta_capture.devices.openni2 import (
    NOMINAL_BASELINE_M,
    library_dir,
    openni_calibration,
    search_dirs,
)
from delta_capture.errors import DeviceError

FOV = (math.radians(58.5), math.radians(45.6))
COLOR_FOV = (math.radians(62.0), math.radians(48.6))


@pytest.mark.unit
def test_registered_depth_shares_the_colour_camera():
    c = openni_calibration((640, 480), FOV, (1280, 960), COLOR_FOV, 0.001, registered=True)
    assert c.translation_m == (0, 0, 0) and c.rotation[0] == (1.0, 0.0, 0.0)
    assert c.depth.fx * 2 == pytest.approx(c.color.fx)  # same camera, half the pixels
    assert c.color.fx == pytest.approx(1280 / (2 * math.tan(COLOR_FOV[0] / 2)))


@pytest.mark.unit
def test_unregistered_depth_has_its_own_camera_and_the_nominal_baseline():
    c = openni_calibration((640, 480), FOV, (640, 480), COLOR_FOV, 0.0001, registered=False)
    assert c.depth.fx == pytest.approx(640 / (2 * math.tan(FOV[0] / 2)))
    assert c.depth.fx != pytest.approx(c.color.fx)
    assert c.translation_m == (NOMINAL_BASELINE_M, 0.0, 0.0) and c.depth_unit_m == 0.0001


@pytest.mark.unit
def test_library_is_found_as_installed_or_through_links_to_debians(tmp_path):
    with pytest.raises(DeviceError, match="apt-get install libopenni2-0"):
        library_dir([tmp_path / "none", tmp_path])
    redist = tmp_path / "redist"
    redist.mkdir()
    (redist / "libOpenNI2.so").write_bytes(b"")
    assert library_dir([tmp_path, redist]) == str(redist)
    debian = tmp_path / "debian"
    (debian / "OpenNI2" / "Drivers").mkdir(parents=True)
    (debian / "libOpenNI2.so.0").write_bytes(b"so")
    shim = Path(library_dir([debian]))
    assert (shim / "libOpenNI2.so").read_bytes() == b"so"
    assert (shim / "OpenNI2" / "Drivers").resolve() == (debian / "OpenNI2" / "Drivers").resolve()
    assert search_dirs({"OPENNI2_REDIST": str(redist)})[0] == redist


def _need_real_library() -> None:
    if importlib.util.find_spec("openni") is None:
        pytest.skip("the openni bindings are not installed (pip install 'delta-capture[openni2]')")
    try:
        library_dir()
    except DeviceError as exc:
        pytest.skip(f"libopenni2-0 is not installed: {exc}")


@pytest.mark.integration
def test_real_library_loads_and_reports_no_device():
    _need_real_library()
    from delta_capture.devices import open_device

    with pytest.raises(DeviceError, match="no OpenNI2 device found: plug in the sensor"):
        open_device("openni2")
    with pytest.raises(DeviceError, match="no such OpenNI2 recording"):
        open_device("openni2", "/nonexistent/take.oni")


#: The command line in a process that skips interpreter shutdown: OpenNI2's ``Dummy`` test
#: driver crashes in ``oniShutdown`` (the bindings' atexit hook) once one of its devices was
#: opened.
CLI_WITHOUT_SHUTDOWN = ("import os, sys\nfrom delta_capture.cli import main\n"
                        "rc = main(sys.argv[1:])\nsys.stdout.flush()\nos._exit(rc)\n")


@pytest.mark.integration
def test_dummy_device_streams_into_a_recording_the_core_accepts(tmp_path):
    _need_real_library()
    from delta_core.io.recording import open_recording, validate_recording

    spool = tmp_path / "spool"
    run = subprocess.run([sys.executable, "-c", CLI_WITHOUT_SHUTDOWN, "--device", "openni2",
                          "Dummy", "--no-upload", "--spool", str(spool), "--duration", "1",
                          "--step-out", "0", "--countdown", "0", "--sex", "male",
                          "--no-checks"],  # the driver's pattern holds no person
                         capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "openni2 (OpenNI 2.2.0, Dummy): depth 320x240, colour 320x240, 30 fps" in run.stdout
    (archive,) = spool.glob("pending/*/recording.tar")
    with open_recording(archive) as rec:
        validate_recording(rec, decode=True)
        m = rec.manifest
        assert (m.device.kind, m.device.serial, m.device.fov) == ("openni2", "Dummy", "nominal")
        assert m.depth_size == (320, 240) and m.depth.unit_m == 0.001
        assert m.depth_to_color.translation_m == [NOMINAL_BASELINE_M, 0.0, 0.0]
        t = [f.t_ms for f in m.frames]
        assert 15 <= len(t) <= 32 and t[0] == 0.0 and t[-1] <= 1000.0
        # device time: the driver's 33 ms ticks (a frame may drop on a busy machine)
        assert all(b > a and (b - a) % 33.0 == 0 for a, b in zip(t, t[1:], strict=False))
        assert 1.5 < float(rec.depth_m(len(t) // 2).max()) <= 2.1  # the driver's 2 m pattern
