"""``/v1/sessions``: create a scan session, upload its recording in one request, finalise it,
delete it with everything that came from it. Only the caller's tenant's sessions exist here.

Finalise records the job and its outbox message in one transaction, then sends it; as the
gateway starts it sends what the outbox still holds (``sweep_at_start``)."""

from __future__ import annotations

import logging
import tempfile
import threading
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, FastAPI, HTTPException, Query, Request, Response, status
from sqlalchemy import func, select
from starlette.concurrency import run_in_threadpool
from starlette.requests import ClientDisconnect

from delta_core.errors import RecordingError
from services import audit, outbox
from services.api.deps import (
    AdminKey,
    CeleryDep,
    DbDep,
    ReadKey,
    SettingsDep,
    StorageDep,
    UploadKey,
)
from services.api.schemas import (
    MAX_OFFSET,
    ErrorPublic,
    IdPath,
    JobCreate,
    JobPublic,
    SessionCreate,
    SessionList,
    SessionPublic,
    SessionState,
    Text,
)
from services.deletion import delete_session as delete_session_data
from services.models import ScanSession, Tenant
from services.queue import send_queued, sweep_outbox
from services.sessions import (
    StageNotAllowed,
    check_open,
    finalise_session,
    load_session,
    plan_for,
    refuse_recording,
    spool_dir,
    store_recording,
)

log = logging.getLogger(__name__)


def sweep_at_start(app: FastAPI) -> dict[str, int] | None:
    """Send what the outbox holds unsent (a gateway that stopped between a finalise's commit
    and its send, or a broker that was down): None when the database or broker is not
    reachable now (beat's ``delta.outbox`` tries again)."""
    try:
        return sweep_outbox(app.state.db, app.state.celery)
    except Exception as exc:  # any driver or transport error: the next sweep
        log.warning("outbox sweep at start failed: %s", exc)
        return None


@asynccontextmanager
async def _lifespan(app: FastAPI) -> AsyncIterator[None]:
    """As the gateway starts: ``sweep_at_start`` in a thread (it never delays serving)."""
    threading.Thread(target=sweep_at_start, args=(app,), name="outbox-sweep",
                     daemon=True).start()
    yield


router = APIRouter(prefix="/v1/sessions", tags=["sessions"], lifespan=_lifespan,
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})


@router.post("", status_code=201, summary="Create a scan session.")
def create_session(body: SessionCreate, db: DbDep, key: UploadKey) -> SessionPublic:
    session = ScanSession(subject_sex=body.subject_sex, label=body.label, created_by=key.id,
                          tenant_id=key.tenant_id)
    db.add(session)
    db.flush()
    audit.record(db, key.tenant_id, key, "session.create", "session", session.id)
    db.commit()
    return SessionPublic.model_validate(session)


@router.get("", summary="This tenant's scan sessions, newest first, filtered and "
            "paginated.")
def list_sessions(db: DbDep, key: ReadKey,
                  state: Annotated[SessionState | None, Query(
                      description="Only sessions in this state.")] = None,
                  label: Annotated[Text | None, Query(
                      max_length=200, description="Only sessions with this label.")] = None,
                  limit: Annotated[int, Query(ge=1, le=200)] = 50,
                  offset: Annotated[int, Query(ge=0, le=MAX_OFFSET)] = 0) -> SessionList:
    where = [ScanSession.tenant_id == key.tenant_id]
    if state:
        where.append(ScanSession.state == state)
    if label is not None:
        where.append(ScanSession.label == label)
    total = db.scalar(select(func.count()).select_from(ScanSession).where(*where))
    rows = db.scalars(select(ScanSession).where(*where)
                      .order_by(ScanSession.created_at.desc(), ScanSession.id)
                      .limit(limit).offset(offset))
    return SessionList(items=[SessionPublic.model_validate(r) for r in rows],
                       total=total or 0, limit=limit, offset=offset)


@router.get("/{session_id}", summary="A scan session.")
def get_session(session_id: IdPath, db: DbDep, key: ReadKey) -> SessionPublic:
    return SessionPublic.model_validate(load_session(db, session_id, key.tenant_id))


@router.delete("/{session_id}", status_code=204,
               summary="Delete a session and everything that came from it.",
               description="Removes the recording, partial uploads, every job's stage outputs, "
               "avatars and exports from storage, then the rows; answers when that is done. "
               "Presigned URLs issued before answer 404 from then on (their objects are gone) "
               "and expire after DELTA_DOWNLOAD_TTL_S anyway.")
def delete_session(session_id: IdPath, db: DbDep, store: StorageDep, settings: SettingsDep,
                   key: AdminKey) -> Response:
    session = load_session(db, session_id, key.tenant_id)
    delete_session_data(db, store, session, spool_dir(settings), key)
    db.commit()
    return Response(status_code=204)


@router.put("/{session_id}/recording", summary="Upload a small recording in one request.",
            description="The body is the archive (.tar, .tar.zst or .zip). For large files or "
            "unreliable networks use the resumable tus endpoint `/v1/uploads/`.",
            responses={409: {"model": ErrorPublic}, 413: {"model": ErrorPublic},
                       422: {"model": ErrorPublic}},
            openapi_extra={"requestBody": {"required": True, "content": {
                "application/octet-stream": {"schema": {
                    "type": "string", "format": "binary", "minLength": 1,
                    "description": "The recording archive's bytes."}}}}})
async def put_recording(session_id: IdPath, request: Request, db: DbDep, store: StorageDep,
                        settings: SettingsDep, key: UploadKey) -> SessionPublic:
    session = load_session(db, session_id, key.tenant_id)
    check_open(session)
    limit = settings.max_upload_mb << 20
    declared = request.headers.get("content-length")
    if declared is not None and int(declared) > limit:
        raise HTTPException(status.HTTP_413_CONTENT_TOO_LARGE,
                            f"the recording is larger than {settings.max_upload_mb} MiB")
    with tempfile.TemporaryDirectory(prefix="delta-put-", dir=spool_dir(settings)) as tmp:
        part = Path(tmp) / "recording"
        received = 0
        try:
            with part.open("wb") as f:
                async for chunk in request.stream():
                    received += len(chunk)
                    if received > limit:
                        raise HTTPException(status.HTTP_413_CONTENT_TOO_LARGE,
                                            f"the recording is larger than "
                                            f"{settings.max_upload_mb} MiB")
                    f.write(chunk)
        except ClientDisconnect:
            raise HTTPException(status.HTTP_400_BAD_REQUEST,
                                "the upload was interrupted; nothing was stored") from None
        if declared is not None and received != int(declared):
            raise HTTPException(status.HTTP_400_BAD_REQUEST, f"the body has {received} bytes, "
                                f"Content-Length said {declared}; nothing was stored")
        if received == 0:
            raise HTTPException(status.HTTP_400_BAD_REQUEST, "the body is empty")
        try:
            await run_in_threadpool(store_recording, store, session, part)
        except RecordingError as exc:
            await run_in_threadpool(refuse_recording, db, session, str(exc))
            raise
    audit.record(db, key.tenant_id, key, "recording.upload", "session", session.id,
                 bytes=session.recording_bytes)
    db.commit()
    return SessionPublic.model_validate(session)


@router.post("/{session_id}/finalise", status_code=202,
             summary="Validate the uploaded recording and queue its reconstruction.",
             description="The body (optional) says how far the job goes: `{\"until\": "
             "\"stage2\"}` runs stages 1 and 2, then the export. Without one, the deployment's "
             "default (DELTA_UNTIL_STAGE) capped at the tenant's `max_stage`. A stage beyond "
             "the tenant's `max_stage` answers 403 and the session stays as it was. The job is "
             "recorded before it is sent to the queue: while the broker is unreachable the "
             "answer is still 202 with the job `queued`, and it starts once the broker is back.",
             responses={409: {"model": ErrorPublic}, 422: {"model": ErrorPublic},
                        503: {"model": ErrorPublic}})
def finalise(session_id: IdPath, db: DbDep, store: StorageDep, celery: CeleryDep,
             settings: SettingsDep, key: UploadKey, body: JobCreate | None = None
             ) -> JobPublic:
    session = load_session(db, session_id, key.tenant_id)
    asked = body.until if body is not None else None
    try:
        plan = plan_for(db.get_one(Tenant, key.tenant_id), asked, settings.until_stage)
    except StageNotAllowed as exc:
        raise HTTPException(status.HTTP_403_FORBIDDEN, str(exc)) from None
    job = finalise_session(db, store, session, plan)
    audit.record(db, key.tenant_id, key, "job.create", "job", job.id, session_id=session.id,
                 plan=job.plan)
    message = outbox.add(db, job.id, job.plan)  # committed with the job: never lost
    db.commit()
    send_queued(db, celery, message.id, job.id, job.plan)  # or later, by the sweeper
    return JobPublic.of(job)
