import sys
from types import SimpleNamespace

import pytest
from celery.exceptions import Ignore

from services import jobs
from services.db import transaction
from services.models import Job, ScanSession, Tenant
from services.worker import tasks

pytestmark = pytest.mark.unit
TASK = SimpleNamespace(request=SimpleNamespace(retries=0))


@pytest.fixture()
def ctx(tmp_path, monkeypatch, recording_tar):
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("DELTA_ENV", "test")
    monkeypatch.setenv("DELTA_SECRET_KEY", "test-secret")
    tasks.context.cache_clear()
    ctx = tasks.context()
    with recording_tar.open("rb") as f:
        ctx.store.put_file("sessions/s1/recording.tar", f)
    with transaction(ctx.db) as db:
        db.add(Tenant(id="t1", name="t1"))
        db.flush()
        db.add(ScanSession(id="s1", state="finalised", recording_key="sessions/s1/recording.tar",
                           tenant_id="t1"))
        db.flush()
        db.add(Job(id="j1", session_id="s1", state="queued", stages={}, tenant_id="t1"))
    yield ctx
    tasks.context.cache_clear()


def _job(ctx) -> Job:
    with ctx.db() as db:
        return db.get(Job, "j1")


def test_cancelled_job_is_skipped(ctx):
    with transaction(ctx.db) as db:
        jobs.cancel(db.get(Job, "j1"))
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    assert _job(ctx).stages == {}


def test_redelivered_finished_stage_is_harmless(ctx):
    with transaction(ctx.db) as db:
        job = db.get(Job, "j1")
        jobs.start_stage(job, "stage1")
        jobs.finish_stage(job, "stage1", 2.0, {"frames": 2})
    before = _job(ctx).stages
    assert tasks.run_stage_task(TASK, "j1", "stage1") is None
    assert _job(ctx).stages == before
    assert list(ctx.store.list("jobs")) == []


def test_missing_pipeline_fails_the_job_with_a_clear_message(ctx, monkeypatch):
    # a worker image without the fitting core: importing it fails
    import delta_core
    import delta_core.pipeline  # noqa: F401  (as in a full test run: imported before)

    monkeypatch.setitem(sys.modules, "delta_core.pipeline", None)
    monkeypatch.delattr(delta_core, "pipeline")
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    job = _job(ctx)
    assert job.state == "failed" and job.stages["stage1"]["state"] == "failed"
    assert "pipeline is not available" in job.error


def test_retention_task_deletes_what_is_due_now(ctx):
    from datetime import timedelta

    from services.models import utcnow

    with transaction(ctx.db) as db:
        db.get(Tenant, "t1").recording_retention_days = 1
        db.get(ScanSession, "s1").created_at = utcnow() - timedelta(days=2)
        db.get(Job, "j1").state = "succeeded"
    assert tasks.retention() == {"recordings": ["s1"], "avatars": [], "objects": 1,
                                 "orphans": 0}
    assert not ctx.store.exists("sessions/s1/recording.tar")


def test_a_job_whose_recording_was_deleted_fails_clearly(ctx):
    with transaction(ctx.db) as db:
        db.get(ScanSession, "s1").recording_key = None
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    job = _job(ctx)
    assert job.state == "failed" and "recording was deleted" in job.error
