"""``delta export``: errors on one line, before any file is written."""

from __future__ import annotations

import pytest

from delta_cli import main

pytestmark = pytest.mark.unit


def test_a_folder_without_results_is_refused_on_one_line(tmp_path, capsys):
    (tmp_path / "result" / "work").mkdir(parents=True)
    out = tmp_path / "avatar.glb"
    assert main(["export", str(tmp_path / "result"), "--out", str(out), "--preset", "web"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("delta: error:") and "no stage result" in err[0]
    assert not out.exists()


def test_missing_folder_and_unknown_choices(tmp_path, capsys):
    assert main(["export", str(tmp_path / "nothing"), "--out", str(tmp_path / "a.glb")]) == 1
    assert "no such folder" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["export", str(tmp_path), "--out", "a.glb", "--compression", "zip"])
    assert exit_.value.code == 2
