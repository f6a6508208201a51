"""Scan sessions: one tenant's sessions, a session's recording archive in storage (stored
whole or not at all, then validated) and finalising it into a job, whose plan goes as far as
the request asks within its tenant's ``max_stage`` (``plan_for``).

The archive kind is recognised from its first bytes (not its name) and kept as the key's
suffix: ``tenants/<tenant>/sessions/<id>/recording.tar|.tar.zst|.zip``. A finalised session's
recording no longer changes.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import cast

from sqlalchemy import CursorResult, select, update
from sqlalchemy.orm import Session

from delta_core.errors import DeltaError, RecordingError
from services.errors import Conflict, NotFound
from services.jobs import PIPELINE, plan_until
from services.models import Job, ScanSession, Tenant
from services.settings import ServiceSettings
from services.storage import ObjectStore, local_copy
from services.tenants import session_prefix

_MAGIC = ((b"PK\x03\x04", ".zip"), (b"\x28\xb5\x2f\xfd", ".tar.zst"))


def load_session(db: Session, session_id: str, tenant_id: str) -> ScanSession:
    """The session of ``tenant_id``; ``NotFound`` when missing or another tenant's (the same
    answer)."""
    session = db.scalar(select(ScanSession).where(ScanSession.id == session_id,
                                                  ScanSession.tenant_id == tenant_id))
    if session is None:
        raise NotFound(f"no scan session {session_id!r}")
    return session


def check_open(session: ScanSession) -> None:
    """``Conflict`` when ``session`` is finalised: its recording can no longer change."""
    if session.state == "finalised":
        raise Conflict("the session is finalised; its recording can no longer change")


def archive_suffix(path: Path) -> str:
    """``.zip``, ``.tar.zst`` or ``.tar`` from the file's first bytes; RecordingError else."""
    with path.open("rb") as f:
        head = f.read(512)
    for magic, suffix in _MAGIC:
        if head.startswith(magic):
            return suffix
    if head[257:262] == b"ustar":
        return ".tar"
    raise RecordingError("the upload is not a recording archive (.tar, .tar.zst or .zip)")


def spool_dir(settings: ServiceSettings) -> Path:
    """The gateway's folder for bytes still arriving (partial uploads)."""
    path = settings.data_dir / "uploads"
    path.mkdir(parents=True, exist_ok=True)
    return path


def store_recording(store: ObjectStore, session: ScanSession, src: Path) -> None:
    """Put the complete file ``src`` in storage as ``session``'s recording, replacing the old."""
    key = f"{session_prefix(session.tenant_id, session.id)}/recording{archive_suffix(src)}"
    with src.open("rb") as f:
        size = store.put_file(key, f)
    old = session.recording_key
    session.recording_key, session.recording_bytes, session.state = key, size, "uploaded"
    session.error = None
    if old and old != key:
        store.delete(old)


def refuse_recording(db: Session, session: ScanSession, reason: str) -> None:
    """Note on ``session`` why an upload was refused before it was stored (a previous
    recording stays); committed."""
    session.error = reason
    db.commit()


def reject_recording(db: Session, store: ObjectStore, session: ScanSession, key: str,
                     version: str | None, reason: str) -> bool:
    """The stored recording ``key`` of ``session`` failed validation: delete it and mark the
    session ``rejected`` with ``reason``; committed. Only if it is still the recording that
    was validated (``version``, ``ObjectStore.version``, read before validating) and still
    the session's: a newer one uploaded meanwhile (under the same key) is left alone and
    False returned."""
    db.rollback()  # read the session afresh: a concurrent upload may have committed
    if store.version(key) != version:
        return False
    claimed = cast(CursorResult, db.execute(update(ScanSession).where(
        ScanSession.id == session.id, ScanSession.state == "uploaded",
        ScanSession.recording_key == key).values(
        recording_key=None, recording_bytes=None, state="rejected", error=reason)))
    if claimed.rowcount != 1:
        db.rollback()
        return False
    store.delete(key)
    db.commit()
    return True


def validate_stored(store: ObjectStore, key: str) -> int:
    """Open and check the stored recording ``key``; returns its frame count."""
    from delta_core.io.recording import open_recording, validate_recording

    with tempfile.TemporaryDirectory(prefix="delta-validate-") as tmp:
        archive = local_copy(store, key, Path(tmp))
        with open_recording(archive, workdir=Path(tmp)) as rec:
            validate_recording(rec)
            return len(rec)


class StageNotAllowed(DeltaError):
    """A new job asked for a stage beyond its tenant's maximum (``Tenant.max_stage``)."""


def plan_for(tenant: Tenant, asked: str | None, default: str) -> list[str]:
    """The plan of a new job of ``tenant`` (``plan_until``): up to the stage ``asked``, or with
    none asked up to ``default`` capped at the tenant's ``max_stage``; ``StageNotAllowed``
    when ``asked`` goes beyond ``max_stage``."""
    maximum = tenant.max_stage
    if maximum is None:
        return plan_until(asked or default)
    if asked is None:
        return plan_until(min(default, maximum, key=PIPELINE.index))
    if PIPELINE.index(asked) > PIPELINE.index(maximum):
        raise StageNotAllowed(f"this tenant's jobs may run up to {maximum}; asked for {asked}")
    return plan_until(asked)


def finalise_session(db: Session, store: ObjectStore, session: ScanSession, plan: list[str]) -> Job:
    """Validate the session's stored recording, mark the session finalised and add its job
    (running ``plan``, not yet queued); ``Conflict`` when it is finalised already, has no
    complete recording, or changed meanwhile (a concurrent request)."""
    if session.state == "finalised":
        job_id = db.scalar(select(Job.id).where(Job.session_id == session.id))
        raise Conflict(f"the session is already finalised (job {job_id})")
    if session.state == "rejected":
        raise Conflict(f"the recording was rejected ({session.error}); upload another")
    if session.state != "uploaded" or not session.recording_key:
        raise Conflict("no complete recording uploaded yet")
    key = session.recording_key
    version = store.version(key)
    try:
        validate_stored(store, key)
    except RecordingError as exc:
        if not reject_recording(db, store, session, key, version, str(exc)):
            raise Conflict("a newer recording was uploaded while this one was validated "
                           f"(which failed: {exc}); finalise again") from None
        raise
    claimed = cast(CursorResult, db.execute(update(ScanSession).where(
        ScanSession.id == session.id, ScanSession.state == "uploaded",
        ScanSession.recording_key == session.recording_key).values(state="finalised")))
    if claimed.rowcount != 1:  # finalised or re-uploaded by a concurrent request meanwhile
        db.rollback()
        raise Conflict("the session changed while its recording was validated; try again")
    job = Job(session_id=session.id, tenant_id=session.tenant_id, stages={}, plan=plan)
    db.add(job)
    db.flush()
    return job
