"""Frames per second the capture client's recording writer keeps up with at Kinect v2 sizes
(512x424 depth PNG, 1920x1080 colour JPEG or PNG), on this machine's cores.

    .venv/bin/python benchmarks/bench_capture.py [--frames 60]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
from delta_capture.devices.base import Calibration, DeviceInfo
from delta_capture.frames import Intrinsics
from delta_recording import RecordingWriter, pack_tar


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=60)
    args = p.parse_args()
    ir, color = Intrinsics(365.5, 365.5, 255.5, 211.5), Intrinsics(1060, 1060, 959.5, 539.5)
    info = DeviceInfo("kinect-v2", "bench", None, 30.0,
                      Calibration((512, 424), ir, 0.001, (1920, 1080), color))
    rng = np.random.default_rng(0)
    # smooth depth and a textured colour image, like a room with a person in it
    yy, xx = np.mgrid[0:424, 0:512]
    depth = (2000 + 300 * np.sin(xx / 40) * np.cos(yy / 30)).astype(np.uint16)
    y, x = np.mgrid[0:1080, 0:1920] / 1080.0
    smooth = np.stack([120 + 80 * np.sin(3 * x), 110 + 60 * y, 90 + 50 * np.cos(5 * x * y)], -1)
    rgb = np.clip(smooth + rng.normal(0, 4, smooth.shape), 0, 255).astype(np.uint8)
    for suffix in (".jpg", ".png"):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            with RecordingWriter(Path(tmp) / "rec", info.manifest_head("female"),
                                 color_suffix=suffix) as w:
                w.add_background(depth, rgb)
                for i in range(args.frames):
                    w.add_frame(i * 33.3, depth, rgb)
            seconds = time.perf_counter() - t0
            t1 = time.perf_counter()
            size = pack_tar(Path(tmp) / "rec", Path(tmp) / "rec.tar").stat().st_size
            pack_s = time.perf_counter() - t1
        print(f"colour {suffix}: {args.frames / seconds:5.1f} frames/s written, "
              f"{size / args.frames / 1e6:.2f} MB per frame, packed in {pack_s:.2f} s")


if __name__ == "__main__":
    main()
