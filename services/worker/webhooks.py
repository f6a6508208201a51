"""Webhook delivery on the workers: ``delta.webhook`` POSTs one delivery's event, signed, to
its endpoint and records the attempt; ``delta.webhook_sweep`` (Celery beat, every
``services.queue.WEBHOOK_SWEEP_EVERY_S``) attempts the deliveries that are due and were not
queued (the broker was down, or a retry's message was lost). Both run on the ``export`` queue.

In a worker, every transaction that records deliveries (``services.webhooks.emit``: a stage
completed, an avatar saved, a job failed) queues ``delta.webhook`` for each once it commits
(``services.webhooks.on_commit``). An attempt fails on a connection error, a timeout
(``webhook_timeout_s``) or an answer other than 2xx; it is retried after
``webhook_backoff_s`` doubled each time (at most ``webhook_backoff_max_s``), as a task sent
with that countdown, up to ``webhook_max_attempts`` attempts. Redirects are not followed.
Delivery is at least once: a receiver drops events whose ``Delta-Event-Id`` it has seen.
"""

from __future__ import annotations

import logging
import time
from functools import cache

import httpx
from celery import Celery, shared_task, signals

from delta_core import __version__
from services import webhooks
from services.db import transaction
from services.worker import runner
from services.worker.settings import WorkerSettings

log = logging.getLogger(__name__)
#: Deliveries the sweeper attempts per run, and how long one must be overdue for it to take
#: it (a retry's own message normally comes first).
SWEEP_LIMIT = 20
SWEEP_GRACE_S = 5.0
#: How much of an endpoint's answer the log keeps when it is not a 2xx.
ANSWER_CHARS = 200


def send_deliveries(celery: Celery, delivery_ids: list[str], countdown: float | None = None
                    ) -> None:
    """Queue ``delta.webhook`` for each delivery (after ``countdown`` seconds)."""
    for delivery_id in delivery_ids:
        celery.signature("delta.webhook", args=(delivery_id,), queue="export").apply_async(
            countdown=countdown, retry_policy=celery.conf.task_publish_retry_policy)


def install(celery: Celery) -> None:
    """Queue the deliveries each committed transaction of this process records."""
    webhooks.on_commit(lambda ids: send_deliveries(celery, ids))


@signals.worker_init.connect
def _on_worker_init(sender=None, **_) -> None:
    """A worker starting (before its pool forks): its transactions queue their deliveries."""
    if sender is not None:
        install(sender.app)


@cache
def _client() -> httpx.Client:
    """This process's HTTP client (its connections and TLS set-up reused); no redirects."""
    return httpx.Client(follow_redirects=False)


def post(outgoing: webhooks.Outgoing, timeout_s: float) -> tuple[int | None, str | None, int]:
    """POST ``outgoing``'s body, signed now; returns the answer's status code (None: none),
    the error (None: a 2xx) and the milliseconds it took."""
    headers = {"Content-Type": "application/json",
               "User-Agent": f"Delta-Webhooks/{__version__}",
               webhooks.SIGNATURE_HEADER: webhooks.signature_header(outgoing.secret,
                                                                    outgoing.body),
               webhooks.EVENT_ID_HEADER: outgoing.event_id,
               "Delta-Event-Type": outgoing.event_type,
               "Delta-Delivery-Attempt": str(outgoing.attempt)}
    t0 = time.monotonic()
    status, error = None, None
    try:
        answer = _client().post(outgoing.url, content=outgoing.body, headers=headers,
                                timeout=timeout_s)
        status = answer.status_code
        if not 200 <= status < 300:
            error = f"HTTP {status}: {answer.text[:ANSWER_CHARS]}".rstrip(": ")
    except httpx.TimeoutException:
        error = f"timed out after {timeout_s:g} s"
    except httpx.HTTPError as exc:
        error = f"{type(exc).__name__}: {exc}"
    return status, error, round((time.monotonic() - t0) * 1000)


def deliver(factory, settings: WorkerSettings, delivery_id: str
            ) -> tuple[str, float | None]:
    """One attempt of a delivery, if it is due and nobody else holds it. Returns what
    happened (``sent``, ``failed``, ``retry``, ``not-due``, ``skip``) and, for ``retry`` and
    ``not-due``, the seconds until the next attempt is due."""
    with transaction(factory) as db:
        outgoing = webhooks.claim(db, delivery_id, settings.webhook_timeout_s + 30)
    if outgoing is None:
        return "skip", None
    if isinstance(outgoing, float):
        return "not-due", outgoing
    status, error, ms = post(outgoing, settings.webhook_timeout_s)
    with transaction(factory) as db:
        retry_at = webhooks.record_attempt(
            db, delivery_id, outgoing.attempt, status, error, ms,
            settings.webhook_max_attempts, settings.webhook_backoff_s,
            settings.webhook_backoff_max_s)
    if error is None:
        log.info("webhook %s (%s) delivered to %s: %s in %d ms", outgoing.event_id,
                 outgoing.event_type, outgoing.url, status, ms)
        return "sent", None
    if retry_at is None:
        log.warning("webhook %s to %s failed for good after %d attempts: %s",
                    outgoing.event_id, outgoing.url, outgoing.attempt, error)
        return "failed", None
    wait_s = max(0.0, (retry_at - webhooks.utcnow()).total_seconds())
    log.warning("webhook %s to %s: attempt %d failed (%s); next in %.1f s", outgoing.event_id,
                outgoing.url, outgoing.attempt, error, wait_s)
    return "retry", wait_s


@shared_task(bind=True, name="delta.webhook", acks_late=True)
def webhook(self, delivery_id: str) -> str:
    """Attempt a webhook delivery (by id); a failed attempt sends this task again with the
    back-off as its countdown, one not due yet is sent again for when it is."""
    ctx = runner.context()
    outcome, wait_s = deliver(ctx.db, ctx.settings, delivery_id)
    if wait_s is not None:
        send_deliveries(self.app, [delivery_id], countdown=wait_s + 0.05)
    return outcome


@shared_task(bind=True, name="delta.webhook_sweep", acks_late=True)
def webhook_sweep(self) -> dict:
    """Attempt the webhook deliveries due for ``SWEEP_GRACE_S`` and held by nobody (at most
    ``SWEEP_LIMIT``): those whose message never reached the broker."""
    ctx = runner.context()
    with ctx.db() as db:
        ids = webhooks.due(db, SWEEP_GRACE_S, SWEEP_LIMIT)
    done: dict[str, int] = {}
    for delivery_id in ids:
        outcome, wait_s = deliver(ctx.db, ctx.settings, delivery_id)
        if outcome == "retry":
            send_deliveries(self.app, [delivery_id], countdown=wait_s + 0.05)
        done[outcome] = done.get(outcome, 0) + 1
    if done:
        log.info("webhook sweep: %s", done)
    return done
