"""Packing a recording folder into an uncompressed ``.tar`` (its images are compressed
already), as the capture client uploads it; the core packs ``.tar.zst`` and ``.zip`` too."""

from __future__ import annotations

import os
import tarfile
from pathlib import Path

from delta_recording.errors import RecordingFormatError
from delta_recording.manifest import MANIFEST_NAME


def pack_tar(folder: Path, archive: Path) -> Path:
    """Pack the recording ``folder`` into ``archive`` atomically, members relative to the
    folder; links are refused. Returns ``archive``."""
    folder, archive = Path(folder), Path(archive)
    if not (folder / MANIFEST_NAME).is_file():
        raise RecordingFormatError(f"{folder}: no {MANIFEST_NAME} (not a finished recording)")
    tmp = archive.with_name(archive.name + ".partial")
    try:
        with tarfile.open(tmp, "w", format=tarfile.PAX_FORMAT) as tar:
            for path in sorted(folder.rglob("*")):
                if path.is_symlink():
                    raise RecordingFormatError(f"{path.relative_to(folder)}: is a link (links "
                                               "are refused)")
                if path.is_file():
                    tar.add(path, arcname=path.relative_to(folder).as_posix(), recursive=False)
        os.replace(tmp, archive)
    finally:
        tmp.unlink(missing_ok=True)
    return archive
