"""The FastAPI application factory and its health probes."""

from __future__ import annotations

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import JSONResponse

from delta_core import __version__
from services.api.settings import ApiSettings
from services.storage import open_storage


def create_app(settings: ApiSettings | None = None) -> FastAPI:
    """Build the gateway for ``settings`` (read from the environment when omitted)."""
    settings = settings or ApiSettings()
    app = FastAPI(title="Delta", version=__version__,
                  description="Avatars from RGB-D recordings: uploads, jobs, downloads.")
    app.state.settings = settings
    app.state.storage = open_storage(settings)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins,
                           allow_methods=["*"], allow_headers=["*"])

    @app.get("/healthz", tags=["probes"], summary="Liveness: the process answers.")
    def healthz() -> dict[str, str]:
        return {"status": "ok", "version": __version__}

    @app.get("/readyz", tags=["probes"], summary="Readiness: storage is reachable.")
    def readyz() -> JSONResponse:
        problems = app.state.storage.check()
        body = {"status": "ok" if not problems else "unavailable", "problems": problems}
        return JSONResponse(body, status_code=200 if not problems else 503)

    return app
