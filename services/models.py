"""Tables of the job database: tenants, API keys, scan sessions, uploads, jobs and the parts
of their stages, the outbox of messages to the broker, avatars, the audit log, and webhook
endpoints with their events, deliveries and attempts.

Every key and every row made through it belongs to one tenant (``tenant_id``); the gateway
filters every read by it. Ids are random hex strings (tenant ids are chosen slugs); times are
timezone-aware UTC. Per-stage job state is one JSON
column ``stages``: ``{stage: {"state", "progress" (0..1), "message", "started_at",
"finished_at", "seconds", "stats"}}``.
"""

from __future__ import annotations

import secrets
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import (
    JSON,
    BigInteger,
    Boolean,
    DateTime,
    Float,
    ForeignKey,
    Integer,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column
from sqlalchemy.types import TypeDecorator

#: Job states; the last three are final.
JOB_STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL_JOB_STATES = frozenset({"succeeded", "failed", "cancelled"})
#: Session states, in order: created, a complete recording stored, validated and queued;
#: ``rejected``: the stored recording failed validation and was deleted (``error`` says why;
#: another one may be uploaded).
SESSION_STATES = ("open", "uploaded", "finalised", "rejected")
#: Scopes of a key within its tenant (``admin`` holds the other two); ``operator`` manages
#: tenants and grants nothing inside one.
SCOPES = ("upload", "read", "admin", "operator")
#: The tenant of keys made without naming one (the embedded default).
DEFAULT_TENANT = "default"


def new_id() -> str:
    return secrets.token_hex(8)


def new_upload_id() -> str:
    return secrets.token_hex(16)


def utcnow() -> datetime:
    return datetime.now(UTC)


class UTCDateTime(TypeDecorator):
    """A timezone-aware time whose tzinfo is always ``datetime.UTC``: naive values (SQLite
    stores no zone) are taken as UTC, aware ones (psycopg's own zone objects) converted."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect) -> datetime | None:
        return _as_utc(value)

    def process_result_value(self, value: datetime | None, dialect) -> datetime | None:
        return _as_utc(value)


def _as_utc(value: datetime | None) -> datetime | None:
    if value is None:
        return None
    if value.tzinfo is None:
        return value.replace(tzinfo=UTC)
    return value.astimezone(UTC)


class Base(DeclarativeBase):
    type_annotation_map = {datetime: UTCDateTime, dict[str, Any]: JSON, list[str]: JSON}


class Tenant(Base):
    """An organisation (a shop, clinic, gym): owns keys and data, and its privacy settings.

    Retention: recordings / avatars older than that many days are deleted (None: kept).
    ``anonymise_faces``: downloads blur the face unless a request says otherwise.
    ``max_stage``: the last reconstruction stage its jobs may run (None: any); set by the
    operator, not by the tenant's admin."""

    __tablename__ = "tenants"
    id: Mapped[str] = mapped_column(String(40), primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    recording_retention_days: Mapped[int | None] = mapped_column(Integer, default=None)
    avatar_retention_days: Mapped[int | None] = mapped_column(Integer, default=None)
    anonymise_faces: Mapped[bool] = mapped_column(Boolean, default=False)
    max_stage: Mapped[str | None] = mapped_column(String(8), default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    disabled_at: Mapped[datetime | None] = mapped_column(default=None)


class ApiKey(Base):
    """A key is ``dk_<id>_<secret>``; only the SHA-256 of the whole key is stored."""

    __tablename__ = "api_keys"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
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
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    state: Mapped[str] = mapped_column(String(16), default="open", index=True)
    subject_sex: Mapped[str | None] = mapped_column(String(8), default=None)
    label: Mapped[str | None] = mapped_column(String(200), default=None)
    recording_key: Mapped[str | None] = mapped_column(String(300), default=None)
    recording_bytes: Mapped[int | None] = mapped_column(BigInteger, default=None)
    recording_deleted_at: Mapped[datetime | None] = mapped_column(default=None)
    #: Why the last recording uploaded was refused or rejected (None once one is stored).
    error: Mapped[str | None] = mapped_column(Text, default=None)
    created_by: Mapped[str | None] = mapped_column(String(16), default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)


class Upload(Base):
    """A resumable (tus) upload of a session's recording; bytes live in a partial file."""

    __tablename__ = "uploads"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_upload_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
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
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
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


class StagePart(Base):
    """A finished step of a stage that runs in parts on several workers (stage 2: per round
    from 0, ``part`` 0..n−1 the per-frame steps, ``MERGE_PART`` the step over all frames;
    round −1 the preparation), and which worker ran it. One row per step: a step delivered
    twice adds nothing."""

    __tablename__ = "stage_parts"
    job_id: Mapped[str] = mapped_column(String(16), primary_key=True)
    stage: Mapped[str] = mapped_column(String(16), primary_key=True)
    round: Mapped[int] = mapped_column(Integer, primary_key=True)
    part: Mapped[int] = mapped_column(Integer, primary_key=True)
    worker: Mapped[str] = mapped_column(String(200), default="")
    seconds: Mapped[float] = mapped_column(Float, default=0.0)
    finished_at: Mapped[datetime] = mapped_column(default=utcnow)


#: ``StagePart.part`` of a round's step over all frames.
MERGE_PART = -1


class OutboxMessage(Base):
    """A message to be sent to the broker (the transactional outbox): a job's stages, or
    (``task`` set, ``stages`` empty) one task message of the job, ``task`` with ``args`` to
    ``queue`` (stage 2's parts and merges). Added in the same transaction as the job (or its
    retry, or the step that sends it), sent after the commit and marked ``sent_at``; one
    that could not be sent (the broker was down) stays unsent and the sweeper sends it later
    (``services.queue.sweep_outbox``). ``claimed_until``: the sender that holds it until then
    (a compare-and-set, so two senders never send one message at once)."""

    __tablename__ = "outbox"
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    job_id: Mapped[str] = mapped_column(String(16), index=True)
    stages: Mapped[list[str]] = mapped_column(default=list)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    claimed_until: Mapped[datetime | None] = mapped_column(default=None)
    sent_at: Mapped[datetime | None] = mapped_column(default=None, index=True)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    #: Why the last try to send it failed (None once sent).
    error: Mapped[str | None] = mapped_column(Text, default=None)
    #: A task message: the task's name, its arguments and its queue (None: ``stages``).
    task: Mapped[str | None] = mapped_column(String(64), default=None)
    args: Mapped[list[Any] | None] = mapped_column(JSON, default=None)
    queue: Mapped[str | None] = mapped_column(String(16), default=None)


class Avatar(Base):
    """A finished avatar: its GLB in storage, measurements and fit statistics."""

    __tablename__ = "avatars"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id"), unique=True)
    session_id: Mapped[str] = mapped_column(ForeignKey("scan_sessions.id"), index=True)
    glb_key: Mapped[str] = mapped_column(String(300))
    work_prefix: Mapped[str] = mapped_column(String(300))
    measurements: Mapped[dict[str, Any]] = mapped_column(default=dict)
    stats: Mapped[dict[str, Any]] = mapped_column(default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class AuditEvent(Base):
    """Who (key id, tenant) did what (``action`` on ``object_kind`` ``object_id``) and when.

    ``key_id`` is None for what the service did by itself (retention) or the command line."""

    __tablename__ = "audit_events"
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    tenant_id: Mapped[str] = mapped_column(String(40), index=True)
    key_id: Mapped[str | None] = mapped_column(String(16), default=None)
    action: Mapped[str] = mapped_column(String(40), index=True)
    object_kind: Mapped[str] = mapped_column(String(20))
    object_id: Mapped[str] = mapped_column(String(40))
    detail: Mapped[dict[str, Any]] = mapped_column(default=dict)
    at: Mapped[datetime] = mapped_column(default=utcnow, index=True)


class WebhookEndpoint(Base):
    """A URL a tenant's events are POSTed to (``services.webhooks``): the event types it
    wants, and its signing secret, stored as it is (the worker signs with it; shown to the
    tenant only at creation). ``deleted_at``: no longer sent to; its log is kept."""

    __tablename__ = "webhook_endpoints"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    url: Mapped[str] = mapped_column(Text)
    description: Mapped[str | None] = mapped_column(String(200), default=None)
    events: Mapped[list[str]] = mapped_column(default=list)
    secret: Mapped[str] = mapped_column(String(100))
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    deleted_at: Mapped[datetime | None] = mapped_column(default=None)


class WebhookEvent(Base):
    """Something that happened to a tenant's job (``type``), as sent: ``payload`` is the
    body, ``{"id", "type", "created_at", "data"}``."""

    __tablename__ = "webhook_events"
    id: Mapped[str] = mapped_column(String(40), primary_key=True)
    tenant_id: Mapped[str] = mapped_column(String(40), index=True)
    type: Mapped[str] = mapped_column(String(40))
    job_id: Mapped[str | None] = mapped_column(String(16), default=None, index=True)
    payload: Mapped[dict[str, Any]] = mapped_column(default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class WebhookDelivery(Base):
    """One event to one endpoint: ``state`` pending (``next_attempt_at``: when it is tried
    next), succeeded, failed (every attempt failed) or cancelled (the endpoint was deleted);
    ``claimed_until``: the worker attempting it holds it until then."""

    __tablename__ = "webhook_deliveries"
    id: Mapped[str] = mapped_column(String(16), primary_key=True, default=new_id)
    event_id: Mapped[str] = mapped_column(ForeignKey("webhook_events.id"), index=True)
    endpoint_id: Mapped[str] = mapped_column(ForeignKey("webhook_endpoints.id"), index=True)
    tenant_id: Mapped[str] = mapped_column(String(40), index=True)
    state: Mapped[str] = mapped_column(String(16), default="pending", index=True)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    next_attempt_at: Mapped[datetime | None] = mapped_column(default=None, index=True)
    claimed_until: Mapped[datetime | None] = mapped_column(default=None)
    last_status: Mapped[int | None] = mapped_column(Integer, default=None)
    last_error: Mapped[str | None] = mapped_column(Text, default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(default=None)


class WebhookAttempt(Base):
    """One POST of a delivery (the delivery log): the answer's status code (None: no answer),
    the error (None: a 2xx), how long it took, and when the next attempt is due (None: none)."""

    __tablename__ = "webhook_attempts"
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    delivery_id: Mapped[str] = mapped_column(ForeignKey("webhook_deliveries.id"), index=True)
    attempt: Mapped[int] = mapped_column(Integer)
    at: Mapped[datetime] = mapped_column(default=utcnow)
    status_code: Mapped[int | None] = mapped_column(Integer, default=None)
    error: Mapped[str | None] = mapped_column(Text, default=None)
    duration_ms: Mapped[int] = mapped_column(Integer, default=0)
    next_retry_at: Mapped[datetime | None] = mapped_column(default=None)


class IdempotencyRecord(Base):
    """A request sent with an ``Idempotency-Key`` and the answer it got
    (``services.api.idempotency``): unique per caller (``scope``, a digest of the API key
    presented) and key. ``status`` None: the first request is still running; a 2xx is kept
    with its body and replayed for the same request again, until ``expires_at``."""

    __tablename__ = "idempotency_keys"
    __table_args__ = (UniqueConstraint("scope", "key", name="uq_idempotency_scope_key"),)
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    scope: Mapped[str] = mapped_column(String(64))
    key: Mapped[str] = mapped_column(String(255))
    fingerprint: Mapped[str] = mapped_column(String(64), doc="SHA-256 of method, path, body.")
    method: Mapped[str] = mapped_column(String(8))
    path: Mapped[str] = mapped_column(String(300))
    status: Mapped[int | None] = mapped_column(Integer, default=None)
    headers: Mapped[dict[str, Any] | None] = mapped_column(default=None)
    body: Mapped[str | None] = mapped_column(Text, default=None)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    expires_at: Mapped[datetime] = mapped_column(index=True)
