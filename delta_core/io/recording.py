"""Scan-session recordings (``docs/recording-format.md``): manifest model, lazy reader, writer.

A recording is a folder (or a ``.tar``, ``.tar.zst`` or ``.zip`` of one) holding
``recording.json`` and the depth and colour images it names. :func:`open_recording` checks the
manifest and that every listed file exists inside the recording; images are decoded one at a
time when asked for, so a 1,000-frame recording is read with bounded memory.
:func:`validate_recording` checks every image header. :class:`RecordingWriter` writes the layout.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
import warnings
import weakref
from collections import deque
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path, PurePosixPath
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from delta_core.errors import RecordingError
from delta_core.geometry.camera import Intrinsics, StereoRig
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

FORMAT = "delta-recording"
VERSION = 1
MANIFEST_NAME = "recording.json"
GROUND_TRUTH_DIR = "ground_truth"
#: Largest image side a manifest may declare, in pixels (refused before any decoding).
MAX_IMAGE_SIDE = 16384
#: Largest manifest file read, in bytes.
MAX_MANIFEST_BYTES = 64 << 20

Side = Annotated[int, Field(gt=0, le=MAX_IMAGE_SIDE)]
Finite = Annotated[float, Field(allow_inf_nan=False)]


class _Open(BaseModel):
    """Unknown keys are kept (a later version may add fields)."""

    model_config = ConfigDict(extra="allow")


class Device(_Open):
    kind: str
    driver: str | None = None
    serial: str | None = None


class Subject(_Open):
    sex: Literal["female", "male"] | None = None


def _check_intrinsics(intr: Intrinsics) -> Intrinsics:
    values = [intr.fx, intr.fy, intr.cx, intr.cy, intr.k1, intr.k2, intr.p1, intr.p2, intr.k3]
    if not all(math.isfinite(v) for v in values):
        raise ValueError("intrinsics must be finite numbers")
    if intr.fx <= 0 or intr.fy <= 0:
        raise ValueError("focal lengths fx, fy must be positive")
    return intr


class ColorStream(_Open):
    """Colour images: size in pixels and the colour camera's intrinsics."""

    width: Side
    height: Side
    intrinsics: Annotated[Intrinsics, AfterValidator(_check_intrinsics)]


class DepthStream(ColorStream):
    """Depth images: size in pixels, metres per raw unit, the depth camera's intrinsics."""

    unit_m: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)]


class DepthToColor(_Open):
    """``X_color = rotation @ X_depth + translation_m``; rotation (3, 3) orthonormal."""

    rotation: Annotated[list[Annotated[list[Finite], Field(min_length=3, max_length=3)]],
                        Field(min_length=3, max_length=3)]
    translation_m: Annotated[list[Finite], Field(min_length=3, max_length=3)]

    @field_validator("rotation")
    @classmethod
    def _orthonormal(cls, rotation: list[list[float]]) -> list[list[float]]:
        r = np.asarray(rotation, dtype=np.float64)
        if not np.allclose(r @ r.T, np.eye(3), atol=1e-4) or np.linalg.det(r) < 0:
            raise ValueError("rotation must be a proper rotation matrix (orthonormal, det +1)")
        return rotation


def _relative_path(value: str) -> str:
    path = PurePosixPath(value)
    if not value or "\\" in value or "\x00" in value:
        raise ValueError(f"path {value!r} is not a relative POSIX path")
    if path.is_absolute() or ".." in path.parts or (len(value) > 1 and value[1] == ":"):
        raise ValueError(f"path {value!r} leaves the recording (absolute or '..')")
    return value


RelativePath = Annotated[str, AfterValidator(_relative_path)]


class ImagePair(_Open):
    """One depth and one colour image, paths relative to the recording's root."""

    depth: RelativePath
    color: RelativePath


class FrameEntry(ImagePair):
    """A frame: unique ``index``, time stamp ``t_ms`` in milliseconds."""

    index: Annotated[int, Field(ge=0)]
    t_ms: Finite


class ManifestHead(_Open):
    """Everything in ``recording.json`` except the image lists (what a writer starts from)."""

    format: str
    version: int
    device: Device
    subject: Subject = Field(default_factory=Subject)
    fps: Annotated[float, Field(gt=0, allow_inf_nan=False)]
    depth: DepthStream
    color: ColorStream
    depth_to_color: DepthToColor

    @field_validator("subject", mode="before")
    @classmethod
    def _no_subject(cls, value: Any) -> Any:
        return {} if value is None else value  # "subject": null is the same as no subject

    @field_validator("format")
    @classmethod
    def _format(cls, value: str) -> str:
        if value != FORMAT:
            raise ValueError(f"format {value!r} is not {FORMAT!r}")
        return value

    @field_validator("version")
    @classmethod
    def _version(cls, value: int) -> int:
        if value > VERSION:
            raise ValueError(f"version {value} is newer than this reader knows ({VERSION})")
        if value < 1:
            raise ValueError(f"version {value} does not exist")
        return value

    @property
    def depth_size(self) -> tuple[int, int]:
        """(width, height) of the depth images."""
        return self.depth.width, self.depth.height

    @property
    def color_size(self) -> tuple[int, int]:
        """(width, height) of the colour images."""
        return self.color.width, self.color.height

    @property
    def rig(self) -> StereoRig:
        """The two cameras as the geometry code takes them."""
        return StereoRig(
            depth=self.depth.intrinsics,
            color=self.color.intrinsics,
            color_size=self.color_size,
            rotation=np.asarray(self.depth_to_color.rotation, dtype=np.float64),
            translation_m=np.asarray(self.depth_to_color.translation_m, dtype=np.float64),
        )


class Manifest(ManifestHead):
    """``recording.json``: the head plus >= 1 background shot and >= 1 frame in time order."""

    background: Annotated[list[ImagePair], Field(min_length=1)]
    frames: Annotated[list[FrameEntry], Field(min_length=1)]

    @model_validator(mode="after")
    def _frames(self) -> Manifest:
        seen_index: set[int] = set()
        seen_file: set[str] = set()
        for pos, frame in enumerate(self.frames):
            if frame.index in seen_index:
                raise ValueError(f"frames[{pos}]: frame index {frame.index} is listed twice")
            seen_index.add(frame.index)
            if pos and frame.t_ms < self.frames[pos - 1].t_ms:
                raise ValueError(f"frames[{pos}]: t_ms {frame.t_ms} decreases (frames must be in "
                                 "time order)")
        for pos, pair in enumerate([*self.background, *self.frames]):
            for name in (pair.depth, pair.color):
                key = PurePosixPath(name).as_posix()
                if key in seen_file:
                    where = f"frames[{pos - len(self.background)}]" if pos >= len(
                        self.background) else f"background[{pos}]"
                    raise ValueError(f"{where}: image {name!r} is listed twice")
                seen_file.add(key)
        return self


def _error_line(err: ValidationError) -> str:
    first = err.errors(include_url=False)[0]
    where = ".".join(str(part) for part in first["loc"])
    message = first["msg"].removeprefix("Value error, ")
    more = f" (and {err.error_count() - 1} more problems)" if err.error_count() > 1 else ""
    return f"{where}: {message}{more}" if where else f"{message}{more}"


def parse_manifest(data: bytes | str | dict[str, Any], label: str = MANIFEST_NAME) -> Manifest:
    """Parse and check a manifest (JSON text or already decoded); raises ``RecordingError`` only."""
    if not isinstance(data, dict):
        try:
            data = json.loads(data)
        except (ValueError, RecursionError) as exc:  # JSONDecodeError, UnicodeDecodeError
            raise RecordingError(f"{label}: malformed JSON ({exc})") from None
    if not isinstance(data, dict):
        raise RecordingError(f"{label}: the manifest must be a JSON object")
    fmt, version = data.get("format"), data.get("version")
    if fmt != FORMAT:  # checked first: another format's fields say nothing
        raise RecordingError(f"{label}: format {fmt!r} is not {FORMAT!r}")
    if isinstance(version, int) and not isinstance(version, bool) and version > VERSION:
        raise RecordingError(f"{label}: version {version} is newer than this reader knows "
                             f"({VERSION})")
    try:
        return Manifest.model_validate(data)
    except ValidationError as exc:
        raise RecordingError(f"{label}: {_error_line(exc)}") from None
    except RecursionError:
        raise RecordingError(f"{label}: manifest nested too deeply") from None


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

    def color(self, i: int) -> np.ndarray:
        """Colour of frame ``i``: (Hc, Wc, 3) uint8 sRGB."""
        return self._color(self.manifest.frames[i].color)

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

    def background_depth_m(self) -> np.ndarray:
        """(H, W) float32 metres: per-pixel median of the measured background values, 0 = none."""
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

    def background_color(self) -> np.ndarray:
        """(Hc, Wc, 3) uint8: per-pixel median of the background colour images."""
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
        for name in (pair.depth, pair.color):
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
        color_header = images.read_header(rec.path(pair.color), pair.color)
        images.check_color_header(color_header, m.color_size, pair.color)
        if decode:
            rec._depth(pair.depth)
            rec._color(pair.color)


def quantise_depth(depth_m: np.ndarray, unit_m: float) -> np.ndarray:
    """(H, W) metres -> raw uint16 units; NaN, <= 0 and out-of-range values become 0 (none)."""
    with np.errstate(invalid="ignore"):
        raw = np.rint(np.nan_to_num(depth_m, nan=0.0, posinf=0.0) / unit_m)
    raw[(raw < 0) | (raw > np.iinfo(np.uint16).max)] = 0
    return raw.astype(np.uint16)


class RecordingWriter:
    """Write a recording folder: images as they come, ``recording.json`` on :meth:`close`.

    ``manifest_without_frames`` is everything but ``background`` and ``frames`` (in a dict
    they must be absent or empty; a ``Manifest``'s are left out). Colour images are JPEG
    (``color_suffix=".jpg"``) or PNG (``".png"``). Used as a context manager, the manifest is
    written only when the block succeeds.
    """

    def __init__(self, root: Path, manifest_without_frames: dict[str, Any] | Manifest, *,
                 color_suffix: str = ".jpg"):
        if isinstance(manifest_without_frames, BaseModel):  # e.g. another recording's
            head = manifest_without_frames.model_dump(exclude={"background", "frames"})
        else:
            head = dict(manifest_without_frames)
            if head.pop("background", None) or head.pop("frames", None):
                raise ValueError("manifest_without_frames must not list background or frames")
        try:
            self.head = ManifestHead.model_validate(head)
        except ValidationError as exc:
            raise RecordingError(f"manifest: {_error_line(exc)}") from None
        if color_suffix not in (".jpg", ".png"):
            raise ValueError(f"color_suffix must be .jpg or .png, not {color_suffix!r}")
        self.root = Path(root)
        if self.root.exists() and any(self.root.iterdir()):
            raise RecordingError(f"{self.root}: output folder exists and is not empty")
        (self.root / "background").mkdir(parents=True, exist_ok=True)
        (self.root / "frames").mkdir(exist_ok=True)
        self._suffix = color_suffix
        self._background: list[dict[str, str]] = []
        self._frames: list[dict[str, Any]] = []

    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is None:
            self.close()

    def _write_pair(self, depth_name: str, color_name: str, depth_m: np.ndarray,
                    color: np.ndarray) -> None:
        width, height = self.head.depth_size
        if depth_m.shape != (height, width):
            raise ValueError(f"depth must be {(height, width)}, got {depth_m.shape}")
        width, height = self.head.color_size
        if color.shape != (height, width, 3):
            raise ValueError(f"colour must be {(height, width, 3)}, got {color.shape}")
        images.write_depth(self.root / depth_name, quantise_depth(depth_m, self.head.depth.unit_m))
        images.write_color(self.root / color_name, np.asarray(color, dtype=np.uint8))

    def add_background(self, depth_m: np.ndarray, color: np.ndarray) -> None:
        """Add a background shot: depth (H, W) metres (0/NaN = none), colour (Hc, Wc, 3) uint8."""
        k = len(self._background)
        tag = "" if k == 0 else f"_{k:03d}"
        pair = {"depth": f"background/depth{tag}.png",
                "color": f"background/color{tag}{self._suffix}"}
        self._write_pair(pair["depth"], pair["color"], depth_m, color)
        self._background.append(pair)

    def add_frame(self, t_ms: float, depth_m: np.ndarray, color: np.ndarray) -> int:
        """Add the next frame at ``t_ms`` (non-decreasing); depth is quantised to ``unit_m``.

        Returns the frame's index.
        """
        if not math.isfinite(t_ms) or (self._frames and t_ms < self._frames[-1]["t_ms"]):
            raise ValueError(f"t_ms {t_ms} must be finite and non-decreasing")
        index = len(self._frames)
        depth_name = f"frames/{index:06d}_depth.png"
        color_name = f"frames/{index:06d}_color{self._suffix}"
        self._write_pair(depth_name, color_name, depth_m, color)
        self._frames.append({"index": index, "t_ms": float(t_ms), "depth": depth_name,
                             "color": color_name})
        return index

    def ground_truth_path(self, name: str) -> Path:
        """``ground_truth/<name>`` (folder created) for files the caller writes."""
        _relative_path(name)
        path = self.root / GROUND_TRUTH_DIR / name
        path.parent.mkdir(parents=True, exist_ok=True)
        return path

    def close(self) -> Path:
        """Check and write ``recording.json`` (atomically); returns the recording's root."""
        data = {**self.head.model_dump(), "background": self._background, "frames": self._frames}
        manifest = parse_manifest(data)
        tmp = self.root / (MANIFEST_NAME + ".partial")
        tmp.write_text(manifest.model_dump_json(indent=1))
        os.replace(tmp, self.root / MANIFEST_NAME)
        return self.root


def pack_recording(folder: Path, archive: Path) -> Path:
    """Pack a recording folder into ``archive`` (``.tar``, ``.tar.zst`` or ``.zip`` by suffix).

    Members are named relative to the recording's root; links are refused.
    """
    root = _find_root(Path(folder))
    _load(root)
    return pack_folder(root, Path(archive))
