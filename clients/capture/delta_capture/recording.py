"""The writer side of the ``delta-recording`` format (version 1), and reading a recording
folder back for replay.

Written here with numpy and Pillow instead of importing ``delta_core.io.recording``: a kiosk
installs this light package, not the fitting core (JAX, open3d, OpenImageIO). The service
validates every upload with the core's reader, and the tests check what this writer makes
with it.
"""

from __future__ import annotations

import json
import os
import tarfile
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path, PurePosixPath
from typing import Any

import numpy as np
from PIL import Image

FORMAT = "delta-recording"
VERSION = 1
MANIFEST_NAME = "recording.json"
#: Image encodes in flight at once (Pillow encodes outside the GIL).
_IN_FLIGHT = 8


def write_depth_png(path: Path, raw: np.ndarray) -> None:
    """(H, W) uint16 raw depth -> single-channel 16-bit PNG."""
    if raw.dtype != np.uint16 or raw.ndim != 2:
        raise ValueError(f"depth must be (H, W) uint16, got {raw.shape} {raw.dtype}")
    Image.fromarray(raw).save(path, compress_level=1)


def write_color(path: Path, rgb: np.ndarray) -> None:
    """(H, W, 3) uint8 sRGB -> JPEG (quality 92) or PNG by suffix."""
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"colour must be (H, W, 3) uint8, got {rgb.shape} {rgb.dtype}")
    image = Image.fromarray(rgb)
    if path.suffix == ".png":
        image.save(path, compress_level=1)
    else:
        image.save(path, quality=92)


class RecordingWriter:
    """Write a recording folder at ``root`` (created, must be empty): images as frames come,
    encoded on worker threads, ``recording.json`` last, by :meth:`close`.

    ``head`` is the manifest without ``background`` and ``frames``: device, subject, fps,
    depth (width, height, unit_m, intrinsics), color (width, height, intrinsics),
    depth_to_color. Depth is raw uint16 in ``head["depth"]["unit_m"]`` units."""

    def __init__(self, root: Path, head: dict[str, Any], *, color_suffix: str = ".jpg"):
        self.root = Path(root)
        if self.root.exists() and any(self.root.iterdir()):
            raise FileExistsError(f"{self.root} exists and is not empty")
        (self.root / "background").mkdir(parents=True, exist_ok=True)
        (self.root / "frames").mkdir(exist_ok=True)
        self.head = {"format": FORMAT, "version": VERSION, **head}
        self._depth_shape = (head["depth"]["height"], head["depth"]["width"])
        self._color_shape = (head["color"]["height"], head["color"]["width"], 3)
        self._suffix = color_suffix
        self._background: list[dict[str, str]] = []
        self._frames: list[dict[str, Any]] = []
        self._pool = ThreadPoolExecutor(2, thread_name_prefix="delta-capture-encode")
        self._pending: list[Future] = []

    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self._pool.shutdown(cancel_futures=True)

    def _write(self, depth_name: str, color_name: str, depth_raw: np.ndarray,
               color: np.ndarray) -> None:
        if depth_raw.shape != self._depth_shape:
            raise ValueError(f"depth must be {self._depth_shape}, got {depth_raw.shape}")
        if color.shape != self._color_shape:
            raise ValueError(f"colour must be {self._color_shape}, got {color.shape}")
        for f in [f for f in self._pending if f.done()]:
            f.result()  # an encoding error surfaces here
        self._pending = [f for f in self._pending if not f.done()]
        while len(self._pending) >= _IN_FLIGHT:
            self._pending.pop(0).result()
        self._pending.append(self._pool.submit(write_depth_png, self.root / depth_name,
                                               depth_raw))
        self._pending.append(self._pool.submit(write_color, self.root / color_name, color))

    def add_background(self, depth_raw: np.ndarray, color: np.ndarray) -> None:
        """Add a background shot of the empty scene."""
        k = len(self._background)
        tag = "" if k == 0 else f"_{k:03d}"
        pair = {"depth": f"background/depth{tag}.png",
                "color": f"background/color{tag}{self._suffix}"}
        self._write(pair["depth"], pair["color"], depth_raw, color)
        self._background.append(pair)

    def add_frame(self, t_ms: float, depth_raw: np.ndarray, color: np.ndarray) -> int:
        """Add the next frame at ``t_ms`` (non-decreasing); returns its index."""
        if self._frames and t_ms < self._frames[-1]["t_ms"]:
            raise ValueError(f"t_ms {t_ms} is before the previous frame's")
        index = len(self._frames)
        entry = {"index": index, "t_ms": float(t_ms), "depth": f"frames/{index:06d}_depth.png",
                 "color": f"frames/{index:06d}_color{self._suffix}"}
        self._write(entry["depth"], entry["color"], depth_raw, color)
        self._frames.append(entry)
        return index

    def __len__(self) -> int:
        return len(self._frames)

    def close(self) -> Path:
        """Wait for the images, then write ``recording.json`` atomically; returns the root."""
        for f in self._pending:
            f.result()
        self._pool.shutdown()
        if not self._background or not self._frames:
            raise ValueError("a recording needs a background shot and at least one frame")
        manifest = {**self.head, "background": self._background, "frames": self._frames}
        tmp = self.root / (MANIFEST_NAME + ".partial")
        tmp.write_text(json.dumps(manifest, indent=1))
        os.replace(tmp, self.root / MANIFEST_NAME)
        return self.root


def pack_tar(folder: Path, archive: Path) -> Path:
    """Pack a recording folder into an uncompressed ``.tar`` (its images are compressed
    already), members relative to the folder, written to ``archive`` atomically."""
    folder, archive = Path(folder), Path(archive)
    tmp = archive.with_name(archive.name + ".partial")
    with tarfile.open(tmp, "w", format=tarfile.PAX_FORMAT) as tar:
        for path in sorted(folder.rglob("*")):
            if path.is_symlink():
                raise ValueError(f"{path}: links are not packed")
            if path.is_file():
                tar.add(path, arcname=path.relative_to(folder).as_posix(), recursive=False)
    os.replace(tmp, archive)
    return archive


def read_manifest(folder: Path) -> dict[str, Any]:
    """The ``recording.json`` of a recording folder, checked for format and version."""
    path = Path(folder) / MANIFEST_NAME
    if not path.is_file():
        raise FileNotFoundError(f"{folder} is not a recording folder (no {MANIFEST_NAME})")
    manifest = json.loads(path.read_text())
    if manifest.get("format") != FORMAT or manifest.get("version") != VERSION:
        raise ValueError(f"{path}: not a {FORMAT} version {VERSION} manifest")
    return manifest


def _inside(folder: Path, name: str) -> Path:
    rel = PurePosixPath(name)
    if rel.is_absolute() or ".." in rel.parts:
        raise ValueError(f"{name!r} leaves the recording")
    return Path(folder) / rel


def read_depth_png(folder: Path, name: str) -> np.ndarray:
    """A recording's 16-bit depth PNG -> (H, W) uint16 raw units."""
    with Image.open(_inside(folder, name)) as image:
        raw = np.asarray(image)
    if raw.dtype != np.uint16:  # Pillow may widen 16-bit greyscale to int32
        raw = raw.astype(np.uint16)
    return raw


def read_color(folder: Path, name: str) -> np.ndarray:
    """A recording's colour image -> (H, W, 3) uint8 RGB."""
    with Image.open(_inside(folder, name)) as image:
        return np.asarray(image.convert("RGB"))
