"""Deleting personal data: a session (recording, jobs, stage outputs, avatars, exports, partial
uploads, the webhook events and outbox messages about its jobs), an avatar (and those events),
a session's raw recording, or a whole tenant (its webhook endpoints too).

Objects go first, rows after (in the caller's transaction): when storage fails midway the rows
are still there and the deletion can be asked for again. A job still queued or running is
cancelled with its rows; its worker stops at its next progress report.
"""

from __future__ import annotations

from pathlib import Path

from sqlalchemy import delete, select, update
from sqlalchemy.orm import Session

from services import audit, jobs, outbox, webhooks
from services.models import (
    ApiKey,
    Avatar,
    Job,
    ScanSession,
    StagePart,
    Tenant,
    Upload,
    utcnow,
)
from services.storage import ObjectStore
from services.tenants import job_prefix, session_prefix, tenant_prefix


def _delete_job_objects(store: ObjectStore, job: Job) -> int:
    """The job's folder, and its work folder as laid out before tenants (``jobs/<id>``)."""
    return (store.delete_prefix(job_prefix(job.tenant_id, job.id))
            + store.delete_prefix(f"jobs/{job.id}"))


def delete_avatar(db: Session, store: ObjectStore, avatar: Avatar, key: ApiKey | None = None,
                  reason: str = "request") -> int:
    """Remove the avatar's files with its job's whole work folder (the fitted body, exports)
    and its row; the job stays, without an avatar. Returns the objects removed."""
    removed = store.delete_prefix(job_prefix(avatar.tenant_id, avatar.job_id))
    if not avatar.work_prefix.startswith(f"{job_prefix(avatar.tenant_id, avatar.job_id)}/"):
        removed += store.delete_prefix(avatar.work_prefix)  # laid out before tenants
    db.execute(update(Job).where(Job.id == avatar.job_id).values(avatar_id=None))
    webhooks.forget_job(db, avatar.job_id)
    audit.record(db, avatar.tenant_id, key, "avatar.delete", "avatar", avatar.id,
                 session_id=avatar.session_id, objects=removed, reason=reason)
    db.delete(avatar)
    return removed


def delete_recording(db: Session, store: ObjectStore, session: ScanSession,
                     key: ApiKey | None = None, reason: str = "request") -> int:
    """Remove a session's raw recording; the session, its jobs and avatars stay."""
    removed = store.delete_prefix(session_prefix(session.tenant_id, session.id))
    if session.recording_key and store.delete(session.recording_key):
        removed += 1  # laid out before tenants
    session.recording_key, session.recording_bytes = None, None
    session.recording_deleted_at = utcnow()
    audit.record(db, session.tenant_id, key, "recording.delete", "session", session.id,
                 objects=removed, reason=reason)
    return removed


def delete_session(db: Session, store: ObjectStore, session: ScanSession, spool: Path,
                   key: ApiKey | None = None, reason: str = "request") -> int:
    """Remove everything that came from ``session`` and its rows; ``spool`` is the gateway's
    folder of partial uploads. Returns the objects removed."""
    removed = 0
    for job in db.scalars(select(Job).where(Job.session_id == session.id)):
        jobs.cancel(job)
        for avatar in db.scalars(select(Avatar).where(Avatar.job_id == job.id)):
            removed += delete_avatar(db, store, avatar, key, reason)
        removed += _delete_job_objects(store, job)
    for upload in db.scalars(select(Upload).where(Upload.session_id == session.id)):
        (spool / f"{upload.id}.part").unlink(missing_ok=True)
        db.delete(upload)
    removed += delete_recording(db, store, session, key, reason)
    db.flush()
    for job in db.scalars(select(Job).where(Job.session_id == session.id)):
        db.execute(delete(StagePart).where(StagePart.job_id == job.id))
        webhooks.forget_job(db, job.id)
        outbox.forget_job(db, job.id)
        db.delete(job)
    audit.record(db, session.tenant_id, key, "session.delete", "session", session.id,
                 objects=removed, reason=reason)
    db.delete(session)
    db.flush()
    return removed


def purge_tenant(db: Session, store: ObjectStore, tenant: Tenant, spool: Path,
                 key: ApiKey | None = None) -> int:
    """Offboarding: delete every session of ``tenant`` (as :func:`delete_session`) and every
    object under its prefix, revoke its keys and disable it. Returns the objects removed."""
    now = utcnow()
    if tenant.disabled_at is None:
        tenant.disabled_at = now
    db.execute(update(ApiKey).where(ApiKey.tenant_id == tenant.id,
                                    ApiKey.revoked_at.is_(None)).values(revoked_at=now))
    db.flush()
    removed = 0
    for session in list(db.scalars(select(ScanSession)
                                   .where(ScanSession.tenant_id == tenant.id))):
        removed += delete_session(db, store, session, spool, key, reason="tenant purge")
    removed += store.delete_prefix(tenant_prefix(tenant.id))
    webhooks.forget_tenant(db, tenant.id)
    audit.record(db, tenant.id, key, "tenant.purge", "tenant", tenant.id, objects=removed)
    return removed
