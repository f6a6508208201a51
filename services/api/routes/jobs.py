"""``/v1/jobs``: status, list with filters and pagination, cancel, retry, live events (SSE);
only the caller's tenant's jobs."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from typing import Annotated, Literal

from fastapi import APIRouter, HTTPException, Query, Request, status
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


@router.get("", summary="Jobs, newest first, filtered and paginated.")
def list_jobs(db: DbDep, key: ReadKey,
              state: Annotated[JobState | None, Query(description="Only jobs in this state.")]
              = None,
              session_id: Annotated[Text | None, Query(description="Only this session's.")] = None,
              limit: Annotated[int, Query(ge=1, le=200)] = 50,
              offset: Annotated[int, Query(ge=0, le=MAX_OFFSET)] = 0) -> JobList:
    where = [Job.tenant_id == key.tenant_id]
    if state:
        where.append(Job.state == state)
    if session_id:
        where.append(Job.session_id == session_id)
    total = db.scalar(select(func.count()).select_from(Job).where(*where)) or 0
    rows = db.scalars(select(Job).where(*where).order_by(Job.created_at.desc(), Job.id)
                      .limit(limit).offset(offset))
    return JobList(items=[JobPublic.of(j) for j in rows], total=total, limit=limit,
                   offset=offset)


def _job_public(factory, job_id: str, tenant_id: str) -> JobPublic:
    with factory() as db:
        return JobPublic.of(jobs.load_job(db, job_id, tenant_id))


@router.get("/{job_id}", summary="A job: state, current stage, per-stage progress and timings.")
async def get_job(job_id: IdPath, request: Request, key: ReadKey) -> JobPublic:
    # async with one thread hop for the read: this is what dashboards poll
    return await run_in_threadpool(_job_public, request.app.state.db, job_id, key.tenant_id)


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
