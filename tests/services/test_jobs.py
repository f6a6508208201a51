
import pytest

from services import jobs
from services.models import Job

pytestmark = pytest.mark.unit


def _job() -> Job:
    return Job(id="j1", session_id="s1", state="queued", stages={}, attempts=1)


def test_stages_run_in_order_to_success():
    job = _job()
    assert jobs.remaining_stages(job) == list(jobs.PIPELINE)
    for stage in jobs.PIPELINE:
        jobs.start_stage(job, stage)
        assert job.state == "running" and job.current_stage == stage
        jobs.report_progress(job, stage, 1.7, "almost")
        assert job.stages[stage]["progress"] == 1.0 and job.stages[stage]["message"] == "almost"
        jobs.finish_stage(job, stage, 1.23456, {"frames": 8})
        assert job.stages[stage]["seconds"] == 1.235 and job.stages[stage]["stats"]["frames"] == 8
    assert job.state == "succeeded" and job.current_stage is None and job.finished_at
    assert jobs.remaining_stages(job) == []
    assert not jobs.cancel(job) and not jobs.reset_for_retry(job)


def test_a_plan_ends_with_the_export():
    assert jobs.plan_until("stage1") == ["stage1", "export"]
    assert jobs.plan_until("stage3") == list(jobs.PIPELINE)
    job = _job()
    job.plan = jobs.plan_until("stage1")
    jobs.start_stage(job, "stage1")
    jobs.finish_stage(job, "stage1", 1.0, {})
    assert job.state == "running" and jobs.remaining_stages(job) == ["export"]
    jobs.start_stage(job, "export")
    jobs.finish_stage(job, "export", 1.0, {})
    assert job.state == "succeeded"


def test_failed_job_retries_from_its_first_unfinished_stage():
    job = _job()
    jobs.start_stage(job, "stage1")
    jobs.finish_stage(job, "stage1", 1.0, {})
    jobs.start_stage(job, "stage2")
    jobs.fail(job, "stage2", "stage2: no person in frame 3")
    assert job.state == "failed" and job.stages["stage2"]["state"] == "failed"
    assert jobs.reset_for_retry(job)
    assert job.state == "queued" and job.error is None and job.attempts == 2
    assert jobs.remaining_stages(job) == ["stage2", "stage3", "export"]


def test_cancel_marks_the_running_stage():
    job = _job()
    jobs.start_stage(job, "stage1")
    assert jobs.cancel(job)
    assert job.state == "cancelled" and job.stages["stage1"]["state"] == "cancelled"
    assert not jobs.cancel(job)
    assert jobs.reset_for_retry(job) and jobs.remaining_stages(job)[0] == "stage1"
