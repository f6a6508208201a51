"""The capture client's light writer makes recordings the fitting core's reader accepts."""

import json

import numpy as np
import pytest
from delta_capture.recording import (
    RecordingWriter,
    pack_tar,
    read_color,
    read_depth_png,
    read_manifest,
)

pytestmark = pytest.mark.unit


def head(w=40, h=30, cw=48, ch=36):
    intr = {"fx": 50.0, "fy": 50.0, "cx": (w - 1) / 2, "cy": (h - 1) / 2}
    return {"device": {"kind": "openni2", "driver": "test"}, "subject": {"sex": "male"},
            "fps": 30.0,
            "depth": {"width": w, "height": h, "unit_m": 0.0001, "intrinsics": intr},
            "color": {"width": cw, "height": ch, "intrinsics": {**intr, "cx": 23.5}},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [-0.025, 0, 0]}}


def frames(n, rng):
    for i in range(n):
        yield (i * 33.4, rng.integers(0, 40000, (30, 40), dtype=np.uint16),
               rng.integers(0, 256, (36, 48, 3), dtype=np.uint8))


@pytest.mark.parametrize("suffix", [".png", ".jpg"])
def test_written_recording_passes_the_core_reader(tmp_path, suffix):
    from delta_core.io.recording import open_recording, validate_recording

    rng = np.random.default_rng(1)
    made = list(frames(5, rng))
    bg_depth = rng.integers(0, 40000, (30, 40), dtype=np.uint16)
    bg_color = rng.integers(0, 256, (36, 48, 3), dtype=np.uint8)
    with RecordingWriter(tmp_path / "rec", head(), color_suffix=suffix) as w:
        w.add_background(bg_depth, bg_color)
        for t, d, c in made:
            w.add_frame(t, d, c)
    archive = pack_tar(tmp_path / "rec", tmp_path / "rec.tar")
    with open_recording(archive) as rec:
        validate_recording(rec, decode=True)
        assert len(rec) == 5 and rec.manifest.device.kind == "openni2"
        assert [f.t_ms for f in rec.manifest.frames] == [t for t, _, _ in made]
        np.testing.assert_allclose(rec.depth_m(3), made[3][1] * 0.0001, atol=1e-7)
        np.testing.assert_allclose(rec.background_depth_m(), bg_depth * 0.0001, atol=1e-7)
        if suffix == ".png":
            np.testing.assert_array_equal(rec.color(2), made[2][2])
    np.testing.assert_array_equal(read_depth_png(tmp_path / "rec", "frames/000004_depth.png"),
                                  made[4][1])
    assert read_color(tmp_path / "rec", "background/color" + suffix).shape == (36, 48, 3)
    assert read_manifest(tmp_path / "rec")["subject"] == {"sex": "male"}


def test_writer_refuses_wrong_shapes_and_time_going_back(tmp_path):
    w = RecordingWriter(tmp_path / "rec", head())
    with pytest.raises(ValueError, match="depth must be"):
        w.add_frame(0.0, np.zeros((31, 40), np.uint16), np.zeros((36, 48, 3), np.uint8))
    w.add_frame(10.0, np.zeros((30, 40), np.uint16), np.zeros((36, 48, 3), np.uint8))
    with pytest.raises(ValueError, match="before"):
        w.add_frame(5.0, np.zeros((30, 40), np.uint16), np.zeros((36, 48, 3), np.uint8))
    with pytest.raises(ValueError, match="background"):
        w.close()
    assert not (tmp_path / "rec" / "recording.json").exists()


def test_unfinished_recording_has_no_manifest(tmp_path):
    with pytest.raises(RuntimeError), RecordingWriter(tmp_path / "rec", head()) as w:
        w.add_background(np.zeros((30, 40), np.uint16), np.zeros((36, 48, 3), np.uint8))
        raise RuntimeError("device unplugged")
    assert not (tmp_path / "rec" / "recording.json").exists()
    with pytest.raises(FileNotFoundError, match="not a recording folder"):
        read_manifest(tmp_path / "rec")
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "recording.json").write_text(json.dumps({"format": "x"}))
    with pytest.raises(ValueError, match="not a delta-recording"):
        read_manifest(tmp_path / "other")
