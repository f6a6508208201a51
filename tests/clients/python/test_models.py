"""Typed results read the API's JSON and can be read like it."""

from datetime import datetime

import pytest
from delta_client import Job, JobFailed

pytestmark = pytest.mark.unit

BODY = {"id": "j1", "session_id": "s1", "state": "failed", "plan": ["stage1", "export"],
        "current_stage": "stage1", "progress": 0.25,
        "stages": {"stage1": {"state": "failed", "progress": 0.5, "message": "frame 3",
                              "started_at": "2026-01-02T03:04:05+00:00", "seconds": None}},
        "error": "FitError: no person", "attempts": 2, "avatar_id": None,
        "created_at": "2026-01-02T03:04:00+00:00", "updated_at": "2026-01-02T03:05:00+00:00",
        "finished_at": None}


def test_job_from_json_typed_and_subscriptable():
    job = Job.of(BODY)
    assert job.stages["stage1"].progress == 0.5 and job.finished
    assert isinstance(job.created_at, datetime) and job.created_at.tzinfo is not None
    assert job["current_stage"] == "stage1" and job["avatar_id"] is None
    with pytest.raises(KeyError):
        job["nope"]
    err = JobFailed(job)
    assert "j1 failed: FitError: no person" in str(err) and err.job is job



def test_avatar_quality_is_typed():
    from delta_client.models import Avatar

    body = {"id": "a1", "job_id": "j1", "session_id": "s1",
            "created_at": "2026-01-02T03:04:00+00:00", "measurements": {},
            "downloads": {"coverage": "/v1/avatars/a1/coverage.png"},
            "quality": {"stage": "stage1", "rescan_advised": True,
                        "reasons": ["the back was never seen"],
                        "measurements": {"waist_girth": {
                            "typical_mm": 30.0, "interval_90_mm": [-54.0, 54.0],
                            "coverage": 0.6, "regions": ["torso_front", "torso_back"]}},
                        "regions": {"torso_back": {"covered": 0.0, "seen": 0.0,
                                                   "mean_frames": 0.0, "confidence": 0.0}},
                        "fit": {"frames": 8}, "arm_abduction_deg": 44.0}}
    avatar = Avatar.of(body)
    q = avatar.quality
    assert q.rescan_advised and q.reasons == ("the back was never seen",)
    assert q.measurements["waist_girth"].interval_90_mm == (-54.0, 54.0)
    assert q.regions["torso_back"].seen == 0.0 and q["stage"] == "stage1"
    assert Avatar.of({**body, "quality": None}).quality is None


def test_the_stages_a_job_has_published_an_avatar_of():
    from delta_client import Job

    def job(plan, stages):
        return Job.of({"id": "j", "session_id": "s", "state": "running", "plan": plan,
                       "stages": stages})

    done = {"state": "done", "progress": 1.0}
    published = {**done, "stats": {"avatar": {"stage": "stage1"}}}
    full = ["stage1", "stage2", "stage3", "export"]
    assert job(full, {"stage1": {"state": "running", "progress": 0.5}}).avatar_stages == []
    assert job(full, {"stage1": published, "stage2": done}).avatar_stages == ["stage1"]
    assert job(full, {"stage1": published, "stage2": published, "stage3": done,
                      "export": done}).avatar_stages == ["stage1", "stage2", "stage3"]
    assert job(["stage1", "export"], {"stage1": done, "export": done}).avatar_stages == [
        "stage1"]


def test_avatar_warnings_and_texture_are_read():
    from delta_client.models import Avatar

    body = {"id": "a1", "job_id": "j1", "session_id": "s1", "created_at": None,
            "measurements": {}, "downloads": {}, "textured": False,
            "warnings": ["the fit explains the depth only in part: median residual 14.0 mm"]}
    avatar = Avatar.of(body)
    assert avatar.textured is False and avatar.warnings[0].startswith("the fit explains")
    older = Avatar.of({k: v for k, v in body.items() if k not in ("textured", "warnings")})
    assert older.textured is True and older.warnings == ()
