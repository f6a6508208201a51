"""API keys: ``dk_<id>_<secret>``, each of one tenant, with scopes ``upload``, ``read``,
``admin`` (within its tenant) and ``operator`` (manages tenants).

Only the SHA-256 of the whole key is stored (the secret has 256 bits of entropy, so a plain
hash suffices); the key itself is shown once, at creation. ``admin`` implies ``upload`` and
``read``, not ``operator``. Keys of a disabled tenant do not verify.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
from collections.abc import Iterable

from sqlalchemy import select
from sqlalchemy.orm import Session

from delta_core.errors import DeltaError
from services.models import SCOPES, ApiKey, Tenant, new_id, utcnow
from services.tenants import default_tenant, get_tenant


class ApiKeyError(DeltaError):
    """A key is unknown, revoked or asked for an unknown scope."""


def _hash(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def create_key(db: Session, name: str, scopes: Iterable[str],
               tenant_id: str | None = None) -> tuple[ApiKey, str]:
    """Store a new key of ``tenant_id`` (None: the default tenant, made if missing); returns
    the row and the key (the only time it is known)."""
    tenant = get_tenant(db, tenant_id) if tenant_id else default_tenant(db)
    if tenant.disabled_at is not None:
        raise ApiKeyError(f"tenant {tenant.id!r} is disabled")
    wanted = sorted(set(scopes))
    unknown = [s for s in wanted if s not in SCOPES]
    if unknown or not wanted:
        raise ApiKeyError(f"scopes must be a non-empty subset of {', '.join(SCOPES)} "
                        f"(got {', '.join(wanted) or 'none'})")
    key_id = new_id()
    key = f"dk_{key_id}_{secrets.token_urlsafe(32)}"
    row = ApiKey(id=key_id, tenant_id=tenant.id, name=name, scopes=",".join(wanted),
                 key_hash=_hash(key))
    db.add(row)
    db.flush()
    return row, key


def list_keys(db: Session, tenant_id: str | None = None) -> list[ApiKey]:
    """Every key, or those of ``tenant_id``."""
    query = select(ApiKey).order_by(ApiKey.created_at)
    if tenant_id:
        query = query.where(ApiKey.tenant_id == tenant_id)
    return list(db.scalars(query))


def revoke_key(db: Session, key_id: str) -> ApiKey:
    row = db.get(ApiKey, key_id)
    if row is None:
        raise ApiKeyError(f"no API key with id {key_id!r}")
    if row.revoked_at is None:
        row.revoked_at = utcnow()
    return row


def verify_key(db: Session, key: str) -> ApiKey | None:
    """The live key row that ``key`` is, or None."""
    parts = key.split("_", 2)
    if len(parts) != 3 or parts[0] != "dk":
        return None
    row = db.get(ApiKey, parts[1])
    if row is None or row.revoked_at is not None:
        return None
    tenant = db.get(Tenant, row.tenant_id)
    if tenant is None or tenant.disabled_at is not None:
        return None
    return row if hmac.compare_digest(row.key_hash, _hash(key)) else None


def has_scope(row: ApiKey, scope: str) -> bool:
    if scope == "operator":
        return "operator" in row.scope_set
    return "admin" in row.scope_set or scope in row.scope_set
