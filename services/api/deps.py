"""Dependencies of the ``/v1`` routes as ``Annotated`` aliases: settings, database, storage,
the Celery sender, and the caller's API key checked for a scope and its rate limit."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Annotated

from celery import Celery
from fastapi import Depends, Header, HTTPException, Request, status
from sqlalchemy.orm import Session

from services.api.settings import ApiSettings
from services.keys import has_scope, verify_key
from services.models import ApiKey
from services.storage import LocalStore, S3Store


def get_settings(request: Request) -> ApiSettings:
    return request.app.state.settings


def get_db(request: Request) -> Iterator[Session]:
    with request.app.state.db() as db:
        yield db


def get_storage(request: Request) -> LocalStore | S3Store:
    return request.app.state.storage


def get_celery(request: Request) -> Celery:
    return request.app.state.celery


SettingsDep = Annotated[ApiSettings, Depends(get_settings)]
DbDep = Annotated[Session, Depends(get_db)]
StorageDep = Annotated[LocalStore | S3Store, Depends(get_storage)]
CeleryDep = Annotated[Celery, Depends(get_celery)]


def _presented_key(x_api_key: str | None, authorization: str | None) -> str | None:
    if x_api_key:
        return x_api_key
    if authorization and authorization.lower().startswith("bearer "):
        return authorization[7:].strip()
    return None


def require(*scopes: str) -> Callable[..., ApiKey]:
    """A dependency admitting a live key holding any of ``scopes`` (``admin`` holds all)."""

    def check(request: Request, db: DbDep,
              x_api_key: Annotated[str | None, Header()] = None,
              authorization: Annotated[str | None, Header()] = None) -> ApiKey:
        presented = _presented_key(x_api_key, authorization)
        if not presented:
            raise HTTPException(status.HTTP_401_UNAUTHORIZED,
                                "missing API key (send X-API-Key or Authorization: Bearer)",
                                headers={"WWW-Authenticate": "Bearer"})
        key = verify_key(db, presented)
        if key is None:
            raise HTTPException(status.HTTP_401_UNAUTHORIZED, "unknown or revoked API key",
                                headers={"WWW-Authenticate": "Bearer"})
        if not any(has_scope(key, s) for s in scopes):
            raise HTTPException(status.HTTP_403_FORBIDDEN,
                                f"this API key lacks the scope {' or '.join(scopes)}")
        if not request.app.state.buckets.allow(key.id):
            raise HTTPException(status.HTTP_429_TOO_MANY_REQUESTS,
                                "rate limit exceeded for this API key; slow down",
                                headers={"Retry-After": "1"})
        return key

    return check


UploadKey = Annotated[ApiKey, Depends(require("upload"))]
ReadKey = Annotated[ApiKey, Depends(require("read", "upload"))]
DownloadKey = Annotated[ApiKey, Depends(require("read"))]
AdminKey = Annotated[ApiKey, Depends(require("admin"))]
