"""The transactional outbox: what is to be sent to the broker, recorded in the job database in
the same transaction as the job it belongs to, so that a committed job is never without its
message and a broker outage only delays it.

A message (``OutboxMessage``) holds a job's stages (``add``) or one task message of the job
(``add_task``: stage 2's parts and merges). It is added with the job (or the step that sends
it), held by its adder for
``CLAIM_S`` seconds (the adder sends it right after the commit), then ``mark_sent``; one whose
send failed is ``release``-d with the reason. The sweeper (``services.queue.sweep_outbox``)
takes the unsent ones that nobody holds (``claim``: a compare-and-set on ``claimed_until``)
and sends them. Delivery is at least once: a sender that dies between the broker's answer and
``mark_sent`` leaves its message to be sent again, which the workers' claim of a stage
(``services.jobs.claim_stage``) makes harmless. These functions read and write in the
caller's transaction.
"""

from __future__ import annotations

from datetime import timedelta

from sqlalchemy import delete, func, or_, select, update
from sqlalchemy.orm import Session

from services.models import FINAL_JOB_STATES, Job, OutboxMessage, utcnow

#: How long a sender holds a message it is sending; after that the sweeper may take it.
CLAIM_S = 30.0
#: Sent messages are kept this long (to see what was sent when), then pruned by the sweeper.
KEEP_SENT_S = 86400.0


def add(db: Session, job_id: str, stages: list[str]) -> OutboxMessage:
    """Record that ``stages`` of the job are to be sent, held by the caller (who sends it
    after committing)."""
    message = OutboxMessage(job_id=job_id, stages=list(stages), attempts=1,
                            claimed_until=utcnow() + timedelta(seconds=CLAIM_S))
    db.add(message)
    db.flush()
    return message


def add_task(db: Session, job_id: str, task: str, args: list, queue: str) -> OutboxMessage:
    """Record that task ``task`` with ``args`` is to be sent to ``queue`` for the job, held by
    the caller (who sends it after committing)."""
    message = OutboxMessage(job_id=job_id, stages=[], task=task, args=list(args), queue=queue,
                            attempts=1, claimed_until=utcnow() + timedelta(seconds=CLAIM_S))
    db.add(message)
    db.flush()
    return message


def pending(db: Session, limit: int = 100) -> list[int]:
    """Ids of unsent messages nobody holds now, oldest first."""
    now = utcnow()
    return list(db.scalars(select(OutboxMessage.id).where(
        OutboxMessage.sent_at.is_(None),
        or_(OutboxMessage.claimed_until.is_(None), OutboxMessage.claimed_until < now))
        .order_by(OutboxMessage.id).limit(limit)))


def claim(db: Session, message_id: int) -> OutboxMessage | None:
    """Hold the message for ``CLAIM_S`` if it is unsent and nobody holds it (compare-and-set:
    of two sweepers, one gets it); None otherwise."""
    now = utcnow()
    done = db.execute(update(OutboxMessage).where(
        OutboxMessage.id == message_id, OutboxMessage.sent_at.is_(None),
        or_(OutboxMessage.claimed_until.is_(None), OutboxMessage.claimed_until < now))
        .values(claimed_until=now + timedelta(seconds=CLAIM_S),
                attempts=OutboxMessage.attempts + 1)
        .execution_options(synchronize_session=False))
    if done.rowcount != 1:
        return None
    return db.get(OutboxMessage, message_id, populate_existing=True)


def still_wanted(db: Session, message: OutboxMessage) -> bool:
    """The message's job is there and not final (a cancelled or deleted job needs nothing
    sent)."""
    job = db.get(Job, message.job_id)
    return job is not None and job.state not in FINAL_JOB_STATES


def mark_sent(db: Session, message_id: int, note: str | None = None) -> None:
    """The broker took the message (or, with ``note``, it is dropped: its job needs nothing)."""
    db.execute(update(OutboxMessage).where(OutboxMessage.id == message_id)
               .values(sent_at=utcnow(), claimed_until=None, error=note)
               .execution_options(synchronize_session=False))


def release(db: Session, message_id: int, error: str) -> None:
    """Sending failed: anyone may take the message again; ``error`` says why."""
    db.execute(update(OutboxMessage).where(OutboxMessage.id == message_id)
               .values(claimed_until=None, error=error[:2000])
               .execution_options(synchronize_session=False))


def unsent_of(db: Session, job_id: str) -> list[OutboxMessage]:
    """The job's messages not sent yet, oldest first."""
    return list(db.scalars(select(OutboxMessage).where(
        OutboxMessage.job_id == job_id, OutboxMessage.sent_at.is_(None))
        .order_by(OutboxMessage.id)))


def unclaimed(db: Session, older_than_s: float, now=None) -> list[tuple[str, str]]:
    """``(job id, stage)`` of jobs whose latest message of stages was sent more than
    ``older_than_s`` ago while no worker has claimed its first stage since (the job not
    final, that stage without a record): the message is waiting in its queue, or it was
    lost with the worker that received it (killed before claiming the stage; the broker gives
    it back only after its visibility timeout). ``delta.reclaim`` sends those whose queue is
    empty again."""
    cutoff = (now or utcnow()) - timedelta(seconds=older_than_s)
    latest = (select(func.max(OutboxMessage.id).label("id"))
              .where(OutboxMessage.task.is_(None))  # a job's stages, not its task messages
              .group_by(OutboxMessage.job_id).subquery())
    rows = db.execute(select(OutboxMessage, Job)
                      .join(latest, OutboxMessage.id == latest.c.id)
                      .join(Job, Job.id == OutboxMessage.job_id)
                      .where(OutboxMessage.sent_at.is_not(None), OutboxMessage.sent_at < cutoff,
                             OutboxMessage.error.is_(None),
                             Job.state.not_in(FINAL_JOB_STATES))
                      .order_by(OutboxMessage.id))
    return [(job.id, message.stages[0]) for message, job in rows
            if message.stages and message.stages[0] not in (job.stages or {})]


def sent_for(db: Session, job_id: str, stage: str) -> int:
    """How many messages starting with ``stage`` were sent for the job."""
    return sum(1 for stages in db.scalars(select(OutboxMessage.stages).where(
        OutboxMessage.job_id == job_id, OutboxMessage.sent_at.is_not(None),
        OutboxMessage.task.is_(None)))
        if stages and stages[0] == stage)


def forget_job(db: Session, job_id: str) -> None:
    """Delete the job's messages, sent or not (the job's rows are being deleted)."""
    db.execute(delete(OutboxMessage).where(OutboxMessage.job_id == job_id)
               .execution_options(synchronize_session=False))


def prune(db: Session, older_than_s: float = KEEP_SENT_S) -> int:
    """Delete messages sent (or dropped) more than ``older_than_s`` ago; returns how many."""
    cutoff = utcnow() - timedelta(seconds=older_than_s)
    done = db.execute(delete(OutboxMessage).where(OutboxMessage.sent_at.is_not(None),
                                                  OutboxMessage.sent_at < cutoff)
                      .execution_options(synchronize_session=False))
    return done.rowcount

