"""A job's work folder lives in object storage between stages (``jobs/<job_id>/work/``).

Before a stage the prefix is downloaded into a temporary folder and the recording archive
beside it (``fetch_object``); after the stage the files it wrote or changed are uploaded under
the same deterministic keys, so a re-run overwrites instead of duplicating.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from services.storage import LocalStore, S3Store

Snapshot = dict[str, tuple[int, int]]  # relative path -> (size in bytes, mtime in ns)


def work_prefix(job_id: str) -> str:
    return f"jobs/{job_id}/work"


def download_prefix(store: LocalStore | S3Store, prefix: str, dest: Path) -> Snapshot:
    """Copy every object under ``prefix`` into ``dest``; returns what is there afterwards."""
    dest.mkdir(parents=True, exist_ok=True)
    for key in store.list(prefix):
        target = dest / key[len(prefix) + 1:]
        target.parent.mkdir(parents=True, exist_ok=True)
        with store.open(key) as src, target.open("wb") as dst:
            shutil.copyfileobj(src, dst, 1 << 20)
    return snapshot(dest)


def snapshot(folder: Path) -> Snapshot:
    return {p.relative_to(folder).as_posix(): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in folder.rglob("*") if p.is_file()}


def upload_changed(store: LocalStore | S3Store, prefix: str, folder: Path,
                   before: Snapshot) -> list[str]:
    """Upload files of ``folder`` that are new or changed since ``before``; returns their keys."""
    keys = []
    for rel, sig in sorted(snapshot(folder).items()):
        if before.get(rel) != sig:
            with (folder / rel).open("rb") as src:
                store.put_file(f"{prefix}/{rel}", src)
            keys.append(f"{prefix}/{rel}")
    return keys


def fetch_object(store: LocalStore | S3Store, key: str, dest: Path) -> Path:
    """Stream object ``key`` into file ``dest`` (its folder is made); returns ``dest``."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    with store.open(key) as src, dest.open("wb") as dst:
        shutil.copyfileobj(src, dst, 1 << 20)
    return dest
