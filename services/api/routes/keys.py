"""``/v1/keys`` (admin keys): the API keys of the caller's own tenant: create (the key is
shown once), list (never the secrets), revoke. Tenant scopes only; ``operator`` keys are made
on the command line."""

from __future__ import annotations

from datetime import datetime
from typing import Literal

from fastapi import APIRouter, HTTPException, status
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy import select

from services import audit
from services.api.deps import AdminKey, DbDep
from services.api.schemas import ErrorPublic, IdPath, Text
from services.keys import create_key, list_keys
from services.models import ApiKey, utcnow

router = APIRouter(prefix="/v1/keys", tags=["keys"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})


KEY_EXAMPLE = {"id": "3e8a1f09", "tenant_id": "gym-3", "name": "kiosk-3",
               "scopes": "upload,read", "created_at": "2026-12-21T10:00:00Z",
               "revoked_at": None}


class KeyCreate(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"name": "kiosk-3", "scopes": ["upload", "read"]}]})
    name: Text = Field(min_length=1, max_length=200, description="Who uses it, e.g. kiosk-3.")
    scopes: list[Literal["upload", "read", "admin"]] = Field(min_length=1)


class ApiKeyPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [KEY_EXAMPLE]})
    id: str
    tenant_id: str
    name: str
    scopes: str = Field(description="Comma-separated.")
    created_at: datetime
    revoked_at: datetime | None


class NewApiKey(ApiKeyPublic):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {**KEY_EXAMPLE, "key": "dk_3e8a1f09_Zx4d9Qm2Lr7Tn1Vb8Kc5Hy3Wp6Js0Fg"}]})
    key: str = Field(description="The key itself: shown this once, stored only hashed.")


def _load(db, key_id: str, tenant_id: str) -> ApiKey:
    row = db.scalar(select(ApiKey).where(ApiKey.id == key_id, ApiKey.tenant_id == tenant_id))
    if row is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no API key {key_id!r}")
    return row


@router.post("", status_code=201, summary="Create a key of this tenant (admin).")
def create(body: KeyCreate, db: DbDep, caller: AdminKey) -> NewApiKey:
    row, key = create_key(db, body.name, body.scopes, caller.tenant_id)
    audit.record(db, caller.tenant_id, caller, "key.create", "key", row.id, scopes=row.scopes)
    db.commit()
    return NewApiKey.model_validate({**ApiKeyPublic.model_validate(row).model_dump(),
                                     "key": key})


@router.get("", summary="This tenant's keys, never their secrets (admin).")
def list_all(db: DbDep, caller: AdminKey) -> list[ApiKeyPublic]:
    return [ApiKeyPublic.model_validate(k) for k in list_keys(db, caller.tenant_id)]


@router.delete("/{key_id}", summary="Revoke a key of this tenant (admin); it stops working "
               "within the gateway's 5 s key cache.")
def revoke(key_id: IdPath, db: DbDep, caller: AdminKey) -> ApiKeyPublic:
    row = _load(db, key_id, caller.tenant_id)
    if row.revoked_at is None:
        row.revoked_at = utcnow()
        audit.record(db, caller.tenant_id, caller, "key.revoke", "key", row.id)
    db.commit()
    return ApiKeyPublic.model_validate(row)
