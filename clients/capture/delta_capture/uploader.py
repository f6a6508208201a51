"""Send the queued recordings: scan session, resumable upload, finalise; each step's result
is written to the queue entry as soon as it is known, so a restart repeats nothing that
reached the server. A server that cannot be reached is tried again with back-off."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TypeVar

from delta_client import Backoff, DeltaClient, DeltaClientError, Job
from delta_client.retry import Retrier

from delta_capture.spool import Entry, Spool

T = TypeVar("T")
#: Answers that refuse the recording itself: sending it again cannot help.
REFUSED_STATUSES = (413, 422)
Say = Callable[[str], None]
Progress = Callable[[int, int], None]


def _retrying(call: Callable[[], T], backoff: Backoff, say: Say, what: str) -> T:
    retrier = Retrier(backoff)
    while True:
        try:
            return call()
        except DeltaClientError as exc:
            wait = retrier.next_wait() if exc.retryable else None
            if wait is None:
                raise
            say(f"{what}: {exc.detail}; trying again in {wait:.0f} s")
            time.sleep(wait)


def _finalised_job(client: DeltaClient, entry: Entry, exc: DeltaClientError) -> Job:
    """The job of a session finalised by an earlier run that died before saving its id."""
    items = client.jobs(session_id=entry.session_id, limit=1).items
    if not items:
        raise exc
    return items[0]


def send(client: DeltaClient, spool: Spool, entry: Entry, *, backoff: Backoff,
         chunk_bytes: int = 4 << 20, max_bytes_per_s: float | None = None, say: Say = print,
         progress: Callable[[Entry], Progress] | None = None) -> Entry:
    """Send one pending entry (resuming what an earlier run began) and move it to ``sent``;
    returns it with its ``job_id``. ``progress(entry)`` makes the ``(offset, length)``
    callback of its upload; ``max_bytes_per_s`` caps its rate."""
    if entry.session_id is None:
        session_id = _retrying(lambda: client.create_session(entry.label, entry.subject_sex),
                               backoff, say, "creating the scan session")
        entry = spool.update(entry, session_id=session_id)
    if entry.job_id is None:
        result = client.upload(
            entry.session_id, spool.archive(entry), journal=spool.journal(entry),
            chunk_bytes=chunk_bytes, backoff=backoff, max_bytes_per_s=max_bytes_per_s,
            on_progress=progress(entry) if progress else None,
            on_retry=lambda exc, wait: say(f"upload: {exc.detail}; trying again in "
                                           f"{wait:.0f} s"))
        if result.resumed_from:
            say(f"upload resumed at {result.resumed_from} of {result.length} bytes "
                f"(sent {result.sent_bytes} this time)")
        try:
            job = _retrying(lambda: client.finalise(entry.session_id), backoff, say,
                            "finalising")
        except DeltaClientError as exc:
            if exc.status != 409 or "finalised" not in exc.detail:
                raise
            job = _finalised_job(client, entry, exc)
        entry = spool.update(entry, job_id=job.id)
    spool.mark_sent(entry)
    say(f"recording {entry.id} sent; job {entry.job_id}: {client.job_url(entry.job_id)}")
    return entry


def send_pending(client: DeltaClient, spool: Spool, *, backoff: Backoff,
                 chunk_bytes: int = 4 << 20, max_bytes_per_s: float | None = None,
                 say: Say = print, progress: Callable[[Entry], Progress] | None = None
                 ) -> list[Entry]:
    """Send every pending entry, oldest first; returns them as sent. A recording the service
    refuses (too large, invalid: 413, 422) moves to ``refused`` and its error is raised after
    the others were tried; any other error (server unreachable, key refused) stops at once and
    leaves the entries queued."""
    sent, failures = [], []
    for entry in spool.pending():
        try:
            sent.append(send(client, spool, entry, backoff=backoff, chunk_bytes=chunk_bytes,
                             max_bytes_per_s=max_bytes_per_s, say=say, progress=progress))
        except DeltaClientError as exc:
            if exc.status not in REFUSED_STATUSES:
                raise
            where = spool.mark_refused(entry, exc.detail)
            say(f"recording {entry.id} refused: {exc.detail} (kept in {where})")
            failures.append(exc)
    if failures:
        raise failures[0]
    return sent
