"""The web dashboard at ``/dashboard/`` and ``GET /v1/me``, the caller's key, which the
dashboard signs in with.

The dashboard's sources are the npm project ``web/``; its build (``npm run build`` there) is
committed in ``services/api/dashboard/`` and served from here as static files, with a content
security policy that admits nothing from another origin.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, HTTPException, status
from fastapi.responses import FileResponse, RedirectResponse
from pydantic import BaseModel, ConfigDict, Field

from services.api.deps import ReadKey
from services.api.schemas import ErrorPublic

DASHBOARD_DIR = Path(__file__).resolve().parents[1] / "dashboard"

#: Same-origin only; blob: and data: for the textures three.js decodes from a GLB.
CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; "
       "connect-src 'self' blob: data:; worker-src 'self' blob:; object-src 'none'; "
       "base-uri 'none'; frame-ancestors 'none'")

router = APIRouter()


class KeyPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {"id": "3e8a1f09", "name": "kiosk-3", "tenant_id": "gym-3",
         "scopes": ["read", "upload"]}]})
    id: str
    name: str
    tenant_id: str
    scopes: list[str] = Field(description="upload, read and/or admin (admin holds all).")


@router.get("/v1/me", tags=["keys"], summary="The API key of this request: its name and scopes.",
            responses={401: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})
def me(key: ReadKey) -> KeyPublic:
    return KeyPublic(id=key.id, name=key.name, tenant_id=key.tenant_id,
                     scopes=sorted(key.scope_set))


@router.get("/", include_in_schema=False)
def root() -> RedirectResponse:
    return RedirectResponse("/dashboard/")


@router.get("/dashboard", include_in_schema=False)
def dashboard_root() -> RedirectResponse:
    return RedirectResponse("/dashboard/")


@router.get("/dashboard/{path:path}", include_in_schema=False)
def dashboard_file(path: str) -> FileResponse:
    """A file of the built dashboard; its single page for the empty path."""
    file = (DASHBOARD_DIR / (path or "index.html")).resolve()
    if not file.is_relative_to(DASHBOARD_DIR) or not file.is_file():
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no dashboard file {path!r}")
    return FileResponse(file, headers={"Content-Security-Policy": CSP, "Cache-Control": "no-cache",
                                       "X-Content-Type-Options": "nosniff"})
