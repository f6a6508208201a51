"""The Python SDK against a real ``delta serve`` process (the full upload → avatar path runs
through it in ``tests/services/test_demo.py``)."""

import subprocess
import sys

import pytest
from delta_client import DeltaClient, DeltaClientError

pytestmark = pytest.mark.integration


def make_key(env, *scopes):
    args = [sys.executable, "-m", "delta_core", "keys", "create", "sdk-test"]
    for s in scopes:
        args += ["--scope", s]
    out = subprocess.run(args, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()[0]


def test_sdk_sessions_and_errors(delta_serve, delta_env, tmp_path):
    key = make_key(delta_env, "upload", "read")
    with DeltaClient(delta_serve, key) as delta:
        assert delta.health()["status"] == "ok"
        session = delta.create_session("kiosk 1")
        with pytest.raises(DeltaClientError) as nothing_uploaded:
            delta.finalise(session)
        assert nothing_uploaded.value.status == 409 and "recording" in nothing_uploaded.value.detail
        bad = tmp_path / "bad.tar"
        bad.write_bytes(b"not an archive")
        with pytest.raises(DeltaClientError) as refused:
            delta.upload_recording(session, bad)
        assert 400 <= refused.value.status < 500 and refused.value.detail
    with DeltaClient(delta_serve, "dk_wrong_key") as stranger:
        with pytest.raises(DeltaClientError) as denied:
            stranger.create_session()
        assert denied.value.status == 401
