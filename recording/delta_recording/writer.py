"""Writing a recording folder: images as frames come, encoded with Pillow on worker threads
(outside the GIL, so a writer keeps up with a sensor), ``recording.json`` last."""

from __future__ import annotations

import math
import os
from collections import deque
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel

from delta_recording import images
from delta_recording.errors import RecordingFormatError
from delta_recording.manifest import (
    FORMAT,
    GROUND_TRUTH_DIR,
    MANIFEST_NAME,
    MINOR_VERSION,
    VERSION,
    ManifestHead,
    parse_manifest,
    relative_path,
)

#: Encoding threads, and image encodes in flight at once (bounds the memory held).
WORKERS = 2
IN_FLIGHT = 8


class RecordingWriter:
    """Write a recording into the folder ``root`` (created; must be empty).

    ``head`` is the manifest without ``background`` and ``frames``: a dict (``format``,
    ``version`` and ``minor_version`` may be left out: this code's are written; image lists
    absent or empty) or another recording's manifest; without ``color`` (and
    ``depth_to_color``) the recording has no colour. Depth images come as (H, W) uint16 raw
    units of ``depth.unit_m``, as sensors deliver them, or as floating-point metres, quantised
    (NaN, <= 0: none); colour, exactly when the head has a colour stream, as (Hc, Wc, 3) uint8
    sRGB, saved as JPEG (``color_suffix=".jpg"``, of ``jpeg_quality``) or PNG (``".png"``).
    Background shots are optional. Arrays are copied, so a caller may reuse its buffers. As a
    context manager, the manifest is written only when the block succeeds.
    """

    def __init__(self, root: Path, head: dict[str, Any] | BaseModel, *,
                 color_suffix: str = ".jpg", jpeg_quality: int = images.JPEG_QUALITY):
        if isinstance(head, BaseModel):  # e.g. another recording's manifest
            fields = head.model_dump(exclude={"background", "frames"})
        else:
            fields = dict(head)
            if fields.pop("background", None) or fields.pop("frames", None):
                raise ValueError("the head must not list background or frames")
        self.head = ManifestHead.parse({"format": FORMAT, **fields, "version": VERSION,
                                        "minor_version": MINOR_VERSION}, "manifest")
        if color_suffix not in (".jpg", ".png"):
            raise ValueError(f"color_suffix must be .jpg or .png, not {color_suffix!r}")
        self.root = Path(root)
        if self.root.exists() and any(self.root.iterdir()):
            raise RecordingFormatError(f"{self.root}: output folder exists and is not empty")
        (self.root / "frames").mkdir(parents=True, exist_ok=True)
        self._suffix = color_suffix
        self._jpeg_quality = jpeg_quality
        self._background: list[dict[str, str]] = []
        self._frames: list[dict[str, Any]] = []
        self._pool = ThreadPoolExecutor(WORKERS, thread_name_prefix="delta-recording-encode")
        self._pending: deque[Future[None]] = deque()

    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        if exc_type is None:
            self.close()
        else:  # no manifest: the folder is no recording
            self._pool.shutdown(cancel_futures=True)

    def _raw_depth(self, depth: np.ndarray) -> np.ndarray:
        depth = np.asarray(depth)
        width, height = self.head.depth_size
        if depth.shape != (height, width):
            raise ValueError(f"depth must be {(height, width)}, got {depth.shape}")
        if depth.dtype == np.uint16:
            return depth.copy()
        if np.issubdtype(depth.dtype, np.floating):
            return images.quantise_depth(depth, self.head.depth.unit_m)
        raise ValueError(f"depth must be uint16 raw units or floating-point metres, not "
                         f"{depth.dtype}")

    def _rgb(self, color: np.ndarray | None) -> np.ndarray | None:
        if not self.head.has_color:
            if color is not None:
                raise ValueError("the recording has no colour stream: pass no colour image")
            return None
        if color is None:
            raise ValueError("the recording has a colour stream: every image pair needs its "
                             "colour image")
        color = np.asarray(color)
        width, height = self.head.color_size
        if color.shape != (height, width, 3) or color.dtype != np.uint8:
            raise ValueError(f"colour must be {(height, width, 3)} uint8, got {color.shape} "
                             f"{color.dtype}")
        return color.copy()

    def _wait(self, in_flight: int) -> None:
        """Wait until at most ``in_flight`` encodes are pending; their errors surface here."""
        while self._pending and (len(self._pending) > in_flight or self._pending[0].done()):
            self._pending.popleft().result()

    def _write_pair(self, depth_name: str, color_name: str, depth: np.ndarray,
                    color: np.ndarray | None) -> dict[str, str]:
        """Queue the pair's images; returns the paths written (no colour: depth only)."""
        raw, rgb = self._raw_depth(depth), self._rgb(color)
        self._wait(IN_FLIGHT - 2)
        self._pending.append(self._pool.submit(images.write_depth, self.root / depth_name, raw))
        if rgb is None:
            return {"depth": depth_name}
        self._pending.append(self._pool.submit(images.write_color, self.root / color_name, rgb,
                                               self._jpeg_quality))
        return {"depth": depth_name, "color": color_name}

    def add_background(self, depth: np.ndarray, color: np.ndarray | None = None) -> None:
        """Add a shot of the empty scene (several make a per-pixel median); ``color`` exactly
        when the recording has colour."""
        k = len(self._background)
        tag = "" if k == 0 else f"_{k:03d}"
        (self.root / "background").mkdir(exist_ok=True)
        self._background.append(self._write_pair(
            f"background/depth{tag}.png", f"background/color{tag}{self._suffix}", depth, color))

    def add_frame(self, t_ms: float, depth: np.ndarray, color: np.ndarray | None = None) -> int:
        """Add the next frame at ``t_ms`` (finite, non-decreasing); ``color`` exactly when the
        recording has colour; returns its index."""
        if not math.isfinite(t_ms) or (self._frames and t_ms < self._frames[-1]["t_ms"]):
            raise ValueError(f"t_ms {t_ms} must be finite and non-decreasing")
        index = len(self._frames)
        pair = self._write_pair(f"frames/{index:06d}_depth.png",
                                f"frames/{index:06d}_color{self._suffix}", depth, color)
        self._frames.append({"index": index, "t_ms": float(t_ms), **pair})
        return index

    def ground_truth_path(self, name: str) -> Path:
        """``ground_truth/<name>`` (folder created) for files the caller writes."""
        relative_path(name)
        path = self.root / GROUND_TRUTH_DIR / name
        path.parent.mkdir(parents=True, exist_ok=True)
        return path

    def close(self) -> Path:
        """Wait for the images, check the manifest and write it atomically; returns the root.

        A manifest refused here (no frame) is not written, and the writer stays open for what
        is missing.
        """
        self._wait(0)
        manifest = parse_manifest({**self.head.model_dump(), "background": self._background,
                                   "frames": self._frames})
        tmp = self.root / (MANIFEST_NAME + ".partial")
        tmp.write_text(manifest.model_dump_json(indent=1, exclude_none=True))
        os.replace(tmp, self.root / MANIFEST_NAME)
        self._pool.shutdown()
        return self.root
