"""``delta tenants``: text lines by default, one JSON document with ``--json``."""

import json
from datetime import datetime

import pytest

from delta_cli import main

pytestmark = pytest.mark.integration

TENANT_FIELDS = {"id", "name", "recording_retention_days", "avatar_retention_days",
                 "anonymise_faces", "max_stage", "created_at", "disabled_at"}


@pytest.fixture()
def delta(tmp_path, monkeypatch, capsys):
    """``delta ARGS...`` in this process against a job database in ``tmp_path``: (exit code,
    stdout, stderr)."""
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path))
    monkeypatch.setenv("DELTA_ENV", "development")

    def run(*args: str) -> tuple[int, str, str]:
        code = main(list(args))
        out = capsys.readouterr()
        return code, out.out, out.err

    return run


def _json(result: tuple[int, str, str]):
    code, out, err = result
    assert code == 0, err
    return json.loads(out)


def _utc(text: str) -> datetime:
    moment = datetime.fromisoformat(text)
    assert moment.utcoffset().total_seconds() == 0
    return moment


def test_create_list_set_disable_as_json(delta):
    made = _json(delta("tenants", "create", "acme", "--name", "Acme Gym",
                       "--recording-retention-days", "30", "--json"))
    assert set(made) == TENANT_FIELDS
    assert (made["id"], made["name"], made["recording_retention_days"],
            made["avatar_retention_days"], made["anonymise_faces"],
            made["disabled_at"]) == ("acme", "Acme Gym", 30, None, False, None)
    _utc(made["created_at"])

    changed = _json(delta("tenants", "set", "acme", "--anonymise-faces",
                          "--avatar-retention-days", "7", "--json"))
    assert changed["anonymise_faces"] is True and changed["avatar_retention_days"] == 7
    assert changed["created_at"] == made["created_at"]

    listed = _json(delta("tenants", "list", "--json"))
    assert isinstance(listed, list) and all(set(t) == TENANT_FIELDS for t in listed)
    assert {t["id"]: t for t in listed}["acme"] == changed

    disabled = _json(delta("tenants", "disable", "acme", "--json"))
    assert _utc(disabled["disabled_at"]) >= _utc(made["created_at"])


def test_purge_and_retention_as_json(delta):
    delta("tenants", "create", "gone")
    purged = _json(delta("tenants", "purge", "gone", "--yes", "--json"))
    assert set(purged) == {"tenant", "objects_deleted"}
    assert purged["tenant"]["id"] == "gone" and purged["tenant"]["disabled_at"] is not None
    assert purged["objects_deleted"] == 0
    report = _json(delta("tenants", "retention", "--json"))
    assert report == {"recordings": [], "avatars": [], "objects_deleted": 0,
                      "orphans_deleted": 0}


def test_text_output_is_one_line_per_tenant(delta):
    code, out, err = delta("tenants", "create", "shop-1", "--recording-retention-days", "never")
    assert code == 0 and err == ""
    assert out == ("shop-1\tshop-1\trecordings kept\tavatars kept\tfaces kept\t"
                   "jobs up to any stage\tactive\n")
    code, out, _ = delta("tenants", "list")
    assert code == 0 and "shop-1\tshop-1\t" in out


def test_unknown_tenant_is_one_line_and_no_json(delta):
    code, out, err = delta("tenants", "set", "nosuch", "--name", "x", "--json")
    assert code == 1 and out == ""
    assert err.startswith("delta: error: ") and err.count("\n") == 1


def test_max_stage_round_trip(delta):
    made = _json(delta("tenants", "create", "kiosk", "--max-stage", "stage2", "--json"))
    assert made["max_stage"] == "stage2"
    changed = _json(delta("tenants", "set", "kiosk", "--max-stage", "stage1", "--json"))
    assert changed["max_stage"] == "stage1"
    assert {t["id"]: t for t in _json(delta("tenants", "list", "--json"))}["kiosk"] == changed
    code, out, _ = delta("tenants", "set", "kiosk", "--name", "Kiosk")  # others: kept
    assert code == 0 and "\tjobs up to stage1\t" in out
    assert _json(delta("tenants", "set", "kiosk", "--max-stage", "none", "--json"))[
        "max_stage"] is None
    with pytest.raises(SystemExit) as refused:  # argparse: usage and exit 2
        delta("tenants", "set", "kiosk", "--max-stage", "export")
    assert refused.value.code == 2
