"""Webhooks: a tenant's endpoints, the events they are sent, signing, and the delivery log.

A tenant registers endpoint URLs (``create_endpoint``), each with its own secret
(``whsec_...``, returned once at creation) and the event types it wants (``EVENT_TYPES``;
default all). When a job's stage completes, its avatar is saved or it fails, ``emit`` records
the event (``WebhookEvent``) and one ``WebhookDelivery`` per subscribed endpoint in the
caller's transaction; once that transaction commits, the ids are handed to the dispatcher
(``on_commit``: the worker sends ``delta.webhook`` per delivery, ``services.worker.webhooks``);
deliveries no dispatcher took are sent by the sweeper (``due``). A delivery is attempted at
most ``max_attempts`` times, with exponential back-off between attempts (``backoff_s``); each
attempt is one ``WebhookAttempt`` row (status code, error, duration, next retry).

Signing, as Stripe does: the body is the event as compact JSON; the header
``Delta-Signature: t=<unix seconds>,v1=<hex HMAC-SHA256 of "<t>.<body>" keyed by the
secret>``; ``verify_signature`` is what a receiver runs (it uses only the standard library, so
it can be copied). The timestamp is the attempt's, so a retried delivery carries a fresh one.

Secrets are stored as they are in the job database (``webhook_endpoints.secret``): the worker
needs them to sign, so a hash would not do. The API and the command line show a secret only in
the answer that creates its endpoint; to change it, create a new endpoint and delete the old
one.

The DB functions read and write in the caller's transaction.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import secrets
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any
from urllib.parse import urlsplit

from sqlalchemy import delete, event, func, or_, select, update
from sqlalchemy.orm import Session, object_session

from delta_core.errors import DeltaError
from services.errors import NotFound
from services.models import (
    Job,
    WebhookAttempt,
    WebhookDelivery,
    WebhookEndpoint,
    WebhookEvent,
    new_id,
    utcnow,
)

#: The events an endpoint may subscribe to.
EVENT_TYPES = ("job.stage_completed", "avatar.ready", "job.failed")
#: The header with the timestamp and signature, and the one naming the event.
SIGNATURE_HEADER = "Delta-Signature"
EVENT_ID_HEADER = "Delta-Event-Id"
#: A receiver refuses a signature older (or newer) than this by default.
DEFAULT_TOLERANCE_S = 300
MAX_URL_LENGTH = 2000
#: Delivery states: waiting for (another) attempt, delivered (a 2xx), given up after the last
#: attempt, or dropped because its endpoint was deleted.
DELIVERY_STATES = ("pending", "succeeded", "failed", "cancelled")
log = logging.getLogger(__name__)
#: What ``db.info`` holds under this key: ids of deliveries added in the open transaction.
_PENDING = "delta.webhook_deliveries"


class WebhookError(DeltaError):
    """A webhook endpoint's URL or event types are not acceptable."""


# --- signing: pure functions ---------------------------------------------------------------


def new_secret() -> str:
    """A signing secret: ``whsec_`` and 256 random bits."""
    return f"whsec_{secrets.token_urlsafe(32)}"


def sign(secret: str, timestamp: int, body: bytes) -> str:
    """The hex HMAC-SHA256 of ``"<timestamp>.<body>"`` keyed by ``secret`` (UTF-8)."""
    message = str(timestamp).encode() + b"." + body
    return hmac.new(secret.encode(), message, hashlib.sha256).hexdigest()


def signature_header(secret: str, body: bytes, timestamp: int | None = None) -> str:
    """The ``Delta-Signature`` value for ``body`` sent at ``timestamp`` (unix s; now)."""
    t = int(time.time()) if timestamp is None else int(timestamp)
    return f"t={t},v1={sign(secret, t, body)}"


def verify_signature(secret: str, header: str, body: bytes,
                     tolerance_s: float = DEFAULT_TOLERANCE_S,
                     now: float | None = None) -> None:
    """Check a ``Delta-Signature`` header against the raw request ``body`` (bytes as
    received, before any JSON parsing): raises ``ValueError`` saying why it fails (malformed,
    timestamp more than ``tolerance_s`` seconds from ``now``, or no ``v1`` signature made with
    ``secret``); returns None when it holds."""
    fields: dict[str, list[str]] = {}
    for item in header.split(","):
        key, sep, value = item.strip().partition("=")
        if sep:
            fields.setdefault(key, []).append(value)
    try:
        timestamp = int(fields["t"][0])
    except (KeyError, ValueError):
        raise ValueError("malformed signature header: no t=<unix seconds>") from None
    if not fields.get("v1"):
        raise ValueError("malformed signature header: no v1=<signature>")
    age = (time.time() if now is None else now) - timestamp
    if abs(age) > tolerance_s:
        raise ValueError(f"timestamp is {age:.0f} s from now, beyond the tolerance of "
                         f"{tolerance_s:g} s")
    message = str(timestamp).encode() + b"." + body
    expected = hmac.new(secret.encode(), message, hashlib.sha256).hexdigest()
    if not any(hmac.compare_digest(expected, v) for v in fields["v1"]):
        raise ValueError("no signature matches the secret and the body")


def backoff_s(attempt: int, base_s: float, max_s: float) -> float:
    """Seconds to wait after failed attempt ``attempt`` (1, 2, ...): ``base_s`` doubled
    each time, at most ``max_s``."""
    return min(base_s * 2 ** (attempt - 1), max_s)


def encode(payload: dict[str, Any]) -> bytes:
    """The body of an event as sent and signed: compact JSON, keys in order, UTF-8."""
    return json.dumps(payload, separators=(",", ":"), sort_keys=True,
                      ensure_ascii=False).encode()


def check_url(url: str) -> str:
    """``url`` when an endpoint may have it: absolute http(s) with a host, no credentials in
    it, at most ``MAX_URL_LENGTH`` characters; ``WebhookError`` otherwise."""
    if len(url) > MAX_URL_LENGTH:
        raise WebhookError(f"url is longer than {MAX_URL_LENGTH} characters")
    if any(c.isspace() or ord(c) < 32 for c in url):
        raise WebhookError("url must not contain whitespace or control characters")
    try:
        parts = urlsplit(url)
        parts.port  # noqa: B018 (raises on a bad port)
    except ValueError as exc:
        raise WebhookError(f"url {url!r} is not a valid URL: {exc}") from None
    if parts.scheme not in ("http", "https"):
        raise WebhookError(f"url must start with http:// or https:// (got {url!r})")
    if not parts.hostname:
        raise WebhookError(f"url {url!r} has no host")
    if parts.username or parts.password:
        raise WebhookError("url must not contain a user name or password")
    return url


def check_events(events: Iterable[str] | None) -> list[str]:
    """The event types asked for, deduplicated in ``EVENT_TYPES`` order (None or empty:
    all); ``WebhookError`` naming unknown ones."""
    wanted = list(events or [])
    unknown = sorted(set(wanted) - set(EVENT_TYPES))
    if unknown:
        raise WebhookError(f"unknown event type(s) {', '.join(map(repr, unknown))} "
                           f"(known: {', '.join(EVENT_TYPES)})")
    return [e for e in EVENT_TYPES if e in wanted] if wanted else list(EVENT_TYPES)


# --- endpoints ------------------------------------------------------------------------------


def create_endpoint(db: Session, tenant_id: str, url: str, events: Iterable[str] | None = None,
                    description: str | None = None) -> WebhookEndpoint:
    """Register ``url`` for ``tenant_id``'s events of the given types (default all); its
    ``secret`` is on the returned row."""
    row = WebhookEndpoint(tenant_id=tenant_id, url=check_url(url), events=check_events(events),
                          description=description, secret=new_secret())
    db.add(row)
    db.flush()
    return row


def list_endpoints(db: Session, tenant_id: str | None = None) -> list[WebhookEndpoint]:
    """The live (not deleted) endpoints, of ``tenant_id`` or every tenant, oldest first."""
    query = select(WebhookEndpoint).where(WebhookEndpoint.deleted_at.is_(None))
    if tenant_id is not None:
        query = query.where(WebhookEndpoint.tenant_id == tenant_id)
    return list(db.scalars(query.order_by(WebhookEndpoint.created_at, WebhookEndpoint.id)))


def get_endpoint(db: Session, endpoint_id: str, tenant_id: str | None = None
                 ) -> WebhookEndpoint:
    """A live endpoint (of ``tenant_id`` when given); ``NotFound`` otherwise."""
    row = db.get(WebhookEndpoint, endpoint_id)
    if (row is None or row.deleted_at is not None
            or (tenant_id is not None and row.tenant_id != tenant_id)):
        raise NotFound(f"no webhook endpoint {endpoint_id!r}")
    return row


def delete_endpoint(db: Session, endpoint_id: str, tenant_id: str | None = None
                    ) -> WebhookEndpoint:
    """Stop sending to the endpoint: it is marked deleted and its pending deliveries
    cancelled (its log is kept)."""
    row = get_endpoint(db, endpoint_id, tenant_id)
    row.deleted_at = utcnow()
    db.execute(update(WebhookDelivery).where(WebhookDelivery.endpoint_id == row.id,
                                             WebhookDelivery.state == "pending")
               .values(state="cancelled", next_attempt_at=None, finished_at=utcnow(),
                       last_error="the endpoint was deleted")
               .execution_options(synchronize_session=False))
    return row


def deliveries(db: Session, endpoint_id: str, tenant_id: str | None = None, limit: int = 50,
               offset: int = 0) -> tuple[list[WebhookDelivery], dict[str, list[WebhookAttempt]],
                                         dict[str, WebhookEvent], int]:
    """The endpoint's deliveries, newest first, with each one's attempts (oldest first), their
    events, and the total count."""
    row = db.get(WebhookEndpoint, endpoint_id)
    if row is None or (tenant_id is not None and row.tenant_id != tenant_id):
        raise NotFound(f"no webhook endpoint {endpoint_id!r}")
    where = WebhookDelivery.endpoint_id == endpoint_id
    total = db.scalar(select(func.count()).select_from(WebhookDelivery).where(where)) or 0
    rows = list(db.scalars(select(WebhookDelivery).where(where)
                           .order_by(WebhookDelivery.created_at.desc(),
                                     WebhookDelivery.id.desc())
                           .limit(limit).offset(offset)))
    ids = [d.id for d in rows]
    attempts: dict[str, list[WebhookAttempt]] = {i: [] for i in ids}
    for a in db.scalars(select(WebhookAttempt).where(WebhookAttempt.delivery_id.in_(ids))
                        .order_by(WebhookAttempt.attempt, WebhookAttempt.id)):
        attempts[a.delivery_id].append(a)
    events = {e.id: e for e in db.scalars(select(WebhookEvent).where(
        WebhookEvent.id.in_({d.event_id for d in rows})))}
    return rows, attempts, events, total


# --- emission -------------------------------------------------------------------------------


def job_summary(job: Job) -> dict[str, Any]:
    """What an event says of a job."""
    return {"id": job.id, "session_id": job.session_id, "state": job.state,
            "plan": list(job.plan or []), "current_stage": job.current_stage,
            "stages": {s: r.get("state") for s, r in (job.stages or {}).items()},
            "avatar_id": job.avatar_id, "error": job.error,
            "created_at": _iso(job.created_at), "finished_at": _iso(job.finished_at)}


def _iso(moment: datetime | None) -> str | None:
    return moment.isoformat() if moment is not None else None


def emit(db: Session, tenant_id: str, event_type: str, data: dict[str, Any],
         job_id: str | None = None) -> WebhookEvent | None:
    """Record an event of ``tenant_id`` and a pending delivery to each of its live endpoints
    that wants it, in the caller's transaction; the deliveries go to the dispatcher once it
    commits (``on_commit``). None (nothing recorded) when no endpoint wants it."""
    if event_type not in EVENT_TYPES:
        raise ValueError(f"unknown event type {event_type!r}")
    endpoints = [e for e in list_endpoints(db, tenant_id) if event_type in (e.events or [])]
    if not endpoints:
        return None
    now = utcnow()
    row = WebhookEvent(id=f"evt_{secrets.token_hex(12)}", tenant_id=tenant_id,
                       type=event_type, job_id=job_id, created_at=now)
    row.payload = {"id": row.id, "type": event_type, "created_at": now.isoformat(),
                   "data": data}
    db.add(row)
    db.flush()  # before its deliveries (no relationship orders the inserts)
    ids = []
    for endpoint in endpoints:
        delivery = WebhookDelivery(id=new_id(), event_id=row.id, endpoint_id=endpoint.id,
                                   tenant_id=tenant_id, state="pending", attempts=0,
                                   next_attempt_at=now, created_at=now)
        db.add(delivery)
        ids.append(delivery.id)
    db.flush()
    db.info.setdefault(_PENDING, []).extend(ids)
    return row


def emit_for_job(job: Job, event_type: str, **data: Any) -> None:
    """``emit`` an event about ``job`` (its summary under ``data["job"]``, then ``data``) in
    the transaction of the session holding the row; nothing for a row in no session."""
    db = object_session(job)
    if db is not None:
        emit(db, job.tenant_id, event_type, {"job": job_summary(job), **data}, job.id)


def avatar_summary(avatar) -> dict[str, Any]:
    """What ``avatar.ready`` says of an avatar (paths relative to the gateway)."""
    return {"id": avatar.id, "job_id": avatar.job_id, "session_id": avatar.session_id,
            "measurements": avatar.measurements, "created_at": _iso(avatar.created_at),
            "glb": f"/v1/avatars/{avatar.id}.glb", "url": f"/v1/avatars/{avatar.id}"}


#: Called after a commit with the ids of the deliveries that transaction added; None: the
#: sweeper sends them.
_dispatcher: Callable[[list[str]], None] | None = None


def on_commit(dispatch: Callable[[list[str]], None] | None) -> None:
    """Hand every committed delivery to ``dispatch`` (the worker queues ``delta.webhook``);
    None: leave them to the sweeper. A dispatcher that raises loses nothing: the sweeper
    sends what it missed."""
    global _dispatcher
    _dispatcher = dispatch


@event.listens_for(Session, "after_commit")
def _after_commit(db: Session) -> None:
    ids = db.info.pop(_PENDING, None)
    if ids and _dispatcher is not None:
        try:
            _dispatcher(list(ids))
        except Exception:  # the broker is down: the sweeper sends them later
            log.warning("webhook deliveries %s not queued; the sweeper sends them", ids,
                        exc_info=True)


@event.listens_for(Session, "after_rollback")
def _after_rollback(db: Session) -> None:
    db.info.pop(_PENDING, None)


# --- delivery (the worker's side) -----------------------------------------------------------


@dataclass(frozen=True)
class Outgoing:
    """A delivery claimed for one attempt: where to POST what, signed with which secret."""

    delivery_id: str
    attempt: int
    url: str
    secret: str
    event_id: str
    event_type: str
    body: bytes


def claim(db: Session, delivery_id: str, hold_s: float) -> Outgoing | float | None:
    """Take a pending delivery for one attempt, held for ``hold_s`` seconds (a compare-and-set
    on ``claimed_until``: of two workers, one gets it). Returns what to send; the seconds
    until it is due when it is pending but not due yet; None when it is finished, cancelled,
    held by another worker, or gone."""
    now = utcnow()
    done = db.execute(update(WebhookDelivery).where(
        WebhookDelivery.id == delivery_id, WebhookDelivery.state == "pending",
        WebhookDelivery.next_attempt_at <= now,
        or_(WebhookDelivery.claimed_until.is_(None), WebhookDelivery.claimed_until < now))
        .values(claimed_until=now + timedelta(seconds=hold_s))
        .execution_options(synchronize_session=False))
    delivery = db.get(WebhookDelivery, delivery_id, populate_existing=True)
    if done.rowcount != 1:
        if (delivery is not None and delivery.state == "pending"
                and delivery.next_attempt_at is not None and delivery.next_attempt_at > now):
            return (delivery.next_attempt_at - now).total_seconds()
        return None
    endpoint = db.get(WebhookEndpoint, delivery.endpoint_id)
    if endpoint is None or endpoint.deleted_at is not None:
        delivery.state, delivery.next_attempt_at = "cancelled", None
        delivery.claimed_until, delivery.finished_at = None, now
        delivery.last_error = "the endpoint was deleted"
        return None
    ev = db.get(WebhookEvent, delivery.event_id)
    if ev is None:  # deleted meanwhile (services.deletion)
        return None
    return Outgoing(delivery.id, delivery.attempts + 1, endpoint.url, endpoint.secret, ev.id,
                    ev.type, encode(ev.payload))


def record_attempt(db: Session, delivery_id: str, attempt: int, status_code: int | None,
                   error: str | None, duration_ms: int, max_attempts: int, base_s: float,
                   max_s: float) -> datetime | None:
    """Log attempt ``attempt`` of a delivery and release it: a 2xx (``error`` None)
    succeeds it; otherwise it is retried after ``backoff_s`` or, after ``max_attempts``,
    fails. Returns when the next attempt is due (None: no more)."""
    now = utcnow()
    delivery = db.get(WebhookDelivery, delivery_id, populate_existing=True)
    if delivery is None:  # its event was deleted while the attempt ran (services.deletion)
        return None
    ok = error is None
    retry_at = None
    if not ok and attempt < max_attempts and delivery.state == "pending":
        retry_at = now + timedelta(seconds=backoff_s(attempt, base_s, max_s))
    db.add(WebhookAttempt(delivery_id=delivery_id, attempt=attempt, at=now,
                          status_code=status_code, error=error[:2000] if error else None,
                          duration_ms=duration_ms, next_retry_at=retry_at))
    delivery.attempts = max(delivery.attempts, attempt)
    delivery.last_status, delivery.last_error = status_code, error[:2000] if error else None
    delivery.claimed_until = None
    if delivery.state == "pending":
        delivery.next_attempt_at = retry_at
        if retry_at is None:
            delivery.state, delivery.finished_at = ("succeeded" if ok else "failed"), now
    return retry_at


def due(db: Session, grace_s: float = 0.0, limit: int = 100) -> list[str]:
    """Ids of pending deliveries due for ``grace_s`` seconds and held by nobody, oldest due
    first: those no dispatcher took, or whose retry message was lost."""
    now = utcnow()
    return list(db.scalars(select(WebhookDelivery.id).where(
        WebhookDelivery.state == "pending",
        WebhookDelivery.next_attempt_at <= now - timedelta(seconds=grace_s),
        or_(WebhookDelivery.claimed_until.is_(None), WebhookDelivery.claimed_until < now))
        .order_by(WebhookDelivery.next_attempt_at).limit(limit)))


# --- deleting personal data ------------------------------------------------------------------


def forget_job(db: Session, job_id: str) -> int:
    """Delete the events about a job (their payloads hold its summary and the avatar's
    measurements) with their deliveries and attempts, when its avatar or session is deleted.
    Returns the events deleted."""
    return _forget(db, select(WebhookEvent.id).where(WebhookEvent.job_id == job_id))


def forget_tenant(db: Session, tenant_id: str) -> int:
    """Delete every webhook row of a tenant: its events, deliveries, attempts and endpoints
    (their secrets with them), as a purge does. Returns the events deleted."""
    n = _forget(db, select(WebhookEvent.id).where(WebhookEvent.tenant_id == tenant_id))
    db.execute(delete(WebhookEndpoint).where(WebhookEndpoint.tenant_id == tenant_id))
    return n


def _forget(db: Session, event_ids) -> int:
    ids = list(db.scalars(event_ids))
    if not ids:
        return 0
    deliveries = select(WebhookDelivery.id).where(WebhookDelivery.event_id.in_(ids))
    db.execute(delete(WebhookAttempt).where(WebhookAttempt.delivery_id.in_(deliveries)))
    db.execute(delete(WebhookDelivery).where(WebhookDelivery.event_id.in_(ids)))
    db.execute(delete(WebhookEvent).where(WebhookEvent.id.in_(ids)))
    return len(ids)
