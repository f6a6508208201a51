"""``delta webhooks`` (#24): an operator registers, lists and deletes a tenant's endpoints;
bad input is one line on stderr, no traceback."""

import json
from dataclasses import dataclass

import pytest

from delta_cli import main

pytestmark = pytest.mark.unit


@dataclass
class Ran:
    returncode: int
    stdout: str
    stderr: str


@pytest.fixture()
def env(tmp_path, monkeypatch, capsys):
    """``delta webhooks ...`` run in this process on a job database in ``tmp_path``."""
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path))
    monkeypatch.setenv("DELTA_ENV", "development")
    return capsys


def _delta(capsys, *args) -> Ran:
    try:
        code = main(["webhooks", *args])
    except SystemExit as exc:  # argparse's usage errors
        code = exc.code
    out = capsys.readouterr()
    return Ran(code, out.out, out.err)


def test_create_list_delete_and_the_secret_only_at_creation(env):
    made = _delta(env, "create", "https://app.example/hook", "--event", "job.failed",
                  "--event", "avatar.ready")
    assert made.returncode == 0, made.stderr
    endpoint_id, secret = made.stdout.split()
    assert secret.startswith("whsec_") and "not shown again" in made.stderr
    listed = json.loads(_delta(env, "list", "--json").stdout)
    assert listed == [{"id": endpoint_id, "tenant": "default",
                       "url": "https://app.example/hook",
                       "events": ["avatar.ready", "job.failed"], "description": None,
                       "created_at": listed[0]["created_at"]}]
    assert secret not in _delta(env, "list").stdout
    assert json.loads(_delta(env, "deliveries", endpoint_id, "--json").stdout) == []
    gone = json.loads(_delta(env, "delete", endpoint_id, "--json").stdout)
    assert gone["id"] == endpoint_id and gone["deleted_at"]
    assert json.loads(_delta(env, "list", "--json").stdout) == []


@pytest.mark.parametrize(("args", "says"), [
    (("create", "ftp://app.example/hook"), "url must start with http:// or https://"),
    (("create", "https://app.example/hook", "--tenant", "nobody"), "no tenant 'nobody'"),
    (("create", "https://app.example/hook", "--event", "job.done"), "invalid choice"),
    (("delete", "0123456789abcdef"), "no webhook endpoint '0123456789abcdef'"),
    (("deliveries", "0123456789abcdef"), "no webhook endpoint"),
])
def test_bad_input_is_one_line_without_a_traceback(env, args, says):
    out = _delta(env, *args)
    assert out.returncode != 0
    assert says in out.stderr and "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1
