"""The manifest ``recording.json`` (``docs/recording-format.md``): its schema, the path rules,
and parsing (:func:`parse_manifest`, :meth:`ManifestHead.parse`), which names the field that
breaks a rule. JSON text is first checked against :class:`ManifestLimits` in one pass that
builds nothing (:func:`check_bounds`), so an oversized manifest is refused before it costs
memory."""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from pathlib import PurePosixPath
from typing import Annotated, Any, Literal, Self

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

from delta_recording.camera import Intrinsics
from delta_recording.errors import RecordingFormatError

FORMAT = "delta-recording"
VERSION = 1
#: The newest minor version this code knows: 1 lets a recording go without a background shot
#: and without colour. A minor version only adds what a manifest may leave out or hold, so a
#: newer one is read with what this code knows (its unknown keys ignored).
MINOR_VERSION = 1
MANIFEST_NAME = "recording.json"
GROUND_TRUTH_DIR = "ground_truth"
#: Largest image side a manifest may declare, in pixels (refused before any decoding).
MAX_IMAGE_SIDE = 16384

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


def relative_path(value: str) -> str:
    """``value`` if it is a relative POSIX path that stays inside the recording."""
    path = PurePosixPath(value)
    if not value or "\\" in value or "\x00" in value:
        raise ValueError(f"path {value!r} is not a relative POSIX path")
    if path.is_absolute() or ".." in path.parts or (len(value) > 1 and value[1] == ":"):
        raise ValueError(f"path {value!r} leaves the recording (absolute or '..')")
    return value


RelativePath = Annotated[str, AfterValidator(relative_path)]


class ImagePair(_Open):
    """One depth and one colour image, paths relative to the recording's root; ``color`` is
    None (absent) in a recording without colour."""

    depth: RelativePath
    color: RelativePath | None = None

    @property
    def images(self) -> tuple[str, ...]:
        """The paths the pair names."""
        return (self.depth,) if self.color is None else (self.depth, self.color)


class FrameEntry(ImagePair):
    """A frame: unique ``index``, time stamp ``t_ms`` in milliseconds."""

    index: Annotated[int, Field(ge=0)]
    t_ms: Finite


@dataclass(frozen=True)
class ManifestLimits:
    """What a manifest may hold before it is decoded (:func:`check_bounds`): JSON is cheap to
    send and dear to decode (a 57 MiB list of frames costs over a gigabyte as Python objects),
    so these are checked on the text first, in one pass that stops at the first excess.

    ``max_items``: entries of one list (``frames`` among them; an archive holds at most 20,000
    files, two per frame), ``max_members``: keys of one object, ``max_depth``: lists and
    objects inside one another, ``max_string``: bytes of one string (paths, names),
    ``max_values``: JSON values in all."""

    max_items: int = 10_000
    max_members: int = 1_000
    max_depth: int = 16
    max_string: int = 4_096
    max_values: int = 1_000_000


DEFAULT_LIMITS = ManifestLimits()
#: A string (escapes kept whole), or one structural character.
_TOKEN = re.compile(rb'"[^"\\]*(?:\\.[^"\\]*)*"|[\[\]{},:]', re.DOTALL)


def _where(path: list[str | int]) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
    return out or "the manifest"


def check_bounds(data: bytes | str, limits: ManifestLimits = DEFAULT_LIMITS,
                 label: str = MANIFEST_NAME) -> None:
    """Refuse JSON text that holds more than ``limits`` allow, before it is decoded:
    :class:`RecordingFormatError` naming the place (``frames: more than 10000 entries``).

    One pass over the text's strings and structural characters, nothing built: time linear
    in the text, memory constant. Text that is not JSON passes here and is refused by the
    decoder."""
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    if raw.count(b",") >= limits.max_values:  # counted in C: the cheapest refusal first
        raise RecordingFormatError(f"{label}: more than {limits.max_values} JSON values")
    # per open list or object: [is_object, entries so far, key or index of the current one]
    stack: list[list] = []
    expect_key = False
    for match in _TOKEN.finditer(raw):
        token = match.group()
        kind = token[:1]
        if kind == b'"':
            if len(token) - 2 > limits.max_string:
                path = [*(f[2] for f in stack)]
                raise RecordingFormatError(f"{label}: {_where(path)}: a string longer than "
                                           f"{limits.max_string} bytes")
            if expect_key and stack:
                stack[-1][2] = token[1:-1].decode("utf-8", "replace")
                expect_key = False
        elif kind in (b"{", b"["):
            if len(stack) >= limits.max_depth:
                path = [f[2] for f in stack]
                raise RecordingFormatError(f"{label}: {_where(path)}: nested deeper than "
                                           f"{limits.max_depth} lists and objects")
            is_object = kind == b"{"
            stack.append([is_object, 0, None if is_object else 0])
            expect_key = is_object
        elif kind in (b"}", b"]"):
            if stack:
                stack.pop()
            expect_key = False
        elif kind == b"," and stack:
            top = stack[-1]
            top[1] += 1
            if top[0]:
                expect_key = True
                if top[1] >= limits.max_members:
                    path = [f[2] for f in stack[:-1]]
                    raise RecordingFormatError(f"{label}: {_where(path)}: more than "
                                               f"{limits.max_members} keys")
            else:
                top[2] = top[1]
                if top[1] >= limits.max_items:
                    path = [f[2] for f in stack[:-1]]
                    raise RecordingFormatError(f"{label}: {_where(path)}: more than "
                                               f"{limits.max_items} entries")


def _error_line(err: ValidationError) -> str:
    first = err.errors(include_url=False)[0]
    where = ".".join(str(part) for part in first["loc"])
    message = first["msg"].removeprefix("Value error, ")
    more = f" (and {err.error_count() - 1} more problems)" if err.error_count() > 1 else ""
    return f"{where}: {message}{more}" if where else f"{message}{more}"


class ManifestHead(_Open):
    """Everything in ``recording.json`` except the image lists (what a writer starts from)."""

    format: str
    version: int
    minor_version: Annotated[int, Field(ge=0)] = 0
    device: Device
    subject: Subject = Field(default_factory=Subject)
    fps: Annotated[float, Field(gt=0, allow_inf_nan=False)]
    depth: DepthStream
    color: ColorStream | None = None
    depth_to_color: DepthToColor | None = None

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

    @model_validator(mode="after")
    def _streams(self) -> Self:
        if self.color is None:
            if self.minor_version < 1:
                raise ValueError("color: missing (a recording without colour needs "
                                 "minor_version 1)")
        elif self.depth_to_color is None:
            raise ValueError("depth_to_color: missing (the recording has a colour stream)")
        return self

    @property
    def has_color(self) -> bool:
        """Whether the recording has colour images (a colour stream)."""
        return self.color is not None

    @classmethod
    def parse(cls, data: bytes | str | dict[str, Any], label: str = MANIFEST_NAME) -> Self:
        """Parse and check JSON text or an already decoded manifest (a subclass parses as
        itself; ``ManifestHead`` takes one without image lists).

        Raises :class:`RecordingFormatError` only, as ``"<label>: <field>: <rule>"``.
        """
        if not isinstance(data, dict):
            check_bounds(data, DEFAULT_LIMITS, label)
            try:
                data = json.loads(data)
            except (ValueError, RecursionError) as exc:  # JSONDecodeError, UnicodeDecodeError
                raise RecordingFormatError(f"{label}: malformed JSON ({exc})") from None
        if not isinstance(data, dict):
            raise RecordingFormatError(f"{label}: the manifest must be a JSON object")
        fmt, version = data.get("format"), data.get("version")
        if fmt != FORMAT:  # checked first: another format's fields say nothing
            raise RecordingFormatError(f"{label}: format {fmt!r} is not {FORMAT!r}")
        if isinstance(version, int) and not isinstance(version, bool) and version > VERSION:
            raise RecordingFormatError(f"{label}: version {version} is newer than this reader "
                                       f"knows ({VERSION})")
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise RecordingFormatError(f"{label}: {_error_line(exc)}") from None
        except RecursionError:
            raise RecordingFormatError(f"{label}: manifest nested too deeply") from None

    @property
    def depth_size(self) -> tuple[int, int]:
        """(width, height) of the depth images."""
        return self.depth.width, self.depth.height

    @property
    def color_size(self) -> tuple[int, int] | None:
        """(width, height) of the colour images; None without colour."""
        return None if self.color is None else (self.color.width, self.color.height)


class Manifest(ManifestHead):
    """``recording.json``: the head plus background shots (>= 1 before minor version 1) and
    >= 1 frame in time order, each naming a colour image exactly when there is colour."""

    background: list[ImagePair] = Field(default_factory=list)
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
        if not self.background and self.minor_version < 1:
            raise ValueError("background: no background shot (a recording without one needs "
                             "minor_version 1)")
        for pos, pair in enumerate([*self.background, *self.frames]):
            where = f"frames[{pos - len(self.background)}]" if pos >= len(
                self.background) else f"background[{pos}]"
            if self.has_color and pair.color is None:
                raise ValueError(f"{where}: color: missing (the recording has a colour stream)")
            if not self.has_color and pair.color is not None:
                raise ValueError(f"{where}: color: {pair.color!r} listed, but the recording "
                                 f"has no colour stream")
            for name in pair.images:
                key = PurePosixPath(name).as_posix()
                if key in seen_file:
                    raise ValueError(f"{where}: image {name!r} is listed twice")
                seen_file.add(key)
        return self

    @property
    def has_background(self) -> bool:
        """Whether the recording has a background shot."""
        return bool(self.background)


def parse_manifest(data: bytes | str | dict[str, Any], label: str = MANIFEST_NAME) -> Manifest:
    """Parse and check a manifest (JSON text or already decoded): :meth:`Manifest.parse`."""
    return Manifest.parse(data, label)
