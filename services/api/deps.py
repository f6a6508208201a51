"""Dependencies of the ``/v1`` routes as ``Annotated`` aliases: settings, database, storage,
the Celery sender, and the caller's API key checked for a scope and its rate limit.

Every key belongs to a tenant (``key.tenant_id``): routes must load and list only rows of that
tenant, and answer a row of another tenant exactly like a missing one (404)."""

from __future__ import annotations

import asyncio
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from typing import Annotated

from celery import Celery
from fastapi import Depends, HTTPException, Request, Security, status
from fastapi.security import APIKeyHeader, HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from services.api.settings import ApiSettings
from services.keys import has_scope, verify_key
from services.models import ApiKey
from services.storage import ObjectStore


def get_settings(request: Request) -> ApiSettings:
    return request.app.state.settings


async def get_db(request: Request) -> AsyncIterator[Session]:
    """A session per request, closed when the route function returns."""
    db = request.app.state.db()
    try:
        yield db
    finally:
        db.close()


def get_storage(request: Request) -> ObjectStore:
    return request.app.state.storage


def get_celery(request: Request) -> Celery:
    return request.app.state.celery


SettingsDep = Annotated[ApiSettings, Depends(get_settings)]
DbDep = Annotated[Session, Depends(get_db, scope="function")]
StorageDep = Annotated[ObjectStore, Depends(get_storage)]
CeleryDep = Annotated[Celery, Depends(get_celery)]


#: Both ways of sending a key, as OpenAPI security schemes (checked by ``require``).
API_KEY_HEADER = APIKeyHeader(name="X-API-Key", auto_error=False,
                              description="An API key: dk_<id>_<secret>.")
BEARER = HTTPBearer(auto_error=False, description="The same API key as a bearer token.")


class KeyCache:
    """Verified keys for ``ttl_s`` seconds, saving a database read per request: a revoked key,
    or a key of a disabled tenant, stops working within ``ttl_s``. Concurrent requests with
    the same key while it is being verified wait for that one read."""

    def __init__(self, ttl_s: float = 5.0):
        self.ttl_s = ttl_s
        self._keys: dict[str, tuple[ApiKey | None, float]] = {}
        self._reading: dict[str, asyncio.Future] = {}

    async def get(self, factory, presented: str) -> ApiKey | None:
        while True:
            hit = self._keys.get(presented)
            if hit is not None and hit[1] > time.monotonic():
                return hit[0]
            pending = self._reading.get(presented)
            if pending is None:
                return await self._read(factory, presented)
            try:
                return await asyncio.shield(pending)
            except asyncio.CancelledError:
                if not pending.cancelled():  # this request was cancelled, not the read
                    raise

    async def _read(self, factory, presented: str) -> ApiKey | None:
        pending = self._reading[presented] = asyncio.get_running_loop().create_future()
        try:
            read_at = time.monotonic()
            key = await run_in_threadpool(self._verify, factory, presented)
        except Exception as exc:
            pending.set_exception(exc)
            pending.exception()  # retrieved: no warning when nobody else waited
            raise
        except BaseException:
            pending.cancel()
            raise
        finally:
            del self._reading[presented]
        if len(self._keys) > 10_000:
            self._keys.clear()
        self._keys[presented] = (key, read_at + self.ttl_s)
        pending.set_result(key)
        return key

    @staticmethod
    def _verify(factory, presented: str) -> ApiKey | None:
        with factory() as db:  # its own session: the connection returns at once
            return verify_key(db, presented)


async def charge(request: Request, key: ApiKey, cost: float = 1.0) -> None:
    """Count a request of ``cost`` against the key's rate limit; 429 when refused. The
    decision's RateLimit fields go on the response (``RequestContext``)."""
    decision = await request.app.state.buckets.allow(key.id, cost)
    request.state.ratelimit = decision
    if not decision:
        raise HTTPException(status.HTTP_429_TOO_MANY_REQUESTS,
                            f"rate limit exceeded for this API key ({decision.burst} at "
                            f"once, {decision.rate_per_s:g} a second); slow down",
                            headers={"Retry-After": str(decision.retry_after_s)})


def require(*scopes: str, charged: bool = True) -> Callable[..., Awaitable[ApiKey]]:
    """A dependency admitting a live key holding any of ``scopes`` (``admin`` holds all),
    counted against its rate limit (``charged=False``: the route calls ``charge`` itself,
    once it knows what the request costs).

    Async: a cached key costs no thread hop and no database read."""

    async def check(request: Request,
                    x_api_key: Annotated[str | None, Security(API_KEY_HEADER)] = None,
                    bearer: Annotated[HTTPAuthorizationCredentials | None, Security(BEARER)]
                    = None) -> ApiKey:
        presented = x_api_key or (bearer.credentials if bearer else None)
        if not presented:
            raise HTTPException(status.HTTP_401_UNAUTHORIZED,
                                "missing API key (send X-API-Key or Authorization: Bearer)",
                                headers={"WWW-Authenticate": "Bearer"})
        key = await request.app.state.keys.get(request.app.state.db, presented)
        if key is None:
            raise HTTPException(status.HTTP_401_UNAUTHORIZED, "unknown or revoked API key",
                                headers={"WWW-Authenticate": "Bearer"})
        if not any(has_scope(key, s) for s in scopes):
            raise HTTPException(status.HTTP_403_FORBIDDEN,
                                f"this API key lacks the scope {' or '.join(scopes)}")
        if charged:
            await charge(request, key)
        return key

    return check


UploadKey = Annotated[ApiKey, Depends(require("upload"))]
ReadKey = Annotated[ApiKey, Depends(require("read", "upload"))]
#: A read key whose request the route charges itself (a 304 costs less: ``ratelimit``).
PollKey = Annotated[ApiKey, Depends(require("read", "upload", charged=False))]
DownloadKey = Annotated[ApiKey, Depends(require("read"))]
AdminKey = Annotated[ApiKey, Depends(require("admin"))]
OperatorKey = Annotated[ApiKey, Depends(require("operator"))]
