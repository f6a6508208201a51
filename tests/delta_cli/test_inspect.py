import numpy as np
import pytest

from delta_cli import main
from delta_core.io.images import read_header
from delta_core.io.recording import RecordingWriter, pack_recording

pytestmark = pytest.mark.unit

W, H = 40, 30


def write_scene(root):
    """A wall at 3 m and, in the frames, a 10x8-pixel box at 1.5 m (6.7 % of the image)."""
    head = {"format": "delta-recording", "version": 1, "device": {"kind": "synthetic"},
            "fps": 30.0,
            "depth": {"width": W, "height": H, "unit_m": 0.001,
                      "intrinsics": {"fx": 40.0, "fy": 40.0, "cx": 19.5, "cy": 14.5}},
            "color": {"width": 80, "height": 60,
                      "intrinsics": {"fx": 80.0, "fy": 80.0, "cx": 39.5, "cy": 29.5}},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.05, 0, 0]}}
    wall = np.full((H, W), 3.0, np.float32)
    color = np.full((60, 80, 3), 90, np.uint8)
    with RecordingWriter(root, head) as w:
        w.add_background(wall, color)
        for k in range(3):
            depth = wall.copy()
            depth[10:18, 10 + k:20 + k] = 1.5
            w.add_frame(100.0 * k, depth, color)
    return root


def test_inspect_prints_a_summary_and_draws_a_sheet(tmp_path, capsys):
    archive = pack_recording(write_scene(tmp_path / "rec"), tmp_path / "rec.tar.zst")
    sheet = tmp_path / "out" / "sheet.png"
    assert main(["inspect", str(archive), "--sheet", str(sheet), "--decode"]) == 0
    out = capsys.readouterr().out
    assert "frames:    3 over 0.20 s" in out
    assert "depth:     40x30, 1 mm units; colour 80x60" in out
    rows = [line.split() for line in out.splitlines() if line.strip().startswith(("0 ", "1 ",
                                                                                  "2 "))]
    assert len(rows) == 3
    assert all(row[-1] == "6.7%" and row[3] == "1.500-3.000" for row in rows)
    header = read_header(sheet)
    assert (header.width, header.height, header.channels) == (2 * (W + W), 2 * H, 3)


def test_inspect_refusal_is_one_line(tmp_path, capsys):
    root = write_scene(tmp_path / "rec")
    (root / "frames" / "000001_depth.png").unlink()
    assert main(["inspect", str(root)]) == 1
    err = capsys.readouterr().err
    assert err == ("delta: error: frames/000001_depth.png: missing image listed in "
                   "frames[1]\n")
