"""Frames per second of the capture client's live guidance (``delta_capture.guidance``) at
the Kinect v2's depth resolution (512x424), on one core of this machine: the estimate alone
(person, people, view, distance, arms, orientation), with the coverage and the instruction
(what ``delta-capture --guidance live`` runs on each due frame), and with the kiosk page's
depth preview too.

    .venv/bin/python benchmarks/bench_guidance.py [RECORDING] [--repeat 10]

RECORDING is a recording folder (default: ``delta synth --motion turn-walk --frames 30`` is
made in a temporary folder first, which takes a minute).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from delta_capture.guidance import Guide, estimate_frame
from delta_capture.screen import preview_image
from delta_recording import MANIFEST_NAME, parse_manifest
from PIL import Image


def _depth_frames(folder: Path) -> tuple[np.ndarray, list[np.ndarray], object]:
    manifest = parse_manifest((folder / MANIFEST_NAME).read_bytes())
    unit = manifest.depth.unit_m

    def read(name: str) -> np.ndarray:
        with Image.open(folder / name) as image:
            return np.asarray(image).astype(np.float32) * unit

    return (read(manifest.background[0].depth), [read(f.depth) for f in manifest.frames],
            manifest.depth.intrinsics)


def _rate(what: str, fn, frames: list[np.ndarray], repeat: int) -> None:
    """Print frames per second of ``fn`` over the frames: wall clock, and per CPU second of
    this process (what a busy machine leaves aside)."""
    fn(frames[0])  # warm up
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(repeat):
        for depth in frames:
            fn(depth)
    n = repeat * len(frames)
    wall, cpu = n / (time.perf_counter() - t0), n / (time.process_time() - c0)
    print(f"{what:<32} {wall:6.1f} frames/s ({1000 / wall:5.1f} ms), {cpu:6.1f} per CPU "
          "second")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("recording", nargs="?", type=Path)
    p.add_argument("--repeat", type=int, default=10, help="passes over the frames")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.recording
        if folder is None:
            folder = Path(tmp) / "turn"
            subprocess.run([sys.executable, "-m", "delta_cli", "synth", str(folder),
                            "--motion", "turn-walk", "--frames", "30", "--color-size",
                            "192x108"], check=True, capture_output=True)
        background, frames, intr = _depth_frames(folder)
    height, width = frames[0].shape
    print(f"{len(frames)} frames of {width}x{height} depth, {args.repeat} passes; "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, load "
          f"{os.getloadavg()[0]:.1f}")
    _rate("estimate:", lambda d: estimate_frame(d, background, intr), frames, args.repeat)
    guide = Guide(background, intr)
    clock = iter(range(10**9))

    def live(depth: np.ndarray) -> None:
        guide.observe(next(clock), depth)  # one second apart: every frame due

    _rate("+ coverage and instruction:", live, frames, args.repeat)

    def with_preview(depth: np.ndarray) -> None:
        live(depth)
        body = guide.estimate.subject
        preview_image(depth, body.mask if body else None)

    _rate("+ kiosk preview image:", with_preview, frames, args.repeat)


if __name__ == "__main__":
    main()
