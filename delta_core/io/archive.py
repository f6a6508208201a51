"""Safe unpacking and packing of recording archives: ``.tar``, ``.tar.zst`` and ``.zip``.

Unpacking writes only inside the given empty folder and refuses, with a
:class:`~delta_core.errors.RecordingError` naming the member and the rule: absolute paths,
``..`` components, links and special files, duplicate names, and archives over the
:class:`ArchiveLimits` (file count, per-file and total size, compression ratio). Declared sizes
(zip central directory, tar headers) are checked before a member is decoded, and the bytes
actually written are counted against them.
"""

from __future__ import annotations

import io
import shutil
import stat
import tarfile
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import IO, BinaryIO, Literal

import zstandard

from delta_core.errors import RecordingError

ArchiveKind = Literal["tar", "tar.zst", "zip"]

_ZSTD_MAGIC = b"\x28\xb5\x2f\xfd"
_ZIP_MAGIC = (b"PK\x03\x04", b"PK\x05\x06")
#: Suffixes whose content is already compressed: stored, not deflated, in a zip.
_COMPRESSED_SUFFIXES = {".png", ".jpg", ".jpeg", ".zst", ".glb", ".npz", ".zip"}
_CHUNK = 1 << 20
#: Allowance for tar headers (512-byte blocks, PAX records) on top of the members' bytes.
_TAR_HEADER_BYTES = 64 << 10


@dataclass(frozen=True)
class ArchiveLimits:
    """What an archive may unpack to; the defaults fit a 1,000-frame Kinect v2 recording.

    ``max_ratio`` bounds unpacked bytes / archive bytes for anything beyond ``ratio_floor_bytes``
    (small, very compressible files such as the manifest are always allowed).
    """

    max_total_bytes: int = 16 << 30
    max_file_bytes: int = 1 << 30
    max_files: int = 20_000
    max_ratio: float = 100.0
    ratio_floor_bytes: int = 16 << 20


def archive_kind(path: Path) -> ArchiveKind | None:
    """Which archive ``path`` is, from its first bytes (``None`` if none of the three)."""
    with Path(path).open("rb") as f:
        head = f.read(512)
    if head.startswith(_ZIP_MAGIC):
        return "zip"
    if head.startswith(_ZSTD_MAGIC):
        return "tar.zst"
    if len(head) >= 262 and head[257:262] == b"ustar":
        return "tar"
    return None


def is_archive(path: Path) -> bool:
    """Whether ``path`` is a ``.tar``, ``.tar.zst`` or ``.zip`` file (by content)."""
    return Path(path).is_file() and archive_kind(path) is not None


def safe_member_name(name: str, archive: str) -> PurePosixPath:
    """The member's relative path; refuses absolute, ``..``, backslash and drive-letter names."""
    stripped = name.removeprefix("./").rstrip("/")
    path = PurePosixPath(stripped)
    if (not stripped or "\\" in name or "\x00" in name or path.is_absolute()
            or ".." in path.parts or (len(stripped) > 1 and stripped[1] == ":")):
        raise RecordingError(f"{archive}: member {name!r} leaves the recording "
                             "(absolute or '..' paths are refused)")
    return path


class _Budget:
    """Running totals of an unpacking, checked against the limits."""

    def __init__(self, archive: Path, limits: ArchiveLimits):
        self.name = archive.name
        self.limits = limits
        self.max_total = min(limits.max_total_bytes,
                             max(limits.ratio_floor_bytes,
                                 int(limits.max_ratio * archive.stat().st_size)))
        self.total = 0
        self.files = 0
        self.names: set[PurePosixPath] = set()

    def count(self) -> None:
        """Account for one more member (files and folders alike)."""
        self.files += 1
        if self.files > self.limits.max_files:
            raise RecordingError(f"{self.name}: more than {self.limits.max_files} files "
                                 "(archive limit)")

    def admit(self, name: PurePosixPath, declared: int) -> None:
        """Account for a file member of ``declared`` bytes before decoding it."""
        if name in self.names:
            raise RecordingError(f"{self.name}: member {name} is listed twice")
        self.names.add(name)
        self.count()
        if declared > self.limits.max_file_bytes:
            raise RecordingError(f"{self.name}: member {name} declares {declared} bytes, over the "
                                 f"per-file limit of {self.limits.max_file_bytes}")
        self.total += declared
        self._check_total()

    def _check_total(self) -> None:
        if self.total > self.max_total:
            raise RecordingError(
                f"{self.name}: unpacks to more than {self.max_total} bytes (archive limit: "
                f"{self.limits.max_total_bytes} bytes, compression ratio "
                f"{self.limits.max_ratio:g})")


def _copy(src: IO[bytes], target: Path, declared: int, label: str) -> None:
    """Copy a member's bytes to a new file, refusing more bytes than it declared."""
    written = 0
    with target.open("xb") as dst:
        while block := src.read(_CHUNK):
            written += len(block)
            if written > declared:
                raise RecordingError(f"{label}: more bytes than its declared {declared}")
            dst.write(block)
    if written != declared:
        raise RecordingError(f"{label}: {written} bytes, declared {declared} (truncated archive)")


def _target(dest: Path, name: PurePosixPath) -> Path:
    target = dest.joinpath(*name.parts)
    target.parent.mkdir(parents=True, exist_ok=True)
    return target


def _extract_zip(archive: Path, dest: Path, budget: _Budget) -> None:
    with zipfile.ZipFile(archive) as zf:
        infos = zf.infolist()
        for info in infos:  # the whole central directory is checked before any decoding
            name = safe_member_name(info.filename, archive.name)
            file_type = stat.S_IFMT(info.external_attr >> 16)  # 0: not recorded (e.g. Windows)
            if file_type == stat.S_IFLNK:
                raise RecordingError(f"{archive.name}: member {info.filename} is a link "
                                     "(links are refused)")
            if file_type not in (0, stat.S_IFREG, stat.S_IFDIR):
                raise RecordingError(f"{archive.name}: member {info.filename} is not a regular "
                                     "file")
            if info.flag_bits & 0x1:
                raise RecordingError(f"{archive.name}: member {info.filename} is encrypted")
            if info.is_dir():
                budget.count()
                continue
            budget.admit(name, info.file_size)
            if (info.file_size > budget.limits.ratio_floor_bytes and info.file_size
                    > budget.limits.max_ratio * max(info.compress_size, 1)):
                raise RecordingError(f"{archive.name}: member {info.filename} has a compression "
                                     f"ratio over {budget.limits.max_ratio:g} (archive bomb)")
        for info in infos:
            name = safe_member_name(info.filename, archive.name)
            if info.is_dir():
                dest.joinpath(*name.parts).mkdir(parents=True, exist_ok=True)
                continue
            with zf.open(info) as src:
                _copy(src, _target(dest, name), info.file_size, f"{archive.name}: {name}")


class _BoundedReader(io.RawIOBase):
    """A read-only stream that refuses to deliver more than ``limit`` bytes."""

    def __init__(self, raw: BinaryIO, limit: int, label: str):
        self.raw, self.limit, self.label, self.count = raw, limit, label, 0

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:  # type: ignore[no-untyped-def]
        data = self.raw.read(len(buffer))
        self.count += len(data)
        if self.count > self.limit:
            raise RecordingError(f"{self.label}: unpacks to more than {self.limit} bytes "
                                 "(archive limit)")
        buffer[: len(data)] = data
        return len(data)


def _tar_members(tf: tarfile.TarFile, archive: str) -> Iterator[tarfile.TarInfo]:
    while (member := tf.next()) is not None:
        if member.issym() or member.islnk():
            raise RecordingError(f"{archive}: member {member.name} is a link (links are refused)")
        if not (member.isreg() or member.isdir()):
            raise RecordingError(f"{archive}: member {member.name} is not a regular file")
        yield member


def _extract_tar(archive: Path, kind: ArchiveKind, dest: Path, budget: _Budget) -> None:
    with archive.open("rb") as raw:
        stream: BinaryIO = raw
        if kind == "tar.zst":
            stream = zstandard.ZstdDecompressor().stream_reader(raw)  # type: ignore[assignment]
        limit = budget.max_total + budget.limits.max_files * _TAR_HEADER_BYTES
        bounded = io.BufferedReader(_BoundedReader(stream, limit, archive.name), _CHUNK)
        with tarfile.open(fileobj=bounded, mode="r|") as tf:
            for member in _tar_members(tf, archive.name):
                name = safe_member_name(member.name, archive.name)
                if member.isdir():
                    budget.count()
                    dest.joinpath(*name.parts).mkdir(parents=True, exist_ok=True)
                    continue
                budget.admit(name, member.size)  # declared in the header, before the data
                src = tf.extractfile(member)
                assert src is not None  # a regular file always has data
                _copy(src, _target(dest, name), member.size, f"{archive.name}: {name}")


def extract_archive(archive: Path, dest: Path, limits: ArchiveLimits | None = None) -> None:
    """Unpack ``archive`` into the empty folder ``dest``, safely (see the module docstring).

    On a refusal, what was written is removed and ``dest`` is left empty.
    """
    archive, dest = Path(archive), Path(dest)
    kind = archive_kind(archive)
    if kind is None:
        raise RecordingError(f"{archive.name}: not a .tar, .tar.zst or .zip archive")
    dest.mkdir(parents=True, exist_ok=True)
    if any(dest.iterdir()):
        raise RecordingError(f"{dest}: unpack folder is not empty")
    budget = _Budget(archive, limits or ArchiveLimits())
    try:
        if kind == "zip":
            _extract_zip(archive, dest, budget)
        else:
            _extract_tar(archive, kind, dest, budget)
    except BaseException as exc:
        for child in dest.iterdir():
            shutil.rmtree(child) if child.is_dir() and not child.is_symlink() else child.unlink()
        if isinstance(exc, (tarfile.TarError, zipfile.BadZipFile, zstandard.ZstdError, EOFError,
                            NotImplementedError, OSError)):
            raise RecordingError(
                f"{archive.name}: corrupt or unsupported archive ({exc})") from None
        raise


def _files(root: Path) -> list[Path]:
    files = []
    for path in sorted(root.rglob("*")):
        if path.is_symlink():
            raise RecordingError(f"{path.relative_to(root)}: is a link (links are refused)")
        if path.is_file():
            files.append(path)
    return files


def pack_folder(root: Path, archive: Path) -> Path:
    """Pack every regular file under ``root`` into ``archive`` (kind from its suffix)."""
    name = archive.name.lower()
    files = _files(root)
    partial = archive.with_name(archive.name + ".partial")
    try:
        if name.endswith(".zip"):
            with zipfile.ZipFile(partial, "w") as zf:
                for path in files:
                    method = (zipfile.ZIP_STORED if path.suffix.lower() in _COMPRESSED_SUFFIXES
                              else zipfile.ZIP_DEFLATED)
                    zf.write(path, path.relative_to(root).as_posix(), compress_type=method)
        elif name.endswith((".tar", ".tar.zst", ".tzst")):
            with partial.open("wb") as raw:
                out: BinaryIO = raw
                writer = None
                if not name.endswith(".tar"):
                    writer = zstandard.ZstdCompressor(level=3).stream_writer(raw, closefd=False)
                    out = writer  # type: ignore[assignment]
                with tarfile.open(fileobj=out, mode="w|", format=tarfile.PAX_FORMAT) as tf:
                    for path in files:
                        tf.add(path, path.relative_to(root).as_posix(), recursive=False)
                if writer is not None:
                    writer.close()
        else:
            raise RecordingError(f"{archive.name}: archive name must end in .tar, .tar.zst or .zip")
        partial.replace(archive)
    finally:
        partial.unlink(missing_ok=True)
    return archive
