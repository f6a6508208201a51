"""The Celery application: broker from settings, explicit queues, late acknowledgement.

Tasks take ids, never arrays; they are idempotent so that ``acks_late`` is safe.
"""

from __future__ import annotations

from celery import Celery
from kombu import Queue

from services.worker.settings import WorkerSettings

QUEUES = ("stage1", "stage2", "stage3", "export")


def create_celery(settings: WorkerSettings | None = None) -> Celery:
    settings = settings or WorkerSettings()
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    celery = Celery("delta", broker=settings.broker_url)
    celery.conf.update(
        task_queues=[Queue(q) for q in QUEUES],
        task_create_missing_queues=False,
        task_default_queue="stage1",
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_serializer="json",
        accept_content=["json"],
        broker_connection_retry_on_startup=True,
    )
    return celery


app = create_celery()
