"""``delta serve``: run the gateway with uvicorn (embedded defaults: no external servers)."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("serve", help="run the HTTP gateway (and dashboard)")
    p.add_argument("--host", help="interface to bind (default DELTA_HOST or 127.0.0.1)")
    p.add_argument("--port", type=int, help="port to bind (default DELTA_PORT or 8000)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import uvicorn
    from pydantic import ValidationError

    from delta_core.errors import ConfigError
    from services.api.app import create_app
    from services.api.settings import ApiSettings

    try:
        settings = ApiSettings()
    except ValidationError as exc:
        raise ConfigError(exc.errors()[0]["msg"]) from None
    host = args.host or settings.host
    port = args.port or settings.port
    print(f"delta: serving on http://{host}:{port} (storage {settings.storage_url})", flush=True)
    uvicorn.run(create_app(settings), host=host, port=port, log_level="info")
    return 0
