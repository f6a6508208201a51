"""``delta evaluate`` on a work folder made from a synthetic recording's own ground truth."""

import json

import pytest

from delta_cli import main
from tests.delta_core.conftest import truth_work_folder


@pytest.mark.slow
def test_evaluate_reports_the_registration_from_the_scan_skeleton(female_model, tmp_path,
                                                                   capsys):
    from delta_core.synth.generate import SynthSpec, generate

    rec = generate(tmp_path / "rec", SynthSpec(motion="static8", frames=2, sex="female",
                                               seed=3, color_size=(64, 36),
                                               texture_size=128), female_model)
    out = tmp_path / "out"
    truth_work_folder(female_model, rec, out / "work", beta_error=0.0)
    assert main(["evaluate", str(out), "--recording", str(rec)]) == 0
    report = json.loads((out / "evaluation.json").read_text())
    reg = report["registration"]
    assert reg["started_from_scan_skeleton"] is True
    # the true shape without its personal detail (up to ~3 mm): close, not exact
    assert 0.05 < reg["scan_to_avatar_mm"]["mean"] < 1.5
    assert report["tracking"]["frames"] == 2 and report["tracking"]["mean_mm"] < 1.0
    assert (out / "error_heat_map.png").stat().st_size > 1000
    assert "registration (scan→avatar)" in capsys.readouterr().out


@pytest.mark.slow
def test_evaluate_without_ground_truth_is_a_clear_error(female_model, tmp_path, capsys):
    from delta_core.synth.generate import SynthSpec, generate

    rec = generate(tmp_path / "rec", SynthSpec(motion="static8", frames=1, sex="female",
                                               seed=3, color_size=(64, 36),
                                               texture_size=128), female_model)
    (rec / "ground_truth" / "scan.ply").unlink()
    out = tmp_path / "out"
    truth_work_folder(female_model, rec, out / "work", beta_error=0.0)
    assert main(["evaluate", str(out), "--recording", str(rec)]) == 1
    assert "no ground_truth/scan.ply" in capsys.readouterr().err


@pytest.mark.slow
def test_evaluate_json_is_the_report_alone_on_stdout(female_model, tmp_path, capsys):
    from delta_core.synth.generate import SynthSpec, generate

    rec = generate(tmp_path / "rec", SynthSpec(motion="static8", frames=1, sex="female",
                                               seed=3, color_size=(64, 36),
                                               texture_size=128), female_model)
    out = tmp_path / "out"
    truth_work_folder(female_model, rec, out / "work", beta_error=0.0)
    capsys.readouterr()
    assert main(["evaluate", str(out), "--recording", str(rec), "--json"]) == 0
    printed = capsys.readouterr()
    report = json.loads(printed.out)
    assert report == json.loads((out / "evaluation.json").read_text())
    assert {"registration", "tracking", "heat_map"} <= set(report)
    assert {"scan_to_avatar_mm", "avatar_to_scan_mm", "symmetric_mean_mm"} <= \
        set(report["registration"])
    assert report["heat_map"] == str(out / "error_heat_map.png")
    assert "registration (scan→avatar)" not in printed.out + printed.err
    assert str(out / "evaluation.json") in printed.err
