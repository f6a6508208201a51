"""``delta worker``: run a Celery stage worker on the configured broker."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("worker", help="run a Celery stage worker")
    p.add_argument("--queues", help="comma-separated queues (default DELTA_QUEUES or all)")
    p.add_argument("--concurrency", type=int, help="jobs at once (default DELTA_CONCURRENCY)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from pydantic import ValidationError

    from delta_core.errors import ConfigError
    from services.worker.celery_app import create_celery
    from services.worker.settings import WorkerSettings

    try:
        settings = WorkerSettings()
    except ValidationError as exc:
        raise ConfigError(exc.errors()[0]["msg"]) from None
    queues = args.queues or ",".join(settings.queues)
    celery = create_celery(settings)
    celery.worker_main(["worker", "--loglevel=INFO", "-Q", queues,
                        f"--concurrency={args.concurrency or settings.concurrency}",
                        "--pool=solo" if (args.concurrency or settings.concurrency) == 1
                        else "--pool=prefork"])
    return 0
