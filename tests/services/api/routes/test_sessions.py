import io
import zipfile

import pytest

pytestmark = pytest.mark.unit
PREFIX = "tenants/default/sessions"  # the gateway fixture's keys are of the default tenant


def _session(gw, **body) -> str:
    r = gw.client.post("/v1/sessions", json=body, headers=gw.h())
    assert r.status_code == 201, r.text
    return r.json()["id"]


def _put(gw, sid, data: bytes):
    return gw.client.put(f"/v1/sessions/{sid}/recording", content=data,
                         headers=gw.h(**{"Content-Type": "application/octet-stream"}))


def test_upload_finalise_queues_a_job(gateway, recording_tar):
    gw = gateway
    sid = _session(gw, subject_sex="female", label="kiosk-1")
    r = _put(gw, sid, recording_tar.read_bytes())
    assert r.status_code == 200 and r.json()["state"] == "uploaded"
    assert r.json()["recording_bytes"] == recording_tar.stat().st_size
    store = gw.client.app.state.storage
    assert store.open(f"{PREFIX}/{sid}/recording.tar").read() == recording_tar.read_bytes()
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 202, r.text
    job = r.json()
    assert job["state"] == "queued" and job["session_id"] == sid and job["progress"] == 0
    listed = gw.client.get("/v1/jobs", params={"session_id": sid}, headers=gw.h("read")).json()
    assert [j["id"] for j in listed["items"]] == [job["id"]]
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 409 and job["id"] in r.json()["detail"]
    assert _put(gw, sid, recording_tar.read_bytes()).status_code == 409


def test_bad_recordings_are_refused_and_keep_the_previous_one(gateway, recording_tar, tmp_path):
    gw = gateway
    sid = _session(gw)
    good = recording_tar.read_bytes()
    assert _put(gw, sid, good).status_code == 200
    r = _put(gw, sid, b"this is not an archive" * 50)
    assert r.status_code == 422 and "not a recording archive" in r.json()["detail"]
    store = gw.client.app.state.storage
    assert store.open(f"{PREFIX}/{sid}/recording.tar").read() == good
    assert list(store.list(f"{PREFIX}/{sid}")) == [f"{PREFIX}/{sid}/recording.tar"]

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        zf.writestr("recording.json", '{"format": "delta-recording", "version": 1}')
        zf.writestr("../escaped.txt", "gotcha")
    assert _put(gw, sid, buf.getvalue()).status_code == 200  # a zip: judged at finalise
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 422 and r.json()["detail"]
    assert not any(p.name == "escaped.txt" for p in tmp_path.parent.rglob("escaped.txt"))
    rejected = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()
    assert rejected["state"] == "rejected" and rejected["error"] == r.json()["detail"]
    assert list(store.list(f"{PREFIX}/{sid}")) == []  # the rejected recording is gone

    truncated = good[: len(good) // 2]
    assert _put(gw, sid, truncated).status_code == 200
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 422 and r.json()["detail"]
    assert gw.client.get("/v1/jobs", headers=gw.h("read")).json()["total"] == 0


def test_size_limit_and_unknown_session(tmp_path):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, max_upload_mb=1)
    sid = _session(gw)
    r = _put(gw, sid, b"\0" * ((1 << 20) + 1))
    assert r.status_code == 413 and "1 MiB" in r.json()["detail"]
    assert list(gw.client.app.state.storage.list("sessions")) == []
    assert not any((gw.settings.data_dir / "uploads").glob("*"))
    r = gw.client.post("/v1/sessions/nope/finalise", headers=gw.h())
    assert r.status_code == 404 and "nope" in r.json()["detail"]
    r = gw.client.post("/v1/sessions", json={"subject_sex": "other"}, headers=gw.h())
    assert r.status_code == 422


def test_an_unreachable_broker_leaves_the_job_queued_in_the_outbox(gateway, recording_tar,
                                                                     monkeypatch):
    from services import outbox

    def send_job(celery, job_id, stages, retry_policy=None):
        raise ConnectionError("connection refused")

    monkeypatch.setattr("services.queue.send_job", send_job)
    gw = gateway
    sid = _session(gw)
    _put(gw, sid, recording_tar.read_bytes())
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 202 and r.json()["state"] == "queued", r.text
    (job,) = gw.client.get("/v1/jobs", params={"session_id": sid},
                           headers=gw.h("read")).json()["items"]
    assert job["state"] == "queued" and job["error"] is None
    with gw.client.app.state.db() as db:
        (message,) = outbox.unsent_of(db, job["id"])
        assert "connection refused" in message.error


def test_a_recording_rejected_at_finalise_is_deleted_and_the_session_says_why(
        gateway, recording_tar):
    gw, store = gateway, gateway.client.app.state.storage
    sid = _session(gw)
    good = recording_tar.read_bytes()
    assert _put(gw, sid, good[: len(good) // 2]).status_code == 200  # a tar, cut short
    assert list(store.list(f"{PREFIX}/{sid}"))
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 422
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "rejected" and s["error"] == r.json()["detail"]
    assert s["recording_bytes"] is None
    assert list(store.list(f"{PREFIX}/{sid}")) == []
    again = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert again.status_code == 409 and "rejected" in again.json()["detail"]
    # another upload is taken, and clears the reason
    r = _put(gw, sid, good)
    assert r.status_code == 200 and r.json()["state"] == "uploaded" and r.json()["error"] is None


def test_a_refused_put_says_why_on_the_session(gateway):
    gw = gateway
    sid = _session(gw)
    r = _put(gw, sid, b"not an archive" * 100)
    assert r.status_code == 422
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "open" and "not a recording archive" in s["error"]
    assert list(gw.client.app.state.storage.list(f"{PREFIX}/{sid}")) == []


def _uploaded(gw, recording_tar) -> str:
    sid = _session(gw)
    assert _put(gw, sid, recording_tar.read_bytes()).status_code == 200
    return sid


@pytest.fixture()
def sent(monkeypatch) -> list[list[str]]:
    """The stages of every job sent to the broker, in order."""
    seen: list[list[str]] = []
    monkeypatch.setattr("services.queue.send_job",
                        lambda celery, job_id, stages, retry_policy=None: seen.append(stages))
    return seen


def _operator(gw) -> dict[str, str]:
    from services.db import transaction
    from services.keys import create_key

    with transaction(gw.client.app.state.db) as db:
        return {"X-API-Key": create_key(db, "ops", ["operator"])[1]}


def _run(gw, job_id: str) -> None:
    """What the workers do: each stage the job has left, in order, claimed and finished."""
    from services import jobs
    from services.db import transaction

    with transaction(gw.client.app.state.db) as db:
        for stage in jobs.remaining_of(db, job_id):
            assert jobs.claim_stage(db, job_id, stage, stale_s=60).outcome == "run"
            assert jobs.complete_stage(db, job_id, stage, 1.0, {})


def test_a_job_asked_to_go_until_stage1_runs_stage1_then_the_export_and_stops(
        tmp_path, recording_tar, sent):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, until_stage="stage3")  # the deployment would go further
    with gw.client:
        sid = _uploaded(gw, recording_tar)
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", json={"until": "stage1"},
                           headers=gw.h())
        assert r.status_code == 202, r.text
        job = r.json()
        assert job["plan"] == ["stage1", "export"] and sent == [["stage1", "export"]]
        _run(gw, job["id"])
        done = gw.client.get(f"/v1/jobs/{job['id']}", headers=gw.h("read")).json()
        assert done["state"] == "succeeded" and done["progress"] == 1
        assert done["plan"] == ["stage1", "export"] and set(done["stages"]) == {
            "stage1", "export"}
        assert done["avatar_id"]


def test_finalise_without_a_body_runs_the_deployments_default(tmp_path, recording_tar, sent):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, until_stage="stage2")
    with gw.client:
        for kw in ({}, {"json": {}}, {"json": {"until": None}}):
            sid = _uploaded(gw, recording_tar)
            r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h(), **kw)
            assert r.status_code == 202, r.text
            assert r.json()["plan"] == ["stage1", "stage2", "export"]
        sid = _uploaded(gw, recording_tar)
        for body in ({"until": "stage4"}, {"until": "export"}, {"stage": "stage1"}):
            r = gw.client.post(f"/v1/sessions/{sid}/finalise", json=body, headers=gw.h())
            assert r.status_code == 422 and r.json()["detail"].startswith("body."), r.text
        assert gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()["state"] == "uploaded"


def test_the_tenants_max_stage_refuses_more_and_caps_the_default(tmp_path, recording_tar, sent):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, until_stage="stage3")
    with gw.client:
        op = _operator(gw)
        r = gw.client.patch("/v1/tenants/default", json={"max_stage": "stage1"}, headers=op)
        assert r.status_code == 200 and r.json()["max_stage"] == "stage1"
        sid = _uploaded(gw, recording_tar)
        for asked in ("stage3", "stage2"):
            r = gw.client.post(f"/v1/sessions/{sid}/finalise", json={"until": asked},
                               headers=gw.h())
            assert r.status_code == 403, r.text
            assert r.json()["detail"] == (f"this tenant's jobs may run up to stage1; "
                                          f"asked for {asked}")
        session = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()
        assert session["state"] == "uploaded"  # nothing happened: ask again, for less
        assert gw.client.get("/v1/jobs", headers=gw.h("read")).json()["total"] == 0 and not sent
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())  # the default:
        assert r.status_code == 202 and r.json()["plan"] == ["stage1", "export"]  # capped
        sid = _uploaded(gw, recording_tar)
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", json={"until": "stage1"},
                           headers=gw.h())
        assert r.status_code == 202 and r.json()["plan"] == ["stage1", "export"]

        gw.client.patch("/v1/tenants/default", json={"max_stage": "stage2"}, headers=op)
        sid = _uploaded(gw, recording_tar)  # a default under the maximum is kept
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
        assert r.json()["plan"] == ["stage1", "stage2", "export"]
        cleared = gw.client.patch("/v1/tenants/default", json={"max_stage": None}, headers=op)
        assert cleared.json()["max_stage"] is None
        sid = _uploaded(gw, recording_tar)
        r = gw.client.post(f"/v1/sessions/{sid}/finalise", json={"until": "stage3"},
                           headers=gw.h())
        assert r.status_code == 202 and r.json()["plan"] == ["stage1", "stage2", "stage3",
                                                             "export"]


def test_a_retried_job_keeps_its_plan(tmp_path, recording_tar, sent):
    from services import jobs
    from services.db import transaction
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, until_stage="stage1")
    with gw.client:
        sid = _uploaded(gw, recording_tar)
        job = gw.client.post(f"/v1/sessions/{sid}/finalise", json={"until": "stage2"},
                             headers=gw.h()).json()
        with transaction(gw.client.app.state.db) as db:  # stage 1 done, stage 2 failed
            assert jobs.claim_stage(db, job["id"], "stage1", stale_s=60).outcome == "run"
            jobs.complete_stage(db, job["id"], "stage1", 1.0, {})
            jobs.claim_stage(db, job["id"], "stage2", stale_s=60)
            jobs.fail_job(db, job["id"], "stage2", "stage2: out of memory")
        r = gw.client.post(f"/v1/jobs/{job['id']}/retry", headers=gw.h())
        assert r.status_code == 202, r.text
        assert r.json()["plan"] == ["stage1", "stage2", "export"]
        assert sent == [["stage1", "stage2", "export"], ["stage2", "export"]]
        _run(gw, job["id"])
        done = gw.client.get(f"/v1/jobs/{job['id']}", headers=gw.h("read")).json()
        assert done["state"] == "succeeded" and "stage3" not in done["stages"]


@pytest.mark.slow  # building and uploading 57 MiB: a few seconds; the refusal well under one
def test_a_manifest_bomb_is_rejected_at_finalise_cheaply_with_its_reason(gateway, tmp_path):
    """#31, defect 4: a 57 MiB manifest (700,000 frames) under the 64 MiB cap."""
    import tarfile
    import time

    frame = b'{"index": 0, "t_ms": 0, "depth": "d.png", "color": "c.png"}, '
    manifest = b'{"format": "delta-recording", "version": 1, "frames": [' + frame * 985_000
    manifest = manifest[:-2] + b"]}"
    assert 56 << 20 < len(manifest) < 64 << 20
    archive = tmp_path / "bomb.tar"
    with tarfile.open(archive, "w") as tar:
        info = tarfile.TarInfo("recording.json")
        info.size = len(manifest)
        tar.addfile(info, io.BytesIO(manifest))
    gw = gateway
    sid = _session(gw)
    assert _put(gw, sid, archive.read_bytes()).status_code == 200
    t0 = time.monotonic()
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 422 and "more than 1000000 JSON values" in r.json()["detail"]
    assert time.monotonic() - t0 < 5
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "rejected" and "JSON values" in s["error"]


def test_a_rejection_never_deletes_a_newer_recording_uploaded_during_validation(
        gateway, recording_tar, monkeypatch):
    """The finalise of a bad recording validates it while a good one is uploaded under the
    same key: the good one stays, the session is not rejected, the finalise answers 409."""
    from delta_core.errors import RecordingError
    from services import sessions
    from services.db import transaction

    gw, store = gateway, gateway.client.app.state.storage
    sid = _session(gw)
    good = recording_tar.read_bytes()
    assert _put(gw, sid, good[: len(good) // 2]).status_code == 200  # cut short: invalid

    def validate_while_a_new_one_arrives(store_, key):
        with transaction(gw.client.app.state.db) as db:  # the concurrent PUT, committed
            session = sessions.load_session(db, sid, "default")
            sessions.store_recording(store_, session, recording_tar)
        raise RecordingError("recording.tar: truncated")

    monkeypatch.setattr(sessions, "validate_stored", validate_while_a_new_one_arrives)
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 409 and "newer recording" in r.json()["detail"], r.text
    assert store.open(f"{PREFIX}/{sid}/recording.tar").read() == good
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "uploaded" and s["recording_bytes"] == len(good)
    monkeypatch.undo()
    r = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert r.status_code == 202, r.text  # the newer one is finalised


def test_sessions_are_listed_newest_first_filtered_and_paginated(gateway):
    gw = gateway
    made = [gw.client.post("/v1/sessions", json={"label": f"kiosk-{i}"},
                           headers=gw.h()).json()["id"] for i in range(3)]
    r = gw.client.get("/v1/sessions", headers=gw.h("read"))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["total"] == 3 and [s["id"] for s in body["items"]] == made[::-1]
    page = gw.client.get("/v1/sessions?limit=1&offset=1", headers=gw.h("read")).json()
    assert [s["id"] for s in page["items"]] == [made[1]] and page["total"] == 3
    one = gw.client.get("/v1/sessions?label=kiosk-0", headers=gw.h("read")).json()
    assert [s["id"] for s in one["items"]] == [made[0]]
    assert gw.client.get("/v1/sessions?state=finalised",
                         headers=gw.h("read")).json()["total"] == 0
    assert gw.client.get("/v1/sessions?state=nope", headers=gw.h("read")).status_code == 422
