"""One Celery task per stage (``delta.stage1`` ... ``delta.export``), each on its own queue.

A task takes a job id. It skips a stage already done (a re-delivered message is harmless),
stops when the job was cancelled, runs the stage on a temporary copy of the job's work folder
and uploads what the stage wrote. Domain errors fail the job with their message; transient
I/O errors are retried with back-off; anything else fails the job as an internal error.
"""

from __future__ import annotations

import json
import logging
import tempfile
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from botocore.exceptions import ConnectTimeoutError, EndpointConnectionError
from celery import shared_task
from celery.exceptions import Ignore, SoftTimeLimitExceeded
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, sessionmaker

from delta_core.errors import DeltaError
from services import jobs
from services.db import init_db, make_engine, session_factory, transaction
from services.models import FINAL_JOB_STATES, Avatar, Job, ScanSession, utcnow
from services.storage import LocalStore, S3Store, open_storage
from services.tenants import job_work_prefix
from services.worker.settings import WorkerSettings
from services.worker.workdir import download_prefix, fetch_object, upload_changed

log = logging.getLogger(__name__)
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
    store: LocalStore | S3Store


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


def _run_stage(ctx: WorkerContext, job_id: str, stage: str, prefix: str, recording_key: str,
               sex: str | None) -> dict:
    from delta_core import pipeline  # the fitting core: heavy, imported in the worker only
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.settings import CoreSettings

    enable_compilation_cache(CoreSettings().jax_cache_dir)  # compiled solvers outlive the process
    with tempfile.TemporaryDirectory(prefix=f"delta-{job_id}-{stage}-") as tmp:
        work = Path(tmp) / "work"
        before = download_prefix(ctx.store, prefix, work)
        report = _progress_reporter(ctx, job_id, stage)
        if stage == "export":  # avatar/{avatar.glb, avatar.json, poses.json}
            paths = pipeline.write_outputs(work, work / "avatar")
            doc = json.loads(paths["json"].read_text())
            stats = {"glb_bytes": paths["glb"].stat().st_size,
                     "measurements": doc.get("measurements_m", {})}
        else:
            from delta_core.io.recording import open_recording

            archive = fetch_object(ctx.store, recording_key, Path(tmp) / "recording.archive")
            with open_recording(archive, workdir=Path(tmp)) as rec:
                stats = pipeline.run_stage(stage, rec.root, work, sex=sex, progress=report)
        upload_changed(ctx.store, prefix, work, before)
    return stats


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


def run_stage_task(task, job_id: str, stage: str) -> None:
    """The body of every stage task."""
    ctx = context()
    begun = _begin(task, ctx, job_id, stage)
    if begun is None:
        return
    t0 = time.monotonic()
    try:
        with _heartbeat(ctx, job_id, stage):
            stats = _run_stage(ctx, job_id, stage, *begun)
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
    _finish(ctx, job_id, stage, time.monotonic() - t0, stats)


def _stage_task(stage: str):
    @shared_task(bind=True, name=f"delta.{stage}", acks_late=True, max_retries=MAX_RETRIES)
    def task(self, job_id: str) -> None:
        run_stage_task(self, job_id, stage)

    task.__doc__ = f"Run {stage} of a job (by id) and store its outputs."
    return task


stage1 = _stage_task("stage1")
stage2 = _stage_task("stage2")
stage3 = _stage_task("stage3")
export = _stage_task("export")


@shared_task(name="delta.retention", acks_late=True)
def retention() -> dict:
    """Delete what is past each tenant's retention now (run by Celery beat, see
    ``services.worker.celery_app``); logs and returns what it removed."""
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
