"""``/v1/jobs``: status, list with filters and pagination, cancel, retry, live events (SSE);
only the caller's tenant's jobs.

Polling is cheap: ``GET /v1/jobs/{id}`` and ``GET /v1/jobs`` send an ``ETag``, and a request
whose ``If-None-Match`` holds it is answered 304 without a body. A job's tag is made from its
``updated_at`` (every change of a job sets it). A polled job's answer is kept in this process
(``JobSummaries``) and served without a database read while a refresher thread, reading every
polled job's ``updated_at`` in one query four times a second, confirms it: an answer is at most
``JobSummaries.FRESH_S`` (1 s) behind a change a worker makes, and a change this process
commits shows at once. A 304 costs a tenth of a request against the key's rate limit
(``services.api.ratelimit``). A list's tag is made from the query, the count and the newest
``updated_at`` of the jobs it filters, one aggregate query.
"""

from __future__ import annotations

import asyncio
import hashlib
import logging
import threading
import time
from collections.abc import AsyncIterator
from datetime import datetime
from typing import Annotated, Literal

from fastapi import APIRouter, Header, HTTPException, Query, Request, Response, status
from fastapi.responses import StreamingResponse
from sqlalchemy import event, func, select
from starlette.concurrency import run_in_threadpool

from services import jobs
from services.api.deps import CeleryDep, DbDep, PollKey, ReadKey, UploadKey, charge
from services.api.ratelimit import NOT_MODIFIED_COST
from services.api.schemas import MAX_OFFSET, ErrorPublic, IdPath, JobList, JobPublic, Text
from services.errors import NotFound
from services.models import FINAL_JOB_STATES, Job
from services.queue import queue_job

router = APIRouter(prefix="/v1/jobs", tags=["jobs"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})
log = logging.getLogger(__name__)
EVENT_POLL_S = 0.5
#: With no change for this long, the event stream sends a comment line (s).
EVENT_KEEPALIVE_S = 15.0

JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]
IfNoneMatch = Annotated[str | None, Header(
    max_length=1024, description="ETags of a previous answer: 304 when the resource still "
    "has one of them.")]
#: The 304 of a conditional GET, for the OpenAPI.
NOT_MODIFIED = {304: {"description": "Not modified: the ETag sent in If-None-Match is "
                      "current; no body.", "headers": {"ETag": {"schema": {"type": "string"}}}}}
ETAG_HEADER = {"ETag": {"description": "The version of this answer; send it back as "
                        "If-None-Match.", "schema": {"type": "string"}}}
#: Polling answers may be kept, but are checked with the gateway each time.
CACHE_CONTROL = "private, no-cache"


def etag_of(*parts: object) -> str:
    return '"' + hashlib.sha256("|".join(map(str, parts)).encode()).hexdigest()[:20] + '"'


def matches(if_none_match: str | None, etag: str) -> bool:
    """Whether ``If-None-Match`` names ``etag`` (weak comparison, ``*`` any)."""
    if not if_none_match:
        return False
    tags = {t.strip().removeprefix("W/") for t in if_none_match.split(",")}
    return "*" in tags or etag in tags


def _not_modified(etag: str) -> Response:
    return Response(status_code=304, headers={"ETag": etag, "Cache-Control": CACHE_CONTROL})


class JobSummaries:
    """Each polled job's answer (its ETag and JSON) in this process, kept current without a
    database read per poll.

    A refresher thread reads the ``updated_at`` of every job polled in the last ``KEEP_S``
    seconds, all in one query every ``REFRESH_S`` seconds, and drops the answers of those
    that changed or went; a commit of this process's sessions (``app.state.db``) that touches
    a job drops its answer at once. An answer is used only while the refresher confirmed it
    less than ``FRESH_S`` seconds ago (else the poll reads the database, as when the refresher
    cannot), so it is never more than ``FRESH_S`` older than the job, whoever changed it.
    At most ``size`` jobs (all dropped when full); the thread ends when nothing is polled."""

    #: Seconds between the refresher's reads.
    REFRESH_S = 0.25
    #: The most an answer may lag behind its job (s).
    FRESH_S = 1.0
    #: A job not polled for this long is forgotten; with none left, the thread ends (s).
    KEEP_S = 10.0
    #: Jobs read per query.
    CHUNK = 500

    def __init__(self, factory, size: int = 10_000):
        self.factory, self.size = factory, size
        # job id -> [tenant id, updated_at, etag, body, confirmed at, last polled at]
        self._jobs: dict[str, list] = {}
        self._epoch = 0  # counts drops: an answer read before a drop is not kept
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        event.listen(factory, "after_flush", _note_changed_jobs)
        event.listen(factory, "do_orm_execute", _note_bulk_changes)
        event.listen(factory, "after_commit", self._drop_committed)
        event.listen(factory, "after_soft_rollback", _forget_changed_jobs)

    @property
    def epoch(self) -> int:
        return self._epoch

    def fresh(self, job_id: str, tenant_id: str) -> tuple[str, bytes] | None:
        """The job's (ETag, JSON) when confirmed within ``FRESH_S``; None: read it."""
        hit = self._jobs.get(job_id)
        if hit is None or hit[0] != tenant_id:
            return None
        now = time.monotonic()
        if now - hit[4] > self.FRESH_S:
            return None
        hit[5] = now
        return hit[2], hit[3]

    def get(self, job_id: str, tenant_id: str, updated_at: datetime) -> tuple[str, bytes] | None:
        """The answer made from ``updated_at`` (read just now), however old its confirmation."""
        hit = self._jobs.get(job_id)
        if hit is None or hit[0] != tenant_id or hit[1] != updated_at:
            return None
        return hit[2], hit[3]

    def put(self, job_id: str, tenant_id: str, updated_at: datetime, etag: str, body: bytes,
            read_at: float, epoch: int) -> None:
        """Keep the answer of a job read at ``read_at`` (monotonic), unless a drop came after
        ``epoch`` (the read may predate that change)."""
        with self._lock:
            if epoch != self._epoch:
                return
            if len(self._jobs) >= self.size:
                self._jobs.clear()
            self._jobs[job_id] = [tenant_id, updated_at, etag, body, read_at, time.monotonic()]
            if self._thread is None:
                self._thread = threading.Thread(target=self._refresh, daemon=True,
                                                name="delta-job-summaries")
                self._thread.start()

    def drop(self, job_ids=None) -> None:
        """Forget the answers of ``job_ids`` (None: of every job)."""
        with self._lock:
            self._epoch += 1
            if job_ids is None:
                self._jobs.clear()
            for job_id in job_ids or ():
                self._jobs.pop(job_id, None)

    def _drop_committed(self, session) -> None:
        changed = session.info.pop(_CHANGED, None)
        if changed == _ALL:
            self.drop()
        elif changed:
            self.drop(changed)

    def _refresh(self) -> None:
        while True:
            time.sleep(self.REFRESH_S)
            now = time.monotonic()
            with self._lock:
                for job_id in [j for j, hit in self._jobs.items() if now - hit[5] > self.KEEP_S]:
                    del self._jobs[job_id]
                if not self._jobs:
                    self._thread = None
                    return
                polled = {j: hit[1] for j, hit in self._jobs.items()}
            try:
                current = self._read(list(polled))
            except Exception as exc:  # unreachable database: answers age, polls read it
                log.warning("job answers not refreshed: %s", exc)
                continue
            with self._lock:
                for job_id, seen in polled.items():
                    hit = self._jobs.get(job_id)
                    if hit is None:
                        continue
                    if current.get(job_id) != hit[1]:  # changed or deleted
                        del self._jobs[job_id]
                    elif hit[1] == seen:
                        hit[4] = max(hit[4], now)

    def _read(self, job_ids: list[str]) -> dict[str, datetime]:
        out: dict[str, datetime] = {}
        with self.factory() as db:
            for i in range(0, len(job_ids), self.CHUNK):
                out.update(db.execute(select(Job.id, Job.updated_at)
                                      .where(Job.id.in_(job_ids[i:i + self.CHUNK]))).all())
        return out


#: ``Session.info`` entry: ids of the jobs the session's flushes changed since its commit.
_CHANGED = "delta_changed_jobs"


#: ``_CHANGED`` after an UPDATE or DELETE statement on jobs: which rows is not known.
_ALL = "all"


def _note_changed_jobs(session, _flush_context) -> None:
    ids = {o.id for o in (*session.new, *session.dirty, *session.deleted)
           if isinstance(o, Job) and o.id}
    if ids and session.info.get(_CHANGED) != _ALL:
        session.info.setdefault(_CHANGED, set()).update(ids)


def _note_bulk_changes(execute_state) -> None:
    mapper = execute_state.bind_mapper
    if ((execute_state.is_update or execute_state.is_delete) and mapper is not None
            and mapper.class_ is Job):
        execute_state.session.info[_CHANGED] = _ALL


def _forget_changed_jobs(session, _previous_transaction) -> None:
    session.info.pop(_CHANGED, None)


def _summaries(request: Request) -> JobSummaries:
    app = request.app
    if not hasattr(app.state, "job_summaries"):
        app.state.job_summaries = JobSummaries(app.state.db)
    return app.state.job_summaries


@router.get("", summary="Jobs, newest first, filtered and paginated.", response_model=JobList,
            responses={200: {"headers": ETAG_HEADER}, **NOT_MODIFIED})
def list_jobs(db: DbDep, key: ReadKey,
              state: Annotated[JobState | None, Query(description="Only jobs in this state.")]
              = None,
              session_id: Annotated[Text | None, Query(description="Only this session's.")] = None,
              limit: Annotated[int, Query(ge=1, le=200)] = 50,
              offset: Annotated[int, Query(ge=0, le=MAX_OFFSET)] = 0,
              if_none_match: IfNoneMatch = None) -> Response:
    where = [Job.tenant_id == key.tenant_id]
    if state:
        where.append(Job.state == state)
    if session_id:
        where.append(Job.session_id == session_id)
    total, newest = db.execute(select(func.count(), func.max(Job.updated_at))
                               .select_from(Job).where(*where)).one()
    etag = etag_of("jobs", key.tenant_id, state, session_id, limit, offset, total, newest)
    if matches(if_none_match, etag):
        return _not_modified(etag)
    rows = db.scalars(select(Job).where(*where).order_by(Job.created_at.desc(), Job.id)
                      .limit(limit).offset(offset))
    body = JobList(items=[JobPublic.of(j) for j in rows], total=total or 0, limit=limit,
                   offset=offset)
    return Response(body.model_dump_json(), media_type="application/json",
                    headers={"ETag": etag, "Cache-Control": CACHE_CONTROL})


def _job_public(factory, job_id: str, tenant_id: str) -> JobPublic:
    with factory() as db:
        return JobPublic.of(jobs.load_job(db, job_id, tenant_id))


def _job_answer(factory, summaries: JobSummaries, job_id: str, tenant_id: str,
                if_none_match: str | None) -> tuple[str, bytes | None]:
    """The job's (ETag, JSON), the JSON None when ``If-None-Match`` holds the tag; one read of
    ``updated_at`` when the job's answer is known."""
    read_at, epoch = time.monotonic(), summaries.epoch
    with factory() as db:
        updated_at = db.scalar(select(Job.updated_at).where(Job.id == job_id,
                                                            Job.tenant_id == tenant_id))
        if updated_at is None:
            raise NotFound(f"no job {job_id!r}")
        hit = summaries.get(job_id, tenant_id, updated_at)
        if hit is None:
            etag = etag_of(job_id, updated_at.isoformat())
            if matches(if_none_match, etag):
                return etag, None
            job = jobs.load_job(db, job_id, tenant_id)
            hit = etag_of(job_id, job.updated_at.isoformat()), \
                JobPublic.of(job).model_dump_json().encode()
            updated_at = job.updated_at
    summaries.put(job_id, tenant_id, updated_at, *hit, read_at=read_at, epoch=epoch)
    return hit if not matches(if_none_match, hit[0]) else (hit[0], None)


@router.get("/{job_id}", summary="A job: state, current stage, per-stage progress and timings.",
            response_model=JobPublic, responses={200: {"headers": ETAG_HEADER}, **NOT_MODIFIED})
async def get_job(job_id: IdPath, request: Request, key: PollKey,
                  if_none_match: IfNoneMatch = None) -> Response:
    # what dashboards poll: a known answer costs no thread hop and no database read
    summaries = _summaries(request)
    hit = summaries.fresh(job_id, key.tenant_id)
    if hit is not None:
        etag, body = hit[0], None if matches(if_none_match, hit[0]) else hit[1]
    else:
        try:
            etag, body = await run_in_threadpool(_job_answer, request.app.state.db, summaries,
                                                 job_id, key.tenant_id, if_none_match)
        except NotFound:
            await charge(request, key)
            raise
    await charge(request, key, NOT_MODIFIED_COST if body is None else 1.0)
    if body is None:
        return _not_modified(etag)
    return Response(body, media_type="application/json",
                    headers={"ETag": etag, "Cache-Control": CACHE_CONTROL})


@router.post("/{job_id}/cancel", summary="Cancel a queued or running job.",
             responses={409: {"model": ErrorPublic}})
def cancel_job(job_id: IdPath, db: DbDep, key: UploadKey) -> JobPublic:
    # the row is locked from the check to the commit: a worker cannot finish the job between
    # them (a cancel that comes too late answers 409, "the job is already succeeded")
    job = jobs.cancel_job(db, job_id, key.tenant_id)
    db.commit()
    return JobPublic.of(job)


@router.post("/{job_id}/retry", status_code=202, summary="Run a failed or cancelled job again "
             "from its first unfinished stage.", responses={409: {"model": ErrorPublic}})
def retry_job(job_id: IdPath, db: DbDep, celery: CeleryDep, key: UploadKey) -> JobPublic:
    job = jobs.load_job(db, job_id, key.tenant_id)
    if not jobs.reset_for_retry(job):
        raise HTTPException(status.HTTP_409_CONFLICT,
                            f"only failed or cancelled jobs can be retried (this one is "
                            f"{job.state})")
    db.commit()
    queue_job(db, celery, job, jobs.remaining_stages(job))
    return JobPublic.of(job)


@router.get("/{job_id}/events", summary="Job progress as server-sent events.",
            description="One `job` event (a JobPublic) at once and whenever the job changes; "
            "the stream ends after the job reaches a final state.",
            response_class=StreamingResponse,
            responses={200: {"content": {"text/event-stream": {
                "schema": {"type": "string", "description": "Server-sent events: per event "
                           "`event: job`, `id:` (the job's updated_at, Unix seconds) and "
                           "`data:` a JobPublic as JSON (#/components/schemas/JobPublic), "
                           "then a blank line; `: keepalive` comment lines between."},
                "example": "event: job\nid: 1766311200.0\ndata: {\"id\": \"9a41be07c2d35f18\", "
                           "\"state\": \"running\", \"...\": \"...\"}\n\n"}}}})
def job_events(job_id: IdPath, request: Request, db: DbDep, key: ReadKey) -> StreamingResponse:
    jobs.load_job(db, job_id, key.tenant_id)

    async def stream() -> AsyncIterator[str]:
        last, quiet_s = None, 0.0
        while not await request.is_disconnected():
            try:
                job = await run_in_threadpool(_job_public, request.app.state.db, job_id,
                                              key.tenant_id)
            except NotFound:  # deleted meanwhile
                return
            body = job.model_dump_json()
            if body != last:
                last, quiet_s = body, 0.0
                yield f"event: job\nid: {job.updated_at.timestamp()}\ndata: {body}\n\n"
            elif quiet_s >= EVENT_KEEPALIVE_S:  # a comment line keeps proxies and clients open
                quiet_s = 0.0
                yield ": keepalive\n\n"
            if job.state in FINAL_JOB_STATES:
                return
            await asyncio.sleep(EVENT_POLL_S)
            quiet_s += EVENT_POLL_S

    return StreamingResponse(stream(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})
