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
