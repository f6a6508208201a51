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
before the broker would redeliver it; the outbox sweeper ``delta.outbox`` every
``OUTBOX_EVERY_S``; and the webhook sweeper ``delta.webhook_sweep`` every
``WEBHOOK_SWEEP_EVERY_S``. Webhook deliveries (``delta.webhook``) go to the ``export`` queue
too (``services.worker.webhooks``).

A job's stages reach the broker through the transactional outbox (``services.outbox``), one
stage at a time: ``queue_job`` (the gateway's finalise and retry) records the message with the
job, commits, then sends its first stage; the worker that finishes a stage records the message
of the stages left in the transaction that records the stage's end (``hold_next``) and sends
it after the commit (``send_held``), and so does the lease sweeper when it sends a lost stage
again. When the broker is down the message stays in the outbox (the job ``queued``, or
``running`` between two stages) and ``sweep_outbox`` (beat, and the gateway as it starts)
sends it once the broker is back: an outage delays a job and never fails it. Stage 2's part
and merge messages (``delta.stage2_part``, ``delta.stage2_merge``) go the same way, one
outbox row per task message: recorded in the transaction that records the step sending them
(``hold_task``), sent after the commit (``send_held_tasks``), left to the sweeper when the
broker is down.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from functools import partial

from celery import Celery
from kombu import Exchange, Queue
from sqlalchemy.orm import Session, sessionmaker

from services import outbox
from services.errors import Unavailable
from services.models import Job, OutboxMessage
from services.settings import ServiceSettings

log = logging.getLogger(__name__)

QUEUES = ("stage1", "stage2", "stage3", "export")
#: The gateway gives up publishing after about a second: its caller gets a 503 instead.
GATEWAY_RETRY = {"max_retries": 2, "interval_start": 0.2, "interval_step": 0.3,
                 "interval_max": 0.5}
#: A worker queueing a job's next stage gives up after about 4 s: the message stays in the
#: outbox, whose sweeper sends it once the broker is back.
WORKER_RETRY = {"max_retries": 4, "interval_start": 0.5, "interval_step": 0.5,
                "interval_max": 1.5}
#: How often beat sends ``delta.reclaim``; one not started by then is dropped (the next one
#: comes).
RECLAIM_EVERY_S = 30.0
#: How often beat sends the outbox sweeper ``delta.outbox`` (messages the broker missed).
OUTBOX_EVERY_S = 10.0
#: How often beat sends the webhook sweeper ``delta.webhook_sweep`` (deliveries due).
WEBHOOK_SWEEP_EVERY_S = 10.0


def create_celery(settings: ServiceSettings | None = None) -> Celery:
    """The app for ``settings``; the gateway uses it to send, ``delta worker`` to consume (with
    worker settings, whose ``stage_time_limit_s`` becomes the tasks' time limit)."""
    settings = settings or ServiceSettings()
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    celery = Celery("delta", broker=settings.broker_url, include=["services.worker.tasks",
                                                              "services.worker.webhooks"])
    limit = getattr(settings, "stage_time_limit_s", None)
    celery.conf.update(
        # one direct exchange per queue: a task sent to a queue reaches that queue only
        task_queues=[Queue(q, Exchange(q, type="direct"), routing_key=q) for q in QUEUES],
        task_routes={**{f"delta.{q}": {"queue": q} for q in QUEUES},
                     "delta.stage2_part": {"queue": "stage2"},
                     "delta.stage2_merge": {"queue": "stage2"},
                     "delta.retention": {"queue": "export"},
                     "delta.reclaim": {"queue": "export"},
                     "delta.outbox": {"queue": "export"},
                     "delta.webhook": {"queue": "export"},
                     "delta.webhook_sweep": {"queue": "export"}},
        beat_schedule={"retention": {"task": "delta.retention",
                                     "schedule": float(settings.retention_interval_s),
                                     "options": {"queue": "export"}},
                       "reclaim": {"task": "delta.reclaim", "schedule": RECLAIM_EVERY_S,
                                   "options": {"queue": "export",
                                               "expires": RECLAIM_EVERY_S}},
                       "outbox": {"task": "delta.outbox", "schedule": OUTBOX_EVERY_S,
                                  "options": {"queue": "export", "expires": OUTBOX_EVERY_S}},
                       "webhooks": {"task": "delta.webhook_sweep",
                                    "schedule": WEBHOOK_SWEEP_EVERY_S,
                                    "options": {"queue": "export",
                                                "expires": WEBHOOK_SWEEP_EVERY_S}}},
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
        # a publish that names no retry policy (webhook deliveries) rides out a broker
        # restart (~1 min)
        task_publish_retry_policy={"max_retries": 30, "interval_start": 0.5,
                                   "interval_step": 0.5, "interval_max": 2.0},
    )
    if settings.broker_url.startswith(("redis://", "rediss://")):
        celery.conf.broker_transport_options = {"visibility_timeout": settings.visibility_timeout_s}
    return celery


def waiting(celery: Celery, queue: str) -> int:
    """How many messages wait in ``queue`` on the broker (received ones not counted); 0 for
    a queue no worker has declared yet."""
    from amqp.exceptions import ChannelError

    with celery.connection_for_read() as conn:
        try:
            return conn.default_channel.queue_declare(queue=queue, passive=True).message_count
        except ChannelError:  # not declared: nothing waits there
            return 0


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
    """Queue the first of a job's remaining ``stages``; the worker that finishes it queues the
    rest (``hold_next``, ``send_held``). Publishing gives up after ``retry_policy`` (default:
    the gateway's, about a second)."""
    stage_signature(celery, stages[0], job_id).apply_async(
        retry_policy=retry_policy or GATEWAY_RETRY)


def send_export(celery: Celery, avatar_id: str, fmt: str, options: dict, key: str) -> None:
    """Ask a worker to make an avatar export (``delta.export_file`` on the ``export`` queue,
    see ``services.exports``); ``Unavailable`` when the broker cannot be reached now."""
    try:
        celery.signature("delta.export_file", args=(avatar_id, fmt, options, key),
                         immutable=True, queue="export").apply_async(retry_policy=GATEWAY_RETRY)
    except Exception as exc:  # kombu raises transport-specific errors
        raise Unavailable(f"could not queue the export, broker unreachable: {exc}") from None


def queue_job(db: Session, celery: Celery, job: Job, stages: list[str]) -> bool:
    """Send ``job``'s ``stages`` through the outbox: the message is recorded in the caller's
    transaction, committed, then sent at once. True when the broker took it; False when it
    could not be reached: the job stays ``queued`` and the sweeper (``sweep_outbox``) sends it
    once the broker is back. Never fails the job."""
    message = outbox.add(db, job.id, stages)
    db.commit()
    return send_queued(db, celery, message.id, job.id, stages)


def hold_next(db: Session, job_id: str, stages: list[str]) -> tuple[int, list[str]] | None:
    """In the caller's transaction (the one that records a stage's end, or a lost stage):
    the outbox message of the job's ``stages`` still to run, held by the caller, who sends
    it after the commit (``send_held``); None when no stage is left."""
    if not stages:
        return None
    return outbox.add(db, job_id, stages).id, list(stages)


def send_held(factory: sessionmaker[Session], celery: Celery, job_id: str,
              held: tuple[int, list[str]] | None, retry_policy: dict | None = None) -> bool:
    """Send a message ``hold_next`` recorded (now committed), trying for ``retry_policy``
    (default ``WORKER_RETRY``, about 4 s); when the broker stays unreachable the message is
    released for the sweeper and False returned: the job waits, it does not fail."""
    if held is None:
        return True
    message_id, stages = held
    with factory() as db:
        return send_queued(db, celery, message_id, job_id, stages,
                           retry_policy or WORKER_RETRY)


def send_task(celery: Celery, name: str, args: list, queue: str,
              retry_policy: dict | None = None) -> None:
    """Publish task ``name`` with ``args`` to ``queue``, giving up after ``retry_policy``
    (default ``WORKER_RETRY``, about 4 s)."""
    celery.signature(name, args=tuple(args), immutable=True, queue=queue).apply_async(
        retry_policy=retry_policy or WORKER_RETRY)


def hold_task(db: Session, job_id: str, name: str, args: list, queue: str) -> int:
    """In the caller's transaction (the one that records the step sending it): the outbox
    message of task ``name`` with ``args`` to ``queue`` for the job, held by the caller, who
    sends it after the commit (``send_held_tasks``); its id."""
    return outbox.add_task(db, job_id, name, args, queue).id


def send_held_tasks(factory: sessionmaker[Session], celery: Celery, job_id: str,
                    held: list[int], retry_policy: dict | None = None) -> bool:
    """Send the task messages ``hold_task`` recorded (now committed), in order, each trying
    for ``retry_policy`` (default ``WORKER_RETRY``); at the first the broker does not take,
    it and the rest are released for the sweeper and False returned: the job waits, it does
    not fail."""
    with factory() as db:
        for i, message_id in enumerate(held):
            message = db.get(OutboxMessage, message_id)
            if message is None:  # the job was deleted meanwhile
                continue
            name, args, queue = message.task, list(message.args), message.queue
            if not _send_recorded(db, message_id, job_id, f"{name} stays in the outbox",
                                  partial(send_task, celery, name, args, queue, retry_policy)):
                for rest in held[i + 1:]:
                    outbox.release(db, rest, "not tried: the broker was unreachable")
                db.commit()
                return False
    return True


def send_queued(db: Session, celery: Celery, message_id: int, job_id: str,
                stages: list[str], retry_policy: dict | None = None) -> bool:
    """Publish a held outbox message of stages and record the outcome (committed): sent, or
    released with the broker's error for the sweeper to try again. True when sent."""
    return _send_recorded(db, message_id, job_id, "its stages stay in the outbox",
                          partial(send_job, celery, job_id, stages, retry_policy))


def _send_recorded(db: Session, message_id: int, job_id: str, what: str,
                   publish: Callable[[], None]) -> bool:
    """``publish()`` a held outbox message and record the outcome (committed): sent, or
    released with the broker's error (logged with ``what``). True when sent."""
    try:
        publish()
    except Exception as exc:  # kombu raises transport-specific errors
        db.rollback()
        outbox.release(db, message_id, f"broker unreachable: {exc}")
        db.commit()
        log.warning("job %s: the broker is unreachable (%s); %s", job_id, exc, what)
        return False
    outbox.mark_sent(db, message_id)
    db.commit()
    return True


def sweep_outbox(factory: sessionmaker[Session], celery: Celery,
                 retry_policy: dict | None = None) -> dict[str, int]:
    """Send every outbox message (a job's stages, or a task message) that is unsent and held
    by nobody (``outbox.claim``), oldest first; one whose job is final or gone is dropped
    unsent; those sent a day ago are pruned. Stops at the first failure (the broker is down:
    the rest would fail too). Run by beat (``delta.outbox``) and as the gateway starts.
    Returns how many were sent, dropped, and failed (0 or 1)."""
    done = {"sent": 0, "dropped": 0, "failed": 0}
    with factory() as db:
        ids = outbox.pending(db)
        outbox.prune(db)
        db.commit()
    for message_id in ids:
        with factory() as db:
            message = outbox.claim(db, message_id)
            if message is None:  # sent or taken by another sender meanwhile
                db.rollback()
                continue
            job_id, stages = message.job_id, list(message.stages)
            task, args, queue = message.task, list(message.args or []), message.queue
            if not outbox.still_wanted(db, message):
                outbox.mark_sent(db, message_id, "dropped: the job is final or gone")
                db.commit()
                done["dropped"] += 1
                continue
            db.commit()
            if task is None:
                sent = send_queued(db, celery, message_id, job_id, stages, retry_policy)
            else:
                sent = _send_recorded(db, message_id, job_id, f"{task} stays in the outbox",
                                      partial(send_task, celery, task, args, queue,
                                              retry_policy or GATEWAY_RETRY))
            if not sent:
                done["failed"] += 1
                break
            done["sent"] += 1
            log.info("job %s: %s sent from the outbox", job_id, task or stages)
    return done
