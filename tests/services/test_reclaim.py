"""Issue #31, defect 3: the lease sweeper (``delta.reclaim``) finds running stages whose
worker stopped beating, records it on the stage and sends the stage again; the third loss
fails the job. Real SQLite; the integration test kills a real Celery worker mid-stage."""

from __future__ import annotations

from datetime import timedelta
from types import SimpleNamespace

import pytest

from services import jobs
from services.api.schemas import JobPublic
from services.db import init_db, make_engine, session_factory, transaction
from services.models import Job, ScanSession, Tenant, utcnow
from tests.services.conftest import job_database

pytestmark = pytest.mark.unit
LEASE_S = 60.0


@pytest.fixture()
def db(tmp_path):
    return job_database(f"sqlite:///{tmp_path / 'jobs.sqlite'}")


def _add(factory, job_id: str, state: str = "running", stage: str | None = "stage1",
         age_s: float | None = None, **record) -> None:
    """A job at ``stage``, its heartbeat ``age_s`` seconds old (running)."""
    stages = {}
    if stage is not None:
        beat = (utcnow() - timedelta(seconds=age_s or 0)).isoformat()
        stages[stage] = {"state": "running", "progress": 0.2, "started_at": beat,
                         "heartbeat": beat, **record}
    with transaction(factory) as s:
        s.add(Job(id=job_id, session_id="s1", tenant_id="t1", state=state, stages=stages,
                  current_stage=stage))


def _job(factory, job_id: str) -> Job:
    with factory() as s:
        return s.get(Job, job_id)


def test_only_running_stages_silent_past_the_lease_are_selected(db):
    _add(db, "old", age_s=61)
    _add(db, "fresh", age_s=5)
    _add(db, "edge", age_s=59)
    _add(db, "queued", state="queued", stage=None)
    _add(db, "cancelled", state="cancelled", age_s=600)
    _add(db, "failed", state="failed", age_s=600)
    _add(db, "done", age_s=600, **{"state": "done"})  # waits for its next stage's worker
    _add(db, "parts", age_s=600, split=[[0, 1]], rounds=1, run="abc")  # stage 2 in parts
    _add(db, "resent", age_s=600, resent_at=utcnow().isoformat())  # waits for a worker
    _add(db, "lost again", age_s=600,
         resent_at=(utcnow() - timedelta(seconds=900)).isoformat())  # ran again, lost again
    with db() as s:
        assert jobs.lost_stages(s, LEASE_S) == [("old", "stage1"), ("lost again", "stage1")]
        assert jobs.lost_stages(s, LEASE_S, now=utcnow() + timedelta(seconds=10)) == [
            ("old", "stage1"), ("edge", "stage1"), ("lost again", "stage1")]


def test_a_lost_stage_is_recorded_sent_again_and_runs_again(db):
    _add(db, "j1", age_s=120)
    with transaction(db) as s:
        assert jobs.reclaim_stage(s, "j1", "stage1", LEASE_S, 3) == (
            "resend", list(jobs.PIPELINE))
    job = _job(db, "j1")
    record = job.stages["stage1"]
    assert job.state == "running" and record["state"] == "running"
    assert len(record["stats"]["worker_lost_at"]) == 1 and record["stats"]["attempts"] == 2
    assert "was lost" in record["message"] and "attempt 2 of 3" in record["message"]
    public = JobPublic.of(job).stages["stage1"]  # what a client sees
    assert public.stats["worker_lost_at"] == record["stats"]["worker_lost_at"]
    assert public.stats["attempts"] == 2 and "was lost" in public.message
    with db() as s:  # sent again: not selected while it waits for a worker
        assert jobs.lost_stages(s, LEASE_S) == []
    with transaction(db) as s:  # not twice
        assert jobs.reclaim_stage(s, "j1", "stage1", LEASE_S, 3) == ("skip", [])
    # another worker claims it (its old heartbeat is stale) and finishes it
    with transaction(db) as s:
        assert jobs.claim_stage(s, "j1", "stage1", 20.0).outcome == "run"
        assert jobs.complete_stage(s, "j1", "stage1", 1.0, {"frames": 2})
    stats = _job(db, "j1").stages["stage1"]["stats"]
    assert stats["frames"] == 2 and stats["attempts"] == 2 and len(stats["worker_lost_at"]) == 1


def test_a_stage_done_before_the_sweep_is_not_sent_again(db):
    _add(db, "j1", age_s=120)
    with transaction(db) as s:
        jobs.complete_stage(s, "j1", "stage1", 1.0, {})
        assert jobs.reclaim_stage(s, "j1", "stage1", LEASE_S, 3) == ("skip", [])
    _add(db, "j2", age_s=1)  # beating again by the time the row is locked
    with transaction(db) as s:
        assert jobs.reclaim_stage(s, "j2", "stage1", LEASE_S, 3) == ("skip", [])


def test_the_third_loss_fails_the_job_naming_the_stage(db):
    _add(db, "j1", age_s=120)
    for loss in (1, 2, 3):
        with transaction(db) as s:
            outcome, _ = jobs.reclaim_stage(s, "j1", "stage1", LEASE_S, 3)
        assert outcome == ("resend" if loss < 3 else "failed")
        if loss < 3:  # run again by a worker that is lost in turn
            with transaction(db) as s:
                jobs.claim_stage(s, "j1", "stage1", 20.0)
                job = s.get(Job, "j1")
                old = (utcnow() - timedelta(seconds=120)).isoformat()
                jobs._set_stage(job, "stage1", heartbeat=old)
    job = _job(db, "j1")
    assert job.state == "failed" and job.stages["stage1"]["state"] == "failed"
    assert job.error.startswith("stage1: the worker running stage1 was lost 3 times")
    assert len(job.stages["stage1"]["stats"]["worker_lost_at"]) == 3
    with db() as s:
        assert jobs.lost_stages(s, LEASE_S) == []


def test_the_reclaim_task_sends_what_is_left(db, monkeypatch):
    from services.worker import runner, tasks

    _add(db, "j1", age_s=120)
    _add(db, "j2", age_s=1)
    monkeypatch.setattr(runner, "context", lambda: SimpleNamespace(db=db))
    sent = []
    monkeypatch.setattr(tasks.queue, "send_job",
                        lambda app, job_id, stages, retry_policy=None:
                        sent.append((job_id, stages)))
    app = SimpleNamespace(conf=SimpleNamespace(task_publish_retry_policy={}))
    assert tasks.reclaim.run.__func__(SimpleNamespace(app=app)) == {
        "resent": ["j1"], "failed": []}
    assert sent == [("j1", list(jobs.PIPELINE))]


# --- integration: a real worker SIGKILLed mid-stage, a second one with beat ------------------

FAKE_PIPELINE = '''
"""A stand-in for delta_core.pipeline: stage 1 sleeps FAKE_SLEEP_S; every run is logged."""
import json
import os
import time


def _log(line):
    with open(os.environ["FAKE_RUNS"], "a") as f:
        f.write(f"{os.environ['FAKE_NAME']} {line}\\n")


def run_stage(stage, recording, work, sex=None, progress=None):
    _log(f"start {stage}")
    time.sleep(float(os.environ["FAKE_SLEEP_S"]))
    (work / f"{stage}.txt").write_text("done")
    _log(f"end {stage}")
    return {"frames": 2}


def write_outputs(work, out, stage=None):
    _log("export")
    out.mkdir(parents=True, exist_ok=True)
    (out / "avatar.glb").write_bytes(b"glTF")
    (out / "avatar.json").write_text(json.dumps({"measurements_m": {"height_m": 1.7},
                                                 "stages": {"stage1": {}}}))
    return {"glb": out / "avatar.glb", "json": out / "avatar.json"}
'''

LAUNCH = '''
import importlib
import sys

from services.worker import runner

runner.load_pipeline = lambda: importlib.import_module("fake_pipeline")
from services.queue import create_celery  # noqa: E402
from services.worker.settings import WorkerSettings  # noqa: E402

args = ["worker", "--loglevel=INFO", "-Q", "stage1,export", "--concurrency=1",
        "--pool=prefork", "--without-gossip", "--without-mingle", "-n", sys.argv[1] + "@%h"]
if len(sys.argv) > 2:  # with beat, which sends delta.reclaim every 30 s
    args += ["-B", "--schedule", sys.argv[2]]
create_celery(WorkerSettings()).worker_main(args)
'''


@pytest.mark.integration
@pytest.mark.slow
def test_a_job_whose_worker_is_killed_mid_stage_is_reclaimed_and_succeeds_once(
        service_env, tmp_path, redis_server, recording_tar, monkeypatch):
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    from services.models import Avatar
    from services.queue import create_celery, send_job
    from services.storage import LocalStore
    from services.worker.settings import WorkerSettings
    from tests.services.conftest import REPO

    fake = tmp_path / "fake"
    fake.mkdir()
    (fake / "fake_pipeline.py").write_text(FAKE_PIPELINE)
    (fake / "launch.py").write_text(LAUNCH)
    runs = tmp_path / "runs.log"
    runs.touch()
    env = {**service_env, "DELTA_BROKER_URL": redis_server.url, "FAKE_RUNS": str(runs),
           "PYTHONPATH": os.pathsep.join([str(REPO), str(fake)])}
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    settings = WorkerSettings()
    assert settings.visibility_timeout_s >= 3600  # the broker would redeliver in an hour
    engine = make_engine(settings.database_url)
    init_db(engine)
    factory = session_factory(engine)
    with recording_tar.open("rb") as f:
        LocalStore(Path(settings.storage_url.removeprefix("file://"))).put_file(
            "sessions/s1/recording.tar", f)
    with transaction(factory) as s:
        s.add(Tenant(id="t1", name="t1"))
        s.flush()
        s.add(ScanSession(id="s1", state="finalised", recording_key="sessions/s1/recording.tar",
                          tenant_id="t1"))
        s.flush()
        s.add(Job(id="j1", session_id="s1", tenant_id="t1", state="queued",
                  plan=["stage1", "export"], stages={}))
    procs: list[subprocess.Popen] = []

    def worker(name: str, sleep_s: float, *beat: str) -> subprocess.Popen:
        log = (tmp_path / f"{name}.log").open("a")
        proc = subprocess.Popen([sys.executable, str(fake / "launch.py"), name, *beat],
                                env={**env, "FAKE_NAME": name, "FAKE_SLEEP_S": str(sleep_s)},
                                stdout=log, stderr=subprocess.STDOUT, cwd=REPO,
                                start_new_session=True)
        procs.append(proc)
        return proc

    def wait(check, timeout_s: float, what: str) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if check():
                return
            time.sleep(0.5)
        logs = "\n".join(f"--- {p.name}\n{p.read_text()[-3000:]}"
                         for p in sorted(tmp_path.glob("*.log")))
        raise AssertionError(f"{what} not within {timeout_s} s; job {_job(factory, 'j1').stages}"
                             f"\n{logs}")

    try:
        first = worker("first", 3600)
        send_job(create_celery(settings), "j1", ["stage1", "export"])
        wait(lambda: "first start stage1" in runs.read_text(), 90, "stage 1 on the first worker")
        time.sleep(6)  # a heartbeat or two
        os.killpg(first.pid, signal.SIGKILL)  # the whole worker, its pool included
        first.wait(10)
        killed_at = time.monotonic()
        assert _job(factory, "j1").state == "running"
        worker("second", 1, str(tmp_path / "beat-schedule"))
        wait(lambda: _job(factory, "j1").state in ("succeeded", "failed"), 180,
             "the reclaimed job's end")
        took_s = time.monotonic() - killed_at
    finally:
        for proc in procs:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in procs:
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(10)
    job = _job(factory, "j1")
    assert job.state == "succeeded", job.error
    stage1 = job.stages["stage1"]
    assert len(stage1["stats"]["worker_lost_at"]) == 1 and stage1["stats"]["attempts"] == 2
    assert JobPublic.of(job).stages["stage1"].stats["worker_lost_at"]  # a client sees it
    assert runs.read_text().splitlines() == [
        "first start stage1", "second start stage1", "second end stage1", "second export"]
    with factory() as s:
        assert s.query(Avatar).filter_by(job_id="j1").count() == 1
    assert took_s < 180
    print(f"reclaimed and succeeded {took_s:.0f} s after the kill")
