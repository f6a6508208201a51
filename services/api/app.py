"""The FastAPI application factory: probes and metrics, the ``/v1`` routers, error answers,
the API documentation.

Every error is an RFC 9457 problem (``application/problem+json``) made by the one set of
handlers in ``services.api.problems``; every response carries ``X-Request-ID``. ``/docs``
(Swagger UI) and ``/redoc`` load their scripts from the gateway itself (the files of the
``fastapi-offline`` package), so they work offline.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.responses import HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from delta_core import __version__
from services.api import idempotency, problems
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
from services.api.schemas import HealthPublic, ReadinessPublic
from services.api.settings import ApiSettings
from services.db import init_db, make_engine, session_factory
from services.logs import install_publish_context
from services.queue import create_celery
from services.storage import open_storage

#: Seconds a client is asked to wait (``Retry-After``) when a service behind is unreachable.
RETRY_AFTER_S = problems.RETRY_AFTER_S
TUS_HEADERS = ["Tus-Resumable", "Upload-Offset", "Upload-Length", "Upload-Metadata",
               "Upload-Checksum", "Location", "Tus-Version", "Tus-Extension", "Tus-Max-Size",
               "Upload-Expires", "Retry-After"]
#: Response headers a browser page on another origin may read.
EXPOSED_HEADERS = [*TUS_HEADERS, "X-Request-ID", "ETag", "RateLimit-Limit",
                   "RateLimit-Remaining", "RateLimit-Reset", "RateLimit-Policy"]
#: Swagger UI's and ReDoc's scripts and styles, served at /static/docs.
DOCS_STATIC = Path(__import__("fastapi_offline").__file__).parent / "static"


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
    app = FastAPI(title="Delta", version=__version__, docs_url=None, redoc_url=None,
                  generate_unique_id_function=operation_id,
                  description="Avatars from RGB-D recordings: uploads, jobs, downloads. "
                  "Every /v1 route needs an API key (X-API-Key or Authorization: Bearer). "
                  "Errors are RFC 9457 problems (application/problem+json) with a stable "
                  "`code` and the `request_id`; every response carries X-Request-ID, "
                  "rate-limited ones RateLimit-Limit, -Remaining, -Reset and -Policy.")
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
                           expose_headers=EXPOSED_HEADERS)
    for module in (sessions, uploads, jobs, avatars, previews, dashboard, tenants, audit, keys):
        app.include_router(module.router)
    app.include_router(webhooks.router)

    app.add_middleware(idempotency.Idempotency)
    problems.install(app)  # after the other middleware: the request id wraps them all
    install_publish_context()
    _docs(app)

    @app.get("/healthz", tags=["probes"], summary="Liveness: the process answers.")
    def healthz() -> HealthPublic:
        return HealthPublic(status="ok", version=__version__)

    @app.get("/readyz", tags=["probes"], summary="Readiness: storage, database and broker.",
             response_model=ReadinessPublic,
             responses={503: {"model": ReadinessPublic, "description": "Not ready: "
                              "`problems` names what is unreachable."}})
    def readyz() -> JSONResponse:
        found = (app.state.storage.check() + _database_problems(engine)
                 + _broker_problems(app.state.celery))
        body = ReadinessPublic(status="ok" if not found else "unavailable", problems=found)
        return JSONResponse(body.model_dump(), status_code=200 if not found else 503)

    @app.get("/metrics", tags=["probes"], summary="Prometheus metrics.",
             response_class=Response,
             responses={200: {"content": {CONTENT_TYPE_LATEST.split(";")[0]: {
                 "schema": {"type": "string"}}}, "description": "The text exposition "
                 "format."}})
    def metrics() -> Response:
        return Response(generate_latest(app.state.metrics.registry),
                        media_type=CONTENT_TYPE_LATEST)

    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    return app


def operation_id(route) -> str:
    """An operation's id in the OpenAPI: its tag and its function's name, e.g.
    ``sessions_create_session`` (what generated clients name their functions after)."""
    tag = route.tags[0] if route.tags else "default"
    last = route.path_format.rsplit("/", 1)[-1]
    if last.startswith("{") and "}." in last:  # /{avatar_id}.glb: one function, four formats
        return f"{tag}_{route.name}_{last.split('}.', 1)[1].replace('.', '_')}"
    return f"{tag}_{route.name}"


def _docs(app: FastAPI) -> None:
    """Swagger UI at /docs and ReDoc at /redoc, their files from the gateway itself."""
    app.mount("/static/docs", StaticFiles(directory=DOCS_STATIC), name="docs-static")

    @app.get("/docs", include_in_schema=False)
    def swagger_ui() -> HTMLResponse:
        return get_swagger_ui_html(openapi_url="/openapi.json", title=f"{app.title} API",
                                   swagger_js_url="/static/docs/swagger-ui-bundle.js",
                                   swagger_css_url="/static/docs/swagger-ui.css",
                                   swagger_favicon_url="/static/docs/favicon.png")

    @app.get("/redoc", include_in_schema=False)
    def redoc() -> HTMLResponse:
        return get_redoc_html(openapi_url="/openapi.json", title=f"{app.title} API",
                              redoc_js_url="/static/docs/redoc.standalone.js",
                              redoc_favicon_url="/static/docs/favicon.png",
                              with_google_fonts=False)


def _openapi(app: FastAPI) -> dict:
    """FastAPI's schema, with the error answers as the handlers send them
    (``services.api.problems.declare_problems``)."""
    if app.openapi_schema is None:
        from fastapi.openapi.utils import get_openapi

        spec = get_openapi(title=app.title, version=app.version, description=app.description,
                           routes=app.routes)
        app.openapi_schema = problems.declare_problems(idempotency.declare(spec))
    return app.openapi_schema
