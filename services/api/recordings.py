"""A session's recording archive in storage: stored whole or not at all, then validated.

The archive kind is recognised from its first bytes (not its name) and kept as the key's
suffix: ``tenants/<tenant>/sessions/<id>/recording.tar|.tar.zst|.zip``.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from delta_core.errors import RecordingError
from services.models import ScanSession
from services.settings import ServiceSettings
from services.storage import ObjectStore, local_copy
from services.tenants import session_prefix

_MAGIC = ((b"PK\x03\x04", ".zip"), (b"\x28\xb5\x2f\xfd", ".tar.zst"))


def archive_suffix(path: Path) -> str:
    """``.zip``, ``.tar.zst`` or ``.tar`` from the file's first bytes; RecordingError else."""
    with path.open("rb") as f:
        head = f.read(512)
    for magic, suffix in _MAGIC:
        if head.startswith(magic):
            return suffix
    if head[257:262] == b"ustar":
        return ".tar"
    raise RecordingError("the upload is not a recording archive (.tar, .tar.zst or .zip)")


def spool_dir(settings: ServiceSettings) -> Path:
    """The gateway's folder for bytes still arriving (partial uploads)."""
    path = settings.data_dir / "uploads"
    path.mkdir(parents=True, exist_ok=True)
    return path


def store_recording(store: ObjectStore, session: ScanSession, src: Path) -> None:
    """Put the complete file ``src`` in storage as ``session``'s recording, replacing the old."""
    key = f"{session_prefix(session.tenant_id, session.id)}/recording{archive_suffix(src)}"
    with src.open("rb") as f:
        size = store.put_file(key, f)
    old = session.recording_key
    session.recording_key, session.recording_bytes, session.state = key, size, "uploaded"
    if old and old != key:
        store.delete(old)


def validate_stored(store: ObjectStore, key: str) -> int:
    """Open and check the stored recording ``key``; returns its frame count."""
    from delta_core.io.recording import open_recording, validate_recording

    with tempfile.TemporaryDirectory(prefix="delta-validate-") as tmp:
        archive = local_copy(store, key, Path(tmp))
        with open_recording(archive, workdir=Path(tmp)) as rec:
            validate_recording(rec)
            return len(rec)
