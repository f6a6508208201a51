"""Job bookkeeping: every write of a job, its stage parts and its avatar, shared by the gateway
(load, cancel, retry) and the workers (claim, progress, finish, fail, parts).

A job runs its ``plan`` in order: the reconstruction stages up to a chosen one, then
``export`` (``PIPELINE`` in full); each name is also the Celery queue of its task. Per-stage
records live in ``Job.stages`` (see ``services.models``); the column is reassigned, never
mutated in place, so that SQLAlchemy sees the change. Functions taking a job change that row;
those taking a database session and a job id read and write in the caller's transaction.

A stage runs in parts (stage 2 with ``stage2_frames_per_part``): per round, one step per run
of frames, then one over all frames (``MERGE_PART``); each finished step is one ``StagePart``
row, so a step delivered twice is recorded once.

Progressive delivery: each reconstruction stage but the plan's last publishes its avatar when
it finishes (its task writes ``avatar/<stage>/``: ``avatar.glb``, ``avatar.json``,
``poses.json``, and notes it under ``avatar`` in the stage's statistics); the export
publishes the last one (``avatar/``). The job's ``Avatar`` row exists from the first
publication on and names the best published so far (``stage_avatars``, ``choose_avatar``).
"""

from __future__ import annotations

import secrets
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any, Literal

from sqlalchemy import delete, select, update
from sqlalchemy.orm import Session

from services import webhooks
from services.errors import Conflict, NotFound
from services.models import (
    FINAL_JOB_STATES,
    MERGE_PART,
    Avatar,
    Job,
    ScanSession,
    StagePart,
    utcnow,
)
from services.tenants import job_work_prefix

PIPELINE = ("stage1", "stage2", "stage3", "export")
RECONSTRUCTION = PIPELINE[:-1]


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


def publishes(plan: list[str], stage: str) -> bool:
    """Whether ``stage``'s own task publishes its avatar: a reconstruction stage with a later
    one in ``plan`` (the last one's avatar is the export's)."""
    stages = [s for s in plan if s in RECONSTRUCTION]
    return stage in stages[:-1]


@dataclass(frozen=True)
class StageAvatar:
    """One published avatar of a job: the ``stage`` it comes from, the keys of its GLB and
    ``poses.json``, its ``measurements`` (metres) and ``quality`` estimate (None when it has
    none)."""

    stage: str
    glb_key: str
    poses_key: str
    measurements: dict[str, Any]
    quality: dict[str, Any] | None

    @classmethod
    def in_folder(cls, stage: str, folder: str, note: dict[str, Any]) -> StageAvatar:
        """The avatar whose files lie in ``folder``, from what the job recorded of it."""
        return cls(stage, f"{folder}/avatar.glb", f"{folder}/poses.json",
                   note.get("measurements") or {}, note.get("quality"))


def stage_avatars(stats: dict[str, dict[str, Any]], work_prefix: str
                  ) -> dict[str, StageAvatar]:
    """The avatars published so far, oldest stage first, from every stage's statistics
    (``{stage: stats}``, as ``Avatar.stats`` holds them): each reconstruction stage whose
    statistics carry ``avatar`` (``avatar/<stage>/``), and the export's (``avatar/``), of
    the stage its statistics name (avatars exported before they named one: the last
    reconstruction stage with statistics)."""
    found = {}
    for stage in RECONSTRUCTION:
        note = (stats.get(stage) or {}).get("avatar")
        if isinstance(note, dict):
            found[stage] = StageAvatar.in_folder(stage, f"{work_prefix}/avatar/{stage}", note)
    export = stats.get("export") or {}
    if set(export) - set(LOST_STATS):  # done (a lost worker's record alone is not)
        ran = [s for s in RECONSTRUCTION if stats.get(s)] or ["stage1"]
        stage = export.get("stage") if export.get("stage") in RECONSTRUCTION else ran[-1]
        found[stage] = StageAvatar.in_folder(stage, f"{work_prefix}/avatar", export)
    return {s: found[s] for s in RECONSTRUCTION if s in found}


def choose_avatar(published: dict[str, StageAvatar], stage: str | None = None) -> StageAvatar:
    """The avatar of ``stage``, or with None the best published (the latest stage's);
    ``NotFound`` naming what is published when there is no such one."""
    if stage is None and published:
        return published[list(published)[-1]]
    if stage in published:
        return published[stage]
    have = ", ".join(published) or "none yet"
    raise NotFound(f"no {stage or 'published'} avatar (published stages: {have})")


def _set_stage(job: Job, stage: str, **fields: Any) -> None:
    stages = dict(job.stages or {})
    stages[stage] = {**stages.get(stage, {}), **fields}
    job.stages = stages


def stage_done(job: Job, stage: str) -> bool:
    return (job.stages or {}).get(stage, {}).get("state") == "done"


def remaining_stages(job: Job) -> list[str]:
    """Stages of the plan not yet done, in order."""
    return [s for s in plan_of(job) if not stage_done(job, s)]


#: What ``reclaim_stage`` records in a stage's (public) ``stats`` when its worker was lost.
LOST_STATS = ("worker_lost_at", "attempts")


def start_stage(job: Job, stage: str) -> None:
    now = utcnow().isoformat()
    job.state, job.current_stage = "running", stage
    _set_stage(job, stage, state="running", progress=0.0, message="", started_at=now,
               heartbeat=now, finished_at=None, seconds=None, resent_at=None, retrying=None)


def heartbeat(job: Job, stage: str) -> None:
    """The worker running ``stage`` is alive (see ``stage_alive``)."""
    _set_stage(job, stage, heartbeat=utcnow().isoformat())


def stage_alive(job: Job, stage: str, stale_s: float) -> bool:
    """``stage`` runs on a worker that gave a heartbeat less than ``stale_s`` seconds ago."""
    record = (job.stages or {}).get(stage, {})
    if record.get("state") != "running" or not record.get("heartbeat") or record.get(
            "retrying"):
        return False
    age = utcnow() - datetime.fromisoformat(record["heartbeat"])
    return age.total_seconds() < stale_s


def report_progress(job: Job, stage: str, fraction: float, message: str) -> None:
    _set_stage(job, stage, progress=min(max(float(fraction), 0.0), 1.0), message=message,
               heartbeat=utcnow().isoformat())


def start_parts(job: Job, stage: str, split: list[list[int]], rounds: int) -> str:
    """``stage`` now runs in parts: per round, one step per run of frames in ``split``, then
    one over all frames (see ``begin_parts``). Returns the run's token, which tells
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
    lost = {k: v for k, v in (job.stages or {}).get(stage, {}).get("stats", {}).items()
            if k in LOST_STATS}  # kept: the stage's workers lost before this run
    _set_stage(job, stage, state="done", progress=1.0, finished_at=utcnow().isoformat(),
               seconds=round(seconds, 3), stats={**stats, **lost})
    if stage == plan_of(job)[-1]:
        job.state, job.current_stage, job.finished_at = "succeeded", None, utcnow()
    webhooks.emit_for_job(job, "job.stage_completed", stage=stage, seconds=round(seconds, 3))


def fail(job: Job, stage: str | None, message: str) -> None:
    if stage:
        _set_stage(job, stage, state="failed", finished_at=utcnow().isoformat())
    job.state, job.error, job.finished_at = "failed", message, utcnow()
    webhooks.emit_for_job(job, "job.failed", stage=stage, error=message)


def cancel(job: Job) -> bool:
    """Cancel a job that is not final; False when it already is."""
    if job.state in FINAL_JOB_STATES:
        return False
    if job.current_stage and not stage_done(job, job.current_stage):
        _set_stage(job, job.current_stage, state="cancelled")
    job.state, job.finished_at = "cancelled", utcnow()
    return True


def cancel_job(db: Session, job_id: str, tenant_id: str) -> Job:
    """``cancel`` the job of ``tenant_id`` with its row locked (``lock_job``), so that a
    worker cannot start or finish a stage between the check and the write; ``Conflict``
    when it is already final (say succeeded a moment ago), ``NotFound`` when missing."""
    job = lock_job(db, job_id, tenant_id)
    if job is None:
        job = load_job(db, job_id, tenant_id)  # NotFound, or final
        raise Conflict(f"the job is already {job.state}")
    cancel(job)
    return job


def reset_for_retry(job: Job) -> bool:
    """Queue a failed or cancelled job again from its first unfinished stage."""
    if job.state not in ("failed", "cancelled"):
        return False
    job.state, job.error, job.finished_at, job.current_stage = "queued", None, None, None
    job.attempts += 1
    return True


# --- the workers' side: a session and a job id, in the caller's transaction ----------------


@dataclass(frozen=True)
class Claim:
    """What a worker sent a stage may do: ``run`` it, with the job's work folder, recording
    and subject's sex; or not: ``done`` already (a message delivered twice), ``busy`` (another
    live worker runs it), ``stop`` (the job is final or gone, or failed now: its recording was
    deleted)."""

    outcome: Literal["run", "done", "busy", "stop"]
    work_prefix: str = ""
    recording_key: str | None = None
    sex: str | None = None
    publish: bool = False  # the stage publishes its avatar (``publishes``)


def lock_job(db: Session, job_id: str, tenant_id: str | None = None) -> Job | None:
    """The job, read afresh with its row locked until the caller's transaction ends, if it
    is there and not final; None otherwise (nothing locked).

    The lock is a compare-and-set: ``UPDATE jobs ... WHERE id = :id AND state NOT IN
    (final states)``, whose row count says whether the job is still live. It holds the row
    (PostgreSQL) or the database (SQLite: one writer at a time) until commit, so a cancel and
    a worker's claim or completion of a stage are serialised: whichever comes second sees
    what the first wrote, never a state read before it."""
    where = [Job.id == job_id, Job.state.not_in(sorted(FINAL_JOB_STATES))]
    if tenant_id is not None:
        where.append(Job.tenant_id == tenant_id)
    done = db.execute(update(Job).where(*where).values(updated_at=utcnow())
                      .execution_options(synchronize_session=False))
    if done.rowcount != 1:
        return None
    return db.get(Job, job_id, populate_existing=True)


def live_job(db: Session, job_id: str) -> Job | None:
    """The job, or None when it is gone or final; locked (``lock_job``): what the caller
    writes cannot undo a cancel committed meanwhile."""
    return lock_job(db, job_id)


def claim_stage(db: Session, job_id: str, stage: str, stale_s: float) -> Claim:
    """Mark ``stage`` running when it may run (see ``Claim``); a worker silent for ``stale_s``
    seconds is dead, and its stage runs again."""
    job = live_job(db, job_id)
    if job is None:
        return Claim("stop")
    if stage_done(job, stage):
        return Claim("done")
    if stage_alive(job, stage, stale_s):
        return Claim("busy")
    session = db.get(ScanSession, job.session_id)
    if stage == "export" or session.recording_key:
        start_stage(job, stage)
        return Claim("run", job_work_prefix(job.tenant_id, job.id), session.recording_key,
                     session.subject_sex, publishes(plan_of(job), stage))
    fail(job, stage, f"{stage}: the session's recording was deleted (retention or request); "
         "upload it again in a new session")
    return Claim("stop")


def record_progress(db: Session, job_id: str, stage: str, fraction: float,
                    message: str = "") -> bool:
    """``report_progress``; False, writing nothing, when the job is gone or final (cancelled:
    its worker stops)."""
    job = live_job(db, job_id)
    if job is None:
        return False
    report_progress(job, stage, fraction, message)
    return True


def record_heartbeat(db: Session, job_id: str, stage: str) -> None:
    """``heartbeat`` while the job is at ``stage`` (and not final)."""
    job = live_job(db, job_id)
    if job is not None and job.current_stage == stage:
        heartbeat(job, stage)


def record_retrying(db: Session, job_id: str, stage: str, in_s: float, message: str) -> None:
    """The worker of ``stage`` gives it back, to be retried in ``in_s`` seconds after a
    transient failure (storage or database unreachable): the stage's ``retrying`` says when,
    so the retried task claims it at once (``stage_alive`` is false: no wait for a heartbeat
    to go stale), and the lease sweeper counts from then (``stage_lost``). Nothing is written
    when the job is gone or final."""
    job = live_job(db, job_id)
    if job is not None and job.current_stage == stage and not stage_done(job, stage):
        due = utcnow() + timedelta(seconds=in_s)
        _set_stage(job, stage, retrying=due.isoformat(), message=message)


def complete_stage(db: Session, job_id: str, stage: str, seconds: float,
                   stats: dict[str, Any]) -> bool:
    """``finish_stage``, and after the export or a stage that published its avatar (its
    statistics carry ``avatar``) the job's avatar (``save_avatar``); False, writing nothing,
    when the job is gone or final (cancelled meanwhile: nothing published). The row is
    locked first (``live_job``): a cancel is either seen here or answered 409."""
    job = live_job(db, job_id)
    if job is None:
        return False
    if stage == "export":  # the avatar of the plan's last reconstruction stage
        stats = {"stage": [s for s in plan_of(job) if s in RECONSTRUCTION][-1], **stats}
    finish_stage(job, stage, seconds, stats)
    if stage == "export" or isinstance(stats.get("avatar"), dict):
        save_avatar(db, job, ready=stage == "export")
    return True


def save_avatar(db: Session, job: Job, ready: bool = True) -> Avatar:
    """The avatar of ``job`` (made at its first publication, updated by each later one and by
    a re-run): every stage's statistics, and the GLB and measurements of the best avatar
    published (``stage_avatars``). ``ready``: the job's last avatar (the export's), told to
    webhooks as ``avatar.ready``. ``Conflict`` for a cancelled or failed job, or one that
    published nothing."""
    if job.state not in ("running", "succeeded"):
        raise Conflict(f"job {job.id} is {job.state}: no avatar")
    prefix = job_work_prefix(job.tenant_id, job.id)
    all_stats = {s: r.get("stats", {}) for s, r in job.stages.items()}
    published = stage_avatars(all_stats, prefix)
    if not published:
        raise Conflict(f"job {job.id} has published no avatar")
    best = choose_avatar(published)
    avatar = db.scalar(select(Avatar).where(Avatar.job_id == job.id))
    if avatar is None:
        avatar = Avatar(job_id=job.id, session_id=job.session_id, tenant_id=job.tenant_id)
        db.add(avatar)
    avatar.glb_key = best.glb_key
    avatar.work_prefix = prefix
    avatar.stats = all_stats
    avatar.measurements = best.measurements
    db.flush()
    job.avatar_id = avatar.id
    if ready:
        webhooks.emit_for_job(job, "avatar.ready", avatar=webhooks.avatar_summary(avatar))
    return avatar


def fail_job(db: Session, job_id: str, stage: str | None, message: str) -> None:
    """``fail`` a job that is there and not final."""
    job = live_job(db, job_id)
    if job is not None:
        fail(job, stage, message)


def remaining_of(db: Session, job_id: str) -> list[str]:
    """``remaining_stages`` of the job; none when it is gone."""
    job = db.get(Job, job_id)
    return remaining_stages(job) if job is not None else []


def begin_parts(db: Session, job_id: str, stage: str, split: list[list[int]], rounds: int,
                worker: str, seconds: float) -> str | None:
    """``stage`` runs in parts now (``start_parts``): an earlier run's steps are dropped and
    the preparation is recorded (round -1, by ``worker`` in ``seconds``). Returns the run's
    token; None, writing nothing, when the job is gone or final."""
    job = live_job(db, job_id)
    if job is None:
        return None
    db.execute(delete(StagePart).where(StagePart.job_id == job_id, StagePart.stage == stage))
    run = start_parts(job, stage, split, rounds)
    report_progress(job, stage, 0.0, f"round 1: {len(split)} parts queued")
    db.add(StagePart(job_id=job_id, stage=stage, round=-1, part=MERGE_PART, worker=worker,
                     seconds=seconds))
    return run


@dataclass(frozen=True)
class Parts:
    """A stage running in parts: its record (``split``, ``rounds``, ``started_at``, see
    ``parts_of``), the job's work folder and its recording."""

    record: dict[str, Any]
    work_prefix: str
    recording_key: str
    publish: bool = False  # the stage publishes its avatar (``publishes``)


def running_parts(db: Session, job_id: str, stage: str, run: str) -> Parts | None:
    """The parts of ``stage`` running as ``run``; None for a step of a job that is gone,
    final, or left over from another run, or (failing the job) whose recording was
    deleted."""
    job = db.get(Job, job_id)
    record = parts_of(job, stage, run) if job is not None else None
    if job is None or record is None:
        return None
    session = db.get(ScanSession, job.session_id)
    if not session.recording_key:
        fail(job, stage, f"{stage}: the session's recording was deleted")
        return None
    return Parts(record, job_work_prefix(job.tenant_id, job_id), session.recording_key,
                 publishes(plan_of(job), stage))


def step_done(db: Session, job_id: str, stage: str, rnd: int, part: int) -> bool:
    """Step ``part`` of round ``rnd`` is recorded."""
    return db.get(StagePart, (job_id, stage, rnd, part)) is not None


def record_step(db: Session, job_id: str, stage: str, rnd: int, part: int, worker: str,
                seconds: float, record: dict[str, Any]) -> bool:
    """Record a finished step (once) and the stage's progress; True when every per-frame
    part of round ``rnd`` is recorded.

    The job's row is locked after the insert, so of two parts finishing at once the second
    to commit sees both (PostgreSQL: row lock; SQLite: one writer at a time)."""
    if not step_done(db, job_id, stage, rnd, part):
        db.add(StagePart(job_id=job_id, stage=stage, round=rnd, part=part, worker=worker,
                         seconds=seconds))
        db.flush()
    db.execute(update(Job).where(Job.id == job_id).values(updated_at=utcnow()))
    job = db.get(Job, job_id, populate_existing=True)
    rows = db.execute(select(StagePart.round, StagePart.part).where(
        StagePart.job_id == job_id, StagePart.stage == stage)).all()
    n_parts = len(record["split"])
    in_round = sum(1 for r, k in rows if r == rnd and k != MERGE_PART)
    steps = record["rounds"] * (n_parts + 1) + 1
    if job is not None and job.state == "running":
        what = "merged" if part == MERGE_PART else f"{in_round}/{n_parts} parts done"
        report_progress(job, stage, len(rows) / steps, f"round {rnd + 1}: {what}")
    return part != MERGE_PART and in_round == n_parts


def complete_parts(db: Session, job_id: str, stage: str, record: dict[str, Any],
                   stats: dict[str, Any], frames_per_part: int) -> bool:
    """``complete_stage`` for a stage run in parts: its wall time since it started, and in
    ``stats["parts"]`` every step, who ran it and for how long."""
    steps = db.scalars(select(StagePart).where(StagePart.job_id == job_id,
                                               StagePart.stage == stage)
                       .order_by(StagePart.round, StagePart.part)).all()
    wall_s = (utcnow() - datetime.fromisoformat(record["started_at"])).total_seconds()
    stats["parts"] = {
        "frames_per_part": frames_per_part, "split": record["split"],
        "worker_seconds": round(sum(s.seconds for s in steps), 3),
        "workers": sorted({s.worker for s in steps}),
        "steps": [{"round": s.round, "part": s.part, "worker": s.worker,
                   "seconds": round(s.seconds, 3)} for s in steps]}
    return complete_stage(db, job_id, stage, wall_s, stats)


# --- the lease sweeper (``delta.reclaim``): stages whose worker was lost --------------------


def _heartbeat_at(record: dict[str, Any]) -> datetime | None:
    """The last sign of life of a stage's worker; a stage given back to be retried
    (``record_retrying``) counts from when its retry is due."""
    beat = record.get("retrying") or record.get("heartbeat") or record.get("started_at")
    return datetime.fromisoformat(beat) if beat else None


def stage_lost(job: Job, lease_s: float, now: datetime) -> str | None:
    """The stage of a running ``job`` whose worker is lost: the job's current stage runs
    (``state`` running) but its last heartbeat is older than ``lease_s`` seconds, and it was
    not sent again since (``resent_at`` newer than that heartbeat: it waits for a worker).
    A stage running in parts (stage 2's split) has no one worker and is left out: each of its
    steps is a message of its own. None when nothing is lost."""
    stage = job.current_stage
    record = (job.stages or {}).get(stage or "", {})
    if job.state != "running" or record.get("state") != "running" or "split" in record:
        return None
    beat = _heartbeat_at(record)
    if beat is None or (now - beat).total_seconds() < lease_s:
        return None
    resent = record.get("resent_at")
    if resent and datetime.fromisoformat(resent) >= beat:
        return None
    return stage


def lost_stages(db: Session, lease_s: float, now: datetime | None = None
                ) -> list[tuple[str, str]]:
    """``(job id, stage)`` of every running job whose stage's worker is lost (``stage_lost``),
    oldest job first."""
    now = now or utcnow()
    running = db.scalars(select(Job).where(Job.state == "running")
                         .order_by(Job.created_at, Job.id))
    return [(job.id, stage) for job in running
            if (stage := stage_lost(job, lease_s, now)) is not None]


def reclaim_stage(db: Session, job_id: str, stage: str, lease_s: float,
                  max_lost: int) -> tuple[Literal["resend", "failed", "skip"], list[str]]:
    """Record that the worker running ``stage`` of the job was lost, with the job's row
    locked (``live_job``; it is checked again: the worker may have been slow only): the
    time joins ``worker_lost_at`` in the stage's ``stats``, with ``attempts`` (runs so far,
    the next included). Returns ``("resend", stages)``: the stages to send again, that one
    first; ``("failed", [])`` after its ``max_lost``-th loss: the job fails, naming the stage;
    ``("skip", [])`` when it is no longer lost, or the job is final or gone."""
    job = live_job(db, job_id)
    now = utcnow()
    if job is None or stage_lost(job, lease_s, now) != stage:
        return "skip", []
    record = job.stages[stage]
    stats = dict(record.get("stats") or {})
    lost_at = [*stats.get("worker_lost_at", []), now.isoformat()]
    stats.update(worker_lost_at=lost_at, attempts=len(lost_at) + 1)
    if len(lost_at) >= max_lost:
        stats["attempts"] = len(lost_at)
        _set_stage(job, stage, stats=stats)
        fail(job, stage, f"{stage}: the worker running {stage} was lost {len(lost_at)} times "
             f"(no heartbeat for {lease_s:.0f} s; last at {now.isoformat()})")
        return "failed", []
    _set_stage(job, stage, stats=stats, resent_at=now.isoformat(),
               message=f"the worker running {stage} was lost (no heartbeat for "
               f"{lease_s:.0f} s); sent again, attempt {len(lost_at) + 1} of {max_lost}")
    return "resend", remaining_stages(job)
