import os
import subprocess
import sys

import pytest

pytestmark = pytest.mark.integration


def _delta(env, *args):
    return subprocess.run([sys.executable, "-m", "delta_cli", *args], env=env,
                          capture_output=True, text=True, timeout=60)


def test_keys_create_list_revoke(tmp_path):
    env = {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_ENV": "development"}
    made = _delta(env, "keys", "create", "kiosk-7", "--scope", "upload", "--scope", "read")
    assert made.returncode == 0, made.stderr
    key = made.stdout.split()[0]
    key_id = key.split("_")[1]
    listed = _delta(env, "keys", "list").stdout
    assert f"{key_id}\tdefault\tkiosk-7\tread,upload" in listed and "active" in listed
    assert key not in listed
    assert _delta(env, "keys", "revoke", key_id).returncode == 0
    assert "revoked" in _delta(env, "keys", "list").stdout
    bad = _delta(env, "keys", "revoke", "nope")
    assert bad.returncode == 1 and bad.stderr.strip() == "delta: error: no API key with id 'nope'"
