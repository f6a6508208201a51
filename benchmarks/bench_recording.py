"""Frames per second of reading and segmenting a recording on the CPU (one process).

Target: >= 60 frames/s for load + back-project + background subtraction at 512x424 on the
2-core development machine, so that I/O is never the bottleneck. Uses ``../shared/fixtures``
(``rotate-f102``) when present, otherwise a Kinect-v2-sized recording written here with
``RecordingWriter`` (a wall, a floor and a moving cylinder).

    .venv/bin/python benchmarks/bench_recording.py [--recording PATH] [--passes 3]
"""

from __future__ import annotations

import argparse
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from delta_core.geometry.background import background_model, foreground_mask
from delta_core.geometry.camera import backproject
from delta_core.geometry.cloud import frame_cloud
from delta_core.io.recording import RecordingWriter, open_recording

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO.parent / "shared" / "fixtures" / "rotate-f102"


def write_synthetic(root: Path, frames: int = 30) -> Path:
    """A 512x424 / 1920x1080 recording: wall at 4 m, floor 1 m below, a cylinder walking."""
    intr = {"fx": 365.5, "fy": 365.5, "cx": 255.5, "cy": 211.5}
    head = {"format": "delta-recording", "version": 1, "device": {"kind": "synthetic"},
            "fps": 30.0, "depth": {"width": 512, "height": 424, "unit_m": 0.001,
                                   "intrinsics": intr},
            "color": {"width": 1920, "height": 1080,
                      "intrinsics": {"fx": 1060.0, "fy": 1060.0, "cx": 959.5, "cy": 539.5}},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.052, 0, 0]}}
    v, u = np.mgrid[0:424, 0:512].astype(np.float64)
    x, y = (u - 255.5) / 365.5, (v - 211.5) / 365.5
    with np.errstate(divide="ignore"):
        background = np.minimum(4.0, np.where(y > 0, 1.0 / y, np.inf))
    rng = np.random.default_rng(0)
    color = rng.integers(0, 256, (1080, 1920, 3)).astype(np.uint8)
    with RecordingWriter(root, head) as w:
        w.add_background(background + rng.normal(0, 0.002, background.shape), color)
        for k in range(frames):
            cx, cz, r = 0.3 * np.sin(k / 5), 2.5 - k * 0.02, 0.2
            a, b, c = x * x + 1, -2 * (cz + cx * x), cx * cx + cz * cz - r * r
            disc = b * b - 4 * a * c
            t = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
            body = (disc > 0) & (y * t > -0.8) & (y * t < 1.0)
            depth = np.where(body, np.minimum(t, background), background)
            w.add_frame(k * 33.3, depth + rng.normal(0, 0.002, depth.shape), color)
    return root


def rate(label: str, n: int, seconds: float) -> None:
    print(f"{label:<58} {n / seconds:8.1f} frames/s  ({1000 * seconds / n:6.2f} ms/frame)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--recording", type=Path)
    parser.add_argument("--passes", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = args.recording or (FIXTURE if FIXTURE.is_dir() else
                                  write_synthetic(Path(tmp) / "synthetic"))
        with open_recording(path) as rec:
            m = rec.manifest
            print(f"recording: {path} ({len(rec)} frames, depth {m.depth.width}x{m.depth.height}, "
                  f"colour {m.color.width}x{m.color.height})")
            t0 = time.perf_counter()
            model = background_model(rec.background_depth_m(), m.depth.intrinsics)
            print(f"background model (once per recording): {time.perf_counter() - t0:.3f} s")
            frames = range(len(rec))
            n = len(rec) * args.passes

            t0 = time.perf_counter()
            for _ in range(args.passes):
                for i in frames:
                    rec.depth_m(i)
            rate("load depth", n, time.perf_counter() - t0)

            t0 = time.perf_counter()
            for _ in range(args.passes):
                for i in frames:
                    depth = rec.depth_m(i)
                    mask = foreground_mask(depth, model)
                    backproject(np.where(mask, depth, 0), m.depth.intrinsics)
            rate("load + background subtraction + back-project", n, time.perf_counter() - t0)

            t0 = time.perf_counter()
            for _ in range(args.passes):
                for _, depth, _ in rec.frames(color=False, prefetch=2):
                    mask = foreground_mask(depth, model)
                    backproject(np.where(mask, depth, 0), m.depth.intrinsics)
            rate("  the same, decoding ahead on 2 threads (Recording.frames)", n,
                 time.perf_counter() - t0)

            t0 = time.perf_counter()
            for _ in range(args.passes):
                for i in frames:
                    frame_cloud(rec.depth_m(i), None, model, m)
            rate("load + frame_cloud (no colour: + normals, P_bg)", n, time.perf_counter() - t0)

            t0 = time.perf_counter()
            for i in frames:
                frame_cloud(rec.depth_m(i), rec.color(i), model, m)
            rate("load depth + colour + frame_cloud with colour", len(rec),
                 time.perf_counter() - t0)

            t0 = time.perf_counter()
            for _, depth, color in rec.frames(prefetch=2):
                frame_cloud(depth, color, model, m)
            rate("  the same, decoding ahead on 2 threads (Recording.frames)", len(rec),
                 time.perf_counter() - t0)
    peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory: {peak_mib:.0f} MiB (frames are decoded one at a time)")


if __name__ == "__main__":
    main()
