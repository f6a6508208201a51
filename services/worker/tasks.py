"""One Celery task per stage (``delta.stage1`` ... ``delta.export``), each on its own queue.

A task takes a job id. It skips a stage already done (a re-delivered message is harmless),
stops when the job was cancelled, runs the stage on a temporary copy of the job's work folder
and uploads what the stage wrote (``services.worker.runner``: with retries, and a finished
stage's results kept on the worker when storage stays down, so its retry stores them instead
of fitting again); the job's rows are written by ``services.jobs``. Domain errors fail the job
with their message; transient I/O errors are retried with back-off, counted in the task's
``transient`` argument (waiting for a stage that another worker runs is no such retry);
anything else fails the job as an internal error.

Stage 2 runs in parts when ``stage2_frames_per_part`` is set: ``delta.stage2`` prepares round
0 and sends one ``delta.stage2_part`` per run of frames (any free stage-2 worker takes one);
the part that completes a round sends ``delta.stage2_merge`` (shape, head poses, texture over
all frames), which sends the next round's parts, and after the last round finishes the stage
and queues the job's remaining stages. Each step is recorded once (``StagePart``) and is safe
to deliver twice.

A finished stage queues the next through the transactional outbox (``services.queue.hold_next``
in the transaction that records its end, ``send_held`` after the commit), and so do stage 2's
part and merge messages (``services.queue.hold_task`` in the transaction that records the step
sending them, ``send_held_tasks`` after the commit): a broker that is down at the end of a
stage or a step delays the job until the outbox sweeper sends the message, and never fails it.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from typing import TypeVar

from botocore.exceptions import ConnectTimeoutError, EndpointConnectionError
from celery import shared_task
from celery.exceptions import Ignore, SoftTimeLimitExceeded
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session

from delta_core.errors import DeltaError
from services import exports, jobs, queue
from services.db import transaction
from services.errors import Unavailable
from services.models import MERGE_PART, Avatar, utcnow
from services.tenants import job_work_prefix
from services.worker import runner
from services.worker.runner import JobCancelled, PipelineMissing, WorkerContext

log = logging.getLogger(__name__)
T = TypeVar("T")
TRANSIENT = (ConnectionError, TimeoutError, EndpointConnectionError, ConnectTimeoutError,
             OperationalError, Unavailable)
MAX_RETRIES = 5
STAGE = "stage2"


def _fail(ctx: WorkerContext, job_id: str, stage: str, message: str) -> None:
    with transaction(ctx.db) as db:
        jobs.fail_job(db, job_id, stage, message)


def transient_tries(task) -> int:
    """How many times the task was retried for a transient error: its ``transient`` argument
    (``retry_transient``), not Celery's ``retries``, which also counts the waits for a stage
    that another worker runs."""
    return int((getattr(task.request, "kwargs", None) or {}).get("transient", 0))


def retry_transient(task, ctx: WorkerContext, job_id: str, stage: str, exc: Exception,
                    whole_stage: bool = False):
    """Retry the task after a transient error with back-off (2, 4, ... 30 s), ``MAX_RETRIES``
    times; then fail the job. A whole stage is marked ``retrying`` (``jobs.record_retrying``),
    so that its retry claims it at once instead of waiting for its heartbeat to go stale."""
    tries = transient_tries(task)
    if tries >= MAX_RETRIES:
        _fail(ctx, job_id, stage, f"{stage}: storage or database unreachable: {exc}")
        raise Ignore() from None
    countdown = min(2 ** (tries + 1), 30)
    if whole_stage:
        try:
            with transaction(ctx.db) as db:
                jobs.record_retrying(db, job_id, stage, countdown,
                                     f"storage or database unreachable; "
                                     f"trying again in {countdown} s ({tries + 1} of "
                                     f"{MAX_RETRIES})")
        except OperationalError as db_exc:  # the database is what is down: a stale wait
            log.warning("job %s: could not mark %s retrying: %s", job_id, stage, db_exc)
    kwargs = {**(getattr(task.request, "kwargs", None) or {}), "transient": tries + 1}
    raise task.retry(exc=exc, countdown=countdown, kwargs=kwargs, max_retries=None) from None


def _guarded(task, ctx: WorkerContext, job_id: str, stage: str, run: Callable[[], T],
             whole_stage: bool = False) -> T:
    """``run()`` with the stage's heartbeat; a failure fails the job with a message that names
    it (cancelled: the task stops; transient I/O errors: the task is retried with back-off,
    ``retry_transient``)."""
    try:
        with runner.heartbeat(ctx, job_id, stage):
            return run()
    except JobCancelled:
        raise Ignore() from None
    except TRANSIENT as exc:  # before DeltaError: Unavailable is one
        retry_transient(task, ctx, job_id, stage, exc, whole_stage)
    except DeltaError as exc:
        _fail(ctx, job_id, stage, f"{stage}: {exc}")
        raise Ignore() from None
    except PipelineMissing as exc:
        _fail(ctx, job_id, stage, f"{stage}: the reconstruction pipeline is not available on "
              f"this worker ({exc})")
        raise Ignore() from None
    except SoftTimeLimitExceeded:
        _fail(ctx, job_id, stage, f"{stage}: exceeded the time limit of "
              f"{ctx.settings.stage_time_limit_s} s")
        raise Ignore() from None
    except Exception as exc:
        _fail(ctx, job_id, stage, f"{stage}: internal error: {type(exc).__name__}: {exc}")
        raise


def _finish(task, ctx: WorkerContext, job_id: str, stage: str, seconds: float,
            stats: dict) -> None:
    """Record the stage's end and, in the same transaction, the outbox message of the stages
    left (``queue.hold_next``); send it after the commit. A broker outage leaves it to the
    outbox sweeper: the job waits, it never fails for it."""
    with transaction(ctx.db) as db:
        done = jobs.complete_stage(db, job_id, stage, seconds, stats)
        held = queue.hold_next(db, job_id, jobs.remaining_of(db, job_id)) if done else None
    if not done:  # cancelled meanwhile
        raise Ignore()
    queue.send_held(ctx.db, task.app, job_id, held)


def run_stage_task(task, job_id: str, stage: str) -> None:
    """The body of every stage task: claim the stage (``jobs.claim_stage``), run it, record
    it; ``Ignore`` (the chain stops) when the job is final, gone or cancelled meanwhile."""
    ctx = runner.context()
    with transaction(ctx.db) as db:
        claim = jobs.claim_stage(db, job_id, stage, runner.STALE_S)
    if claim.outcome == "done":
        return
    if claim.outcome == "busy":  # delivered twice: try again once the other worker is silent
        # (the arguments, ``transient`` among them, stay: a wait is not a transient retry)
        raise task.retry(countdown=runner.STALE_S, max_retries=None)
    if claim.outcome == "stop":
        log.info("job %s: %s skipped (final, gone or without its recording)", job_id, stage)
        runner.drop_kept(ctx, job_id)
        raise Ignore()
    if stage == STAGE and ctx.settings.stage2_frames_per_part:
        _begin_parts(task, ctx, job_id, claim)
    t0 = time.monotonic()
    stats = _guarded(task, ctx, job_id, stage,
                     lambda: runner.run_stage(ctx, job_id, stage, claim), whole_stage=True)
    _finish(task, ctx, job_id, stage, time.monotonic() - t0, stats)


# --- stage 2 in parts ---------------------------------------------------------------------


def _begin_parts(task, ctx: WorkerContext, job_id: str, claim: jobs.Claim) -> None:
    """Prepare round 0, record the split and send its parts; raises ``Ignore``: the chain
    goes on from the last merge. Returns, with nothing recorded, when there are no frames to
    split (a recording without colour: the stage then runs whole, handing stage 1's fit on)."""
    t0 = time.monotonic()
    split, rounds = _guarded(task, ctx, job_id, STAGE, lambda: runner.begin_stage2(
        ctx, job_id, claim.work_prefix, claim.recording_key))
    if not split:
        return
    with transaction(ctx.db) as db:  # the split and the messages of round 0's parts
        run = jobs.begin_parts(db, job_id, STAGE, split, rounds, _worker_name(task),
                               time.monotonic() - t0)
        held = _hold_parts(db, job_id, run, 0, len(split)) if run is not None else []
    _send_held(task, ctx, job_id, held)
    raise Ignore()


def _running_parts(ctx: WorkerContext, job_id: str, run: str) -> jobs.Parts:
    with transaction(ctx.db) as db:
        parts = jobs.running_parts(db, job_id, STAGE, run)
    if parts is None:
        log.info("job %s: stage-2 step of run %s skipped", job_id, run)
        raise Ignore()
    return parts


def _step_done(ctx: WorkerContext, job_id: str, rnd: int, part: int) -> bool:
    with ctx.db() as db:
        return jobs.step_done(db, job_id, STAGE, rnd, part)


def _record_step(task, ctx: WorkerContext, job_id: str, parts: jobs.Parts, rnd: int,
                 part: int, seconds: float,
                 hold: Callable[[Session, bool], list[int]]) -> list[int]:
    """Record the step and, in the same transaction, the outbox messages it sends:
    ``hold(db, round_complete)``, their ids (sent after the commit, ``_send_held``)."""
    with transaction(ctx.db) as db:
        complete = jobs.record_step(db, job_id, STAGE, rnd, part, _worker_name(task), seconds,
                                    parts.record)
        return hold(db, complete)


def run_stage2_part(task, job_id: str, rnd: int, part: int, run: str) -> None:
    """Round ``rnd``'s alignments and poses of the frames of ``part``."""
    ctx = runner.context()
    parts = _running_parts(ctx, job_id, run)
    if _step_done(ctx, job_id, rnd, MERGE_PART):
        return  # its round is merged: a late duplicate
    seconds = 0.0
    if not _step_done(ctx, job_id, rnd, part):
        t0 = time.monotonic()
        _guarded(task, ctx, job_id, STAGE,
                 lambda: runner.run_stage2_part(ctx, job_id, parts, rnd, part))
        seconds = time.monotonic() - t0
    held = _record_step(task, ctx, job_id, parts, rnd, part, seconds,
                        lambda db, complete: _hold_merge(db, job_id, rnd, run) if complete
                        else [])
    _send_held(task, ctx, job_id, held)


def run_stage2_merge(task, job_id: str, rnd: int, run: str) -> None:
    """Round ``rnd``'s step over all frames; after the last round, stage 2's end."""
    ctx = runner.context()
    with transaction(ctx.db) as db:
        job = jobs.live_job(db, job_id)
        if job is None:
            raise Ignore()
        finished = jobs.stage_done(job, STAGE)
        prefix = job_work_prefix(job.tenant_id, job_id)
    if finished:  # delivered again after the stage finished: its end queued the rest
        runner.drop_steps(ctx, prefix)
        return
    parts = _running_parts(ctx, job_id, run)
    n_parts, last = len(parts.record["split"]), rnd + 1 == parts.record["rounds"]
    stats, held = None, []

    def hold_next_round(db: Session, _complete: bool) -> list[int]:
        return [] if last else _hold_parts(db, job_id, run, rnd + 1, n_parts)

    if last or not _step_done(ctx, job_id, rnd, MERGE_PART):
        t0 = time.monotonic()
        stats = _guarded(task, ctx, job_id, STAGE,
                         lambda: runner.run_stage2_merge(ctx, job_id, parts, rnd))
        held = _record_step(task, ctx, job_id, parts, rnd, MERGE_PART, time.monotonic() - t0,
                            hold_next_round)
    elif not last:  # merged already (delivered again): its next round's parts once more
        with transaction(ctx.db) as db:
            held = hold_next_round(db, True)
    if not last:
        runner.drop_round(ctx, parts.work_prefix, rnd, n_parts)
        _send_held(task, ctx, job_id, held)
        return
    with transaction(ctx.db) as db:  # the stage's end and the message of the stages left
        done = jobs.complete_parts(db, job_id, STAGE, parts.record, stats,
                                   ctx.settings.stage2_frames_per_part)
        held = queue.hold_next(db, job_id, jobs.remaining_of(db, job_id)) if done else None
    if not done:  # cancelled meanwhile
        raise Ignore()
    runner.drop_steps(ctx, parts.work_prefix)
    queue.send_held(ctx.db, task.app, job_id, held)


def _worker_name(task) -> str:
    """Which worker ran a step: the Celery node (``celery@<host>``) and the process."""
    return f"{task.request.hostname or '?'} pid {os.getpid()}"


def _hold_parts(db: Session, job_id: str, run: str, rnd: int, n_parts: int) -> list[int]:
    """The outbox messages of round ``rnd``'s ``n_parts`` parts, in the caller's transaction."""
    return [queue.hold_task(db, job_id, "delta.stage2_part", [job_id, rnd, k, run], STAGE)
            for k in range(n_parts)]


def _hold_merge(db: Session, job_id: str, rnd: int, run: str) -> list[int]:
    """The outbox message of round ``rnd``'s merge, in the caller's transaction."""
    return [queue.hold_task(db, job_id, "delta.stage2_merge", [job_id, rnd, run], STAGE)]


def _send_held(task, ctx: WorkerContext, job_id: str, held: list[int]) -> None:
    """Send committed part or merge messages (``WORKER_RETRY``); a broker outage leaves them
    to the outbox sweeper: the job waits, it never fails for it."""
    if held:
        queue.send_held_tasks(ctx.db, task.app, job_id, held)


def _stage_task(stage: str):
    @shared_task(bind=True, name=f"delta.{stage}", acks_late=True, max_retries=MAX_RETRIES)
    def task(self, job_id: str, transient: int = 0) -> None:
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
        retry_transient(task, runner.context(), job_id, STAGE, exc)


@shared_task(bind=True, name="delta.stage2_part", acks_late=True, max_retries=MAX_RETRIES)
def stage2_part(self, job_id: str, rnd: int, part: int, run: str, transient: int = 0) -> None:
    """Round ``rnd`` of stage 2 for the frames of ``part`` (see the module's docstring)."""
    _retried(self, job_id, lambda: run_stage2_part(self, job_id, rnd, part, run))


@shared_task(bind=True, name="delta.stage2_merge", acks_late=True, max_retries=MAX_RETRIES)
def stage2_merge(self, job_id: str, rnd: int, run: str, transient: int = 0) -> None:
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

    ctx = runner.context()
    with transaction(ctx.db) as db:
        report = apply_retention(db, ctx.store, utcnow())
    orphans = sweep_orphans(ctx.db, ctx.store)
    log.info("retention: %d recording(s) %s and %d avatar(s) %s deleted, %d objects; %d "
             "orphaned objects", len(report.recordings), report.recordings,
             len(report.avatars), report.avatars, report.objects, orphans)
    return {"recordings": report.recordings, "avatars": report.avatars,
            "objects": report.objects, "orphans": orphans}


@shared_task(bind=True, name="delta.reclaim", acks_late=True)
def reclaim(self) -> dict:
    """The lease sweeper (run by Celery beat every ``queue.RECLAIM_EVERY_S``, see
    ``services.queue``): every running stage whose heartbeat is older than
    ``runner.LEASE_S`` lost its worker; it is recorded on the stage and the job's remaining
    stages are sent again (a stage already done is skipped by its task), or after
    ``runner.MAX_WORKER_LOST`` losses the job fails. Without it such a job would wait for the
    broker's redelivery (Redis: ``visibility_timeout_s``, an hour). A stage whose message was
    received by a worker that died before claiming it is sent again too
    (``_resend_unclaimed``). Logs and returns what it did."""
    ctx = runner.context()
    with ctx.db() as db:
        lost = jobs.lost_stages(db, runner.LEASE_S)
    done: dict[str, list[str]] = {"resent": [], "failed": []}
    for job_id, stage in lost:
        with transaction(ctx.db) as db:  # the loss and the message sending it again, at once
            outcome, stages = jobs.reclaim_stage(db, job_id, stage, runner.LEASE_S,
                                                 runner.MAX_WORKER_LOST)
            held = queue.hold_next(db, job_id, stages) if outcome == "resend" else None
        queue.send_held(ctx.db, self.app, job_id, held)
        if outcome == "resend":
            done["resent"].append(job_id)
            log.warning("job %s: the worker running %s was lost; %s sent again", job_id,
                        stage, stages)
        elif outcome == "failed":
            done["failed"].append(job_id)
            log.warning("job %s failed: the worker running %s was lost %d times", job_id,
                        stage, runner.MAX_WORKER_LOST)
    _resend_unclaimed(self.app, ctx, done)
    return done


def _resend_unclaimed(celery, ctx: WorkerContext, done: dict[str, list[str]]) -> None:
    """Send again the stages whose message was sent a lease ago, never claimed, and is not
    waiting in its queue (``outbox.unclaimed``): the worker that received it died before
    claiming it. After ``runner.MAX_WORKER_LOST`` such losses the job fails."""
    from services import outbox

    with ctx.db() as db:
        candidates = outbox.unclaimed(db, runner.LEASE_S)
    for job_id, stage in candidates:
        if queue.waiting(celery, stage):  # it may be among those waiting
            continue
        with transaction(ctx.db) as db:
            job = jobs.live_job(db, job_id)
            if job is None or stage in (job.stages or {}):
                continue
            lost = outbox.sent_for(db, job_id, stage)
            held = None
            if lost >= runner.MAX_WORKER_LOST:
                jobs.fail(job, stage, f"{stage}: its message was lost {lost} times (received "
                          f"by a worker that stopped before starting it)")
            else:
                held = queue.hold_next(db, job_id, jobs.remaining_stages(job))
        queue.send_held(ctx.db, celery, job_id, held)
        done["resent" if held else "failed"].append(job_id)
        log.warning("job %s: the message of %s was received by a worker that stopped before "
                    "starting it; %s", job_id, stage, "sent again" if held else "job failed")


@shared_task(name="delta.outbox", acks_late=True)
def outbox_sweep() -> dict:
    """The outbox sweeper (run by Celery beat every ``queue.OUTBOX_EVERY_S``): sends the jobs'
    stages that were recorded but not sent (the broker was down when the gateway tried; see
    ``services.queue.sweep_outbox``). Logs and returns what it did."""
    from celery import current_app

    done = queue.sweep_outbox(runner.context().db, current_app)
    if any(done.values()):
        log.info("outbox: %(sent)d sent, %(dropped)d dropped, %(failed)d failed", done)
    return done


@shared_task(bind=True, name="delta.export_file", acks_late=True)
def export_file(self, avatar_id: str, fmt: str, options: dict, key: str,
                transient: int = 0) -> None:
    """Make one avatar export (a format and option set the gateway was asked for) and store
    it under ``key``, where the gateway finds it (``services.exports``). Options the avatar
    cannot honour leave their reason in the export's marker; storage or database outages
    are retried with back-off."""
    ctx = runner.context()
    with ctx.db() as db:
        avatar = db.get(Avatar, avatar_id)
        work_prefix = avatar.work_prefix if avatar is not None else None
    try:
        if work_prefix is None or ctx.store.exists(key):  # deleted, or made meanwhile
            exports.clear(ctx.store, key)
            return
        size = runner.export_file(ctx, work_prefix, fmt, options, key)
        exports.clear(ctx.store, key)
        log.info("avatar %s: %s export %s made (%d bytes)", avatar_id, fmt, options, size)
    except TRANSIENT as exc:
        tries = transient_tries(self)
        if tries >= MAX_RETRIES:
            log.warning("avatar %s: %s export given up: %s", avatar_id, fmt, exc)
            raise Ignore() from None  # its marker goes stale: the next request sends it again
        raise self.retry(exc=exc, countdown=min(2 ** (tries + 1), 30), max_retries=None,
                         kwargs={"transient": tries + 1}) from None
    except (DeltaError, PipelineMissing) as exc:
        exports.mark_failed(ctx.store, key, str(exc))
        raise Ignore() from None
    except Exception:  # a bug: no lasting answer; the next request sends it again
        exports.clear(ctx.store, key)
        raise

