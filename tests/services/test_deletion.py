"""Deleting a session, an avatar or a whole tenant through the gateway, checked in the object
store and the database directly: nothing of what was deleted remains, nothing else changed."""

from __future__ import annotations

import io
import json

import pytest
from sqlalchemy import inspect, select, text

from services import outbox
from services.db import transaction
from services.models import AuditEvent, Base, Job, ScanSession
from tests.services.api.conftest import make_gateway
from tests.services.api.test_tenancy import Tenants

pytestmark = pytest.mark.unit
DATA_TABLES = [t.name for t in Base.metadata.sorted_tables if t.name != "audit_events"]


@pytest.fixture()
def tenants(tmp_path):
    gw = make_gateway(tmp_path)
    with gw.client:
        yield Tenants(gw)


def _hashable(value):
    """A column's value as a set holds it (PostgreSQL's driver decodes JSON columns)."""
    return json.dumps(value, sort_keys=True) if isinstance(value, list | dict) else value


def _rows(app) -> dict[str, set[tuple]]:
    """Every row of every table but the audit log, as tuples."""
    engine = app.state.engine
    with engine.connect() as conn:
        return {t: {tuple(map(_hashable, row))
                    for row in conn.execute(text(f"SELECT * FROM {t}"))}
                for t in DATA_TABLES if inspect(engine).has_table(t)}


def _mentions(rows: dict[str, set[tuple]], ids: set[str]) -> list[tuple]:
    return [row for table in rows.values() for row in table
            if any(str(value) in ids for value in row)]


def test_session_delete_removes_everything_of_it_and_nothing_else(tenants, recording_tar):
    data = recording_tar.read_bytes()
    app, store = tenants.client.app, tenants.client.app.state.storage
    gone = tenants.session_with_avatar("a", data)
    kept_a = tenants.session_with_avatar("a", data)
    kept_b = tenants.session_with_avatar("b", data)
    with app.state.db() as db, db.begin():  # stage 2's part messages (outbox task rows)
        for job_id in (gone["job"], kept_a["job"]):
            outbox.add_task(db, job_id, "delta.stage2_part", [job_id, 0, 0, "r"], "stage2")
    spool = tenants.gw.settings.data_dir / "uploads"
    assert (spool / f"{gone['upload']}.part").exists()
    objects, rows = set(store.list("")), _rows(app)
    ids = set(gone.values())
    mine = {k for k in objects if any(i in k for i in ids)}
    assert len(mine) == 5  # the recording, two avatar files, a stage output, an export

    r = tenants.client.delete(f"/v1/sessions/{gone['session']}", headers=tenants.h("a"))
    assert r.status_code == 204, r.text
    assert set(store.list("")) == objects - mine
    after = _rows(app)
    gone_rows = _mentions(rows, {gone["session"], gone["job"], gone["avatar"], gone["upload"]})
    assert gone_rows and not _mentions(after, ids - {gone["open_session"]})
    assert {r for t in after.values() for r in t} == {r for t in rows.values() for r in t} \
        - set(gone_rows)
    assert not (spool / f"{gone['upload']}.part").exists()
    assert (spool / f"{kept_a['upload']}.part").exists()
    for who, ids_ in (("a", kept_a), ("b", kept_b)):
        assert tenants.client.get(f"/v1/avatars/{ids_['avatar']}.glb",
                                  headers=tenants.h(who, "read")).status_code == 200
    for path in (f"/v1/sessions/{gone['session']}", f"/v1/jobs/{gone['job']}",
                 f"/v1/avatars/{gone['avatar']}", f"/v1/avatars/{gone['avatar']}.glb"):
        assert tenants.client.get(path, headers=tenants.h("a")).status_code == 404
    with app.state.db() as db:
        actions = set(db.scalars(select(AuditEvent.action).where(
            AuditEvent.object_id.in_([gone["session"], gone["avatar"]]))))
    assert {"session.delete", "avatar.delete", "recording.delete"} <= actions


def test_tenant_purge_deletes_only_that_tenant(tenants, recording_tar):
    data = recording_tar.read_bytes()
    app, store = tenants.client.app, tenants.client.app.state.storage
    tenants.session_with_avatar("a", data)
    kept = tenants.session_with_avatar("b", data)
    b_objects = set(store.list("tenants/b"))
    b_rows = {t: {r for r in rows if "b" in r} for t, rows in _rows(app).items()}
    op = {"X-API-Key": tenants.operator}
    r = tenants.client.delete("/v1/tenants/a", headers=op)
    assert r.status_code == 200 and r.json()["objects_removed"] == 5
    assert r.json()["tenant"]["disabled_at"]
    assert list(store.list("tenants/a")) == [] and set(store.list("tenants/b")) == b_objects
    after = _rows(app)
    assert {t: {r for r in rows if "b" in r} for t, rows in after.items()} == b_rows
    assert not [r for t in ("scan_sessions", "jobs", "avatars", "uploads") for r in after[t]
                if "a" in r]
    app.state.keys._keys.clear()  # the gateway's 5 s key cache
    assert tenants.client.get("/v1/jobs", headers=tenants.h("a", "read")).status_code == 401
    assert tenants.client.get(f"/v1/avatars/{kept['avatar']}.glb",
                              headers=tenants.h("b", "read")).status_code == 200


def test_objects_laid_out_before_tenants_are_deleted_with_their_session(tenants, recording_tar):
    app, store = tenants.client.app, tenants.client.app.state.storage
    with transaction(app.state.db) as db:
        session = ScanSession(tenant_id="a", state="finalised",
                              recording_key="sessions/old/recording.tar")
        db.add(session)
        db.flush()
        job = Job(tenant_id="a", session_id=session.id, state="failed", stages={})
        db.add(job)
        db.flush()
        sid, job_id = session.id, job.id
    for key in ("sessions/old/recording.tar", f"jobs/{job_id}/work/stage1.npz"):
        store.put_file(key, io.BytesIO(b"old"))
    store.put_file("jobs/other/work/stage1.npz", io.BytesIO(b"not this one"))
    assert tenants.client.delete(f"/v1/sessions/{sid}", headers=tenants.h("a")).status_code \
        == 204
    assert list(store.list("")) == ["jobs/other/work/stage1.npz"]
