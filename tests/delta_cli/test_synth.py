import json

import pytest

from delta_cli import main


@pytest.mark.slow
def test_synth_writes_a_recording(female_model, tmp_path, capsys):
    out = tmp_path / "rec"
    code = main(["synth", str(out), "--motion", "static8", "--frames", "2", "--seed", "5",
                 "--color-size", "96x54", "--clean"])
    assert code == 0
    manifest = json.loads((out / "recording.json").read_text())
    assert manifest["subject"]["sex"] == "female" and len(manifest["frames"]) == 2
    assert manifest["color"]["width"] == 96 and manifest["synth"]["clean"] is True
    assert (out / "ground_truth" / "scan.ply").is_file()
    assert "synth: wrote" in capsys.readouterr().out
    assert main(["synth", str(out), "--frames", "1"]) == 1  # exists and is not empty
    assert "not empty" in capsys.readouterr().err


@pytest.mark.slow
def test_synth_writes_an_archive(female_model, tmp_path):
    from delta_core.io.recording import open_recording

    archive = tmp_path / "rec.tar.zst"
    assert main(["synth", str(archive), "--motion", "partial-exit", "--frames", "1",
                 "--color-size", "64x36", "--sex", "female"]) == 0
    with open_recording(archive) as rec:
        assert len(rec) == 1 and rec.manifest.synth["motion"] == "partial-exit"
    assert [p.name for p in tmp_path.iterdir()] == ["rec.tar.zst"]  # no leftovers


@pytest.mark.unit
def test_synth_refuses_a_bad_colour_size(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["synth", str(tmp_path / "x"), "--color-size", "big"])
    assert exc.value.code == 2
    assert "WIDTHxHEIGHT" in capsys.readouterr().err


@pytest.mark.slow
def test_synth_scene_options_reach_the_recording(female_model, tmp_path):
    import numpy as np

    out = tmp_path / "rec"
    assert main(["synth", str(out), "--motion", "static8", "--frames", "1", "--color-size",
                 "64x36", "--background", "stale", "--people", "2", "--held-object",
                 "--cut-off", "--scale", "0.9"]) == 0
    synth = json.loads((out / "recording.json").read_text())["synth"]
    assert {k: synth[k] for k in ("background", "people", "held_object", "cut_off", "scale",
                                  "intrinsics")} == {
        "background": "stale", "people": 2, "held_object": True, "cut_off": True, "scale": 0.9,
        "intrinsics": "kinect-v2"}
    labels = np.load(out / "ground_truth" / "labels.npz")["labels"]
    assert labels.shape == (1, 424, 512) and set(np.unique(labels)) == {0, 1, 2, 255}


@pytest.mark.unit
def test_synth_refuses_impossible_scenes(tmp_path, capsys):
    assert main(["synth", str(tmp_path / "x"), "--ambiguous"]) == 1
    assert "--ambiguous places two people: give --people 2" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["synth", str(tmp_path / "x"), "--background", "nothing"])
    assert exc.value.code == 2 and "invalid choice: 'nothing'" in capsys.readouterr().err


@pytest.mark.slow
def test_synth_writes_a_depth_only_recording_without_a_background_shot(female_model, tmp_path):
    """``--background none --no-color``: a format-1.1 recording the reader opens, with no
    colour images and no shot."""
    from delta_core.io.recording import open_recording, validate_recording

    out = tmp_path / "rec"
    assert main(["synth", str(out), "--motion", "static8", "--frames", "1", "--color-size",
                 "64x36", "--background", "none", "--no-color"]) == 0
    assert sorted(p.name for p in (out / "frames").iterdir()) == ["000000_depth.png"]
    assert not (out / "background").exists()
    with open_recording(out) as rec:
        validate_recording(rec, decode=True)
        m = rec.manifest
        assert (m.version, m.minor_version, m.has_color, m.has_background) == (1, 1, False,
                                                                               False)
        assert m.model_extra["synth"]["color"] is False and rec.depth_m(0).max() > 1.0
