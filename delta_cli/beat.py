"""``delta beat``: run Celery beat, which sends the scheduled tasks (the retention task every
``DELTA_RETENTION_INTERVAL_S``, the lost-worker sweep every 30 s) to the broker; run exactly
one per deployment."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("beat", help="run the scheduler of periodic tasks (retention, lost "
                       "workers); one per deployment")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from delta_cli.common import load_settings
    from services.logs import install_celery_context
    from services.queue import create_celery
    from services.worker.settings import WorkerSettings

    settings = load_settings(WorkerSettings)
    install_celery_context(settings.log_format, settings.log_level)
    celery = create_celery(settings)
    celery.Beat(loglevel=settings.log_level,
                schedule=str(settings.data_dir / "beat-schedule")).run()
    return 0
