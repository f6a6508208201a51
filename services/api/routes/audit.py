"""``/v1/audit``: the caller's tenant's audit log (admin keys): who created, downloaded or
deleted what, and when."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from services import audit
from services.api.deps import AdminKey, DbDep
from services.api.schemas import MAX_OFFSET, AuditEventPublic, AuditList, ErrorPublic, Text

router = APIRouter(prefix="/v1/audit", tags=["audit"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              429: {"model": ErrorPublic}})


@router.get("", summary="Audit events of this tenant, newest first.")
def list_events(db: DbDep, caller: AdminKey,
                action: Annotated[Text | None, Query(description="Only this action, e.g. "
                                                    "avatar.download.")] = None,
                object_id: Annotated[Text | None, Query(description="Only events about this "
                                                       "session, job or avatar id.")] = None,
                limit: Annotated[int, Query(ge=1, le=500)] = 100,
                offset: Annotated[int, Query(ge=0, le=MAX_OFFSET)] = 0) -> AuditList:
    rows, total = audit.events(db, caller.tenant_id, action=action, object_id=object_id,
                               limit=limit, offset=offset)
    return AuditList(items=[AuditEventPublic.model_validate(r) for r in rows], total=total,
                     limit=limit, offset=offset)
