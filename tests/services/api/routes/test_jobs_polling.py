"""The polling path of ``GET /v1/jobs/{id}``: answers from memory, how far they may lag, the key
cache's revocation bound, and what a poll costs against the key's rate limit."""

import asyncio
import threading
import time

import pytest
from sqlalchemy import event

from services import jobs
from services.api.deps import KeyCache
from services.api.routes.jobs import JobSummaries
from services.db import make_engine, session_factory, transaction
from services.keys import revoke_key
from services.models import Job, ScanSession
from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.unit


def _running_job(factory) -> str:
    with transaction(factory) as db:
        session = ScanSession(state="finalised", tenant_id="default")
        db.add(session)
        db.flush()
        job = Job(session_id=session.id, state="running", stages={}, tenant_id="default")
        jobs.start_stage(job, "stage1")
        db.add(job)
        db.flush()
        return job.id


def _statements_of_requests(engine) -> list[str]:
    """The SQL the gateway runs for requests (not the refresher's own reads)."""
    seen: list[str] = []

    @event.listens_for(engine, "before_cursor_execute")
    def _note(conn, cursor, statement, *_):
        if threading.current_thread().name != "delta-job-summaries":
            seen.append(statement)

    return seen


@pytest.fixture()
def quick(monkeypatch):
    """A refresher every 0.05 s; an answer at most 0.3 s behind its job."""
    monkeypatch.setattr(JobSummaries, "REFRESH_S", 0.05)
    monkeypatch.setattr(JobSummaries, "FRESH_S", 0.3)


def test_polls_are_answered_from_memory_and_follow_a_change_made_elsewhere(gateway, quick):
    gw = gateway
    job_id = _running_job(gw.client.app.state.db)
    first = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read"))
    etag = first.headers["etag"]
    statements = _statements_of_requests(gw.client.app.state.engine)
    cond = gw.h("read", **{"If-None-Match": etag})
    answers = [gw.client.get(f"/v1/jobs/{job_id}", headers=cond) for _ in range(20)]
    assert {r.status_code for r in answers} == {304}
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).content == first.content
    assert statements == []  # neither the key nor the job was read from the database
    # a worker (another process: its own engine) reports progress
    worker = session_factory(make_engine(gw.settings.database_url))
    with transaction(worker) as db:
        jobs.report_progress(db.get(Job, job_id), "stage1", 0.5, "frame 4 of 8")
    time.sleep(JobSummaries.FRESH_S + 0.05)  # the bound: no answer is older than FRESH_S
    changed = gw.client.get(f"/v1/jobs/{job_id}", headers=cond)
    assert changed.status_code == 200 and changed.headers["etag"] != etag
    assert changed.json()["stages"]["stage1"]["message"] == "frame 4 of 8"


def test_an_answer_the_refresher_cannot_confirm_is_read_again(gateway, quick, monkeypatch):
    gw = gateway
    job_id = _running_job(gw.client.app.state.db)
    etag = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).headers["etag"]

    def unreadable(self, job_ids):
        raise OSError("database unreachable")

    monkeypatch.setattr(JobSummaries, "_read", unreadable)
    worker = session_factory(make_engine(gw.settings.database_url))
    with transaction(worker) as db:
        jobs.report_progress(db.get(Job, job_id), "stage1", 0.25, "frame 2 of 8")
    time.sleep(JobSummaries.FRESH_S + 0.05)
    r = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read", **{"If-None-Match": etag}))
    assert r.status_code == 200 and r.json()["stages"]["stage1"]["message"] == "frame 2 of 8"


def test_a_cancel_through_the_gateway_shows_at_once(gateway):
    gw = gateway
    job_id = _running_job(gw.client.app.state.db)
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).json()["state"] == "running"
    assert gw.client.post(f"/v1/jobs/{job_id}/cancel", headers=gw.h()).status_code == 200
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).json()["state"] \
        == "cancelled"


def test_an_update_statement_through_the_gateways_sessions_shows_at_once(gateway):
    from sqlalchemy import update

    gw = gateway
    job_id = _running_job(gw.client.app.state.db)
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).json()["error"] is None
    with transaction(gw.client.app.state.db) as db:  # which rows it touches is not known
        db.execute(update(Job).where(Job.id == job_id).values(error="stage1: out of memory"))
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).json()["error"] \
        == "stage1: out of memory"


def test_a_revoked_key_stops_working_within_the_cache_lifetime(gateway):
    gw = gateway
    gw.client.app.state.keys.ttl_s = 0.3
    job_id = _running_job(gw.client.app.state.db)
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).status_code == 200
    with transaction(session_factory(make_engine(gw.settings.database_url))) as db:
        revoke_key(db, gw.keys["read"].split("_")[1])
    time.sleep(0.35)
    r = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read"))
    assert r.status_code == 401 and "revoked" in r.json()["detail"]


def test_concurrent_requests_with_one_key_read_it_once(gateway, monkeypatch):
    gw = gateway
    reads = []
    verify = KeyCache._verify

    def counted(factory, presented):
        reads.append(presented)
        return verify(factory, presented)

    monkeypatch.setattr(KeyCache, "_verify", staticmethod(counted))
    cache = KeyCache(ttl_s=5.0)

    async def many():
        return await asyncio.gather(*(cache.get(gw.client.app.state.db, gw.keys["read"])
                                      for _ in range(20)))

    found = asyncio.run(many())
    assert len(reads) == 1 and {k.id for k in found} == {gw.keys["read"].split("_")[1]}


def test_a_poll_answered_304_costs_a_tenth_of_a_request(tmp_path):
    gw = make_gateway(tmp_path, rate_limit_per_s=0.001, rate_limit_burst=3)
    with gw.client:
        job_id = _running_job(gw.client.app.state.db)
        first = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read"))  # 1 of 3
        assert first.headers["ratelimit-remaining"] == "2"
        cond = gw.h("read", **{"If-None-Match": first.headers["etag"]})
        codes = [gw.client.get(f"/v1/jobs/{job_id}", headers=cond).status_code
                 for _ in range(20)]  # 20 x 0.1: the other two
        assert codes == [304] * 20
        refused = gw.client.get(f"/v1/jobs/{job_id}", headers=cond)
        assert refused.status_code == 429 and refused.json()["code"] == "rate-limited"
        assert int(refused.headers["retry-after"]) >= 999
        assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read")).status_code == 429
        assert gw.client.get("/v1/jobs/nope", headers=gw.h("read")).status_code == 429
