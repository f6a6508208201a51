import json
import os
from pathlib import Path

import numpy as np
import pytest

from delta_core.errors import RecordingError
from delta_core.io.images import write_color, write_depth
from delta_core.io.recording import (
    Manifest,
    RecordingWriter,
    open_recording,
    pack_recording,
    validate_recording,
)

pytestmark = pytest.mark.unit

W, H, WC, HC = 32, 24, 48, 36


def head(**changes):
    h = {
        "format": "delta-recording", "version": 1,
        "device": {"kind": "synthetic", "driver": "tests", "firmware": "x1"},
        "subject": {"sex": "female"}, "fps": 30.0,
        "depth": {"width": W, "height": H, "unit_m": 0.001,
                  "intrinsics": {"fx": 30.0, "fy": 30.0, "cx": 15.5, "cy": 11.5,
                                 "k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0}},
        "color": {"width": WC, "height": HC,
                  "intrinsics": {"fx": 45.0, "fy": 45.0, "cx": 23.5, "cy": 17.5}},
        "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.052, 0, 0]},
        "future_field": {"kept": True},
    }
    h.update(changes)
    return h


def frame_images(k):
    rng = np.random.default_rng(k)
    depth = rng.uniform(0.5, 4.0, (H, W)).astype(np.float32)
    depth[0, :4] = 0
    color = rng.integers(0, 256, (HC, WC, 3)).astype(np.uint8)
    return depth, color


def write(root: Path, frames=3, backgrounds=1, suffix=".png") -> Path:
    with RecordingWriter(root, head(), color_suffix=suffix) as w:
        for k in range(backgrounds):
            w.add_background(*frame_images(100 + k))
        for k in range(frames):
            assert w.add_frame(k * 33.3, *frame_images(k)) == k
        w.ground_truth_path("frames.json").write_text("{}")
    return root


def manifest_of(root):
    return json.loads((root / "recording.json").read_text())


def rewrite(root, **changes):
    data = manifest_of(root)
    data.update(changes)
    (root / "recording.json").write_text(json.dumps(data))


def test_round_trip_writer_reader(tmp_path):
    root = write(tmp_path / "rec")
    with open_recording(root) as rec:
        assert len(rec) == 3
        validate_recording(rec, decode=True)
        m = rec.manifest
        assert m.subject.sex == "female" and m.fps == 30.0
        assert m.model_extra["future_field"] == {"kept": True}  # unknown keys are kept
        assert m.device.model_extra["firmware"] == "x1"
        assert [f.index for f in m.frames] == [0, 1, 2]
        for k in range(3):
            depth, color = frame_images(k)
            got = rec.depth_m(k)
            assert got.dtype == np.float32 and got.shape == (H, W)
            assert np.abs(got - depth).max() <= 0.0005 + 1e-6  # quantised to 1 mm
            assert (got[0, :4] == 0).all()
            np.testing.assert_array_equal(rec.color(k), color)  # PNG colour is lossless
        assert rec.ground_truth_dir() == root / "ground_truth"
        assert rec.manifest.rig.color_size == (WC, HC)


def test_background_is_the_median_of_its_frames(tmp_path):
    root = write(tmp_path / "rec", frames=1, backgrounds=3)
    stack = np.stack([np.rint(frame_images(100 + k)[0] * 1000) / 1000 for k in range(3)])
    with open_recording(root) as rec:
        np.testing.assert_allclose(rec.background_depth_m(), np.median(stack, 0), atol=1e-6)
        assert rec.background_color().shape == (HC, WC, 3)
        assert rec.ground_truth_dir() == root / "ground_truth"


def test_writer_quantises_and_refuses_misuse(tmp_path):
    with pytest.raises(RecordingError, match="not empty"):
        (tmp_path / "full").mkdir()
        (tmp_path / "full" / "x").write_text("x")
        RecordingWriter(tmp_path / "full", head())
    with pytest.raises(RecordingError, match="format 'other' is not 'delta-recording'"):
        RecordingWriter(tmp_path / "a", head(format="other"))
    w = RecordingWriter(tmp_path / "b", head(), color_suffix=".jpg")
    depth = np.full((H, W), 1.2346, np.float32)
    depth[0, 0], depth[0, 1], depth[0, 2] = np.nan, -1.0, 70.0  # none, none, out of range
    w.add_frame(10.0, depth, np.zeros((HC, WC, 3), np.uint8))
    with pytest.raises(ValueError, match="non-decreasing"):
        w.add_frame(5.0, depth, np.zeros((HC, WC, 3), np.uint8))
    with pytest.raises(ValueError, match="depth must be"):
        w.add_frame(20.0, depth[:-1], np.zeros((HC, WC, 3), np.uint8))
    with pytest.raises(ValueError, match="every image pair needs its colour image"):
        w.add_background(depth)  # the recording has colour
    w.add_background(depth, np.zeros((HC, WC, 3), np.uint8))
    root = w.close()
    with open_recording(root) as rec:
        got = rec.depth_m(0)
        assert got[0, :3].tolist() == [0, 0, 0]
        assert got[1, 1] == np.float32(1235) * np.float32(0.001)
        assert rec.manifest.frames[0].color.endswith(".jpg")


@pytest.mark.parametrize("suffix", [".tar", ".tar.zst", ".zip"])
def test_archive_round_trip_cleans_its_unpack_folder(tmp_path, suffix):
    root = write(tmp_path / "rec")
    archive = pack_recording(root, tmp_path / f"rec{suffix}")
    work = tmp_path / "work"
    with open_recording(archive, workdir=work) as rec:
        assert rec.root.is_relative_to(work)
        validate_recording(rec)
        np.testing.assert_array_equal(rec.color(2), frame_images(2)[1])
        assert rec.ground_truth_dir() is not None
    assert list(work.iterdir()) == []


def test_archive_with_a_top_folder_is_found(tmp_path):
    import tarfile

    root = write(tmp_path / "rec")
    with tarfile.open(tmp_path / "r.tar", "w") as tf:
        tf.add(root, "session-17")
    with open_recording(tmp_path / "r.tar", workdir=tmp_path / "w") as rec:
        assert rec.root.name == "session-17" and len(rec) == 3


# -- refusals: each builds a broken recording and checks the message ------------------------

def broken(tmp_path, how):
    root = write(tmp_path / "rec")
    data = manifest_of(root)
    frames = data["frames"]
    if how == "missing image":
        (root / frames[1]["color"]).unlink()
    elif how == "frame listed twice":
        rewrite(root, frames=[*frames, {**frames[0], "t_ms": 200.0}])
    elif how == "same file twice":
        rewrite(root, frames=[frames[0], {**frames[1], "depth": frames[0]["depth"]}])
    elif how == "t_ms decreasing":
        rewrite(root, frames=[frames[1], {**frames[0], "index": 7}])
    elif how == "dotdot":
        rewrite(root, frames=[{**frames[0], "depth": "../outside.png"}])
    elif how == "absolute":
        rewrite(root, frames=[{**frames[0], "color": "/etc/passwd"}])
    elif how == "link":
        os.symlink(root / frames[0]["depth"], root / "frames" / "link.png")
        rewrite(root, frames=[{**frames[0], "depth": "frames/link.png"}])
    elif how == "other format":
        rewrite(root, format="tum-rgbd")
    elif how == "newer version":
        rewrite(root, version=2)
    elif how == "malformed json":
        (root / "recording.json").write_text('{"format": "delta-recording", ')
    elif how == "no manifest":
        (root / "recording.json").unlink()
    elif how == "bad intrinsics":
        rewrite(root, depth={**data["depth"], "intrinsics": {"fx": -1, "fy": 1, "cx": 0,
                                                              "cy": 0}})
    elif how == "bad sex":
        rewrite(root, subject={"sex": "other"})
    elif how == "no frames":
        rewrite(root, frames=[])
    elif how == "not a rotation":
        rewrite(root, depth_to_color={"rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]],
                                      "translation_m": [0, 0, 0]})
    return root


REFUSALS = {
    "missing image": r"frames/000001_color\.png: missing image listed in frames\[1\]",
    "frame listed twice": r"frames\[3\]: frame index 0 is listed twice",
    "same file twice": r"frames\[1\]: image 'frames/000000_depth\.png' is listed twice",
    "t_ms decreasing": r"frames\[1\]: t_ms 0\.0 decreases",
    "dotdot": r"frames\.0\.depth: path '\.\./outside\.png' leaves the recording",
    "absolute": r"frames\.0\.color: path '/etc/passwd' leaves the recording",
    "link": r"frames/link\.png: path 'frames/link\.png' goes through a link",
    "other format": r"recording\.json: format 'tum-rgbd' is not 'delta-recording'",
    "newer version": r"recording\.json: version 2 is newer than this reader knows \(1\)",
    "malformed json": r"recording\.json: malformed JSON",
    "no manifest": r"no recording\.json",
    "bad intrinsics": r"recording\.json: depth\.intrinsics: focal lengths fx, fy must be positive",
    "bad sex": r"recording\.json: subject\.sex: Input should be 'female' or 'male'",
    "no frames": r"recording\.json: frames: List should have at least 1 item",
    "not a rotation": r"depth_to_color\.rotation: rotation must be a proper rotation matrix",
}


@pytest.mark.parametrize("how", sorted(REFUSALS))
def test_open_refuses(tmp_path, how):
    root = broken(tmp_path, how)
    with pytest.raises(RecordingError, match=REFUSALS[how]):
        open_recording(root)


def replace_image(root, name, writer, array):
    (root / name).unlink()
    writer(root / name, array)


def test_image_refusals_on_read_and_validate(tmp_path):
    root = write(tmp_path / "rec")
    frames = manifest_of(root)["frames"]
    replace_image(root, frames[0]["depth"], write_color, np.zeros((H, W, 3), np.uint8))
    replace_image(root, frames[1]["depth"], write_depth, np.zeros((H + 1, W), np.uint16))
    replace_image(root, frames[2]["color"], write_color, np.zeros((HC, WC - 2, 3), np.uint8))
    rec = open_recording(root)  # images are checked lazily ...
    with pytest.raises(RecordingError, match=r"000000_depth\.png: depth image must be "
                                             r"single-channel 16-bit, found 3 channel"):
        rec.depth_m(0)
    with pytest.raises(RecordingError, match=r"000001_depth\.png: depth image is 32x25, the "
                                             r"manifest declares 32x24"):
        rec.depth_m(1)
    with pytest.raises(RecordingError, match=r"000002_color\.png: colour image is 46x36"):
        rec.color(2)
    with pytest.raises(RecordingError, match=r"000000_depth\.png: depth image must be"):
        validate_recording(rec)  # ... or all at once


def test_truncated_image_is_found_by_a_decoding_validation(tmp_path):
    root = write(tmp_path / "rec")
    name = manifest_of(root)["frames"][2]["depth"]
    data = (root / name).read_bytes()
    (root / name).write_bytes(data[: len(data) // 2])
    rec = open_recording(root)
    validate_recording(rec)  # the header is intact
    with pytest.raises(RecordingError, match=r"000002_depth\.png: unreadable or truncated"):
        validate_recording(rec, decode=True)
    with pytest.raises(RecordingError, match=r"000002_depth\.png: unreadable or truncated"):
        rec.depth_m(2)


def test_manifest_model_round_trips_through_json(tmp_path):
    root = write(tmp_path / "rec")
    m = Manifest.model_validate_json((root / "recording.json").read_text())
    again = Manifest.model_validate_json(m.model_dump_json())
    assert again == m and again.depth.intrinsics.fx == 30.0


def test_writer_copies_the_head_of_another_recording(tmp_path):
    with (open_recording(write(tmp_path / "rec")) as rec,
          RecordingWriter(tmp_path / "copy", rec.manifest, color_suffix=".png") as w):
        w.add_background(rec.background_depth_m(), rec.background_color())
        w.add_frame(0.0, rec.depth_m(1), rec.color(1))
    with open_recording(tmp_path / "copy" / "recording.json") as copy:
        assert len(copy) == 1 and copy.manifest.model_extra["future_field"] == {"kept": True}
        np.testing.assert_array_equal(copy.color(0), frame_images(1)[1])


def test_unpack_folder_goes_with_an_unclosed_recording(tmp_path):
    import gc

    archive = pack_recording(write(tmp_path / "rec"), tmp_path / "rec.zip")
    rec = open_recording(archive, workdir=tmp_path / "work")
    assert len(list((tmp_path / "work").iterdir())) == 1
    del rec
    gc.collect()
    assert list((tmp_path / "work").iterdir()) == []


@pytest.mark.parametrize("prefetch", [0, 2])
def test_frames_iterates_in_order_with_prefetch(tmp_path, prefetch):
    root = write(tmp_path / "rec", frames=5)
    with open_recording(root) as rec:
        seen = [(i, depth, color) for i, depth, color in rec.frames(prefetch=prefetch)]
        assert [i for i, _, _ in seen] == [0, 1, 2, 3, 4]
        for i, depth, color in seen:
            np.testing.assert_array_equal(depth, rec.depth_m(i))
            np.testing.assert_array_equal(color, rec.color(i))
        assert all(c is None for _, _, c in rec.frames(color=False, prefetch=prefetch))
        (root / manifest_of(root)["frames"][3]["depth"]).unlink()
        with pytest.raises(RecordingError, match=r"000003_depth\.png: missing image"):
            list(rec.frames(prefetch=prefetch))
