"""Stage-2 speed: seconds per frame alignment, and for the whole stage per frame.

    .venv/bin/python benchmarks/bench_stage2.py [--frames N] [--color-size WxH] [--full-resolution]

Generates a synthetic recording (static A-pose turning, personal detail, Kinect v2 colour
size by default) with `delta synth`'s generator, starts stage 2 from the true poses moved by
1.5 cm (so the run does not depend on stage 1) and prints, on whatever JAX backend is active:
the time of each batched alignment solve (all frames at once; the first of each round
includes compilation or the cache load), per round the steady-state time of one frame's
alignment (the round's last solve, times the correspondence rounds, divided by the frame
count) and their sum, and the whole stage's time per frame. ``--full-resolution`` adds a
fourth round with E_U at the colour camera's full resolution.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import jax
import numpy as np

from delta_core.geometry.background import background_model
from delta_core.geometry.cloud import frame_cloud
from delta_core.io.jax_cache import enable_compilation_cache
from delta_core.io.model_file import load_model
from delta_core.io.recording import open_recording
from delta_core.settings import CoreSettings
from delta_core.stages.correspondence import PinholeGrid
from delta_core.stages.stage2 import Stage2Frame, Stage2Settings, run_stage2
from delta_core.synth.generate import SynthSpec, generate
from delta_core.synth.truth import stage_poses


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=4)
    ap.add_argument("--color-size", default="1920x1080")
    ap.add_argument("--full-resolution", action="store_true")
    args = ap.parse_args()
    enable_compilation_cache(CoreSettings().jax_cache_dir)
    w, h = (int(x) for x in args.color_size.split("x"))
    model = load_model("male")
    with tempfile.TemporaryDirectory() as tmp:
        spec = SynthSpec(motion="static8", frames=args.frames, sex="male", seed=7,
                         color_size=(w, h), texture_size=1024)
        path = generate(Path(tmp) / "rec", spec, model)
        truth = json.loads((path / "ground_truth" / "subject.json").read_text())
        with open_recording(path) as rec:
            m = rec.manifest
            bg = background_model(rec.background_depth_m(), m.rig.depth)
            frames = [Stage2Frame(frame_cloud(rec.depth_m(i), None, bg, m.rig,
                                              max_points=8000, seed=i), rec.color(i),
                                  rec.depth_m(i)) for i in range(len(rec))]
            background_color = rec.background_color()
    intr = m.rig.depth
    grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, m.depth.width,
                                       m.depth.height)
    theta, trans = stage_poses(model, truth)
    beta = np.asarray(truth["beta"], np.float32)
    head = np.asarray(truth["beta_head"], np.float32)
    settings = Stage2Settings()
    if args.full_resolution:
        settings = replace(settings, rounds=4, image_scales=(0, 4, 2, 1))
    t0 = time.perf_counter()
    res = run_stage2(model, beta, head, theta, trans + np.float32([0.015, -0.01, 0.0]), frames,
                     background_color, m.rig, grid, settings)
    total = time.perf_counter() - t0
    solves = res.timings["alignment_solves_s"]
    n = len(frames)
    print(f"backend: {jax.default_backend()} ({jax.devices()[0].device_kind}), {n} frames, "
          f"colour {w}x{h}")
    print("batched alignment solves (s): " + ", ".join(f"{t:.1f}" for t in solves))
    k = settings.correspondence_rounds
    per_round = [solves[(r + 1) * k - 1] * k / n for r in range(settings.rounds)]
    names = [f"E_U at 1/{x}" if x else "geometric" for x in settings.image_scales]
    print("per frame alignment, steady state (s): " + ", ".join(
        f"{name} {t:.2f}" for name, t in zip(names, per_round, strict=True))
        + f"; all rounds {sum(per_round):.2f}")
    print(f"whole stage 2: {total:.1f} s, {total / n:.1f} s per frame (fit "
          f"{res.timings['fit_s'] / n:.1f} s per frame)")
    print("timings: " + json.dumps({k: v for k, v in res.timings.items()
                                    if k != "alignment_solves_s"}))


if __name__ == "__main__":
    main()
