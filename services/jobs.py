"""Job state transitions, shared by the gateway (cancel, retry) and the workers (stages).

A job runs its ``plan`` in order: the reconstruction stages up to a chosen one, then
``export`` (``PIPELINE`` in full); each name is also the Celery queue of its task. Per-stage
records live in ``Job.stages`` (see ``services.models``); the column is reassigned, never
mutated in place, so that SQLAlchemy sees the change.
"""

from __future__ import annotations

import secrets
from datetime import datetime
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from services.errors import NotFound
from services.models import FINAL_JOB_STATES, Job, utcnow

PIPELINE = ("stage1", "stage2", "stage3", "export")


def load_job(db: Session, job_id: str, tenant_id: str) -> Job:
    """The job of ``tenant_id``; ``NotFound`` when missing or another tenant's (the same
    answer)."""
    job = db.scalar(select(Job).where(Job.id == job_id, Job.tenant_id == tenant_id))
    if job is None:
        raise NotFound(f"no job {job_id!r}")
    return job


def plan_until(last_stage: str) -> list[str]:
    """The reconstruction stages up to ``last_stage``, then ``export``."""
    return [*PIPELINE[:PIPELINE.index(last_stage) + 1], "export"]


def plan_of(job: Job) -> list[str]:
    return list(job.plan or PIPELINE)


def _set_stage(job: Job, stage: str, **fields: Any) -> None:
    stages = dict(job.stages or {})
    stages[stage] = {**stages.get(stage, {}), **fields}
    job.stages = stages


def stage_done(job: Job, stage: str) -> bool:
    return (job.stages or {}).get(stage, {}).get("state") == "done"


def remaining_stages(job: Job) -> list[str]:
    """Stages of the plan not yet done, in order."""
    return [s for s in plan_of(job) if not stage_done(job, s)]


def start_stage(job: Job, stage: str) -> None:
    now = utcnow().isoformat()
    job.state, job.current_stage = "running", stage
    _set_stage(job, stage, state="running", progress=0.0, message="", started_at=now,
               heartbeat=now, finished_at=None, seconds=None)


def heartbeat(job: Job, stage: str) -> None:
    """The worker running ``stage`` is alive (see ``stage_alive``)."""
    _set_stage(job, stage, heartbeat=utcnow().isoformat())


def stage_alive(job: Job, stage: str, stale_s: float) -> bool:
    """``stage`` runs on a worker that gave a heartbeat less than ``stale_s`` seconds ago."""
    record = (job.stages or {}).get(stage, {})
    if record.get("state") != "running" or not record.get("heartbeat"):
        return False
    age = utcnow() - datetime.fromisoformat(record["heartbeat"])
    return age.total_seconds() < stale_s


def report_progress(job: Job, stage: str, fraction: float, message: str) -> None:
    _set_stage(job, stage, progress=min(max(float(fraction), 0.0), 1.0), message=message,
               heartbeat=utcnow().isoformat())


def start_parts(job: Job, stage: str, split: list[list[int]], rounds: int) -> str:
    """``stage`` now runs in parts: per round, one step per run of frames in ``split``, then
    one over all frames (see ``services.worker.tasks``). Returns the run's token, which tells
    this run's steps from leftovers of an earlier one."""
    run = secrets.token_hex(6)
    _set_stage(job, stage, split=split, rounds=rounds, run=run)
    return run


def parts_of(job: Job, stage: str, run: str) -> dict | None:
    """The running ``stage``'s record with its split (``split``, ``rounds``) if it runs in
    parts as ``run``; None for a job that is final, not running that stage, or another run."""
    record = (job.stages or {}).get(stage, {})
    if (job.state in FINAL_JOB_STATES or record.get("state") != "running"
            or record.get("run") != run or "split" not in record):
        return None
    return record


def finish_stage(job: Job, stage: str, seconds: float, stats: dict[str, Any]) -> None:
    _set_stage(job, stage, state="done", progress=1.0, finished_at=utcnow().isoformat(),
               seconds=round(seconds, 3), stats=stats)
    if stage == plan_of(job)[-1]:
        job.state, job.current_stage, job.finished_at = "succeeded", None, utcnow()


def fail(job: Job, stage: str | None, message: str) -> None:
    if stage:
        _set_stage(job, stage, state="failed", finished_at=utcnow().isoformat())
    job.state, job.error, job.finished_at = "failed", message, utcnow()


def cancel(job: Job) -> bool:
    """Cancel a job that is not final; False when it already is."""
    if job.state in FINAL_JOB_STATES:
        return False
    if job.current_stage and not stage_done(job, job.current_stage):
        _set_stage(job, job.current_stage, state="cancelled")
    job.state, job.finished_at = "cancelled", utcnow()
    return True


def reset_for_retry(job: Job) -> bool:
    """Queue a failed or cancelled job again from its first unfinished stage."""
    if job.state not in ("failed", "cancelled"):
        return False
    job.state, job.error, job.finished_at, job.current_stage = "queued", None, None, None
    job.attempts += 1
    return True
