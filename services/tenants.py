"""Tenants (organisations) and where their objects live in storage.

Every object of a tenant is under ``tenants/<tenant_id>/``: a session's recording under
``sessions/<session_id>/``, a job's work folder (stage outputs, avatar files, on-demand
exports) under ``jobs/<job_id>/work/``. Tenant ids are slugs chosen by the operator.
"""

from __future__ import annotations

import re

from sqlalchemy import select
from sqlalchemy.orm import Session

from delta_core.errors import DeltaError
from services.models import DEFAULT_TENANT, Tenant, utcnow

TENANT_ID = re.compile(r"^[a-z0-9][a-z0-9-]{0,39}$")
#: Settings a tenant's admin (and the operator) may change.
TENANT_SETTINGS = ("name", "recording_retention_days", "avatar_retention_days",
                   "anonymise_faces")
#: Settings only the operator may change: ``max_stage``, the last reconstruction stage the
#: tenant's jobs may run (None: any).
OPERATOR_SETTINGS = (*TENANT_SETTINGS, "max_stage")
#: What ``max_stage`` may name: the reconstruction stages in order (``services.jobs.PIPELINE``
#: before the export).
STAGES = ("stage1", "stage2", "stage3")


class TenantError(DeltaError):
    """A tenant is unknown, exists already, is disabled or a setting is out of range."""


def tenant_prefix(tenant_id: str) -> str:
    return f"tenants/{tenant_id}"


def session_prefix(tenant_id: str, session_id: str) -> str:
    """The storage folder of a session's recording."""
    return f"{tenant_prefix(tenant_id)}/sessions/{session_id}"


def job_prefix(tenant_id: str, job_id: str) -> str:
    """The storage folder of everything a job made."""
    return f"{tenant_prefix(tenant_id)}/jobs/{job_id}"


def job_work_prefix(tenant_id: str, job_id: str) -> str:
    """A job's work folder between stages (``services.storage.download_prefix``)."""
    return f"{job_prefix(tenant_id, job_id)}/work"


def create_tenant(db: Session, tenant_id: str, name: str | None = None, **settings) -> Tenant:
    """A new tenant; ``settings`` as in :data:`OPERATOR_SETTINGS`."""
    if not TENANT_ID.match(tenant_id):
        raise TenantError(f"tenant id {tenant_id!r} must be 1-40 lower-case letters, digits or "
                          "dashes, starting with a letter or digit")
    if db.get(Tenant, tenant_id) is not None:
        raise TenantError(f"tenant {tenant_id!r} exists already")
    tenant = Tenant(id=tenant_id, name=name or tenant_id, anonymise_faces=False,
                    created_at=utcnow())
    update_tenant(tenant, **settings)
    db.add(tenant)
    db.flush()
    return tenant


#: The longest retention period (days): a century, well inside a date's range.
MAX_RETENTION_DAYS = 36500


def update_tenant(tenant: Tenant, **settings) -> Tenant:
    """Change ``settings`` (names of :data:`OPERATOR_SETTINGS`; None days: keep forever;
    None ``max_stage``: no limit). Whether the caller may change them is its own check."""
    unknown = sorted(set(settings) - set(OPERATOR_SETTINGS))
    if unknown:
        raise TenantError(f"unknown tenant setting(s) {', '.join(unknown)}")
    for field in ("recording_retention_days", "avatar_retention_days"):
        days = settings.get(field)
        if days is not None and (not isinstance(days, int)
                                 or not 1 <= days <= MAX_RETENTION_DAYS):
            raise TenantError(f"{field} must be a whole number of days from 1 to "
                              f"{MAX_RETENTION_DAYS} (got {days!r})")
    stage = settings.get("max_stage")
    if stage is not None and stage not in STAGES:
        raise TenantError(f"max_stage must be one of {', '.join(STAGES)} or none "
                          f"(got {stage!r})")
    for field, value in settings.items():
        setattr(tenant, field, value)
    return tenant


def get_tenant(db: Session, tenant_id: str) -> Tenant:
    tenant = db.get(Tenant, tenant_id)
    if tenant is None:
        raise TenantError(f"no tenant {tenant_id!r} (create it with `delta tenants create`)")
    return tenant


def default_tenant(db: Session) -> Tenant:
    """The default tenant, made on first use (keys made without naming a tenant)."""
    return db.get(Tenant, DEFAULT_TENANT) or create_tenant(db, DEFAULT_TENANT)


def list_tenants(db: Session) -> list[Tenant]:
    return list(db.scalars(select(Tenant).order_by(Tenant.created_at, Tenant.id)))


def disable_tenant(db: Session, tenant_id: str) -> Tenant:
    """Stop every key of the tenant from working (its data is kept; see ``purge_tenant``)."""
    tenant = get_tenant(db, tenant_id)
    if tenant.disabled_at is None:
        tenant.disabled_at = utcnow()
    return tenant
