"""``delta worker``: run a Celery stage worker on the configured broker."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("worker", help="run a Celery stage worker")
    p.add_argument("--queues", help="comma-separated queues (default DELTA_QUEUES or all)")
    p.add_argument("--concurrency", type=int, help="jobs at once (default DELTA_CONCURRENCY)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from delta_cli.common import load_settings
    from delta_core.errors import ConfigError
    from services.logs import install_celery_context
    from services.queue import QUEUES, create_celery
    from services.worker.settings import WorkerSettings

    settings = load_settings(WorkerSettings)
    queues = args.queues.split(",") if args.queues else settings.queues
    unknown = sorted(set(queues) - set(QUEUES))
    if unknown:
        raise ConfigError(f"unknown queue(s) {', '.join(unknown)} (known: {', '.join(QUEUES)})")
    install_celery_context(settings.log_format, settings.log_level)  # its lines carry job ids
    celery = create_celery(settings)
    # prefork even for one job at a time: Celery enforces the stage time limit only there
    celery.worker_main(["worker", f"--loglevel={settings.log_level}", "-Q", ",".join(queues),
                        f"--concurrency={args.concurrency or settings.concurrency}",
                        "--pool=prefork", "--without-gossip", "--without-mingle"])
    return 0
