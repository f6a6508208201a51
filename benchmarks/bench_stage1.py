"""Stage-1 speed: seconds per 3-frame interval (coarse + fine resolution), after compilation.

    .venv/bin/python benchmarks/bench_stage1.py [RECORDING] [--frames N]

Without RECORDING it generates a clean 24-frame turn-walk recording with `delta synth`'s
generator (15° of turning per frame) and fits its first N frames. Prints the first interval's
time (compilation or cache load, each frame's facing screened) and the median over later
intervals, on whatever JAX backend is active (CPU here; a GPU when one is present).
"""

from __future__ import annotations

import argparse
import tempfile
import time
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
from delta_core.stages.stage1 import run_stage1


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("recording", nargs="?", type=Path)
    ap.add_argument("--frames", type=int, default=8)
    args = ap.parse_args()
    enable_compilation_cache(CoreSettings().jax_cache_dir)
    tmp = tempfile.TemporaryDirectory()
    path = args.recording
    if path is None:
        from delta_core.synth.generate import SynthSpec, generate

        spec = SynthSpec(motion="turn-walk", frames=max(24, args.frames), sex="male", seed=5,
                         color_size=(160, 90), texture_size=256, clean=True)
        path = generate(Path(tmp.name) / "rec", spec, load_model("male"))
    with open_recording(path) as rec:
        m = rec.manifest
        bg = background_model(rec.background_depth_m(), m.rig.depth)
        n = min(args.frames, len(rec))
        clouds = [frame_cloud(rec.depth_m(i), None, bg, m.rig, max_points=6000, seed=i,
                              with_free_space=True)  # as the pipeline builds them
                  for i in range(n)]
    intr = m.rig.depth
    grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, m.depth.width,
                                       m.depth.height)
    model = load_model(m.subject.sex or "male")
    t0 = time.perf_counter()
    res = run_stage1(model, clouds, list(range(n)), grid)
    total = time.perf_counter() - t0
    t = res.timings
    print(f"backend: {jax.default_backend()} ({jax.devices()[0].device_kind}), "
          f"recording {path.name}, {n} frames, {n - 2} intervals")
    print(f"first interval (incl. compile or cache load, facing screening): "
          f"{t['first_interval_s']:.2f} s")
    if "interval_median_s" in t:
        print(f"later intervals: median {t['interval_median_s']:.2f} s per 3-frame interval "
              f"(coarse + fine)")
    print(f"total {total:.1f} s; mean residual "
          f"{np.nanmean([f.residual_mm for f in res.fits]):.2f} mm")
    tmp.cleanup()


if __name__ == "__main__":
    main()
