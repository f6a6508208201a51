"""Retention with a fake clock: exactly what is past its tenant's age goes, recordings and
avatars separately; a recording whose job still runs waits."""

from __future__ import annotations

import io
from datetime import UTC, datetime, timedelta

import pytest

from services.db import init_db, make_engine, session_factory, transaction
from services.models import Avatar, Job, ScanSession
from services.retention import apply_retention, sweep_orphans
from services.storage import LocalStore
from services.tenants import create_tenant, job_work_prefix, session_prefix

pytestmark = pytest.mark.unit
NOW = datetime(2026, 6, 1, 12, 0, tzinfo=UTC)


@pytest.fixture()
def world(tmp_path):
    """Tenants ``short`` (recordings 10 d, avatars 30 d), ``forever`` (no retention) and
    ``avatars`` (avatars 5 d only), each with sessions of given ages (days before NOW)."""
    engine = make_engine(f"sqlite:///{tmp_path / 'delta.sqlite'}")
    init_db(engine)
    factory = session_factory(engine)
    store = LocalStore(tmp_path / "objects")
    ages = {"short": [3, 9.9, 10.1, 40], "forever": [400], "avatars": [1, 6]}
    made: dict[str, list[dict]] = {}
    with transaction(factory) as db:
        create_tenant(db, "short", recording_retention_days=10, avatar_retention_days=30)
        create_tenant(db, "forever")
        create_tenant(db, "avatars", avatar_retention_days=5)
        for tenant, days in ages.items():
            made[tenant] = [_session(db, store, tenant, NOW - timedelta(days=d)) for d in days]
    return factory, store, made


def _session(db, store, tenant: str, at: datetime, job_state: str = "succeeded") -> dict:
    session = ScanSession(tenant_id=tenant, state="finalised", created_at=at)
    db.add(session)
    db.flush()
    key = f"{session_prefix(tenant, session.id)}/recording.tar"
    store.put_file(key, io.BytesIO(b"recording"))
    session.recording_key, session.recording_bytes = key, 9
    job = Job(tenant_id=tenant, session_id=session.id, state=job_state, stages={}, created_at=at)
    db.add(job)
    db.flush()
    work = job_work_prefix(tenant, job.id)
    store.put_file(f"{work}/avatar/avatar.glb", io.BytesIO(b"glTF"))
    store.put_file(f"{work}/stage1.npz", io.BytesIO(b"fit"))
    avatar = Avatar(tenant_id=tenant, job_id=job.id, session_id=session.id, created_at=at,
                    glb_key=f"{work}/avatar/avatar.glb", work_prefix=work)
    db.add(avatar)
    db.flush()
    return {"session": session.id, "job": job.id, "avatar": avatar.id, "recording": key,
            "work": work}


def test_exactly_what_is_past_its_age_is_deleted(world):
    factory, store, made = world
    before = set(store.list(""))
    with transaction(factory) as db:
        report = apply_retention(db, store, NOW)
    short = made["short"]
    assert sorted(report.recordings) == sorted([short[2]["session"], short[3]["session"]])
    assert sorted(report.avatars) == sorted([short[3]["avatar"], made["avatars"][1]["avatar"]])
    gone = {short[2]["recording"], short[3]["recording"]}
    for old in (short[3], made["avatars"][1]):
        gone |= {k for k in before if k.startswith(old["work"] + "/")}
    assert report.objects == len(gone) == 6
    assert set(store.list("")) == before - gone
    with factory() as db:
        sessions = {s.id: s for s in db.query(ScanSession)}
        avatars = {a.id for a in db.query(Avatar)}
    assert len(sessions) == 7  # sessions stay, without their recordings
    for item in short[2:]:
        s = sessions[item["session"]]
        assert s.recording_key is None and s.recording_deleted_at is not None
    assert all(sessions[i["session"]].recording_key for i in short[:2])
    assert avatars == {i["avatar"] for items in made.values() for i in items} - set(
        report.avatars)
    with transaction(factory) as db:  # a second run the same day has nothing left to do
        again = apply_retention(db, store, NOW)
    assert again.recordings == again.avatars == [] and again.objects == 0


def test_days_later_more_is_due_and_running_jobs_keep_their_recording(world):
    factory, store, made = world
    with transaction(factory) as db:
        running = _session(db, store, "short", NOW - timedelta(days=20), job_state="running")
    with transaction(factory) as db:
        report = apply_retention(db, store, NOW + timedelta(days=7))
    short = made["short"]
    assert sorted(report.recordings) == sorted(i["session"] for i in short[1:])
    assert store.exists(running["recording"]) and store.exists(short[0]["recording"])
    with transaction(factory) as db:
        db.get(Job, running["job"]).state = "succeeded"
    with transaction(factory) as db:
        assert apply_retention(db, store, NOW + timedelta(days=7)).recordings == [
            running["session"]]


def test_audit_says_the_service_removed_it(world):
    from services import audit

    factory, store, made = world
    with transaction(factory) as db:
        apply_retention(db, store, NOW)
    with factory() as db:
        events, total = audit.events(db, "short")
    assert total == 3 and all(e.key_id is None and e.detail["reason"] == "retention"
                              for e in events)
    assert {e.action for e in events} == {"recording.delete", "avatar.delete"}


def test_orphaned_objects_are_swept(world):
    factory, store, made = world
    kept = set(store.list(""))
    stray = ["tenants/short/jobs/0000000000000000/work/stage1.npz",
             "tenants/forever/sessions/1111111111111111/recording.tar"]
    for key in stray:
        store.put_file(key, io.BytesIO(b"left behind"))
    assert sweep_orphans(factory, store) == 2
    assert set(store.list("")) == kept
