"""The writer makes recordings the fitting core's reader accepts, from raw sensor units or from
metres, and refuses what would break the format."""

import json

import numpy as np
import pytest
from delta_recording import RecordingFormatError, RecordingWriter, pack_tar

from tests.recording.conftest import HC, WC, H, W, make_head, raw_frame

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("suffix", [".png", ".jpg"])
def test_raw_depth_round_trips_through_the_core_reader(tmp_path, head, suffix):
    from delta_core.io.images import read_header
    from delta_core.io.recording import open_recording, validate_recording

    rng = np.random.default_rng(1)
    background = raw_frame(rng)
    made = [(i * 33.4, *raw_frame(rng)) for i in range(5)]
    with RecordingWriter(tmp_path / "rec", head, color_suffix=suffix) as w:
        w.add_background(*background)
        for t, depth, color in made:
            w.add_frame(t, depth, color)
    with open_recording(pack_tar(tmp_path / "rec", tmp_path / "rec.tar")) as rec:
        validate_recording(rec, decode=True)
        m = rec.manifest
        assert len(rec) == 5 and m.device.kind == "openni2" and m.device.registered is True
        assert m.subject.sex == "male" and (m.format, m.version) == ("delta-recording", 1)
        assert [f.t_ms for f in m.frames] == [t for t, _, _ in made]
        np.testing.assert_array_equal(rec.depth_m(3), made[3][1] * np.float32(0.0001))
        np.testing.assert_array_equal(rec.background_depth_m(),
                                      background[0] * np.float32(0.0001))
        if suffix == ".png":
            np.testing.assert_array_equal(rec.color(2), made[2][2])
        else:  # lossy: noise is smoothed, the mean colour stays
            np.testing.assert_allclose(rec.color(2).mean((0, 1)), made[2][2].mean((0, 1)),
                                       atol=2)
        depth_header = read_header(rec.path(m.frames[0].depth))
        color_header = read_header(rec.path(m.frames[0].color))
    assert (depth_header.channels, depth_header.pixel_type) == (1, "uint16")
    assert (color_header.channels, color_header.pixel_type) == (3, "uint8")
    assert m.frames[0].depth == "frames/000000_depth.png"
    assert m.frames[4].color == f"frames/000004_color{suffix}"
    assert m.background[0].color == f"background/color{suffix}"


def test_metre_depth_is_quantised_to_the_unit(tmp_path):
    from delta_core.io.recording import open_recording

    head = make_head(depth={**make_head()["depth"], "unit_m": 0.001})
    depth = np.full((H, W), 1.2346)
    depth[0, :4] = [np.nan, -1.0, 0.0, 70.0]  # none, none, none, out of range
    with RecordingWriter(tmp_path / "rec", head, color_suffix=".png") as w:
        w.add_background(depth.astype(np.float32), np.zeros((HC, WC, 3), np.uint8))
        w.add_frame(0.0, depth, np.zeros((HC, WC, 3), np.uint8))
    with open_recording(tmp_path / "rec") as rec:
        got = rec.depth_m(0)
        assert got[0, :4].tolist() == [0, 0, 0, 0]
        assert got[1, 1] == np.float32(1235) * np.float32(0.001)
        assert (rec.background_depth_m() == got).all()


def test_arrays_are_copied_so_buffers_may_be_reused(tmp_path, head):
    from delta_core.io.recording import open_recording

    depth = np.full((H, W), 1000, np.uint16)
    color = np.full((HC, WC, 3), 7, np.uint8)
    with RecordingWriter(tmp_path / "rec", head, color_suffix=".png") as w:
        w.add_background(depth, color)
        for k in range(6):
            depth[:] = 1000 + k
            color[:] = 7 + k
            w.add_frame(k, depth, color)
            depth[:], color[:] = 0, 0  # the device's next frame overwrites its buffers
    with open_recording(tmp_path / "rec") as rec:
        for k in range(6):
            assert (rec.depth_m(k) == np.float32(1000 + k) * np.float32(0.0001)).all()
            assert (rec.color(k) == 7 + k).all()


def test_refuses_wrong_images_and_time_going_back(tmp_path, head):
    w = RecordingWriter(tmp_path / "rec", head)
    depth, color = raw_frame(np.random.default_rng(0))
    with pytest.raises(ValueError, match=r"depth must be \(30, 40\), got \(29, 40\)"):
        w.add_frame(0.0, depth[1:], color)
    with pytest.raises(ValueError, match="uint16 raw units or floating-point metres, not int32"):
        w.add_frame(0.0, depth.astype(np.int32), color)
    with pytest.raises(ValueError, match=r"colour must be \(36, 48, 3\) uint8, got "
                                         r"\(36, 48, 3\) float32"):
        w.add_frame(0.0, depth, color.astype(np.float32))
    with pytest.raises(ValueError, match="colour must be"):
        w.add_background(depth, color[..., :2])
    assert w.add_frame(10.0, depth, color) == 0
    with pytest.raises(ValueError, match="t_ms 5.0 must be finite and non-decreasing"):
        w.add_frame(5.0, depth, color)
    with pytest.raises(ValueError, match="t_ms nan must be finite"):
        w.add_frame(float("nan"), depth, color)
    assert w.add_frame(10.0, depth, color) == 1  # equal times are allowed
    with pytest.raises(ValueError, match="leaves the recording"):
        w.ground_truth_path("../scan.ply")


def test_a_refused_manifest_is_not_written_and_the_writer_stays_open(tmp_path, head):
    rng = np.random.default_rng(0)
    w = RecordingWriter(tmp_path / "rec", head)
    w.add_background(*raw_frame(rng))
    with pytest.raises(RecordingFormatError, match=r"^recording\.json: frames: List "
                                                   "should have at least 1 item"):
        w.close()
    assert not (tmp_path / "rec" / "recording.json").exists()
    w.add_frame(0.0, *raw_frame(rng))
    root = w.close()
    manifest = json.loads((root / "recording.json").read_text())
    assert len(manifest["background"]) == 1 and len(manifest["frames"]) == 1
    assert not list(root.glob("*.partial"))


def test_an_unfinished_recording_has_no_manifest(tmp_path, head):
    with pytest.raises(RuntimeError), RecordingWriter(tmp_path / "rec", head) as w:
        w.add_background(*raw_frame(np.random.default_rng(0)))
        raise RuntimeError("device unplugged")
    assert not (tmp_path / "rec" / "recording.json").exists()
    with pytest.raises(RecordingFormatError, match="no recording.json"):
        pack_tar(tmp_path / "rec", tmp_path / "rec.tar")


def test_an_encoding_error_surfaces_in_the_caller(tmp_path, head):
    w = RecordingWriter(tmp_path / "rec", head)
    (tmp_path / "rec" / "frames").rmdir()  # nowhere to write the frames
    w.add_background(*raw_frame(np.random.default_rng(0)))
    w.add_frame(0.0, *raw_frame(np.random.default_rng(1)))
    with pytest.raises(FileNotFoundError):
        w.close()
    assert not (tmp_path / "rec" / "recording.json").exists()


@pytest.mark.parametrize(("change", "message"), [
    ({"format": "other"}, r"^manifest: format 'other' is not 'delta-recording'"),
    ({"fps": "fast"}, r"^manifest: fps: Input should be a valid number"),
    ({"depth": {"width": 4, "height": 3, "unit_m": 0.001}}, r"^manifest: depth\.intrinsics: "
                                                            "Field required"),
])
def test_a_bad_head_is_refused_naming_the_field(tmp_path, change, message):
    with pytest.raises(RecordingFormatError, match=message):
        RecordingWriter(tmp_path / "rec", make_head(**change))
    assert not (tmp_path / "rec").exists()


def test_refuses_a_full_folder_and_listed_images(tmp_path, head):
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    with pytest.raises(RecordingFormatError, match="output folder exists and is not empty"):
        RecordingWriter(tmp_path / "full", head)
    with pytest.raises(ValueError, match="must not list background or frames"):
        RecordingWriter(tmp_path / "a", {**head, "frames": [{"index": 0}]})
    with pytest.raises(ValueError, match=r"color_suffix must be \.jpg or \.png"):
        RecordingWriter(tmp_path / "b", head, color_suffix=".webp")


def test_copies_the_head_of_another_recording(tmp_path, head):
    from delta_core.io.recording import open_recording

    rng = np.random.default_rng(0)
    with RecordingWriter(tmp_path / "rec", {**head, "future_field": {"kept": True}}) as w:
        w.add_background(*raw_frame(rng))
        w.add_frame(0.0, *raw_frame(rng))
    with (open_recording(tmp_path / "rec") as rec,
          RecordingWriter(tmp_path / "copy", rec.manifest, color_suffix=".png") as w):
        w.add_background(rec.background_depth_m(), rec.background_color())
        w.add_frame(0.0, rec.depth_m(0), rec.color(0))
    with open_recording(tmp_path / "copy") as copy:
        assert copy.manifest.model_extra["future_field"] == {"kept": True}
        assert copy.manifest.depth == rec.manifest.depth


def test_jpeg_quality_is_the_writers_choice(tmp_path, head):
    yy, xx = np.mgrid[0:HC, 0:WC]
    color = np.stack([xx * 5, yy * 7, (xx + yy) * 3], -1).astype(np.uint8)
    depth = np.full((H, W), 1000, np.uint16)
    sizes = {}
    for quality in (60, 95):
        with RecordingWriter(tmp_path / f"q{quality}", head, jpeg_quality=quality) as w:
            w.add_background(depth, color)
            w.add_frame(0.0, depth, color)
        sizes[quality] = (tmp_path / f"q{quality}" / "frames" / "000000_color.jpg").stat().st_size
    assert sizes[60] < sizes[95]


def test_a_depth_only_recording_without_a_background_shot_reads_back(tmp_path, head):
    """Format 1.1: no colour stream and no background shot; the reader gives no colour and no
    shot, and every image is checked."""
    from delta_core.io.recording import open_recording, validate_recording

    bare = {k: v for k, v in head.items() if k not in ("color", "depth_to_color")}
    rng = np.random.default_rng(2)
    made = [raw_frame(rng)[0] for _ in range(3)]
    with RecordingWriter(tmp_path / "rec", bare) as w:
        with pytest.raises(ValueError, match="has no colour stream"):
            w.add_frame(0.0, made[0], np.zeros((HC, WC, 3), np.uint8))
        for k, depth in enumerate(made):
            w.add_frame(33.3 * k, depth)
    written = json.loads((tmp_path / "rec" / "recording.json").read_text())
    assert written["minor_version"] == 1 and written["background"] == []
    assert "color" not in written and all("color" not in f for f in written["frames"])
    assert not (tmp_path / "rec" / "background").exists()
    with open_recording(pack_tar(tmp_path / "rec", tmp_path / "rec.tar")) as rec:
        validate_recording(rec, decode=True)
        m = rec.manifest
        assert not m.has_color and not m.has_background
        assert rec.color(1) is None and rec.background_depth_m() is None
        assert rec.background_color() is None
        np.testing.assert_array_equal(rec.depth_m(2), made[2] * np.float32(0.0001))
        assert m.rig.color_size == m.depth_size  # the depth camera stands in
