"""``/v1/jobs``: status, list with filters and pagination, cancel, retry, live events (SSE);
only the caller's tenant's jobs.

Polling is cheap: ``GET /v1/jobs/{id}`` and ``GET /v1/jobs`` send an ``ETag``, and a request
whose ``If-None-Match`` holds it is answered 304 without a body. A job's tag is made from its
``updated_at`` (every change of a job sets it), read alone by primary key; its JSON is kept per
job in this process (``JobSummaries``) until the job changes. A list's tag is made from the
query, the count and the newest ``updated_at`` of the jobs it filters, one aggregate query.
"""

from __future__ import annotations

import asyncio
import hashlib
import threading
from collections.abc import AsyncIterator
from datetime import datetime
from typing import Annotated, Literal

from fastapi import APIRouter, Header, HTTPException, Query, Request, Response, status
from fastapi.responses import StreamingResponse
from sqlalchemy import func, select
from starlette.concurrency import run_in_threadpool

from services import jobs
from services.api.deps import CeleryDep, DbDep, ReadKey, UploadKey
from services.api.schemas import MAX_OFFSET, ErrorPublic, IdPath, JobList, JobPublic, Text
from services.errors import NotFound
from services.models import FINAL_JOB_STATES, Job
from services.queue import queue_job

router = APIRouter(prefix="/v1/jobs", tags=["jobs"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})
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
    """Each job's JSON as last answered, by job id, with the ``updated_at`` it was made from;
    at most ``size`` jobs (all dropped when full)."""

    def __init__(self, size: int = 10_000):
        self.size = size
        self._jobs: dict[str, tuple[str, datetime, str, bytes]] = {}
        self._lock = threading.Lock()

    def get(self, job_id: str, tenant_id: str, updated_at: datetime) -> tuple[str, bytes] | None:
        hit = self._jobs.get(job_id)
        if hit is None or hit[0] != tenant_id or hit[1] != updated_at:
            return None
        return hit[2], hit[3]

    def put(self, job_id: str, tenant_id: str, updated_at: datetime, etag: str,
            body: bytes) -> None:
        with self._lock:
            if len(self._jobs) >= self.size:
                self._jobs.clear()
            self._jobs[job_id] = (tenant_id, updated_at, etag, body)


def _summaries(request: Request) -> JobSummaries:
    app = request.app
    if not hasattr(app.state, "job_summaries"):
        app.state.job_summaries = JobSummaries()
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
                if_none_match: str | None) -> Response:
    """The job's JSON, or 304; one read of ``updated_at`` when the job has not changed."""
    with factory() as db:
        updated_at = db.scalar(select(Job.updated_at).where(Job.id == job_id,
                                                            Job.tenant_id == tenant_id))
        if updated_at is None:
            raise NotFound(f"no job {job_id!r}")
        etag = etag_of(job_id, updated_at.isoformat())
        if matches(if_none_match, etag):
            return _not_modified(etag)
        hit = summaries.get(job_id, tenant_id, updated_at)
        if hit is None:
            job = jobs.load_job(db, job_id, tenant_id)
            etag = etag_of(job_id, job.updated_at.isoformat())
            hit = etag, JobPublic.of(job).model_dump_json().encode()
            summaries.put(job_id, tenant_id, job.updated_at, *hit)
    return Response(hit[1], media_type="application/json",
                    headers={"ETag": hit[0], "Cache-Control": CACHE_CONTROL})


@router.get("/{job_id}", summary="A job: state, current stage, per-stage progress and timings.",
            response_model=JobPublic, responses={200: {"headers": ETAG_HEADER}, **NOT_MODIFIED})
async def get_job(job_id: IdPath, request: Request, key: ReadKey,
                  if_none_match: IfNoneMatch = None) -> Response:
    # async with one thread hop for the read: this is what dashboards poll
    return await run_in_threadpool(_job_answer, request.app.state.db, _summaries(request),
                                   job_id, key.tenant_id, if_none_match)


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
            responses={200: {"content": {"text/event-stream": {}}}})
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
