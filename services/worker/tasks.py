"""One Celery task per stage (``delta.stage1`` ... ``delta.export``), each on its own queue.

A task takes a job id. It skips a stage already done (a re-delivered message is harmless),
stops when the job was cancelled, runs the stage on a temporary copy of the job's work folder
and uploads what the stage wrote. Domain errors fail the job with their message; transient
I/O errors are retried with back-off; anything else fails the job as an internal error.

Stage 2 runs in parts when ``stage2_frames_per_part`` is set: ``delta.stage2`` prepares round
0 and sends one ``delta.stage2_part`` per run of frames (any free stage-2 worker takes one);
the part that completes a round sends ``delta.stage2_merge`` (shape, head poses, texture over
all frames), which sends the next round's parts, and after the last round finishes the stage
and sends the job's remaining stages. Each step is recorded once (``StagePart``) and is safe
to deliver twice.
"""

from __future__ import annotations

import json
import logging
import os
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime
from functools import cache
from pathlib import Path
from typing import TypeVar

from botocore.exceptions import ConnectTimeoutError, EndpointConnectionError
from celery import shared_task
from celery.exceptions import Ignore, SoftTimeLimitExceeded
from sqlalchemy import delete, select, update
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, sessionmaker

from delta_core.errors import DeltaError
from services import jobs, queue
from services.db import init_db, make_engine, session_factory, transaction
from services.models import (
    FINAL_JOB_STATES,
    MERGE_PART,
    Avatar,
    Job,
    ScanSession,
    StagePart,
    utcnow,
)
from services.storage import (
    ObjectStore,
    download_prefix,
    fetch_object,
    open_storage,
    upload_changed,
)
from services.tenants import job_work_prefix
from services.worker.settings import WorkerSettings

log = logging.getLogger(__name__)
T = TypeVar("T")
TRANSIENT = (ConnectionError, TimeoutError, EndpointConnectionError, ConnectTimeoutError,
             OperationalError)
MAX_RETRIES = 5
PROGRESS_EVERY_S = 0.5
#: A running stage's worker writes a heartbeat this often; one silent for STALE_S is dead.
HEARTBEAT_S = 5.0
STALE_S = 20.0


class JobCancelled(Exception):
    """The job was cancelled while its stage ran."""


@dataclass(frozen=True)
class WorkerContext:
    settings: WorkerSettings
    db: sessionmaker[Session]
    store: ObjectStore


@cache
def context() -> WorkerContext:
    """This worker process's settings, database and storage (made on first use)."""
    settings = WorkerSettings()
    engine = make_engine(settings.database_url)
    init_db(engine)
    return WorkerContext(settings, session_factory(engine), open_storage(settings))


def _progress_reporter(ctx: WorkerContext, job_id: str, stage: str):
    last = [0.0]

    def report(fraction: float, message: str = "") -> None:
        now = time.monotonic()
        if now - last[0] < PROGRESS_EVERY_S and fraction < 1.0:
            return
        last[0] = now
        with transaction(ctx.db) as db:
            job = db.get(Job, job_id)
            if job is None or job.state == "cancelled":
                raise JobCancelled(job_id)
            jobs.report_progress(job, stage, fraction, message)

    return report


@contextmanager
def _heartbeat(ctx: WorkerContext, job_id: str, stage: str) -> Iterator[None]:
    """Beat every ``HEARTBEAT_S`` while the block runs, from a thread: the stage itself may
    report no progress for a long while."""
    stop = threading.Event()

    def beat() -> None:
        while not stop.wait(HEARTBEAT_S):
            try:
                with transaction(ctx.db) as db:
                    job = db.get(Job, job_id)
                    if job is not None and job.current_stage == stage:
                        jobs.heartbeat(job, stage)
            except OperationalError as exc:  # a locked or unreachable database: next beat
                log.warning("heartbeat of job %s failed: %s", job_id, exc)

    thread = threading.Thread(target=beat, name=f"heartbeat-{job_id}", daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join()


def _begin(task, ctx: WorkerContext, job_id: str, stage: str
           ) -> tuple[str, str, str | None] | None:
    """Mark ``stage`` running and return the work prefix, recording key and sex; None when the
    stage is already done; ``Ignore`` (the chain stops) when the job is final or gone, or,
    failing the job, when its recording was deleted; a later retry while another live worker
    runs the stage (a message delivered twice)."""
    with transaction(ctx.db) as db:
        job = db.get(Job, job_id)
        if job is None or job.state in FINAL_JOB_STATES:
            log.info("job %s is %s: %s skipped", job_id, job and job.state, stage)
            raise Ignore()
        if jobs.stage_done(job, stage):
            return None
        if jobs.stage_alive(job, stage, STALE_S):
            raise task.retry(countdown=STALE_S, max_retries=None)
        session = db.get(ScanSession, job.session_id)
        if stage == "export" or session.recording_key:
            jobs.start_stage(job, stage)
            return (job_work_prefix(job.tenant_id, job.id), session.recording_key,
                    session.subject_sex)
        jobs.fail(job, stage, f"{stage}: the session's recording was deleted (retention or "
                  "request); upload it again in a new session")
    raise Ignore()


@contextmanager
def _workspace(ctx: WorkerContext, job_id: str, step: str, prefix: str,
               recording_key: str | None) -> Iterator[tuple[Path, Path | None]]:
    """A temporary copy of the job's work folder and its opened recording (None without a
    key); what the block writes or changes there is uploaded after it."""
    from delta_core.io.recording import open_recording

    with tempfile.TemporaryDirectory(prefix=f"delta-{job_id}-{step}-") as tmp:
        work = Path(tmp) / "work"
        before = download_prefix(ctx.store, prefix, work)
        if recording_key is None:
            yield work, None
        else:
            archive = fetch_object(ctx.store, recording_key, Path(tmp) / "recording.archive")
            with open_recording(archive, workdir=Path(tmp)) as rec:
                yield work, rec.root
        upload_changed(ctx.store, prefix, work, before)


def _run_stage(ctx: WorkerContext, job_id: str, stage: str, prefix: str, recording_key: str,
               sex: str | None) -> dict:
    from delta_core import pipeline  # the fitting core: heavy, imported in the worker only

    _enable_cache()
    report = _progress_reporter(ctx, job_id, stage)
    with _workspace(ctx, job_id, stage, prefix,
                    None if stage == "export" else recording_key) as (work, recording):
        if stage == "export":  # avatar/{avatar.glb, avatar.json, poses.json}
            paths = pipeline.write_outputs(work, work / "avatar")
            doc = json.loads(paths["json"].read_text())
            return {"glb_bytes": paths["glb"].stat().st_size,
                    "measurements": doc.get("measurements_m", {})}
        return pipeline.run_stage(stage, recording, work, sex=sex, progress=report)


def _enable_cache() -> None:
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.settings import CoreSettings

    enable_compilation_cache(CoreSettings().jax_cache_dir)  # compiled solvers outlive the process


def _finish(ctx: WorkerContext, job_id: str, stage: str, seconds: float, stats: dict) -> None:
    with transaction(ctx.db) as db:
        job = db.get(Job, job_id)
        if job is None or job.state == "cancelled":
            raise Ignore()
        jobs.finish_stage(job, stage, seconds, stats)
        if stage == "export":
            avatar = db.query(Avatar).filter_by(job_id=job_id).one_or_none()
            if avatar is None:
                avatar = Avatar(job_id=job_id, session_id=job.session_id,
                                tenant_id=job.tenant_id)
                db.add(avatar)
            prefix = job_work_prefix(job.tenant_id, job_id)
            avatar.glb_key = f"{prefix}/avatar/avatar.glb"
            avatar.work_prefix = prefix
            all_stats = {s: r.get("stats", {}) for s, r in job.stages.items()}
            avatar.stats = all_stats
            avatar.measurements = next((st["measurements"] for st in all_stats.values()
                                        if isinstance(st.get("measurements"), dict)), {})
            db.flush()
            job.avatar_id = avatar.id


def _fail(ctx: WorkerContext, job_id: str, stage: str, message: str) -> None:
    with transaction(ctx.db) as db:
        job = db.get(Job, job_id)
        if job is not None and job.state not in FINAL_JOB_STATES:
            jobs.fail(job, stage, message)


def _guarded(task, ctx: WorkerContext, job_id: str, stage: str, run: Callable[[], T]) -> T:
    """``run()`` with the stage's heartbeat; a failure fails the job with a message that names
    it (cancelled: the task stops; transient I/O errors: the task is retried with back-off)."""
    try:
        with _heartbeat(ctx, job_id, stage):
            return run()
    except JobCancelled:
        raise Ignore() from None
    except DeltaError as exc:
        _fail(ctx, job_id, stage, f"{stage}: {exc}")
        raise Ignore() from None
    except ImportError as exc:
        _fail(ctx, job_id, stage, f"{stage}: the reconstruction pipeline is not available on "
              f"this worker ({exc})")
        raise Ignore() from None
    except SoftTimeLimitExceeded:
        _fail(ctx, job_id, stage, f"{stage}: exceeded the time limit of "
              f"{ctx.settings.stage_time_limit_s} s")
        raise Ignore() from None
    except TRANSIENT as exc:
        if task.request.retries >= MAX_RETRIES:
            _fail(ctx, job_id, stage, f"{stage}: storage or database unreachable: {exc}")
            raise Ignore() from None
        raise task.retry(exc=exc, countdown=2 ** task.request.retries) from None
    except Exception as exc:
        _fail(ctx, job_id, stage, f"{stage}: internal error: {type(exc).__name__}: {exc}")
        raise


def run_stage_task(task, job_id: str, stage: str) -> None:
    """The body of every stage task."""
    ctx = context()
    begun = _begin(task, ctx, job_id, stage)
    if begun is None:
        return
    if stage == "stage2" and ctx.settings.stage2_frames_per_part:
        _begin_parts(task, ctx, job_id, *begun)
    t0 = time.monotonic()
    stats = _guarded(task, ctx, job_id, stage, lambda: _run_stage(ctx, job_id, stage, *begun))
    _finish(ctx, job_id, stage, time.monotonic() - t0, stats)


# --- stage 2 in parts ---------------------------------------------------------------------

STAGE = "stage2"


def _begin_parts(task, ctx: WorkerContext, job_id: str, prefix: str, recording_key: str,
                 sex: str | None) -> None:
    """Prepare round 0, record the split and send its parts; raises ``Ignore``: the chain
    goes on from the last merge."""
    from delta_core import pipeline

    def prepare() -> dict:
        _enable_cache()
        ctx.store.delete_prefix(f"{prefix}/stage2")  # an earlier run's steps
        with _workspace(ctx, job_id, "stage2-begin", prefix, recording_key) as (work, rec):
            return pipeline.begin_stage2_steps(rec, work)

    t0 = time.monotonic()
    info = _guarded(task, ctx, job_id, STAGE, prepare)
    split = pipeline.stage2_split(info["frames"], ctx.settings.stage2_frames_per_part)
    with transaction(ctx.db) as db:
        db.execute(delete(StagePart).where(StagePart.job_id == job_id,
                                           StagePart.stage == STAGE))
        job = db.get(Job, job_id)
        if job is None or job.state in FINAL_JOB_STATES:
            raise Ignore()
        run = jobs.start_parts(job, STAGE, split, info["rounds"])
        jobs.report_progress(job, STAGE, 0.0, f"round 1: {len(split)} parts queued")
        db.add(StagePart(job_id=job_id, stage=STAGE, round=-1, part=MERGE_PART,  # the start
                         worker=_worker_name(task), seconds=time.monotonic() - t0))
    _send_parts(task, job_id, run, 0, len(split))
    raise Ignore()


def run_stage2_part(task, job_id: str, rnd: int, part: int, run: str) -> None:
    """Round ``rnd``'s alignments and poses of the frames of ``part``."""
    from delta_core import pipeline

    ctx = context()
    plan, prefix, recording_key = _parts_plan(ctx, job_id, run)
    if _step_done(ctx, job_id, rnd, MERGE_PART):
        return  # its round is merged: a late duplicate
    seconds = 0.0
    if not _step_done(ctx, job_id, rnd, part):
        def step() -> None:
            _enable_cache()
            with _workspace(ctx, job_id, f"stage2-{rnd}-{part}", prefix,
                            recording_key) as (work, rec):
                pipeline.stage2_part(rec, work, rnd, part, plan["split"][part])

        t0 = time.monotonic()
        _guarded(task, ctx, job_id, STAGE, step)
        seconds = time.monotonic() - t0
    if _record_step(task, ctx, job_id, rnd, part, seconds, plan):
        _send(task, "delta.stage2_merge", job_id, rnd, run)


def run_stage2_merge(task, job_id: str, rnd: int, run: str) -> None:
    """Round ``rnd``'s step over all frames; after the last round, stage 2's end."""
    from delta_core import pipeline

    ctx = context()
    with transaction(ctx.db) as db:
        job = db.get(Job, job_id)
        if job is None or job.state in FINAL_JOB_STATES:
            raise Ignore()
        if jobs.stage_done(job, STAGE):  # delivered again after the stage finished
            prefix, remaining = job_work_prefix(job.tenant_id, job_id), jobs.remaining_stages(job)
            ctx.store.delete_prefix(f"{prefix}/stage2")
            _send_remaining(task, job_id, remaining)
            return
    plan, prefix, recording_key = _parts_plan(ctx, job_id, run)
    n_parts, last = len(plan["split"]), rnd + 1 == plan["rounds"]
    stats, seconds = None, 0.0
    if last or not _step_done(ctx, job_id, rnd, MERGE_PART):
        def step() -> dict | None:
            _enable_cache()
            with _workspace(ctx, job_id, f"stage2-{rnd}-merge", prefix,
                            recording_key) as (work, rec):
                return pipeline.stage2_merge(rec, work, rnd, n_parts)

        t0 = time.monotonic()
        stats = _guarded(task, ctx, job_id, STAGE, step)
        seconds = time.monotonic() - t0
        _record_step(task, ctx, job_id, rnd, MERGE_PART, seconds, plan)
    if not last:
        for key in [f"{prefix}/stage2/state_{rnd}.npz",
                    *(f"{prefix}/stage2/part_{rnd}_{k}.npz" for k in range(n_parts))]:
            ctx.store.delete(key)
        _send_parts(task, job_id, run, rnd + 1, n_parts)
        return
    with transaction(ctx.db) as db:
        steps = db.scalars(select(StagePart).where(StagePart.job_id == job_id,
                                                   StagePart.stage == STAGE)
                           .order_by(StagePart.round, StagePart.part)).all()
    wall_s = (utcnow() - datetime.fromisoformat(plan["started_at"])).total_seconds()
    stats["parts"] = {
        "frames_per_part": ctx.settings.stage2_frames_per_part, "split": plan["split"],
        "worker_seconds": round(sum(s.seconds for s in steps), 3),
        "workers": sorted({s.worker for s in steps}),
        "steps": [{"round": s.round, "part": s.part, "worker": s.worker,
                   "seconds": round(s.seconds, 3)} for s in steps]}
    _finish(ctx, job_id, STAGE, wall_s, stats)
    ctx.store.delete_prefix(f"{prefix}/stage2")
    with ctx.db() as db:
        remaining = jobs.remaining_stages(db.get(Job, job_id))
    _send_remaining(task, job_id, remaining)


def _parts_plan(ctx: WorkerContext, job_id: str, run: str) -> tuple[dict, str, str]:
    """The running stage 2's split, the work prefix and the recording key; ``Ignore`` for a
    step of a job that is final or cancelled, or left over from another run."""
    with ctx.db() as db:
        job = db.get(Job, job_id)
        plan = jobs.parts_of(job, STAGE, run) if job is not None else None
        if plan is None:
            log.info("job %s: stage-2 step of run %s skipped", job_id, run)
            raise Ignore()
        session = db.get(ScanSession, job.session_id)
        if not session.recording_key:
            _fail(ctx, job_id, STAGE, f"{STAGE}: the session's recording was deleted")
            raise Ignore()
        return plan, job_work_prefix(job.tenant_id, job_id), session.recording_key


def _step_done(ctx: WorkerContext, job_id: str, rnd: int, part: int) -> bool:
    with ctx.db() as db:
        return db.get(StagePart, (job_id, STAGE, rnd, part)) is not None


def _record_step(task, ctx: WorkerContext, job_id: str, rnd: int, part: int, seconds: float,
                 plan: dict) -> bool:
    """Record a finished step (once) and the stage's progress; True when every per-frame
    part of round ``rnd`` is recorded.

    The job's row is locked after the insert, so of two parts finishing at once the second
    to commit sees both (PostgreSQL: row lock; SQLite: one writer at a time)."""
    with transaction(ctx.db) as db:
        if db.get(StagePart, (job_id, STAGE, rnd, part)) is None:
            db.add(StagePart(job_id=job_id, stage=STAGE, round=rnd, part=part,
                             worker=_worker_name(task), seconds=seconds))
            db.flush()
        db.execute(update(Job).where(Job.id == job_id).values(updated_at=utcnow()))
        job = db.get(Job, job_id, populate_existing=True)
        rows = db.execute(select(StagePart.round, StagePart.part).where(
            StagePart.job_id == job_id, StagePart.stage == STAGE)).all()
        n_parts = len(plan["split"])
        in_round = sum(1 for r, k in rows if r == rnd and k != MERGE_PART)
        steps = plan["rounds"] * (n_parts + 1) + 1
        if job is not None and job.state == "running":
            what = "merged" if part == MERGE_PART else f"{in_round}/{n_parts} parts done"
            jobs.report_progress(job, STAGE, len(rows) / steps, f"round {rnd + 1}: {what}")
        return part != MERGE_PART and in_round == n_parts


def _worker_name(task) -> str:
    """Which worker ran a step: the Celery node (``celery@<host>``) and the process."""
    return f"{task.request.hostname or '?'} pid {os.getpid()}"


def _send(task, name: str, *args) -> None:
    task.app.signature(name, args=args, immutable=True, queue=STAGE).apply_async()


def _send_parts(task, job_id: str, run: str, rnd: int, n_parts: int) -> None:
    for k in range(n_parts):
        _send(task, "delta.stage2_part", job_id, rnd, k, run)


def _send_remaining(task, job_id: str, stages: list[str]) -> None:
    if stages:
        queue.send_job(task.app, job_id, stages,
                       retry_policy=task.app.conf.task_publish_retry_policy)


def _stage_task(stage: str):
    @shared_task(bind=True, name=f"delta.{stage}", acks_late=True, max_retries=MAX_RETRIES)
    def task(self, job_id: str) -> None:
        run_stage_task(self, job_id, stage)

    task.__doc__ = f"Run {stage} of a job (by id) and store its outputs."
    return task


def _retried(task, job_id: str, body: Callable[[], None]) -> None:
    """``body()``, retried with back-off when the database or storage is unreachable in its
    bookkeeping (the fitting inside is guarded on its own): a step whose record is lost
    would leave its round unmerged."""
    try:
        body()
    except TRANSIENT as exc:
        if task.request.retries >= MAX_RETRIES:
            _fail(context(), job_id, STAGE, f"{STAGE}: storage or database unreachable: {exc}")
            raise Ignore() from None
        raise task.retry(exc=exc, countdown=2 ** task.request.retries) from None


@shared_task(bind=True, name="delta.stage2_part", acks_late=True, max_retries=MAX_RETRIES)
def stage2_part(self, job_id: str, rnd: int, part: int, run: str) -> None:
    """Round ``rnd`` of stage 2 for the frames of ``part`` (see the module's docstring)."""
    _retried(self, job_id, lambda: run_stage2_part(self, job_id, rnd, part, run))


@shared_task(bind=True, name="delta.stage2_merge", acks_late=True, max_retries=MAX_RETRIES)
def stage2_merge(self, job_id: str, rnd: int, run: str) -> None:
    """Round ``rnd`` of stage 2 over all frames, once its parts are done."""
    _retried(self, job_id, lambda: run_stage2_merge(self, job_id, rnd, run))


stage1 = _stage_task("stage1")
stage2 = _stage_task("stage2")
stage3 = _stage_task("stage3")
export = _stage_task("export")


@shared_task(name="delta.retention", acks_late=True)
def retention() -> dict:
    """Delete what is past each tenant's retention now (run by Celery beat, see
    ``services.queue``); logs and returns what it removed."""
    from services.retention import apply_retention, sweep_orphans

    ctx = context()
    with transaction(ctx.db) as db:
        report = apply_retention(db, ctx.store, utcnow())
    orphans = sweep_orphans(ctx.db, ctx.store)
    log.info("retention: %d recording(s) %s and %d avatar(s) %s deleted, %d objects; %d "
             "orphaned objects", len(report.recordings), report.recordings,
             len(report.avatars), report.avatars, report.objects, orphans)
    return {"recordings": report.recordings, "avatars": report.avatars,
            "objects": report.objects, "orphans": orphans}
