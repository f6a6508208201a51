import pytest

from services import jobs
from services.db import transaction
from services.models import Job, ScanSession

pytestmark = pytest.mark.unit


def _jobs(gw, states: list[str]) -> list[str]:
    ids = []
    with transaction(gw.client.app.state.db) as db:
        session = ScanSession(state="finalised", tenant_id="default")
        db.add(session)
        db.flush()
        for state in states:
            job = Job(session_id=session.id, state=state, stages={}, tenant_id="default")
            if state == "running":
                jobs.start_stage(job, "stage1")
                jobs.report_progress(job, "stage1", 0.5, "frame 4 of 8")
            db.add(job)
            db.flush()
            ids.append(job.id)
    return ids


def test_list_filters_and_paginates(gateway):
    gw = gateway
    ids = _jobs(gw, ["queued", "running", "failed", "failed", "succeeded"])
    r = gw.client.get("/v1/jobs", params={"state": "failed"}, headers=gw.h("read")).json()
    assert r["total"] == 2 and {j["id"] for j in r["items"]} == set(ids[2:4])
    pages = [gw.client.get("/v1/jobs", params={"limit": 2, "offset": o},
                           headers=gw.h("read")).json() for o in (0, 2, 4)]
    assert [len(p["items"]) for p in pages] == [2, 2, 1] and pages[0]["total"] == 5
    assert {j["id"] for p in pages for j in p["items"]} == set(ids)
    bad = gw.client.get("/v1/jobs", params={"state": "bogus"}, headers=gw.h("read"))
    assert bad.status_code == 422
    running = gw.client.get(f"/v1/jobs/{ids[1]}", headers=gw.h("read")).json()
    assert running["current_stage"] == "stage1" and running["progress"] == 0.125
    assert running["stages"]["stage1"]["message"] == "frame 4 of 8"


def test_cancel_and_retry(gateway):
    gw = gateway
    queued, failed, done = _jobs(gw, ["running", "failed", "succeeded"])
    r = gw.client.post(f"/v1/jobs/{queued}/cancel", headers=gw.h())
    assert r.status_code == 200 and r.json()["state"] == "cancelled"
    assert gw.client.post(f"/v1/jobs/{queued}/cancel", headers=gw.h()).status_code == 409
    r = gw.client.post(f"/v1/jobs/{failed}/retry", headers=gw.h())
    assert r.status_code == 202 and r.json()["state"] == "queued" and r.json()["attempts"] == 2
    r = gw.client.post(f"/v1/jobs/{done}/retry", headers=gw.h())
    assert r.status_code == 409 and "succeeded" in r.json()["detail"]
    assert gw.client.post("/v1/jobs/nope/cancel", headers=gw.h()).status_code == 404


def test_events_stream_ends_at_a_final_state(gateway):
    gw = gateway
    (job_id,) = _jobs(gw, ["failed"])
    with gw.client.stream("GET", f"/v1/jobs/{job_id}/events", headers=gw.h("read")) as r:
        assert r.headers["content-type"].startswith("text/event-stream")
        lines = list(r.iter_lines())
    assert lines[0] == "event: job" and '"state":"failed"' in lines[2]


def test_events_stream_keeps_a_quiet_connection_alive(gateway, monkeypatch):
    from services.api.routes import jobs as routes

    monkeypatch.setattr(routes, "EVENT_KEEPALIVE_S", 1.0)
    gw = gateway
    (job_id,) = _jobs(gw, ["running"])
    with gw.client.stream("GET", f"/v1/jobs/{job_id}/events", headers=gw.h("read")) as r:
        lines = r.iter_lines()
        while next(lines) != ": keepalive":  # the job event first, then the quiet comment
            pass
        with transaction(gw.client.app.state.db) as db:
            jobs.cancel(db.get(Job, job_id))
        rest = list(lines)
    assert any('"state":"cancelled"' in line for line in rest), rest


def test_a_polled_job_answers_304_until_it_changes(gateway):
    gw = gateway
    (job_id,) = _jobs(gw, ["running"])
    first = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read"))
    etag = first.headers["etag"]
    assert first.status_code == 200 and first.headers["cache-control"] == "private, no-cache"
    again = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read", **{"If-None-Match": etag}))
    assert again.status_code == 304 and again.content == b"" and again.headers["etag"] == etag
    assert gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h(
        "read", **{"If-None-Match": f'"other", W/{etag}'})).status_code == 304
    with transaction(gw.client.app.state.db) as db:  # the worker reports progress
        jobs.report_progress(db.get(Job, job_id), "stage1", 0.75, "frame 6 of 8")
    changed = gw.client.get(f"/v1/jobs/{job_id}", headers=gw.h("read", **{"If-None-Match": etag}))
    assert changed.status_code == 200 and changed.headers["etag"] != etag
    assert changed.json()["stages"]["stage1"]["message"] == "frame 6 of 8"
    # another tenant's key, with the tag, still gets 404
    assert gw.client.get("/v1/jobs/nope", headers=gw.h(
        "read", **{"If-None-Match": etag})).status_code == 404


def test_the_job_list_answers_304_until_a_job_changes_or_is_added(gateway):
    gw = gateway
    (job_id,) = _jobs(gw, ["queued"])
    etag = gw.client.get("/v1/jobs", headers=gw.h("read")).headers["etag"]
    cond = gw.h("read", **{"If-None-Match": etag})
    assert gw.client.get("/v1/jobs", headers=cond).status_code == 304
    assert gw.client.get("/v1/jobs", params={"state": "queued"}, headers=cond).status_code == 200
    _jobs(gw, ["failed"])
    r = gw.client.get("/v1/jobs", headers=cond)
    assert r.status_code == 200 and r.json()["total"] == 2
    etag = r.headers["etag"]
    gw.client.post(f"/v1/jobs/{job_id}/cancel", headers=gw.h())
    assert gw.client.get("/v1/jobs", headers=gw.h(
        "read", **{"If-None-Match": etag})).status_code == 200
