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
    # what the service will think: the shot is fine, but a 0.4 m box is nobody
    assert "background: usable: the background shot matches the frames" in out
    assert "person:    found by background shot; 0 people in view" in out
    assert "sensor:    plausible intrinsics (53 degree horizontal field of view)" in out
    assert "refuse:    no person found in any frame" in out
    assert "verdict:   the service would refuse this recording" in out


@pytest.mark.slow
def test_inspect_says_what_the_service_will_think(female_model, tmp_path, capsys):
    """An all-zero background shot and non-square pixels: the person is still found (not 93 %
    of the image), and the intrinsics are refused."""
    root = tmp_path / "rec"
    assert main(["synth", str(root), "--motion", "static8", "--frames", "2", "--color-size",
                 "96x54", "--background", "empty", "--intrinsics", "nonsquare"]) == 0
    capsys.readouterr()
    assert main(["inspect", str(root)]) == 0
    out = capsys.readouterr().out
    assert "1 background shot(s)" in out
    rows = [line.split() for line in out.splitlines() if line.strip().startswith(("0 ", "1 "))]
    assert len(rows) == 2 and all(0.5 < float(row[-1].rstrip("%")) < 10 for row in rows)
    assert ("background: not usable: the background shot is empty or nearly: it measures 0% "
            "of the pixels the frames measure") in out
    assert "person:    found by planes and clusters; 1 person in view" in out
    assert "view:      in view" in out
    stature = next(line for line in out.splitlines() if line.startswith("stature:"))
    assert 1.4 < float(stature.split()[1]) < 2.1
    assert "sensor:    not plausible intrinsics" in out
    assert "refuse:    non-square pixels: fx/fy = 1.47" in out
    assert "verdict:   the service would refuse this recording" in out


def test_inspect_refusal_is_one_line(tmp_path, capsys):
    root = write_scene(tmp_path / "rec")
    (root / "frames" / "000001_depth.png").unlink()
    assert main(["inspect", str(root)]) == 1
    err = capsys.readouterr().err
    assert err == ("delta: error: frames/000001_depth.png: missing image listed in "
                   "frames[1]\n")


def test_inspect_json_is_one_document_on_stdout(tmp_path, capsys):
    import json

    archive = pack_recording(write_scene(tmp_path / "rec"), tmp_path / "rec.tar.zst")
    assert main(["inspect", str(archive), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert (doc["frames"], doc["duration_s"], doc["background_shots"]) == (3, 0.2, 1)
    assert doc["depth"] == {"width": W, "height": H, "unit_m": 0.001}
    assert doc["color"] == {"width": 80, "height": 60}
    assert [f["foreground"] for f in doc["per_frame"]] == [0.0667] * 3
    assert doc["refused"] is True
    assert {"kind": "refuse", "text": "no person found in any frame"} in doc["verdict"]
