import subprocess
import sys

import pytest

from delta_cli import COMMAND_MODULES, main

pytestmark = pytest.mark.unit


def run_delta(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "delta_cli", *args],
                          capture_output=True, text=True, timeout=60)


def test_help_lists_every_command():
    out = run_delta("--help")
    assert out.returncode == 0
    for name in COMMAND_MODULES:
        assert f"    {name} " in out.stdout


def test_version():
    out = run_delta("--version")
    assert out.returncode == 0 and out.stdout.startswith("delta ")


@pytest.mark.parametrize("args", [("--bogus",), ("serve", "--port", "notanumber"),
                                  ("nosuchcommand",)])
def test_usage_error_is_one_line(args):
    out = run_delta(*args)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and out.stderr.startswith("delta")
    assert "Traceback" not in out.stderr


def test_domain_error_is_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path))
    assert main(["assets", "path"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("delta: error: body-model assets not found") and err.count("\n") == 1


def test_bad_setting_is_one_line(tmp_path):
    out = subprocess.run([sys.executable, "-m", "delta_cli", "serve"], capture_output=True,
                         text=True, timeout=60,
                         env={"DELTA_ENV": "production", "DELTA_DATA_DIR": str(tmp_path),
                              "PATH": "/usr/bin:/bin"})
    assert out.returncode == 1
    assert "DELTA_SECRET_KEY" in out.stderr and out.stderr.count("\n") == 1
