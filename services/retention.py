"""Retention: per tenant, raw recordings and (separately) avatars older than the tenant's
number of days are deleted. The Celery beat task ``delta.retention`` runs :func:`apply_retention`
with the current time; tests give it any time.

A recording's age counts from its session's creation, an avatar's from its own; a recording
whose job is still queued or running is kept until the job ends. The task also removes orphans
(:func:`sweep_orphans`): objects under ``tenants/<t>/sessions/<id>/`` or
``tenants/<t>/jobs/<id>/`` whose row is gone (what a worker uploaded while its session was
being deleted).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime, timedelta

from sqlalchemy import select
from sqlalchemy.orm import Session, sessionmaker

from services.deletion import delete_avatar, delete_recording
from services.models import FINAL_JOB_STATES, Avatar, Job, ScanSession, Tenant
from services.storage import ObjectStore
from services.tenants import job_prefix, session_prefix


@dataclass(frozen=True)
class RetentionReport:
    """What one run removed: session ids whose recording went, avatar ids, the objects of
    both."""

    recordings: list[str] = field(default_factory=list)
    avatars: list[str] = field(default_factory=list)
    objects: int = 0


def apply_retention(db: Session, store: ObjectStore, now: datetime) -> RetentionReport:
    """Delete what is past its tenant's retention at ``now`` (timezone-aware UTC)."""
    recordings: list[str] = []
    avatars: list[str] = []
    objects = 0
    for tenant in db.scalars(select(Tenant).order_by(Tenant.id)):
        if tenant.recording_retention_days:
            cutoff = now - timedelta(days=tenant.recording_retention_days)
            busy = select(Job.session_id).where(Job.state.not_in(FINAL_JOB_STATES))
            for session in db.scalars(select(ScanSession).where(
                    ScanSession.tenant_id == tenant.id, ScanSession.recording_key.is_not(None),
                    ScanSession.created_at < cutoff, ScanSession.id.not_in(busy))):
                objects += delete_recording(db, store, session, reason="retention")
                recordings.append(session.id)
        if tenant.avatar_retention_days:
            cutoff = now - timedelta(days=tenant.avatar_retention_days)
            for avatar in list(db.scalars(select(Avatar).where(
                    Avatar.tenant_id == tenant.id, Avatar.created_at < cutoff))):
                objects += delete_avatar(db, store, avatar, reason="retention")
                avatars.append(avatar.id)
    db.flush()
    return RetentionReport(recordings, avatars, objects)


def sweep_orphans(factory: sessionmaker[Session], store: ObjectStore) -> int:
    """Delete the folders of sessions and jobs that have no row; returns the objects removed.

    Rows are committed before their objects are written, and the rows are read in a database
    session begun after the listing, so a folder still being made is never taken for one."""
    folders: set[tuple[str, str, str]] = set()
    for key in store.list("tenants"):
        parts = key.split("/")
        if len(parts) > 4 and parts[2] in ("sessions", "jobs"):
            folders.add((parts[1], parts[2], parts[3]))
    removed = 0
    with factory() as db:
        orphans = [(tenant, kind, object_id) for tenant, kind, object_id in sorted(folders)
                   if db.get(ScanSession if kind == "sessions" else Job, object_id) is None]
    for tenant, kind, object_id in orphans:
        prefix = session_prefix if kind == "sessions" else job_prefix
        removed += store.delete_prefix(prefix(tenant, object_id))
    return removed
