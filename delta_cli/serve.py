"""``delta serve``: run the gateway with uvicorn, and (embedded default) one stage worker.

Before serving, the job database's schema is upgraded to the head revision (``delta db
upgrade``; nothing to do when a deployment's one-shot step did it already).

With ``DELTA_EMBEDDED_WORKER`` on (the default) a ``delta worker`` process and the scheduler
of periodic tasks (``delta beat``: retention) start beside the gateway and stop with it, so one
command runs the whole service on one machine.

``--workers N`` runs N gateway processes on one port (uvicorn's process manager), for more
requests a second than one process serves: each keeps its own caches (keys, job answers); the
rate limits are shared through Redis (per process with another broker).

Logging is ``services.logs``'s (``DELTA_LOG_FORMAT``, ``DELTA_LOG_LEVEL``, ``DELTA_ACCESS_LOG``);
``--demo`` turns the access log off, so that the demo's progress lines stand out.
"""

from __future__ import annotations

import argparse
import time


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("serve", help="run the HTTP gateway (and, by default, a worker)")
    p.add_argument("--host", help="interface to bind (default DELTA_HOST or 127.0.0.1)")
    p.add_argument("--port", type=int, help="port to bind (default DELTA_PORT or 8000)")
    p.add_argument("--workers", type=int, default=1, metavar="N",
                   help="gateway processes serving the port (default 1; how many: "
                        "docs/operations/sizing.md)")
    p.add_argument("--no-worker", action="store_true",
                   help="do not start a worker beside the gateway (workers run elsewhere)")
    p.add_argument("--demo", action="store_true",
                   help="once up, send a delta synth recording through the service and print "
                        "where its avatar can be downloaded")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import os
    import signal
    import subprocess
    import sys
    import threading

    import uvicorn

    from delta_cli.common import load_settings
    from delta_core.errors import ConfigError
    from services.api.app import create_app
    from services.api.settings import ApiSettings
    from services.db import make_engine, upgrade
    from services.logs import configure_logging

    if args.workers < 1:
        raise ConfigError(f"--workers must be at least 1 (got {args.workers})")
    settings = load_settings(ApiSettings)
    access_log = settings.access_log and not args.demo  # the demo's lines stay readable
    configure_logging(settings.log_format, settings.log_level, access_log=access_log)
    engine = make_engine(settings.database_url)  # the start-up step: the schema to the head
    try:
        upgrade(engine)
    finally:
        engine.dispose()
    host = args.host or settings.host
    port = args.port or settings.port
    helpers = []
    if settings.embedded_worker and not args.no_worker:
        from services.queue import create_celery, declare_queues

        declare_queues(create_celery(settings))
        helpers = [subprocess.Popen([sys.executable, "-m", "delta_cli", cmd],
                                    preexec_fn=_die_with_parent) for cmd in ("worker", "beat")]
    print(f"delta: serving on http://{host}:{port} (storage {settings.storage_url}, "
          f"{'one embedded worker and beat' if helpers else 'no worker here'})", flush=True)
    if args.demo:
        threading.Thread(target=_demo, args=(f"http://{host}:{port}", settings),
                         daemon=True).start()
    # uvicorn re-raises SIGTERM after its own shutdown: as SystemExit, so that the worker is
    # stopped below (and _die_with_parent covers a gateway that is killed outright)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    try:
        if args.workers == 1:
            uvicorn.run(create_app(settings), host=host, port=port, log_config=None,
                        log_level=settings.log_level.lower(), access_log=access_log)
        else:  # each process imports the app itself
            os.environ["DELTA_ACCESS_LOG"] = "true" if access_log else "false"
            uvicorn.run("delta_cli.serve:worker_app", factory=True, workers=args.workers,
                        host=host, port=port, log_config=None,
                        log_level=settings.log_level.lower(), access_log=access_log)
    finally:
        for proc in helpers:
            proc.terminate()
        for proc in helpers:
            try:
                proc.wait(30)
            except subprocess.TimeoutExpired:
                proc.kill()
    return 0


def worker_app():
    """The gateway of one of ``--workers`` processes, its logging set up like the parent's
    (uvicorn calls this in each process)."""
    from delta_cli.common import load_settings
    from services.api.app import create_app
    from services.api.settings import ApiSettings
    from services.logs import configure_logging

    settings = load_settings(ApiSettings)
    configure_logging(settings.log_format, settings.log_level, access_log=settings.access_log)
    return create_app(settings)


def _demo(base: str, settings) -> None:
    import httpx

    from delta_cli.demo import run_demo

    for _ in range(300):  # until the gateway answers
        try:
            if httpx.get(base + "/healthz").status_code == 200:
                break
        except httpx.HTTPError:
            time.sleep(0.2)
    try:
        run_demo(base, settings, say=lambda line: print(line, flush=True))
    except Exception as exc:  # the demo is a show: say what went wrong, keep serving
        print(f"demo: failed: {type(exc).__name__}: {exc}", flush=True)


def _die_with_parent() -> None:
    """In the embedded worker before exec: get SIGTERM when the gateway process ends (Linux)."""
    import ctypes
    import signal

    pr_set_pdeathsig = 1
    ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, signal.SIGTERM)
