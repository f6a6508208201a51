"""Packing a recording folder into the ``.tar`` the capture client uploads."""

import os
import tarfile

import numpy as np
import pytest
from delta_recording import RecordingFormatError, RecordingWriter, pack_tar

from tests.recording.conftest import raw_frame

pytestmark = pytest.mark.unit


def written(root, head):
    rng = np.random.default_rng(0)
    with RecordingWriter(root, head, color_suffix=".png") as w:
        w.add_background(*raw_frame(rng))
        w.add_frame(0.0, *raw_frame(rng))
        w.ground_truth_path("frames.json").write_text("{}")
    return root


def test_members_are_relative_to_the_folder_and_the_core_opens_it(tmp_path, head):
    from delta_core.io.recording import open_recording, validate_recording

    (tmp_path / "out").mkdir()
    archive = pack_tar(written(tmp_path / "rec", head), tmp_path / "out" / "rec.tar")
    with tarfile.open(archive) as tar:
        names = tar.getnames()
    assert names == sorted(names) and "recording.json" in names
    assert {"background/depth.png", "frames/000000_color.png",
            "ground_truth/frames.json"} <= set(names)
    assert not any(n.startswith(("/", "rec/")) for n in names)
    assert os.listdir(tmp_path / "out") == ["rec.tar"]  # no partial file left
    with open_recording(archive, workdir=tmp_path / "work") as rec:
        validate_recording(rec, decode=True)
        assert rec.ground_truth_dir() is not None


def test_links_and_unfinished_folders_are_refused(tmp_path, head):
    root = written(tmp_path / "rec", head)
    os.symlink("/etc/passwd", root / "frames" / "link")
    with pytest.raises(RecordingFormatError, match=r"frames/link: is a link"):
        pack_tar(root, tmp_path / "rec.tar")
    assert not list(tmp_path.glob("rec.tar*"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(RecordingFormatError, match="no recording.json"):
        pack_tar(tmp_path / "empty", tmp_path / "empty.tar")
