"""Avatar exports other than the published GLBs (other formats, export options): made by a
worker on the ``export`` queue (``delta.export_file``), kept in storage under a key derived
from the option set and the stage whose avatar it is (the worker is sent the options with
``stage``), so each set is made once and every later request is a redirect.

Beside an export being made lies a marker object ``<key>.pending`` (JSON): ``requested_at``
while a worker makes it, or ``error`` when it cannot be made (options the avatar cannot
honour: a lasting answer for that option set). A marker older than ``STALE_S`` without an
error is a request that got lost (its worker died); the next request sends it again.
"""

from __future__ import annotations

import hashlib
import io
import json
from datetime import datetime
from typing import Any

from services.models import utcnow
from services.storage import ObjectStore, StorageError

#: A request still not made after this long is sent again.
STALE_S = 600.0


def export_key(work_prefix: str, fmt: str, suffix: str, options: dict[str, Any],
               stage: str) -> str:
    """The key of the export of ``fmt`` with ``options`` of ``stage``'s avatar (the same
    set and stage: the same key; a job publishes an avatar per stage)."""
    digest = hashlib.sha256(json.dumps([fmt, options, stage], sort_keys=True).encode())
    return f"{work_prefix}/exports/{stage}-{digest.hexdigest()[:16]}.{suffix}"


def _marker(key: str) -> str:
    return f"{key}.pending"


def marker(store: ObjectStore, key: str) -> dict[str, Any] | None:
    """The marker of export ``key``: ``{"requested_at": ...}`` or ``{"error": ...}``; None
    when there is none (never requested, or done)."""
    try:
        with store.open(_marker(key)) as f:
            return json.loads(f.read())
    except (StorageError, ValueError):
        return None


def in_progress(mark: dict[str, Any] | None) -> bool:
    """The marker says a worker is making the export now (requested less than ``STALE_S``
    ago)."""
    if not mark or "requested_at" not in mark:
        return False
    age = utcnow() - datetime.fromisoformat(mark["requested_at"])
    return age.total_seconds() < STALE_S


def mark_requested(store: ObjectStore, key: str) -> None:
    _put(store, key, {"requested_at": utcnow().isoformat()})


def mark_failed(store: ObjectStore, key: str, error: str) -> None:
    _put(store, key, {"error": error})


def clear(store: ObjectStore, key: str) -> None:
    store.delete(_marker(key))


def _put(store: ObjectStore, key: str, doc: dict[str, Any]) -> None:
    store.put_file(_marker(key), io.BytesIO(json.dumps(doc).encode()))
