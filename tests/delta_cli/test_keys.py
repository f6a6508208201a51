import json
import os
import re
import subprocess
import sys
from datetime import datetime

import pytest

pytestmark = pytest.mark.integration

#: ``dk_<id>_<secret>``: a 16-hex-digit id and 32 random bytes, URL-safe base64.
KEY = re.compile(r"dk_([0-9a-f]{16})_[A-Za-z0-9_-]{43}")
KEY_FIELDS = {"id", "name", "scopes", "tenant", "created_at", "revoked_at"}


def _delta(env, *args):
    return subprocess.run([sys.executable, "-m", "delta_cli", *args], env=env,
                          capture_output=True, text=True, timeout=60)


@pytest.fixture()
def env(tmp_path):
    return {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_ENV": "development"}


def _verify(tmp_path, key):
    """The key's row as the gateway's database check sees it (None: not a live key)."""
    from services.db import make_engine, session_factory, transaction
    from services.keys import verify_key

    engine = make_engine(f"sqlite:///{tmp_path / 'delta.sqlite'}")
    try:
        with transaction(session_factory(engine)) as db:
            row = verify_key(db, key)
            return None if row is None else (row.id, row.name, row.scopes)
    finally:
        engine.dispose()


def test_keys_create_list_revoke(env, tmp_path):
    made = _delta(env, "keys", "create", "kiosk-7", "--scope", "upload", "--scope", "read")
    assert made.returncode == 0, made.stderr
    match = KEY.fullmatch(made.stdout.removesuffix("\n"))
    assert match and made.stdout.count("\n") == 1, made.stdout  # the key alone on stdout
    key, key_id = match.group(0), match.group(1)
    assert "store it now, it is not shown again" in made.stderr
    assert key_id in made.stderr and "read,upload" in made.stderr and key not in made.stderr
    assert _verify(tmp_path, key) == (key_id, "kiosk-7", "read,upload")
    listed = _delta(env, "keys", "list").stdout
    assert f"{key_id}\tdefault\tkiosk-7\tread,upload" in listed and "active" in listed
    assert key not in listed
    assert _delta(env, "keys", "revoke", key_id).returncode == 0
    assert "revoked" in _delta(env, "keys", "list").stdout
    assert _verify(tmp_path, key) is None
    bad = _delta(env, "keys", "revoke", "nope")
    assert bad.returncode == 1 and bad.stderr.strip() == "delta: error: no API key with id 'nope'"


def test_keys_json(env, tmp_path):
    made = _delta(env, "keys", "create", "dashboard", "--scope", "read", "--json")
    assert made.returncode == 0, made.stderr
    doc = json.loads(made.stdout)
    assert set(doc) == {"id", "name", "scopes", "tenant", "key", "created_at"}
    assert KEY.fullmatch(doc["key"]).group(1) == doc["id"]
    assert (doc["name"], doc["scopes"], doc["tenant"]) == ("dashboard", ["read"], "default")
    assert datetime.fromisoformat(doc["created_at"]).utcoffset().total_seconds() == 0
    assert "store it now" in made.stderr and doc["key"] not in made.stderr
    assert _verify(tmp_path, doc["key"]) == (doc["id"], "dashboard", "read")

    listed = json.loads(_delta(env, "keys", "list", "--json").stdout)
    assert [set(k) for k in listed] == [KEY_FIELDS]
    assert listed[0]["id"] == doc["id"] and listed[0]["revoked_at"] is None
    assert doc["key"] not in json.dumps(listed)
    assert json.loads(_delta(env, "keys", "list", "--tenant", "elsewhere", "--json").stdout) == []

    revoked = _delta(env, "keys", "revoke", doc["id"], "--json")
    assert revoked.returncode == 0, revoked.stderr
    gone = json.loads(revoked.stdout)
    assert set(gone) == KEY_FIELDS and gone["id"] == doc["id"]
    assert datetime.fromisoformat(gone["revoked_at"]) >= datetime.fromisoformat(doc["created_at"])


def test_create_of_an_unknown_tenant_prints_nothing_on_stdout(env):
    out = _delta(env, "keys", "create", "x", "--scope", "read", "--tenant", "nosuch")
    assert out.returncode == 1 and out.stdout == ""
    assert out.stderr.startswith("delta: error: ") and out.stderr.count("\n") == 1
