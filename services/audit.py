"""The audit log: who (key id, tenant) created, downloaded or deleted what, and when.

Actions are ``<kind>.<verb>`` names (``session.create``, ``avatar.download``,
``recording.delete`` ...). Events of the service itself (retention) and of the command line
have no key id.
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from services.models import ApiKey, AuditEvent, utcnow


def record(db: Session, tenant_id: str, key: ApiKey | None, action: str, object_kind: str,
           object_id: str, **detail: Any) -> AuditEvent:
    """Add one event to ``db`` (committed with the caller's transaction)."""
    event = AuditEvent(tenant_id=tenant_id, key_id=key.id if key else None, action=action,
                       object_kind=object_kind, object_id=object_id, detail=detail,
                       at=utcnow())
    db.add(event)
    return event


def events(db: Session, tenant_id: str, *, action: str | None = None,
           object_id: str | None = None, limit: int = 100, offset: int = 0
           ) -> tuple[list[AuditEvent], int]:
    """A tenant's events, newest first, with the total count matching the filters."""
    where = [AuditEvent.tenant_id == tenant_id]
    if action:
        where.append(AuditEvent.action == action)
    if object_id:
        where.append(AuditEvent.object_id == object_id)
    total = db.scalar(select(func.count()).select_from(AuditEvent).where(*where)) or 0
    rows = db.scalars(select(AuditEvent).where(*where)
                      .order_by(AuditEvent.at.desc(), AuditEvent.id.desc())
                      .limit(limit).offset(offset))
    return list(rows), total
