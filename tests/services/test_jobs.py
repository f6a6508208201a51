
import pytest

from services import jobs
from services.models import Job
from tests.services.conftest import job_database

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


# --- the workers' bookkeeping, on a real database ------------------------------------------


@pytest.fixture()
def db(tmp_path):
    """A session factory over a fresh SQLite database with job j1 of session s1 (recorded)."""
    from services.db import transaction
    from services.models import Job

    factory = job_database(f"sqlite:///{tmp_path / 'jobs.sqlite'}", subject_sex="female")
    with transaction(factory) as s:
        s.add(Job(id="j1", session_id="s1", state="queued", stages={}, tenant_id="t1"))
    return factory


def _in(factory, fn, *args):
    from services.db import transaction

    with transaction(factory) as s:
        return fn(s, *args)


def _row(factory, kind, key):
    with factory() as s:
        return s.get(kind, key)


def test_a_stage_is_claimed_once_while_its_worker_lives(db):
    claim = _in(db, jobs.claim_stage, "j1", "stage1", 20.0)
    assert claim == jobs.Claim("run", "tenants/t1/jobs/j1/work", "r.tar", "female",
                               publish=True)  # the full plan: stage 1 publishes its avatar
    assert _row(db, Job, "j1").stages["stage1"]["state"] == "running"
    assert _in(db, jobs.claim_stage, "j1", "stage1", 20.0).outcome == "busy"
    assert _in(db, jobs.claim_stage, "j1", "stage1", 0.0).outcome == "run"  # its worker died
    assert _in(db, jobs.complete_stage, "j1", "stage1", 1.0, {})
    assert _in(db, jobs.claim_stage, "j1", "stage1", 20.0).outcome == "done"
    _in(db, lambda s: jobs.cancel(s.get(Job, "j1")))
    assert _in(db, jobs.claim_stage, "j1", "stage2", 20.0).outcome == "stop"
    assert not _in(db, jobs.record_progress, "j1", "stage2", 0.5, "half")
    assert not _in(db, jobs.complete_stage, "j1", "stage2", 1.0, {})
    _in(db, jobs.fail_job, "j1", "stage2", "too late")
    job = _row(db, Job, "j1")
    assert job.state == "cancelled" and job.error is None and "stage2" not in job.stages


def test_a_job_whose_recording_was_deleted_fails_when_claimed(db):
    from services.models import ScanSession

    _in(db, lambda s: setattr(s.get(ScanSession, "s1"), "recording_key", None))
    assert _in(db, jobs.claim_stage, "j1", "stage1", 20.0).outcome == "stop"
    job = _row(db, Job, "j1")
    assert job.state == "failed" and "recording was deleted" in job.error
    assert _in(db, jobs.claim_stage, "j1", "export", 20.0).outcome == "stop"  # final now


def test_the_export_saves_one_avatar_with_the_measurements(db):
    from services.models import Avatar

    _in(db, jobs.claim_stage, "j1", "stage1", 20.0)
    _in(db, jobs.complete_stage, "j1", "stage1", 1.0, {"frames": 2})
    for _ in range(2):  # a re-run updates the avatar
        _in(db, jobs.claim_stage, "j1", "export", 0.0)
        _in(db, jobs.complete_stage, "j1", "export", 1.0, {"measurements": {"height_m": 1.7}})
    with db() as s:
        (avatar,) = s.query(Avatar).all()
        job = s.get(Job, "j1")
    assert job.state == "succeeded" and job.avatar_id == avatar.id
    assert avatar.glb_key == "tenants/t1/jobs/j1/work/avatar/avatar.glb"
    assert avatar.measurements == {"height_m": 1.7} and avatar.stats["stage1"] == {"frames": 2}


def test_parts_are_recorded_once_and_complete_their_round(db):
    from services.models import MERGE_PART, StagePart

    _in(db, jobs.claim_stage, "j1", "stage2", 20.0)
    _in(db, jobs.begin_parts, "j1", "stage2", [[0], [1]], 1, "old", 1.0)
    run = _in(db, jobs.begin_parts, "j1", "stage2", [[0, 1], [2]], 1, "w", 2.0)
    assert _in(db, jobs.running_parts, "j1", "stage2", "another run") is None
    parts = _in(db, jobs.running_parts, "j1", "stage2", run)
    assert parts.record["split"] == [[0, 1], [2]] and parts.recording_key == "r.tar"
    assert not _in(db, jobs.record_step, "j1", "stage2", 0, 1, "w", 1.0, parts.record)
    assert _in(db, jobs.record_step, "j1", "stage2", 0, 0, "w", 1.0, parts.record)
    assert _in(db, jobs.record_step, "j1", "stage2", 0, 0, "w", 9.0, parts.record)  # again
    assert _in(db, jobs.step_done, "j1", "stage2", 0, 0)
    assert not _in(db, jobs.step_done, "j1", "stage2", 0, MERGE_PART)
    _in(db, jobs.record_step, "j1", "stage2", 0, MERGE_PART, "w", 1.0, parts.record)
    assert _row(db, Job, "j1").stages["stage2"]["progress"] == 1.0
    assert _in(db, jobs.complete_parts, "j1", "stage2", parts.record, {}, 2)
    stats = _row(db, Job, "j1").stages["stage2"]["stats"]["parts"]
    assert [(s["round"], s["part"]) for s in stats["steps"]] == [(-1, -1), (0, -1), (0, 0),
                                                                 (0, 1)]
    assert stats["worker_seconds"] == 5.0 and stats["workers"] == ["w"]  # the old run's gone
    assert _row(db, StagePart, ("j1", "stage2", 0, 0)).seconds == 1.0
    assert _in(db, jobs.remaining_of, "j1") == ["stage1", "stage3", "export"]


def test_a_cancel_is_a_compare_and_set_on_the_job(db):
    from services.errors import Conflict, NotFound
    from services.models import Avatar

    _in(db, jobs.claim_stage, "j1", "stage1", 20.0)
    assert _in(db, jobs.cancel_job, "j1", "t1").state == "cancelled"
    with pytest.raises(Conflict, match="already cancelled"):
        _in(db, jobs.cancel_job, "j1", "t1")
    with pytest.raises(NotFound):
        _in(db, jobs.cancel_job, "j1", "another tenant")
    # the worker that ran stage 1 finishes it: nothing is written, no avatar
    assert not _in(db, jobs.complete_stage, "j1", "export", 1.0, {})
    _in(db, jobs.record_heartbeat, "j1", "stage1")
    job = _row(db, Job, "j1")
    assert job.state == "cancelled" and job.stages["stage1"]["state"] == "cancelled"
    with db() as s:
        assert s.query(Avatar).count() == 0
        with pytest.raises(Conflict, match="no avatar"):
            jobs.save_avatar(s, s.get(Job, "j1"))


def test_a_succeeded_job_cannot_be_cancelled(db):
    from services.errors import Conflict

    for stage in jobs.PIPELINE:
        _in(db, jobs.claim_stage, "j1", stage, 20.0)
        _in(db, jobs.complete_stage, "j1", stage, 1.0, {})
    with pytest.raises(Conflict, match="already succeeded"):
        _in(db, jobs.cancel_job, "j1", "t1")
    assert _row(db, Job, "j1").state == "succeeded"


# --- progressive delivery: an avatar per stage ----------------------------------------------


def test_each_stage_but_the_plans_last_publishes_its_own_avatar():
    assert [s for s in jobs.PIPELINE if jobs.publishes(list(jobs.PIPELINE), s)] == [
        "stage1", "stage2"]  # stage 3's avatar is the export's
    assert not jobs.publishes(jobs.plan_until("stage1"), "stage1")
    assert jobs.publishes(jobs.plan_until("stage2"), "stage1")
    assert not jobs.publishes(jobs.plan_until("stage2"), "stage2")
    assert not jobs.publishes(jobs.plan_until("stage3"), "export")


def test_the_best_published_avatar_is_the_latest_stages_and_earlier_ones_stay_by_name():
    w = "tenants/t1/jobs/j1/work"
    one = {"avatar": {"measurements": {"height_m": 1.6}, "quality": None}}
    assert jobs.stage_avatars({}, w) == {}
    with pytest.raises(jobs.NotFound, match="published stages: none yet"):
        jobs.choose_avatar({})
    published = jobs.stage_avatars({"stage1": one, "stage2": {"frames": 4}}, w)
    assert list(published) == ["stage1"]  # stage 2 ran but did not publish (the plan's last)
    best = jobs.choose_avatar(published)
    assert best == jobs.StageAvatar("stage1", f"{w}/avatar/stage1/avatar.glb",
                                    f"{w}/avatar/stage1/poses.json", {"height_m": 1.6}, None)
    export = {"stage": "stage3", "glb_bytes": 9, "measurements": {"height_m": 1.7}}
    published = jobs.stage_avatars({"export": export, "stage1": one, "stage3": {},
                                    "stage2": one}, w)
    assert list(published) == ["stage1", "stage2", "stage3"]
    best = jobs.choose_avatar(published)
    assert best.stage == "stage3" and best.glb_key == f"{w}/avatar/avatar.glb"
    assert best.measurements == {"height_m": 1.7}
    assert jobs.choose_avatar(published, "stage1").glb_key == f"{w}/avatar/stage1/avatar.glb"
    with pytest.raises(jobs.NotFound, match="no stage3 avatar .published stages: stage1"):
        jobs.choose_avatar(jobs.stage_avatars({"stage1": one}, w), "stage3")
    # an export recorded before it named its stage: the last stage that ran
    old = jobs.stage_avatars({"stage1": {"frames": 4}, "stage2": {"frames": 4},
                              "export": {"glb_bytes": 9}}, w)
    assert list(old) == ["stage2"]
    # a lost export worker's record alone is no avatar
    assert jobs.stage_avatars({"stage1": {"frames": 4},
                               "export": {"worker_lost_at": ["t"], "attempts": 2}}, w) == {}


def test_a_running_jobs_avatar_appears_after_stage_1_and_follows_the_later_stages(db):
    from services.models import Avatar

    w = "tenants/t1/jobs/j1/work"
    _in(db, jobs.claim_stage, "j1", "stage1", 20.0)
    _in(db, jobs.complete_stage, "j1", "stage1", 1.0,
        {"avatar": {"stage": "stage1", "measurements": {"height_m": 1.6}}})
    job, avatar = _row(db, Job, "j1"), None
    with db() as s:
        (avatar,) = s.query(Avatar).all()
    assert job.state == "running" and job.avatar_id == avatar.id
    assert avatar.glb_key == f"{w}/avatar/stage1/avatar.glb"
    assert avatar.measurements == {"height_m": 1.6}
    for stage in ("stage2", "stage3"):  # stage 2 publishes nothing here: no avatar note
        _in(db, jobs.claim_stage, "j1", stage, 20.0)
        _in(db, jobs.complete_stage, "j1", stage, 1.0, {})
    assert _row(db, Avatar, avatar.id).glb_key == f"{w}/avatar/stage1/avatar.glb"
    _in(db, jobs.claim_stage, "j1", "export", 20.0)
    _in(db, jobs.complete_stage, "j1", "export", 1.0,
        {"stage": "stage3", "glb_bytes": 9, "measurements": {"height_m": 1.7}})
    with db() as s:
        (again,) = s.query(Avatar).all()
    assert again.id == avatar.id and _row(db, Job, "j1").state == "succeeded"
    assert again.glb_key == f"{w}/avatar/avatar.glb" and again.measurements["height_m"] == 1.7
