"""The local queue of recordings waiting to be sent, which survives crashes and reboots.

``<root>/pending/<id>/`` holds ``recording.tar``, ``entry.json`` (what was done so far: the
scan session, the job) and ``upload.json`` (the resumable upload's journal). Every file is
replaced atomically, so a process killed at any point leaves a consistent entry; a sent
entry moves to ``<root>/sent/<id>/`` without its archive, one the service refused to
``<root>/refused/<id>/`` with it and the reason.
"""

from __future__ import annotations

import json
import os
import shutil
import uuid
from dataclasses import asdict, dataclass, replace
from datetime import UTC, datetime
from pathlib import Path

from delta_recording import pack_tar

ARCHIVE, ENTRY, JOURNAL = "recording.tar", "entry.json", "upload.json"


@dataclass(frozen=True)
class Entry:
    """A queued recording: when it was queued, its label and subject sex for the session,
    its archive's size, and the server's ids once made."""

    id: str
    queued_at: str
    label: str | None
    subject_sex: str | None
    size: int
    session_id: str | None = None
    job_id: str | None = None


def _write_json(path: Path, data: dict) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w") as f:
        json.dump(data, f, indent=1)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class Spool:
    """The queue at ``root`` (created when missing)."""

    def __init__(self, root: Path):
        self.root = Path(root)
        for sub in ("pending", "sent", "refused", "incoming"):
            (self.root / sub).mkdir(parents=True, exist_ok=True)

    def folder(self, entry: Entry) -> Path:
        return self.root / "pending" / entry.id

    def archive(self, entry: Entry) -> Path:
        return self.folder(entry) / ARCHIVE

    def journal(self, entry: Entry) -> Path:
        return self.folder(entry) / JOURNAL

    def add(self, recording: Path, *, label: str | None = None,
            subject_sex: str | None = None) -> Entry:
        """Pack the recording folder into a new pending entry (all or nothing)."""
        now = datetime.now(UTC)
        entry_id = f"{now:%Y%m%dT%H%M%S.%f}-{uuid.uuid4().hex[:6]}"
        work = self.root / "incoming" / entry_id
        work.mkdir()
        size = pack_tar(recording, work / ARCHIVE).stat().st_size
        entry = Entry(entry_id, now.isoformat(), label, subject_sex, size)
        _write_json(work / ENTRY, asdict(entry))
        os.replace(work, self.root / "pending" / entry_id)
        return entry

    def pending(self) -> list[Entry]:
        """Pending entries, oldest first."""
        entries = []
        for folder in sorted((self.root / "pending").iterdir()):
            try:
                entries.append(Entry(**json.loads((folder / ENTRY).read_text())))
            except (OSError, ValueError, TypeError):
                continue  # not an entry (left by hand); never sent
        return entries

    def update(self, entry: Entry, **changes: str) -> Entry:
        """Record the server's ids as soon as they are known."""
        entry = replace(entry, **changes)
        _write_json(self.folder(entry) / ENTRY, asdict(entry))
        return entry

    def mark_sent(self, entry: Entry) -> Path:
        """Move a finished entry to ``sent/`` and drop its archive; returns the new folder."""
        self.archive(entry).unlink(missing_ok=True)
        dest = self.root / "sent" / entry.id
        if dest.exists():
            shutil.rmtree(dest)
        os.replace(self.folder(entry), dest)
        return dest


    def mark_refused(self, entry: Entry, reason: str) -> Path:
        """Move an entry the service refused (an invalid recording) to ``refused/``, with the
        reason in ``reason.txt``; returns the new folder."""
        (self.folder(entry) / "reason.txt").write_text(reason + "\n")
        dest = self.root / "refused" / entry.id
        os.replace(self.folder(entry), dest)
        return dest
