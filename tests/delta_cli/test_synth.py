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
