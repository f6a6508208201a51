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


def _serve_env(tmp_path, **settings: str) -> dict[str, str]:
    return {"DELTA_DATA_DIR": str(tmp_path), "PATH": "/usr/bin:/bin", **settings}


def test_bad_setting_names_the_variable_and_the_form(tmp_path):
    out = subprocess.run([sys.executable, "-m", "delta_cli", "serve"], capture_output=True,
                         text=True, timeout=60, env=_serve_env(tmp_path, DELTA_PORT="abc"))
    assert out.returncode == 1 and out.stdout == ""
    assert out.stderr == "delta: error: DELTA_PORT: expected an integer, got 'abc'\n"


@pytest.mark.parametrize(("settings", "line"), [
    ({"DELTA_PORT": "99999"}, "DELTA_PORT: expected an integer <= 65535, got '99999'"),
    ({"DELTA_ENV": "prod"},
     "DELTA_ENV: expected one of 'development', 'test', 'production', got 'prod'"),
    ({"DELTA_EMBEDDED_WORKER": "maybe"},
     "DELTA_EMBEDDED_WORKER: expected a boolean (true/false, 1/0, yes/no, on/off), got 'maybe'"),
    ({"DELTA_RATE_LIMIT_PER_S": "0"}, "DELTA_RATE_LIMIT_PER_S: expected a number > 0.0, got '0'"),
    # a complex value: pydantic-settings decodes JSON before validating
    ({"DELTA_CORS_ORIGINS": "https://a.example"},
     "DELTA_CORS_ORIGINS: expected a JSON list of strings, got 'https://a.example'"),
    ({"DELTA_CORS_ORIGINS": "[1]"}, "DELTA_CORS_ORIGINS[0]: expected a string, got 1"),
    # a model validator's message names its variables itself
    ({"DELTA_ENV": "production"}, "DELTA_SECRET_KEY is at its default value"),
])
def test_settings_errors_of_the_gateway(monkeypatch, settings, line):
    from delta_cli.common import load_settings
    from delta_core.errors import ConfigError
    from services.api.settings import ApiSettings

    for name, value in settings.items():
        monkeypatch.setenv(name, value)
    with pytest.raises(ConfigError) as caught:
        load_settings(ApiSettings)
    assert str(caught.value).startswith(line) and "\n" not in str(caught.value)


def test_several_bad_settings_in_one_line(monkeypatch):
    from delta_cli.common import load_settings
    from delta_core.errors import ConfigError
    from services.worker.settings import WorkerSettings

    monkeypatch.setenv("DELTA_CONCURRENCY", "0")
    monkeypatch.setenv("DELTA_VISIBILITY_TIMEOUT_S", "soon")
    with pytest.raises(ConfigError, match=r"^DELTA_VISIBILITY_TIMEOUT_S: expected an integer, "
                       r"got 'soon'; DELTA_CONCURRENCY: expected an integer >= 1, got '0'$"):
        load_settings(WorkerSettings)


def test_a_secret_is_never_echoed_and_aliases_name_the_variable(monkeypatch):
    from pydantic import Field, SecretStr
    from pydantic_settings import BaseSettings, SettingsConfigDict

    from delta_cli.common import load_settings
    from delta_core.errors import ConfigError

    class Probe(BaseSettings):
        model_config = SettingsConfigDict(env_prefix="PROBE_")
        token: SecretStr = Field(SecretStr("x"), min_length=8)
        depth: int = Field(1, validation_alias="OTHER_DEPTH")

    monkeypatch.setenv("PROBE_TOKEN", "hunter2")
    monkeypatch.setenv("OTHER_DEPTH", "deep")
    with pytest.raises(ConfigError) as caught:
        load_settings(Probe)
    line = str(caught.value)
    assert line.startswith("PROBE_TOKEN: expected ") and "hunter2" not in line
    assert "OTHER_DEPTH: expected an integer, got 'deep'" in line


def test_settings_read_without_the_helper_are_reported_too(monkeypatch, capsys):
    """A command that builds a settings class itself still gets the one line from main()."""
    import argparse

    import delta_cli
    from services.api.settings import ApiSettings

    def parser():
        p = argparse.ArgumentParser(prog="delta")
        p.add_subparsers().add_parser("probe").set_defaults(func=lambda args: ApiSettings())
        return p

    monkeypatch.setattr(delta_cli, "build_parser", parser)
    monkeypatch.setenv("DELTA_PORT", "eighty")
    assert main(["probe"]) == 1
    assert capsys.readouterr().err == \
        "delta: error: DELTA_PORT: expected an integer, got 'eighty'\n"


def test_json_documents_hold_no_nan(capsys):
    import json
    from datetime import UTC, datetime

    from delta_cli.common import print_json

    print_json({"a": float("nan"), "b": [1.5, float("inf")],
                "t": datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC)})
    assert json.loads(capsys.readouterr().out) == {"a": None, "b": [1.5, None],
                                                   "t": "2026-01-02T03:04:05+00:00"}


def test_model_info_json(female_model, capsys):
    import json

    assert main(["model", "info", "--json"]) == 0
    files = json.loads(capsys.readouterr().out)
    assert files and all(set(f) == {"sex", "path", "size_bytes", "source", "meta"}
                         for f in files)
    female = next(f for f in files if f["sex"] == "female")
    assert female["size_bytes"] > 0 and female["meta"]["joints"] == len(female_model.joint_names)


def test_every_command_logs_through_the_one_setup(tmp_path):
    """Not only serve and worker: any command's log records go to the one handler, as JSON
    lines with DELTA_LOG_FORMAT=json from DELTA_LOG_LEVEL up; unset, WARNING (the command's
    own output stays clean); a bad value names the variable and the expected form."""
    import json
    import os

    env = {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_LOG_FORMAT": "json",
           "DELTA_LOG_LEVEL": "INFO"}
    out = subprocess.run([sys.executable, "-m", "delta_cli", "db", "upgrade"], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    lines = [json.loads(line) for line in out.stderr.splitlines()]
    assert lines and all(set(r) >= {"ts", "level", "logger", "message", "request_id",
                                    "job_id"} for r in lines)
    assert any(r["logger"].startswith("alembic") for r in lines)
    env.pop("DELTA_LOG_LEVEL")
    quiet = subprocess.run([sys.executable, "-m", "delta_cli", "db", "current"], env=env,
                           capture_output=True, text=True, timeout=120)
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr
    bad = subprocess.run([sys.executable, "-m", "delta_cli", "keys", "list"],
                         env={**env, "DELTA_LOG_LEVEL": "LOUD"}, capture_output=True,
                         text=True, timeout=120)
    assert bad.returncode == 1
    assert bad.stderr == ("delta: error: DELTA_LOG_LEVEL: expected one of 'DEBUG', 'INFO', "
                          "'WARNING', 'ERROR', got 'LOUD'\n")
