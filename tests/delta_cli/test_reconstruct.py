"""``delta reconstruct``: a refused recording ends with exit status 1 and the reason on one
line; a stage's warnings are printed."""

from __future__ import annotations

import numpy as np
import pytest

from delta_cli import main
from delta_core.io.recording import RecordingWriter

W, H = 64, 48


def write_box_scene(root, fy: float = 60.0):
    """A wall at 3 m and, in the frames, a 0.6 m box at 1.5 m: nothing body-sized."""
    intr = {"fx": 60.0, "fy": fy, "cx": (W - 1) / 2, "cy": (H - 1) / 2}
    head = {"format": "delta-recording", "version": 1, "device": {"kind": "synthetic"},
            "fps": 30.0,
            "depth": {"width": W, "height": H, "unit_m": 0.001, "intrinsics": intr},
            "color": {"width": W, "height": H, "intrinsics": intr},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.05, 0, 0]}}
    wall = np.full((H, W), 3.0, np.float32)
    color = np.full((H, W, 3), 90, np.uint8)
    with RecordingWriter(root, head) as w:
        w.add_background(wall, color)
        for k in range(3):
            depth = wall.copy()
            depth[12:36, 20 + k:40 + k] = 1.5
            w.add_frame(100.0 * k, depth, color)
    return root


def _error_lines(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith("delta: error:")]


@pytest.mark.unit
def test_a_recording_without_a_person_is_refused_on_one_line(tmp_path, capsys):
    rec = write_box_scene(tmp_path / "rec")
    assert main(["reconstruct", str(rec), "--out", str(tmp_path / "out"),
                 "--until", "stage1"]) == 1
    err = capsys.readouterr().err
    assert _error_lines(err) == ["delta: error: refused: no person found in any frame"]
    assert not (tmp_path / "out" / "work" / "stage1.json").exists()


@pytest.mark.unit
def test_implausible_intrinsics_are_refused_on_one_line(tmp_path, capsys):
    rec = write_box_scene(tmp_path / "rec", fy=60.0 / 1.47)
    assert main(["reconstruct", str(rec), "--out", str(tmp_path / "out")]) == 1
    [line] = _error_lines(capsys.readouterr().err)
    assert line.startswith("delta: error: refused: the depth camera's intrinsics are "
                           "implausible: non-square pixels: fx/fy = 1.47")


@pytest.mark.unit
def test_the_stages_warnings_are_printed(tmp_path, capsys, monkeypatch):
    import delta_core.pipeline as pipeline

    stats = {"frames": 3, "frames_used": 3, "mean_residual_mm": 4.0,
             "timings": {"total_s": 1.0},
             "warnings": ["2 people in view; the subject is the one nearest the image centre "
                          "and the camera, the others are 2.9 m away at pixel column 400"]}
    monkeypatch.setattr(pipeline, "run_stage", lambda *args, **kwargs: stats)
    monkeypatch.setattr(pipeline, "write_outputs", lambda work, out: {})
    rec = write_box_scene(tmp_path / "rec")
    assert main(["reconstruct", str(rec), "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert "stage1: 3/3 frames, mean residual 4.0 mm" in out
    assert "stage1: warning: 2 people in view; the subject is the one nearest" in out


@pytest.mark.slow
@pytest.mark.parametrize(("scene", "reason"), [
    (("--scale", "0.7"), r"delta: error: refused: the person measures 1\.\d\d m tall, outside "
                         r"the supported adult range 1\.40-2\.10 m \(the body model holds "
                         r"adults of 1\.63 \+- 0\.07 m \(female\) and 1\.77 \+- 0\.075 m "
                         r"\(male\)\)"),
    (("--people", "2", "--ambiguous"), r"delta: error: refused: 2 people are about equally "
                                       r"near the image centre and the camera \(scores differ "
                                       r"by 0\.\d\d, less than 0\.1\): which one is the "
                                       r"subject is unclear"),
], ids=["child", "two-people-ambiguous"])
def test_synthetic_scenes_refused_before_fitting_name_the_reason(female_model, tmp_path, capsys,
                                                                 scene, reason):
    """``delta synth`` scenes of issue #30 that ``delta reconstruct`` refuses before any fit:
    exit status 1, the reason on one line, no stage-1 result."""
    import re

    rec = tmp_path / "rec"
    assert main(["synth", str(rec), "--motion", "static8", "--frames", "2", "--color-size",
                 "96x54", *scene]) == 0
    capsys.readouterr()
    assert main(["reconstruct", str(rec), "--out", str(tmp_path / "out")]) == 1
    [line] = _error_lines(capsys.readouterr().err)
    assert re.fullmatch(reason, line), line
    assert not (tmp_path / "out" / "work" / "stage1.json").exists()
