"""Two tenants over the real service: gateway and Celery worker processes on real Redis and
SeaweedFS (S3, objects encrypted at rest). One start of each server for the whole story:
isolation of every endpoint and of presigned URLs, deletion checked in the bucket and the
database, the retention task run by the worker, and a tenant's offboarding."""

from __future__ import annotations

import base64
import secrets
import sqlite3
import time
from pathlib import Path

import httpx
import pytest

from tests.services.conftest import Service

pytestmark = [pytest.mark.integration, pytest.mark.slow]
TTL_S = 4


def _s3(seaweedfs):
    import boto3

    return boto3.client("s3", endpoint_url=seaweedfs.endpoint, region_name="us-east-1",
                        aws_access_key_id=seaweedfs.access_key,
                        aws_secret_access_key=seaweedfs.secret_key)


def _objects(s3, bucket: str) -> set[str]:
    pages = s3.get_paginator("list_objects_v2").paginate(Bucket=bucket, Prefix="delta/")
    return {o["Key"] for page in pages for o in page.get("Contents", [])}


def _wait(check, timeout_s: float, what: str):
    deadline = time.monotonic() + timeout_s
    while not (result := check()):
        assert time.monotonic() < deadline, what
        time.sleep(0.3)
    return result


class Api:
    def __init__(self, svc: Service, key: str):
        self.base, self.h = svc.base, {"X-API-Key": key}

    def __call__(self, method: str, path: str, **kw) -> httpx.Response:
        headers = {**self.h, **kw.pop("headers", {})}
        return httpx.request(method, self.base + path, headers=headers, timeout=60, **kw)


def _key(svc: Service, tenant: str, *scopes: str) -> str:
    args = [a for s in scopes for a in ("--scope", s)]
    return svc.cli("keys", "create", f"{tenant}-key", "--tenant", tenant, *args).split()[0]


def _session(svc: Service, api: Api, recording: Path, tenant: str) -> dict[str, str]:
    """A tenant's session uploaded with tus and finalised (its job cancelled at once: the tiny
    recording is not worth fitting), an incomplete second upload, and an avatar whose files
    are put where the export stage puts them."""
    from tusclient import client as tus

    sid = api("POST", "/v1/sessions", json={"label": tenant}).json()["id"]
    spare = api("POST", "/v1/uploads/", headers={
        "Tus-Resumable": "1.0.0", "Upload-Length": "100",
        "Upload-Metadata": "session_id " + base64.b64encode(sid.encode()).decode()})
    assert spare.status_code == 201, spare.text
    tus.TusClient(svc.base + "/v1/uploads/", headers=api.h).uploader(
        file_path=str(recording), chunk_size=1 << 14, metadata={"session_id": sid}).upload()
    job = api("POST", f"/v1/sessions/{sid}/finalise").json()
    api("POST", f"/v1/jobs/{job['id']}/cancel")
    return {"session": sid, "job": job["id"], "upload": spare.headers["location"].split("/")[-1]}


def _add_avatar(db: Path, s3, bucket: str, tenant: str, ids: dict[str, str]) -> None:
    work = f"tenants/{tenant}/jobs/{ids['job']}/work"
    for name in ("avatar/avatar.glb", "avatar/poses.json", "stage1.npz"):
        s3.put_object(Bucket=bucket, Key=f"delta/{work}/{name}",
                      Body=b"glTF" + tenant.encode() * 20)
    ids["avatar"] = secrets.token_hex(8)
    with sqlite3.connect(db) as conn:
        conn.execute("INSERT INTO avatars (id, tenant_id, job_id, session_id, glb_key, "
                     "work_prefix, measurements, stats, created_at) VALUES (?, ?, ?, ?, ?, ?, "
                     "'{}', '{}', CURRENT_TIMESTAMP)",
                     (ids["avatar"], tenant, ids["job"], ids["session"],
                      f"{work}/avatar/avatar.glb", work))
        conn.execute("UPDATE jobs SET avatar_id = ? WHERE id = ?", (ids["avatar"], ids["job"]))


def _routes(ids: dict[str, str]) -> list[tuple[str, str]]:
    s, j, a = ids["session"], ids["job"], ids["avatar"]
    return [("GET", f"/v1/sessions/{s}"), ("POST", f"/v1/sessions/{s}/finalise"),
            ("GET", f"/v1/sessions/{s}/preview.jpg"), ("DELETE", f"/v1/sessions/{s}"),
            ("GET", f"/v1/jobs/{j}"), ("GET", f"/v1/jobs/{j}/events"),
            ("POST", f"/v1/jobs/{j}/retry"), ("POST", f"/v1/jobs/{j}/cancel"),
            ("GET", f"/v1/avatars/{a}"), ("GET", f"/v1/avatars/{a}.glb"),
            ("GET", f"/v1/avatars/{a}.ply"), ("GET", f"/v1/avatars/{a}/poses"),
            ("GET", f"/v1/avatars/{a}/measurements"), ("DELETE", f"/v1/avatars/{a}"),
            ("PATCH", f"/v1/uploads/{ids['upload']}"), ("DELETE", f"/v1/uploads/{ids['upload']}")]


def _masked(text: str, ids: dict[str, str]) -> str:
    for value in ids.values():
        text = text.replace(value, "<id>")
    return text


def _rows(db: Path, ids: set[str]) -> list[tuple]:
    with sqlite3.connect(db) as conn:
        return [row for table in ("scan_sessions", "uploads", "jobs", "avatars")
                for row in conn.execute(f"SELECT * FROM {table}")
                if any(str(v) in ids for v in row)]


def test_two_tenants_over_the_real_service(service_env, tmp_path, recording_tar, redis_server,
                                           seaweedfs):
    bucket = seaweedfs.bucket
    service_env.update(
        DELTA_BROKER_URL=redis_server.url, DELTA_STORAGE_URL=f"s3://{bucket}/delta",
        DELTA_S3_ENDPOINT_URL=seaweedfs.endpoint, DELTA_S3_ACCESS_KEY=seaweedfs.access_key,
        DELTA_S3_SECRET_KEY=seaweedfs.secret_key, DELTA_EMBEDDED_WORKER="false",
        DELTA_S3_SSE="AES256", DELTA_DOWNLOAD_TTL_S=str(TTL_S))
    db = Path(service_env["DELTA_DATA_DIR"]) / "delta.sqlite"
    s3 = _s3(seaweedfs)
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()
        svc.worker()
        operator = Api(svc, svc.cli("keys", "create", "ops", "--scope", "operator").split()[0])
        for tenant in ("shop-a", "shop-b"):
            r = operator("POST", "/v1/tenants", json={"id": tenant,
                                                      "recording_retention_days": 1})
            assert r.status_code == 201, r.text
        a, b = (Api(svc, _key(svc, t, "admin")) for t in ("shop-a", "shop-b"))
        ids_a = _session(svc, a, recording_tar, "shop-a")
        ids_b = _session(svc, b, recording_tar, "shop-b")
        for tenant, ids in (("shop-a", ids_a), ("shop-b", ids_b)):
            _add_avatar(db, s3, bucket, tenant, ids)
        recording_key = f"delta/tenants/shop-a/sessions/{ids_a['session']}/recording.tar"
        head = s3.head_object(Bucket=bucket, Key=recording_key)
        assert head.get("ServerSideEncryption") == "AES256"  # encrypted at rest
        before = _objects(s3, bucket)
        assert {k.split("/")[2] for k in before} == {"shop-a", "shop-b"}

        # --- isolation: every id route, guessed ids and lists ----------------------------
        guessed = {k: secrets.token_hex(len(v) // 2) for k, v in ids_a.items()}
        tus = {"Tus-Resumable": "1.0.0", "Upload-Offset": "0",
               "Content-Type": "application/offset+octet-stream"}
        for (method, path), (_, guess) in zip(_routes(ids_a), _routes(guessed), strict=True):
            extra = {"headers": tus} if "/uploads/" in path else {}
            theirs, missing = b(method, path, **extra), b(method, guess, **extra)
            assert theirs.status_code == missing.status_code == 404, (method, path, theirs.text)
            assert _masked(theirs.json()["detail"], ids_a) == \
                _masked(missing.json()["detail"], guessed)
        assert b("GET", "/v1/jobs").json()["total"] == 1
        assert b("GET", "/v1/jobs", params={"session_id": ids_a["session"]}).json()["total"] \
            == 0
        assert {e["tenant_id"] for e in b("GET", "/v1/audit").json()["items"]} == {"shop-b"}
        assert _objects(s3, bucket) == before

        # --- presigned URLs: short-lived, and only for the object they were signed for -----
        r = a("GET", f"/v1/avatars/{ids_a['avatar']}.glb", follow_redirects=False)
        assert r.status_code == 307
        url = r.headers["location"]
        assert f"/tenants/shop-a/jobs/{ids_a['job']}/" in url
        assert httpx.get(url).content == b"glTF" + b"shop-a" * 20
        forged = url.replace(f"tenants/shop-a/jobs/{ids_a['job']}",
                             f"tenants/shop-b/jobs/{ids_b['job']}")
        assert httpx.get(forged).status_code == 403  # a signature covers its key only
        time.sleep(TTL_S + 1)
        assert httpx.get(url).status_code == 403  # expired

        # --- deletion: the bucket and the database hold nothing of the session after -------
        fresh = a("GET", f"/v1/avatars/{ids_a['avatar']}.glb", follow_redirects=False)
        assert httpx.get(fresh.headers["location"]).status_code == 200
        assert a("DELETE", f"/v1/sessions/{ids_a['session']}").status_code == 204
        gone = {k for k in before if any(v in k for v in ids_a.values())}
        assert len(gone) == 4 and _objects(s3, bucket) == before - gone
        assert _rows(db, set(ids_a.values())) == []
        assert httpx.get(fresh.headers["location"]).status_code == 404  # issued before: dead
        assert a("GET", f"/v1/avatars/{ids_a['avatar']}.glb").status_code == 404
        assert b("GET", f"/v1/avatars/{ids_b['avatar']}").status_code == 200

        # --- retention, run by the worker (as Celery beat sends it) ------------------------
        with sqlite3.connect(db) as conn:
            conn.execute("UPDATE scan_sessions SET created_at = datetime('now', '-2 days') "
                         "WHERE id = ?", (ids_b["session"],))
        from services.queue import create_celery
        from services.settings import ServiceSettings

        settings = ServiceSettings(_env_file=None, data_dir=tmp_path, broker_url=redis_server.url)
        create_celery(settings).send_task("delta.retention")
        b_recording = f"delta/tenants/shop-b/sessions/{ids_b['session']}/recording.tar"
        _wait(lambda: b_recording not in _objects(s3, bucket), 60, "retention did not run")
        session_b = b("GET", f"/v1/sessions/{ids_b['session']}").json()
        assert session_b["recording_deleted_at"] and session_b["recording_bytes"] is None
        assert b("GET", f"/v1/avatars/{ids_b['avatar']}").status_code == 200  # not due

        # --- offboarding -------------------------------------------------------------------
        assert b("DELETE", "/v1/tenants/shop-b").status_code == 403  # operators only
        neighbour = "delta/tenants/shop-bb/sessions/0123456789abcdef/recording.tar"
        s3.put_object(Bucket=bucket, Key=neighbour, Body=b"a prefix is a folder")
        r = operator("DELETE", "/v1/tenants/shop-b")
        assert r.status_code == 200 and r.json()["objects_removed"] == 3, r.text
        assert not [k for k in _objects(s3, bucket) if k.startswith("delta/tenants/shop-b/")]
        assert neighbour in _objects(s3, bucket)
        assert _rows(db, set(ids_b.values())) == []
        listed = {t["id"]: t for t in operator("GET", "/v1/tenants").json()}
        assert listed["shop-b"]["disabled_at"] and not listed["shop-a"]["disabled_at"]
        _wait(lambda: b("GET", "/v1/jobs").status_code == 401, 10, "purged keys still work")
    finally:
        svc.stop()
