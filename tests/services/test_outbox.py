"""The transactional outbox (#31, defect 7): a finalise while the broker (a real Redis) is down
answers 202 with the job queued; once Redis is back the sweeper sends the job's stages, once."""

from __future__ import annotations

import base64
import json
import time

import pytest

from services import outbox
from services.models import OutboxMessage
from services.queue import sweep_outbox
from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.integration


def _queued(redis_url: str, queue: str) -> list[dict]:
    """The Celery messages waiting in ``queue`` on Redis: task name, args and chained links."""
    import redis

    out = []
    for raw in redis.Redis.from_url(redis_url).lrange(queue, 0, -1):
        message = json.loads(raw)
        body = json.loads(base64.b64decode(message["body"]))
        out.append({"task": message["headers"]["task"], "args": body[0],
                    "chain": [s["task"] for s in (body[2].get("chain") or [])]})
    return out


def _finalise_with(gw, recording_tar) -> str:
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    r = gw.client.put(f"/v1/sessions/{sid}/recording", content=recording_tar.read_bytes(),
                      headers=gw.h(**{"Content-Type": "application/octet-stream"}))
    assert r.status_code == 200, r.text
    return sid


def test_a_finalise_during_a_broker_outage_is_queued_and_sent_once_redis_is_back(
        tmp_path, redis_server, recording_tar):
    gw = make_gateway(tmp_path, broker_url=redis_server.url, until_stage="stage1")
    app = gw.client.app
    with gw.client:
        sid = _finalise_with(gw, recording_tar)
        redis_server.stop()
        t0 = time.monotonic()
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
        assert r.status_code == 202, r.text
        assert time.monotonic() - t0 < 10
        job = r.json()
        assert job["state"] == "queued" and job["id"] and job["error"] is None
        with app.state.db() as db:
            (message,) = outbox.unsent_of(db, job["id"])
            assert message.stages == ["stage1", "export"]
            assert "broker unreachable" in message.error
        # the sweeper finds the broker still down: nothing lost, nothing sent
        assert sweep_outbox(app.state.db, app.state.celery)["failed"] == 1
        assert gw.client.get(f"/v1/jobs/{job['id']}", headers=gw.h("read")).json()[
            "state"] == "queued"
        again = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
        assert again.status_code == 409 and job["id"] in again.json()["detail"]

        redis_server.start()
        assert sweep_outbox(app.state.db, app.state.celery) == {"sent": 1, "dropped": 0,
                                                                 "failed": 0}
        assert _queued(redis_server.url, "stage1") == [
            {"task": "delta.stage1", "args": [job["id"]], "chain": []}]
        # swept again (beat, a restarted gateway): sent once only
        assert sweep_outbox(app.state.db, app.state.celery)["sent"] == 0
        assert len(_queued(redis_server.url, "stage1")) == 1
        with app.state.db() as db:
            assert outbox.unsent_of(db, job["id"]) == []


def test_the_gateway_sends_what_the_outbox_holds_as_it_starts(tmp_path, redis_server):
    from services.db import transaction
    from services.models import Job, ScanSession

    gw = make_gateway(tmp_path, broker_url=redis_server.url)
    with transaction(gw.client.app.state.db) as db:  # a gateway stopped after its commit
        db.add(ScanSession(id="s1", state="finalised", recording_key="k", tenant_id="default"))
        db.flush()
        db.add(Job(id="j1", session_id="s1", tenant_id="default", stages={},
                   plan=["stage1", "export"]))
        db.add(OutboxMessage(job_id="j1", stages=["stage1", "export"], attempts=1))
        db.add(Job(id="j2", session_id="s1", tenant_id="default", stages={}, state="cancelled"))
        db.add(OutboxMessage(job_id="j2", stages=["stage1", "export"], attempts=1))
    def settled() -> bool:  # the message published and its row marked, the other dropped
        with gw.client.app.state.db() as db:
            return not (outbox.unsent_of(db, "j1") or outbox.unsent_of(db, "j2"))

    with gw.client:
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not (_queued(redis_server.url, "stage1")
                                                   and settled()):
            time.sleep(0.1)
    assert [m["args"] for m in _queued(redis_server.url, "stage1")] == [["j1"]]
    with gw.client.app.state.db() as db:
        assert outbox.unsent_of(db, "j1") == outbox.unsent_of(db, "j2") == []
        assert "dropped" in db.get(OutboxMessage, 2).error  # a cancelled job needs nothing


def test_a_held_message_is_not_swept_until_its_claim_lapses(tmp_path):
    from datetime import timedelta

    from services.db import init_db, make_engine, session_factory, transaction
    from services.models import utcnow

    engine = make_engine(f"sqlite:///{tmp_path / 'jobs.db'}")
    init_db(engine)
    factory = session_factory(engine)
    with transaction(factory) as db:
        held = outbox.add(db, "j1", ["stage1"]).id
    with factory() as db:
        assert outbox.pending(db) == [] and outbox.claim(db, held) is None
    with transaction(factory) as db:
        db.get(OutboxMessage, held).claimed_until = utcnow() - timedelta(seconds=1)
    with transaction(factory) as db:
        assert outbox.pending(db) == [held]
        assert outbox.claim(db, held).attempts == 2
    with factory() as db:  # the second sweeper gets nothing
        assert outbox.claim(db, held) is None
    with transaction(factory) as db:
        outbox.mark_sent(db, held)
    with transaction(factory) as db:
        assert outbox.prune(db) == 0  # sent just now: kept a day
        assert outbox.prune(db, older_than_s=-1) == 1



def test_a_sent_message_no_worker_started_is_found_a_lease_later(tmp_path):
    """``outbox.unclaimed``: the latest sent message of a live job whose first stage nobody
    has claimed since (its worker died between receiving and claiming it)."""
    from datetime import timedelta

    from services.db import transaction
    from services.models import Job, utcnow
    from tests.services.conftest import job_database

    factory = job_database(f"sqlite:///{tmp_path / 'jobs.db'}")
    old, new = utcnow() - timedelta(seconds=120), utcnow() - timedelta(seconds=5)
    done = {"stage1": {"state": "done"}}
    with transaction(factory) as db:
        for job_id, state, stages, sent in [
                ("lost", "running", done, old),           # export sent long ago, not started
                ("started", "running", {**done, "export": {"state": "running"}}, old),
                ("recent", "running", done, new),         # may still be on its way
                ("final", "cancelled", done, old)]:
            db.add(Job(id=job_id, session_id="s1", tenant_id="t1", state=state,
                       stages=stages, plan=["stage1", "export"]))
            db.add(OutboxMessage(job_id=job_id, stages=["export"], attempts=1, sent_at=sent))
        db.add(Job(id="queued", session_id="s1", tenant_id="t1", state="queued",
                   stages={}, plan=["stage1", "export"]))
        db.add(OutboxMessage(job_id="queued", stages=["stage1", "export"], attempts=1,
                             sent_at=old))
        db.add(Job(id="unsent", session_id="s1", tenant_id="t1", state="running",
                   stages=done, plan=["stage1", "export"]))
        db.add(OutboxMessage(job_id="unsent", stages=["stage1", "export"], attempts=1,
                             sent_at=old))
        db.add(OutboxMessage(job_id="unsent", stages=["export"], attempts=1,
                             error="broker unreachable"))  # the sweeper's, not the reclaim's
    with factory() as db:
        assert outbox.unclaimed(db, 60) == [("lost", "export"), ("queued", "stage1")]
        assert outbox.sent_for(db, "lost", "export") == 1
        assert outbox.sent_for(db, "lost", "stage1") == 0
