"""Queueing: the Celery application (broker from settings, explicit queues, late
acknowledgement) and sending a job's stages to it.

The gateway only sends; ``delta worker`` consumes with the same app. Tasks
(``services.worker.tasks``, named by string: senders never import them) take ids, never
arrays; they are idempotent so that ``acks_late`` is safe: a task whose worker died is
delivered again (Redis: after ``visibility_timeout_s``). Job state lives in the job database,
so no result backend is used.
Celery beat (``delta beat``) sends ``delta.retention`` every ``retention_interval_s`` and the
lease sweeper ``delta.reclaim`` every ``RECLAIM_EVERY_S`` to the ``export`` queue (short tasks):
a stage whose worker stopped beating (``services.worker.runner.LEASE_S``) is sent again long
before the broker would redeliver it.
"""

from __future__ import annotations

from celery import Celery, chain
from kombu import Exchange, Queue
from sqlalchemy.orm import Session

from services import jobs
from services.errors import Unavailable
from services.models import Job
from services.settings import ServiceSettings

QUEUES = ("stage1", "stage2", "stage3", "export")
#: The gateway gives up publishing after about a second: its caller gets a 503 instead.
GATEWAY_RETRY = {"max_retries": 2, "interval_start": 0.2, "interval_step": 0.3,
                 "interval_max": 0.5}
#: How often beat sends ``delta.reclaim``; one not started by then is dropped (the next one
#: comes).
RECLAIM_EVERY_S = 30.0


def create_celery(settings: ServiceSettings | None = None) -> Celery:
    """The app for ``settings``; the gateway uses it to send, ``delta worker`` to consume (with
    worker settings, whose ``stage_time_limit_s`` becomes the tasks' time limit)."""
    settings = settings or ServiceSettings()
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    celery = Celery("delta", broker=settings.broker_url, include=["services.worker.tasks"])
    limit = getattr(settings, "stage_time_limit_s", None)
    celery.conf.update(
        # one direct exchange per queue: a task sent to a queue reaches that queue only
        task_queues=[Queue(q, Exchange(q, type="direct"), routing_key=q) for q in QUEUES],
        task_routes={**{f"delta.{q}": {"queue": q} for q in QUEUES},
                     "delta.stage2_part": {"queue": "stage2"},
                     "delta.stage2_merge": {"queue": "stage2"},
                     "delta.retention": {"queue": "export"},
                     "delta.reclaim": {"queue": "export"}},
        beat_schedule={"retention": {"task": "delta.retention",
                                     "schedule": float(settings.retention_interval_s),
                                     "options": {"queue": "export"}},
                       "reclaim": {"task": "delta.reclaim", "schedule": RECLAIM_EVERY_S,
                                   "options": {"queue": "export",
                                               "expires": RECLAIM_EVERY_S}}},
        task_create_missing_queues=False,
        task_default_queue="stage1",
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        task_ignore_result=True,
        task_soft_time_limit=limit,
        task_time_limit=limit + 60 if limit else None,
        worker_prefetch_multiplier=1,
        worker_hijack_root_logger=False,
        task_serializer="json",
        accept_content=["json"],
        broker_connection_retry_on_startup=True,
        broker_connection_max_retries=None,
        # a worker publishing the next stage of a chain rides out a broker restart (~1 min)
        task_publish_retry_policy={"max_retries": 30, "interval_start": 0.5,
                                   "interval_step": 0.5, "interval_max": 2.0},
    )
    if settings.broker_url.startswith(("redis://", "rediss://")):
        celery.conf.broker_transport_options = {"visibility_timeout": settings.visibility_timeout_s}
    return celery


def declare_queues(celery: Celery) -> None:
    """Create every queue on the broker now. Brokers that keep queues in a database (the
    embedded SQLite one) create a queue on first use with a plain insert, so processes that
    first use a queue at the same moment collide; ``delta serve`` declares them once, before
    its worker and beat start."""
    with celery.connection_for_write() as conn:
        conn.ensure_connection(max_retries=3)
        channel = conn.default_channel
        for queue in celery.conf.task_queues:
            queue.bind(channel).declare()


def stage_signature(celery: Celery, stage: str, job_id: str):
    """The immutable signature of ``stage``'s task for ``job_id``, routed to its queue."""
    return celery.signature(f"delta.{stage}", args=(job_id,), immutable=True, queue=stage)


def send_job(celery: Celery, job_id: str, stages: list[str],
             retry_policy: dict | None = None) -> None:
    """Queue ``stages`` of a job as one chain: each stage starts when the one before is done.
    Publishing gives up after ``retry_policy`` (default: the gateway's, about a second)."""
    chain(*(stage_signature(celery, s, job_id) for s in stages)).apply_async(
        retry_policy=retry_policy or GATEWAY_RETRY)


def queue_job(db: Session, celery: Celery, job: Job, stages: list[str]) -> None:
    """Send ``job``'s ``stages``; a broker that cannot be reached fails the job (committed) and
    raises ``Unavailable`` (retry later)."""
    try:
        send_job(celery, job.id, stages)
    except Exception as exc:  # kombu raises transport-specific errors
        jobs.fail(job, None, f"could not queue the job, broker unreachable: {exc}")
        db.commit()
        raise Unavailable(job.error) from None
