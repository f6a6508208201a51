"""A storage outage answers JSON 503 with ``Retry-After``, never a plain-text 500 (issue #31):
the gateway on an S3 store whose endpoint is a closed port (no server needed)."""

from __future__ import annotations

import base64
import io

import pytest

from services.storage import S3Store, StorageUnavailable
from tests.conftest import free_port
from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.unit


@pytest.fixture()
def no_retries(monkeypatch):
    monkeypatch.setenv("AWS_MAX_ATTEMPTS", "1")
    monkeypatch.setenv("AWS_RETRY_MODE", "standard")


@pytest.fixture()
def offline(tmp_path, no_retries):
    gw = make_gateway(tmp_path, storage_url="s3://delta-test",
                      s3_endpoint_url=f"http://127.0.0.1:{free_port()}",
                      s3_access_key="ak", s3_secret_key="sk")
    assert isinstance(gw.client.app.state.storage, S3Store)
    return gw


def _unavailable(r) -> None:
    assert r.status_code == 503, (r.status_code, r.text)
    assert r.headers["content-type"] == "application/problem+json"
    assert r.json()["code"] == "unavailable" and r.json()["status"] == 503
    assert int(r.headers["retry-after"]) > 0
    assert "not reachable" in r.json()["detail"]


def test_put_recording_answers_503_with_retry_after(offline, recording_tar):
    gw = offline
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    r = gw.client.put(f"/v1/sessions/{sid}/recording", content=recording_tar.read_bytes(),
                      headers=gw.h())
    _unavailable(r)
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "open" and s["recording_bytes"] is None


def test_the_final_tus_chunk_answers_503_and_keeps_the_bytes(offline, recording_tar):
    gw, data = offline, recording_tar.read_bytes()
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    tus = {"Tus-Resumable": "1.0.0"}
    url = gw.client.post("/v1/uploads/", headers=gw.h(**tus, **{
        "Upload-Length": str(len(data)),
        "Upload-Metadata": "session_id " + base64.b64encode(sid.encode()).decode(),
    })).headers["location"]
    r = gw.client.patch(url, content=data, headers=gw.h(**tus, **{
        "Content-Type": "application/offset+octet-stream", "Upload-Offset": "0"}))
    _unavailable(r)
    assert any((gw.settings.data_dir / "uploads").glob("*.part"))  # kept for another try


def test_every_s3_operation_reports_an_outage_as_unavailable(no_retries):
    import boto3

    client = boto3.client("s3", endpoint_url=f"http://127.0.0.1:{free_port()}",
                          region_name="us-east-1", aws_access_key_id="ak",
                          aws_secret_access_key="sk")
    store = S3Store("delta-test", "", client)
    for call in (lambda: store.put_file("a/b", io.BytesIO(b"x")), lambda: store.open("a/b"),
                 lambda: store.exists("a/b"), lambda: store.delete("a/b"),
                 lambda: list(store.list("a")), lambda: store.delete_prefix("a")):
        with pytest.raises(StorageUnavailable, match="not reachable"):
            call()


def test_an_export_answers_503_with_retry_after(offline):
    from services.db import transaction
    from services.models import Avatar, Job, ScanSession

    gw = offline
    with transaction(gw.client.app.state.db) as db:
        db.add(ScanSession(id="s" * 16, tenant_id="default", state="finalised"))
        db.flush()
        db.add(Job(id="j" * 16, tenant_id="default", session_id="s" * 16, state="succeeded"))
        db.flush()
        db.add(Avatar(id="a" * 16, tenant_id="default", job_id="j" * 16, session_id="s" * 16,
                      glb_key="tenants/default/jobs/j/avatar.glb",
                      work_prefix="tenants/default/jobs/j"))
    _unavailable(gw.client.get(f"/v1/avatars/{'a' * 16}.ply", headers=gw.h("read")))
