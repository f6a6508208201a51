"""The FastAPI application factory: probes and metrics, the ``/v1`` routers, error bodies.

Every error is a JSON body ``{"detail": "..."}`` naming the problem in one line:
``HTTPException`` from routes and dependencies, invalid requests as 422 (with the full
``errors`` list beside), the service layer's ``NotFound``, ``Conflict`` and ``Unavailable``
as 404, 409 and 503, ``RecordingError`` as 422 and other ``DeltaError`` as 400.
"""

from __future__ import annotations

import json

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from delta_core import __version__
from delta_core.errors import DeltaError, RecordingError
from services.api.deps import KeyCache
from services.api.metrics import Metrics, MetricsMiddleware
from services.api.ratelimit import make_buckets
from services.api.routes import (
    audit,
    avatars,
    dashboard,
    jobs,
    keys,
    previews,
    sessions,
    tenants,
    uploads,
    webhooks,
)
from services.api.settings import ApiSettings
from services.db import init_db, make_engine, session_factory
from services.errors import Conflict, NotFound, Unavailable
from services.queue import create_celery
from services.storage import open_storage

#: The HTTP status of each kind of domain error (the first that matches; others: 400).
ERROR_STATUS = ((NotFound, 404), (Conflict, 409), (Unavailable, 503), (RecordingError, 422))
#: Seconds a client is asked to wait (``Retry-After``) when a service behind is unreachable.
RETRY_AFTER_S = 5
TUS_HEADERS = ["Tus-Resumable", "Upload-Offset", "Upload-Length", "Upload-Metadata",
               "Upload-Checksum", "Location", "Tus-Version", "Tus-Extension", "Tus-Max-Size",
               "Upload-Expires", "Retry-After"]


def _broker_problems(celery) -> list[str]:
    try:
        with celery.connection_for_write() as conn:
            conn.ensure_connection(max_retries=1, timeout=2)
    except Exception as exc:  # any transport error makes us unready
        return [f"broker {celery.conf.broker_url.split('@')[-1]} is not reachable: {exc}"]
    return []


def _database_problems(engine) -> list[str]:
    from sqlalchemy import text

    try:
        with engine.connect() as conn:
            conn.execute(text("SELECT 1"))
    except Exception as exc:  # any driver error makes us unready
        return [f"database is not reachable: {exc}"]
    return []


def create_app(settings: ApiSettings | None = None) -> FastAPI:
    """Build the gateway for ``settings`` (read from the environment when omitted)."""
    settings = settings or ApiSettings()
    app = FastAPI(title="Delta", version=__version__,
                  description="Avatars from RGB-D recordings: uploads, jobs, downloads. "
                  "Every /v1 route needs an API key (X-API-Key or Authorization: Bearer).")
    engine = make_engine(settings.database_url)
    init_db(engine)
    app.state.settings = settings
    app.state.engine = engine
    app.state.db = session_factory(engine)
    app.state.storage = open_storage(settings)
    app.state.celery = create_celery(settings)
    app.state.keys = KeyCache()
    app.state.buckets = make_buckets(settings.broker_url, settings.rate_limit_per_s,
                                     settings.rate_limit_burst)
    app.state.metrics = Metrics(app.state.db)
    app.add_middleware(MetricsMiddleware, metrics=app.state.metrics)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins,
                           allow_methods=["*"], allow_headers=["*"],
                           expose_headers=TUS_HEADERS)
    for module in (sessions, uploads, jobs, avatars, previews, dashboard, tenants, audit, keys):
        app.include_router(module.router)
    app.include_router(webhooks.router)

    @app.exception_handler(RequestValidationError)
    def _invalid_request(request: Request, exc: RequestValidationError) -> Response:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first.get("loc", ()))
        more = f" (and {len(exc.errors()) - 1} more)" if len(exc.errors()) > 1 else ""
        problem = f"{where}: {first['msg']}{more}"
        if first.get("type") == "json_invalid":  # loc is ("body", character position)
            why = (first.get("ctx") or {}).get("error", "")
            problem = (f"body: malformed JSON at character {first['loc'][-1]}"
                       + (f" ({why})" if why else ""))
        body = {"detail": problem,
                "errors": jsonable_encoder(exc.errors())}
        # ASCII escapes: the refused input may hold what UTF-8 cannot encode (lone surrogates)
        return Response(json.dumps(body, ensure_ascii=True, default=str), status_code=422,
                        media_type="application/json")

    @app.exception_handler(DeltaError)
    def _delta_error(request: Request, exc: DeltaError) -> JSONResponse:
        code = next((code for kind, code in ERROR_STATUS if isinstance(exc, kind)), 400)
        retry = {"Retry-After": str(RETRY_AFTER_S)} if code == 503 else None
        return JSONResponse({"detail": str(exc)}, status_code=code, headers=retry)

    @app.get("/healthz", tags=["probes"], summary="Liveness: the process answers.")
    def healthz() -> dict[str, str]:
        return {"status": "ok", "version": __version__}

    @app.get("/readyz", tags=["probes"], summary="Readiness: storage, database and broker.")
    def readyz() -> JSONResponse:
        problems = (app.state.storage.check() + _database_problems(engine)
                    + _broker_problems(app.state.celery))
        body = {"status": "ok" if not problems else "unavailable", "problems": problems}
        return JSONResponse(body, status_code=200 if not problems else 503)

    @app.get("/metrics", tags=["probes"], summary="Prometheus metrics.",
             response_class=Response)
    def metrics() -> Response:
        return Response(generate_latest(app.state.metrics.registry),
                        media_type=CONTENT_TYPE_LATEST)

    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    return app


def _openapi(app: FastAPI) -> dict:
    """FastAPI's schema, with the body every invalid request gets (``_invalid_request``)
    instead of FastAPI's own: ``detail`` is one line, ``errors`` the full list."""
    if app.openapi_schema is None:
        from fastapi.openapi.utils import get_openapi

        spec = get_openapi(title=app.title, version=app.version, description=app.description,
                           routes=app.routes)
        schemas = spec.get("components", {}).get("schemas", {})
        if "HTTPValidationError" in schemas:
            schemas["HTTPValidationError"] = {
                "title": "HTTPValidationError", "type": "object", "required": ["detail"],
                "description": "An invalid request (a malformed JSON body included): 422.",
                "properties": {
                    "detail": {"type": "string", "title": "Detail",
                               "description": "One line naming the first problem."},
                    "errors": {"type": "array", "title": "Errors",
                               "items": {"$ref": "#/components/schemas/ValidationError"}}}}
        app.openapi_schema = spec
    return app.openapi_schema
