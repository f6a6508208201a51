"""Reading scan-session recordings (``docs/recording-format.md``): the lazy reader, validation,
archives.

A recording is a folder (or a ``.tar``, ``.tar.zst`` or ``.zip`` of one) holding
``recording.json`` and the depth and colour images it names. :func:`open_recording` checks the
manifest and that every listed file exists inside the recording; images are decoded one at a
time when asked for, so a 1,000-frame recording is read with bounded memory.
:func:`validate_recording` checks every image header.

The format itself (manifest schema, :class:`Intrinsics`, the writer) is ``delta_recording``'s,
shared with the capture client; it is re-exported here raising the core's
:class:`~delta_core.errors.RecordingError`, and :class:`Manifest` adds the cameras as the
geometry code takes them.
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
import weakref
from collections import deque
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path, PurePosixPath
from typing import Any

import delta_recording
import numpy as np
from delta_recording import (
    FORMAT,
    GROUND_TRUTH_DIR,
    MANIFEST_NAME,
    VERSION,
    FrameEntry,
    ImagePair,
    Intrinsics,
    ManifestHead,
    RecordingFormatError,
)
from pydantic import BaseModel

from delta_core.errors import RecordingError
from delta_core.geometry.camera import StereoRig
from delta_core.io import images
from delta_core.io.archive import ArchiveLimits, extract_archive, is_archive, pack_folder

__all__ = [
    "FORMAT",
    "MANIFEST_NAME",
    "VERSION",
    "ArchiveLimits",
    "FrameEntry",
    "ImagePair",
    "Intrinsics",
    "Manifest",
    "ManifestHead",
    "Recording",
    "RecordingWriter",
    "open_recording",
    "pack_recording",
    "parse_manifest",
    "validate_recording",
]

#: Largest manifest file read, in bytes.
MAX_MANIFEST_BYTES = 64 << 20


@contextmanager
def _core_errors() -> Iterator[None]:
    """``delta_recording``'s format errors as the core's ``RecordingError`` (same message)."""
    try:
        yield
    except RecordingFormatError as exc:
        raise RecordingError(str(exc)) from None


class Manifest(delta_recording.Manifest):
    """``recording.json`` (``delta_recording.Manifest``) with the cameras as a ``StereoRig``."""

    @property
    def rig(self) -> StereoRig:
        """The two cameras as the geometry code takes them. Without colour the depth camera
        stands in for the colour camera (nothing reads colour then: no texture is made)."""
        if not self.has_color:
            return StereoRig(depth=self.depth.intrinsics, color=self.depth.intrinsics,
                             color_size=self.depth_size, rotation=np.eye(3),
                             translation_m=np.zeros(3))
        return StereoRig(
            depth=self.depth.intrinsics,
            color=self.color.intrinsics,
            color_size=self.color_size,
            rotation=np.asarray(self.depth_to_color.rotation, dtype=np.float64),
            translation_m=np.asarray(self.depth_to_color.translation_m, dtype=np.float64),
        )


def parse_manifest(data: bytes | str | dict[str, Any], label: str = MANIFEST_NAME) -> Manifest:
    """Parse and check a manifest (JSON text or already decoded); raises ``RecordingError`` only."""
    with _core_errors():
        return Manifest.parse(data, label)


class RecordingWriter(delta_recording.RecordingWriter):
    """``delta_recording``'s writer (same options), raising ``RecordingError`` where the format
    is broken."""

    def __init__(self, root: Path, head: dict[str, Any] | BaseModel, **options: Any):
        with _core_errors():
            super().__init__(root, head, **options)

    def close(self) -> Path:
        with _core_errors():
            return super().close()


def _inside(root: Path, name: str, label: str) -> Path:
    """``root / name`` after checking that no component is a link and it stays inside ``root``."""
    path = root
    for part in PurePosixPath(name).parts:
        path = path / part
        if path.is_symlink():
            raise RecordingError(f"{label}: path {name!r} goes through a link (links are refused)")
    if not path.resolve().is_relative_to(root.resolve()):
        raise RecordingError(f"{label}: path {name!r} leaves the recording")
    return path


class Recording:
    """An opened recording: its manifest and lazily decoded images; a context manager.

    ``i`` in the accessors is a position in ``manifest.frames`` (not ``FrameEntry.index``).
    """

    def __init__(self, root: Path, manifest: Manifest, *, temp_dir: Path | None = None):
        self.root = root
        self.manifest = manifest
        # the unpack folder goes with the object even if close() is never called
        self._cleanup = (weakref.finalize(self, shutil.rmtree, temp_dir, True)
                         if temp_dir is not None else None)
        self._background_depth: np.ndarray | None = None
        self._background_color: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.manifest.frames)

    def __enter__(self) -> Recording:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Remove the temporary unpack folder of an archive, if any."""
        if self._cleanup is not None:
            self._cleanup()

    def path(self, name: str) -> Path:
        """Path of a file the manifest names (checked to stay inside when opened)."""
        return self.root / name

    def _depth(self, name: str) -> np.ndarray:
        raw = images.read_depth(self.path(name), self.manifest.depth_size, name)
        return raw.astype(np.float32) * np.float32(self.manifest.depth.unit_m)

    def _color(self, name: str) -> np.ndarray:
        return images.read_color(self.path(name), self.manifest.color_size, name)

    def depth_m(self, i: int) -> np.ndarray:
        """Depth of frame ``i``: (H, W) float32 metres along the optical axis, 0 = none."""
        return self._depth(self.manifest.frames[i].depth)

    def color(self, i: int) -> np.ndarray | None:
        """Colour of frame ``i``: (Hc, Wc, 3) uint8 sRGB; None in a recording without colour."""
        name = self.manifest.frames[i].color
        return None if name is None else self._color(name)

    def frames(self, *, color: bool = True,
               prefetch: int = 2) -> Iterator[tuple[int, np.ndarray, np.ndarray | None]]:
        """Every frame in order as ``(i, depth_m(i), color(i) or None)``.

        Up to ``prefetch`` frames are decoded ahead on worker threads (image decoding runs
        outside the GIL), so memory stays bounded; ``prefetch=0`` decodes in the caller.
        """
        def load(i: int) -> tuple[int, np.ndarray, np.ndarray | None]:
            return i, self.depth_m(i), self.color(i) if color else None

        if prefetch <= 0:
            yield from map(load, range(len(self)))
            return
        with ThreadPoolExecutor(max_workers=prefetch) as pool:
            pending: deque[Future[tuple[int, np.ndarray, np.ndarray | None]]] = deque()
            for i in range(len(self)):
                pending.append(pool.submit(load, i))
                if len(pending) > prefetch:
                    yield pending.popleft().result()
            while pending:
                yield pending.popleft().result()

    def background_depth_m(self) -> np.ndarray | None:
        """(H, W) float32 metres: per-pixel median of the measured background values, 0 = none;
        None in a recording without a background shot."""
        if not self.manifest.has_background:
            return None
        if self._background_depth is None:
            stack = np.stack([self._depth(b.depth) for b in self.manifest.background])
            if len(stack) == 1:
                self._background_depth = stack[0]
            else:
                stack[stack <= 0] = np.nan
                with warnings.catch_warnings():  # pixels never measured: NaN -> 0 below
                    warnings.simplefilter("ignore", RuntimeWarning)
                    median = np.nanmedian(stack, axis=0)
                self._background_depth = np.nan_to_num(median, nan=0.0).astype(np.float32)
        return self._background_depth

    def background_color(self) -> np.ndarray | None:
        """(Hc, Wc, 3) uint8: per-pixel median of the background colour images; None without
        colour or without a background shot."""
        if not (self.manifest.has_color and self.manifest.has_background):
            return None
        if self._background_color is None:
            stack = [self._color(b.color) for b in self.manifest.background]
            self._background_color = stack[0] if len(stack) == 1 else np.median(
                np.stack(stack), axis=0).round().astype(np.uint8)
        return self._background_color

    def ground_truth_dir(self) -> Path | None:
        """``ground_truth/`` of a synthetic or lab recording, or ``None``."""
        path = self.root / GROUND_TRUTH_DIR
        return path if path.is_dir() and not path.is_symlink() else None


def _find_root(folder: Path) -> Path:
    """``folder`` or its single sub-folder, whichever holds ``recording.json``."""
    if (folder / MANIFEST_NAME).exists():
        return folder
    entries = [p for p in folder.iterdir() if not p.name.startswith(".")]
    if len(entries) == 1 and entries[0].is_dir() and (entries[0] / MANIFEST_NAME).exists():
        return entries[0]
    raise RecordingError(f"{folder.name}: no {MANIFEST_NAME} (the only required name)")


def _load(root: Path) -> Manifest:
    manifest_path = _inside(root, MANIFEST_NAME, MANIFEST_NAME)
    if not manifest_path.is_file():
        raise RecordingError(f"{MANIFEST_NAME}: missing (the only required name)")
    if manifest_path.stat().st_size > MAX_MANIFEST_BYTES:
        raise RecordingError(f"{MANIFEST_NAME}: larger than {MAX_MANIFEST_BYTES >> 20} MiB")
    manifest = parse_manifest(manifest_path.read_bytes())
    pairs = [(f"background[{k}]", b) for k, b in enumerate(manifest.background)]
    pairs += [(f"frames[{k}]", f) for k, f in enumerate(manifest.frames)]
    for where, pair in pairs:
        for name in pair.images:
            path = _inside(root, name, name)
            if not path.is_file():
                raise RecordingError(f"{name}: missing image listed in {where}")
    return manifest


def open_recording(path: Path, *, limits: ArchiveLimits | None = None,
                   workdir: Path | None = None) -> Recording:
    """Open a recording folder or archive (``.tar``, ``.tar.zst``, ``.zip``).

    Checks the manifest and that every listed file exists and stays inside the recording;
    image headers are checked when read (and all at once by :func:`validate_recording`).
    An archive is unpacked safely (``limits``) into a temporary folder under ``workdir``
    (default: the system's), removed by :meth:`Recording.close`.
    """
    path = Path(path)
    if path.name == MANIFEST_NAME and path.is_file():
        path = path.parent
    if path.is_dir():
        root = _find_root(path)
        return Recording(root, _load(root))
    if not path.is_file():
        raise RecordingError(f"{path}: no such recording (folder or archive)")
    if not is_archive(path):
        raise RecordingError(f"{path.name}: not a recording folder, .tar, .tar.zst or .zip")
    if workdir is not None:
        workdir.mkdir(parents=True, exist_ok=True)
    temp_dir = Path(tempfile.mkdtemp(prefix="recording-", dir=workdir))
    try:
        extract_archive(path, temp_dir, limits or ArchiveLimits())
        root = _find_root(temp_dir)
        return Recording(root, _load(root), temp_dir=temp_dir)
    except BaseException:
        shutil.rmtree(temp_dir, ignore_errors=True)
        raise


def validate_recording(rec: Recording, *, decode: bool = False) -> None:
    """Check every image header (depth 16-bit single-channel, declared sizes).

    With ``decode``, also decode every image (finds truncated files; slow on long recordings).
    Raises ``RecordingError`` naming the file and the rule.
    """
    m = rec.manifest
    for pair in [*m.background, *m.frames]:
        depth_header = images.read_header(rec.path(pair.depth), pair.depth)
        images.check_depth_header(depth_header, m.depth_size, pair.depth)
        if pair.color is not None:
            color_header = images.read_header(rec.path(pair.color), pair.color)
            images.check_color_header(color_header, m.color_size, pair.color)
        if decode:
            rec._depth(pair.depth)
            if pair.color is not None:
                rec._color(pair.color)


def pack_recording(folder: Path, archive: Path) -> Path:
    """Pack a recording folder into ``archive`` (``.tar``, ``.tar.zst`` or ``.zip`` by suffix).

    Members are named relative to the recording's root; links are refused.
    """
    root = _find_root(Path(folder))
    _load(root)
    return pack_folder(root, Path(archive))
