"""Tables of the job database: API keys, scan sessions, uploads, jobs, avatars.

Ids are random hex strings; times are timezone-aware UTC. Per-stage job state is one JSON
column ``stages``: ``{stage: {"state", "progress" (0..1), "message", "started_at",
"finished_at", "seconds", "stats"}}``.
"""

from __future__ import annotations

import secrets
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import JSON, BigInteger, DateTime, ForeignKey, Integer, String, Text
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column
from sqlalchemy.types import TypeDecorator

#: Job states; the last three are final.
JOB_STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL_JOB_STATES = frozenset({"succeeded", "failed", "cancelled"})
#: Session states, in order: created, a complete recording stored, validated and queued.
SESSION_STATES = ("open", "uploaded", "finalised")
SCOPES = ("upload", "read", "admin")


def new_id() -> str:
    return secrets.token_hex(8)


def new_upload_id() -> str:
    return secrets.token_hex(16)


def utcnow() -> datetime:
    return datetime.now(UTC)


class UTCDateTime(TypeDecorator):
    """A timezone-aware UTC time, also from SQLite (which stores no zone)."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_result_value(self, value: datetime | None, dialect) -> datetime | None:
        return value.replace(tzinfo=UTC) if value is not None and value.tzinfo is None else value


class Base(DeclarativeBase):
    type_annotation_map = {datetime: UTCDateTime, dict[str, Any]: JSON, list[str]: JSON}


class ApiKey(Base):
    """A key is ``dk_<id>_<secret>``; only the SHA-256 of the whole key is stored."""

    __tablename__ = "api_keys"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200))
    scopes: Mapped[str] = mapped_column(String(100))  # comma-separated subset of SCOPES
    key_hash: Mapped[str] = mapped_column(String(64))
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    revoked_at: Mapped[datetime | None] = mapped_column(default=None)

    @property
    def scope_set(self) -> frozenset[str]:
        return frozenset(s for s in self.scopes.split(",") if s)


class ScanSession(Base):
    """One person's recording on its way to an avatar."""

    __tablename__ = "scan_sessions"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    state: Mapped[str] = mapped_column(String(16), default="open", index=True)
    subject_sex: Mapped[str | None] = mapped_column(String(8), default=None)
    label: Mapped[str | None] = mapped_column(String(200), default=None)
    recording_key: Mapped[str | None] = mapped_column(String(300), default=None)
    recording_bytes: Mapped[int | None] = mapped_column(BigInteger, default=None)
    created_by: Mapped[str | None] = mapped_column(String(16), default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)


class Upload(Base):
    """A resumable (tus) upload of a session's recording; bytes live in a partial file."""

    __tablename__ = "uploads"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_upload_id)
    session_id: Mapped[str] = mapped_column(ForeignKey("scan_sessions.id"), index=True)
    length: Mapped[int] = mapped_column(BigInteger)
    offset: Mapped[int] = mapped_column(BigInteger, default=0)
    meta: Mapped[dict[str, Any]] = mapped_column(default=dict)
    completed_at: Mapped[datetime | None] = mapped_column(default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class Job(Base):
    """The reconstruction of one session: the stages of ``plan`` run in order on the workers."""

    __tablename__ = "jobs"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    session_id: Mapped[str] = mapped_column(ForeignKey("scan_sessions.id"), index=True)
    state: Mapped[str] = mapped_column(String(16), default="queued", index=True)
    plan: Mapped[list[str]] = mapped_column(default=list)  # its stages, in order
    current_stage: Mapped[str | None] = mapped_column(String(16), default=None)
    stages: Mapped[dict[str, Any]] = mapped_column(default=dict)
    error: Mapped[str | None] = mapped_column(Text, default=None)
    attempts: Mapped[int] = mapped_column(Integer, default=1)
    avatar_id: Mapped[str | None] = mapped_column(String(16), default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow, index=True)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(default=None)


class Avatar(Base):
    """A finished avatar: its GLB in storage, measurements and fit statistics."""

    __tablename__ = "avatars"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id"), unique=True)
    session_id: Mapped[str] = mapped_column(ForeignKey("scan_sessions.id"), index=True)
    glb_key: Mapped[str] = mapped_column(String(300))
    work_prefix: Mapped[str] = mapped_column(String(300))
    measurements: Mapped[dict[str, Any]] = mapped_column(default=dict)
    stats: Mapped[dict[str, Any]] = mapped_column(default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
