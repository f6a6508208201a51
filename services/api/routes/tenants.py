"""``/v1/tenants`` (operator keys): create, list, change, disable and purge tenants, and set
their limits (``max_stage``); and ``/v1/tenant`` (a tenant's admin): its own privacy settings,
not its limits."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, status

from services import audit
from services.api.deps import AdminKey, DbDep, OperatorKey, SettingsDep, StorageDep
from services.api.schemas import (
    ErrorPublic,
    IdPath,
    PurgePublic,
    TenantCreate,
    TenantOperatorSettings,
    TenantPublic,
    TenantSettings,
)
from services.deletion import purge_tenant
from services.models import Tenant
from services.sessions import spool_dir
from services.tenants import create_tenant, disable_tenant, list_tenants, update_tenant

router = APIRouter(tags=["tenants"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})


def _load(db, tenant_id: str) -> Tenant:
    tenant = db.get(Tenant, tenant_id)
    if tenant is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no tenant {tenant_id!r}")
    return tenant


def _changes(body: TenantSettings | TenantOperatorSettings) -> dict:
    """The fields the request sent (a sent null clears a retention period)."""
    return body.model_dump(include=body.model_fields_set - {"id"})


@router.post("/v1/tenants", status_code=201, summary="Create a tenant (operator).",
             responses={409: {"model": ErrorPublic}})
def create(body: TenantCreate, db: DbDep, caller: OperatorKey) -> TenantPublic:
    if db.get(Tenant, body.id) is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, f"tenant {body.id!r} exists already")
    changes = _changes(body)
    tenant = create_tenant(db, body.id, changes.pop("name", None), **changes)
    audit.record(db, tenant.id, caller, "tenant.create", "tenant", tenant.id)
    db.commit()
    return TenantPublic.model_validate(tenant)


@router.get("/v1/tenants", summary="Every tenant (operator).")
def list_all(db: DbDep, _: OperatorKey) -> list[TenantPublic]:
    return [TenantPublic.model_validate(t) for t in list_tenants(db)]


@router.get("/v1/tenants/{tenant_id}", summary="A tenant (operator).")
def get(tenant_id: IdPath, db: DbDep, _: OperatorKey) -> TenantPublic:
    return TenantPublic.model_validate(_load(db, tenant_id))


@router.patch("/v1/tenants/{tenant_id}", summary="Change a tenant's settings (operator).")
def change(tenant_id: IdPath, body: TenantOperatorSettings, db: DbDep, caller: OperatorKey
           ) -> TenantPublic:
    tenant = update_tenant(_load(db, tenant_id), **_changes(body))
    audit.record(db, tenant.id, caller, "tenant.update", "tenant", tenant.id, **_changes(body))
    db.commit()
    return TenantPublic.model_validate(tenant)


@router.post("/v1/tenants/{tenant_id}/disable", summary="Disable a tenant: its keys stop "
             "working, its data is kept (operator).")
def disable(tenant_id: IdPath, db: DbDep, caller: OperatorKey) -> TenantPublic:
    _load(db, tenant_id)
    tenant = disable_tenant(db, tenant_id)
    audit.record(db, tenant.id, caller, "tenant.disable", "tenant", tenant.id)
    db.commit()
    return TenantPublic.model_validate(tenant)


@router.delete("/v1/tenants/{tenant_id}", summary="Offboard a tenant: delete all its data "
               "(recordings, stage outputs, avatars, uploads), revoke its keys, disable it "
               "(operator).", description="Answers when the deletion is done. The tenant "
               "stays, disabled, with its audit log, so that its id is not reused.",
               responses={409: {"model": ErrorPublic}})
def purge(tenant_id: IdPath, db: DbDep, store: StorageDep, settings: SettingsDep,
          caller: OperatorKey) -> PurgePublic:
    tenant = _load(db, tenant_id)
    if tenant.id == caller.tenant_id:
        raise HTTPException(status.HTTP_409_CONFLICT, "an operator key cannot purge its own "
                            "tenant; use a key of another tenant")
    removed = purge_tenant(db, store, tenant, spool_dir(settings), caller)
    db.commit()
    return PurgePublic(tenant=TenantPublic.model_validate(tenant), objects_removed=removed)


@router.get("/v1/tenant", summary="The caller's tenant and its privacy settings (admin).")
def own(db: DbDep, caller: AdminKey) -> TenantPublic:
    return TenantPublic.model_validate(_load(db, caller.tenant_id))


@router.patch("/v1/tenant", summary="Change the caller's tenant's privacy settings (admin).")
def change_own(body: TenantSettings, db: DbDep, caller: AdminKey) -> TenantPublic:
    tenant = update_tenant(_load(db, caller.tenant_id), **_changes(body))
    audit.record(db, tenant.id, caller, "tenant.update", "tenant", tenant.id, **_changes(body))
    db.commit()
    return TenantPublic.model_validate(tenant)
