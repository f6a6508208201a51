"""Resumable uploads by the tus 1.0.0 protocol (creation, checksum), with a journal file.

The journal (a small JSON file) holds the upload's URL as soon as the server made it, so a
process that is killed or a machine that reboots asks the server how many bytes arrived
(``HEAD``) and sends only the rest. Every chunk carries a SHA-256 ``Upload-Checksum``: the
server discards a chunk that was cut off or damaged, so what it holds is always a prefix of
the file.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import httpx

from delta_client.errors import DeltaClientError
from delta_client.models import UploadResult
from delta_client.retry import DEFAULT_BACKOFF, Backoff, Retrier

TUS_VERSION = "1.0.0"
#: tus answers that a later try may fix: a damaged chunk (460), an offset that moved (409).
_RESYNC_STATUSES = frozenset({409, 460})

Send = Callable[..., httpx.Response]


@dataclass(frozen=True)
class JournalEntry:
    """What a journal remembers of one upload: the file's ``fingerprint`` (size and SHA-256),
    the scan session it is for and the upload's ``url`` on the server."""

    fingerprint: str
    session_id: str
    url: str


class UploadJournal:
    """One upload's journal at ``path`` (JSON, replaced atomically)."""

    def __init__(self, path: Path):
        self.path = Path(path)

    def load(self) -> JournalEntry | None:
        try:
            return JournalEntry(**json.loads(self.path.read_text()))
        except (FileNotFoundError, ValueError, TypeError):
            return None

    def save(self, entry: JournalEntry) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_name(self.path.name + ".tmp")
        with tmp.open("w") as f:
            json.dump(asdict(entry), f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def clear(self) -> None:
        self.path.unlink(missing_ok=True)


def fingerprint(path: Path) -> str:
    """``"<size>:<sha256 hex>"`` of a file's bytes."""
    h = hashlib.sha256()
    with Path(path).open("rb") as f:
        while block := f.read(1 << 20):
            h.update(block)
    return f"{Path(path).stat().st_size}:{h.hexdigest()}"


def _headers(**extra: str) -> dict[str, str]:
    return {"Tus-Resumable": TUS_VERSION, **extra}


def _create(send: Send, endpoint: str, length: int, session_id: str) -> str:
    meta = "session_id " + base64.b64encode(session_id.encode()).decode()
    r = send("POST", endpoint, headers=_headers(**{"Upload-Length": str(length),
                                                    "Upload-Metadata": meta}))
    return str(httpx.URL(endpoint).join(r.headers["location"]))


def _offset(send: Send, url: str) -> int:
    return int(send("HEAD", url, headers=_headers()).headers["upload-offset"])


def _patch(send: Send, url: str, offset: int, chunk: bytes) -> int:
    digest = base64.b64encode(hashlib.sha256(chunk).digest()).decode()
    r = send("PATCH", url, content=chunk, headers=_headers(**{
        "Upload-Offset": str(offset), "Content-Type": "application/offset+octet-stream",
        "Upload-Checksum": f"sha256 {digest}"}))
    return int(r.headers["upload-offset"])


def upload_file(send: Send, endpoint: str, path: Path, session_id: str, *,
                journal: UploadJournal | None = None, chunk_bytes: int = 4 << 20,
                backoff: Backoff = DEFAULT_BACKOFF, max_bytes_per_s: float | None = None,
                on_progress: Callable[[int, int], None] | None = None,
                on_retry: Callable[[DeltaClientError, float], None] | None = None
                ) -> UploadResult:
    """Upload ``path`` for ``session_id`` to the tus ``endpoint``, resuming from ``journal``.

    ``send(method, url, **kw)`` makes one request and raises :class:`DeltaClientError` for
    an error answer or none. Transient errors are retried after the waits of ``backoff``
    (reset whenever bytes get through); ``max_bytes_per_s`` caps the rate (a kiosk on a shared
    line). A journal for another file or session, or an upload
    the server no longer knows (404, 410), starts a new upload. ``on_progress(offset,
    length)`` follows the bytes on the server; ``on_retry(error, wait_s)`` hears of each wait.
    """
    path = Path(path)
    length, print_ = path.stat().st_size, fingerprint(path)
    known = journal.load() if journal else None
    url = known.url if known and (known.fingerprint, known.session_id) == (print_,
                                                                          session_id) else None
    retrier = Retrier(backoff)
    resumed_from: int | None = None
    sent, started = 0, time.monotonic()
    while True:
        try:
            if url is None:
                url = _create(send, endpoint, length, session_id)
                if journal:
                    journal.save(JournalEntry(print_, session_id, url))
                offset = 0
            else:
                offset = _offset(send, url)
            resumed_from = offset if resumed_from is None else resumed_from
            if on_progress:
                on_progress(offset, length)
            with path.open("rb") as f:
                while offset < length:
                    f.seek(offset)
                    chunk = f.read(chunk_bytes)
                    sent += len(chunk)
                    offset = _patch(send, url, offset, chunk)
                    retrier.reset()
                    if max_bytes_per_s:
                        time.sleep(max(0.0, started + sent / max_bytes_per_s - time.monotonic()))
                    if on_progress:
                        on_progress(offset, length)
            return UploadResult(url=url, length=length, resumed_from=resumed_from,
                                sent_bytes=sent)
        except DeltaClientError as exc:
            if url is not None and exc.status in (404, 410):
                url = None  # expired or dropped on the server: start again
                continue
            if not (exc.retryable or exc.status in _RESYNC_STATUSES):
                raise
            wait = retrier.next_wait()
            if wait is None:
                raise
            if on_retry:
                on_retry(exc, wait)
            time.sleep(wait)
