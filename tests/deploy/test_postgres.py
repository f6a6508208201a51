"""The job database on a real PostgreSQL (what docker-compose.yml and deploy/k8s run), through
the psycopg driver the images carry: the schema upgraded once before the services start, then
requests served; a gateway or worker started before that refuses, saying what to run. (The
revisions themselves, on SQLite and on PostgreSQL: tests/services/test_db.py.)"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from services.db import SchemaError, head_revision, init_db, make_engine
from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.integration


def _delta(*args: str, database_url: str, tmp_path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_DATABASE_URL": database_url}
    return subprocess.run([sys.executable, "-m", "delta_cli", *args], env=env,
                          capture_output=True, text=True, timeout=120)


def test_gateway_runs_on_postgresql_after_delta_db_upgrade(postgres_url, tmp_path):
    done = _delta("db", "upgrade", database_url=postgres_url, tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr
    assert f"upgraded from none to {head_revision()}" in done.stdout
    again = _delta("db", "upgrade", database_url=postgres_url, tmp_path=tmp_path)
    assert again.returncode == 0 and "nothing to do" in again.stdout
    gateway = make_gateway(tmp_path, database_url=postgres_url)
    assert gateway.client.get("/readyz").json() == {"status": "ok", "problems": []}
    made = gateway.client.post("/v1/sessions", json={"subject_sex": "female", "label": "pg"},
                               headers=gateway.h("upload"))
    assert made.status_code == 201, made.text
    # a second gateway on the same database (a restart, another replica) finds its tables
    second = make_gateway(tmp_path / "second", database_url=postgres_url)
    read = second.client.get(f"/v1/sessions/{made.json()['id']}", headers=gateway.h("read"))
    assert read.status_code == 200, read.text
    assert read.json()["label"] == "pg"


def test_before_the_upgrade_a_worker_and_a_gateway_refuse_saying_what_to_run(
        postgres_url, tmp_path, monkeypatch):
    from services.worker.settings import WorkerSettings

    expected = (f"database schema is at no revision (empty), expected {head_revision()}: "
                "run `delta db upgrade`")
    monkeypatch.setenv("DELTA_DATABASE_URL", postgres_url)
    worker = make_engine(WorkerSettings(_env_file=None).database_url)
    with pytest.raises(SchemaError) as refused:
        init_db(worker)  # what a worker does before its first task
    worker.dispose()
    assert str(refused.value) == expected
    with pytest.raises(SchemaError, match="run `delta db upgrade`"):
        make_gateway(tmp_path, database_url=postgres_url)
    listed = _delta("keys", "list", database_url=postgres_url, tmp_path=tmp_path)
    assert listed.returncode == 1 and listed.stderr == f"delta: error: {expected}\n"
    engine = make_engine(postgres_url)
    with engine.connect() as conn:  # only checked: no table was made
        assert conn.exec_driver_sql("SELECT count(*) FROM information_schema.tables WHERE "
                                    "table_schema = 'public'").scalar() == 0
    engine.dispose()


def _pg_gateway(postgres_url: str, tmp_path):
    from services.db import upgrade

    engine = make_engine(postgres_url)
    upgrade(engine)
    engine.dispose()
    return make_gateway(tmp_path, database_url=postgres_url)


def test_a_multi_chunk_tus_upload_on_postgresql_answers_204_on_every_chunk(postgres_url,
                                                                           tmp_path):
    import base64

    from delta_core.io.recording import pack_recording
    from tests.services.conftest import write_recording

    gw = _pg_gateway(postgres_url, tmp_path)
    data = pack_recording(write_recording(tmp_path / "rec"), tmp_path / "rec.tar").read_bytes()
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    tus = {"Tus-Resumable": "1.0.0"}
    made = gw.client.post("/v1/uploads/", headers=gw.h(**tus, **{
        "Upload-Length": str(len(data)),
        "Upload-Metadata": "session_id " + base64.b64encode(sid.encode()).decode()}))
    assert made.status_code == 201, made.text
    assert made.headers["upload-expires"].endswith(" GMT")
    url, third, offset = made.headers["location"], len(data) // 3 + 1, 0
    while offset < len(data):
        chunk = data[offset:offset + third]
        r = gw.client.patch(url, content=chunk, headers=gw.h(**tus, **{
            "Content-Type": "application/offset+octet-stream", "Upload-Offset": str(offset)}))
        assert r.status_code == 204, r.text
        offset += len(chunk)
        assert r.headers["upload-offset"] == str(offset)
        if offset < len(data):
            assert r.headers["upload-expires"].endswith(" GMT")
    session = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert session["state"] == "uploaded" and session["recording_bytes"] == len(data)


def test_times_read_from_postgresql_are_utc(postgres_url, tmp_path):
    from datetime import UTC

    from sqlalchemy import select

    from services.db import session_factory
    from services.models import ApiKey

    gw = _pg_gateway(postgres_url, tmp_path)
    engine = make_engine(postgres_url)
    with session_factory(engine)() as db:
        key = db.scalars(select(ApiKey)).first()
        assert key.created_at.tzinfo is UTC
    engine.dispose()
    assert gw.keys


def test_a_nul_character_in_a_label_answers_422_on_postgresql(postgres_url, tmp_path):
    gw = _pg_gateway(postgres_url, tmp_path)
    r = gw.client.post("/v1/sessions", json={"label": "kiosk\u00001"}, headers=gw.h())
    assert r.status_code == 422, r.text
    assert "label" in r.json()["detail"]
