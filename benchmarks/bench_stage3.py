"""Stage-3 time and memory: P∪ of a long recording, objective (10) and the displacement map.

    .venv/bin/python benchmarks/bench_stage3.py [RECORDING] [--render N] [--repeat R]
        [--beta-error E]

RECORDING must be a `delta synth` recording; without it a noisy turn-walk recording of N
rendered frames (default 30) is generated first (not timed). Each of its frames is then
written R times (default 10) into the recording that is benchmarked (N·R frames, 300 by
default: rendering 300 frames takes longer than the stage, whose cost depends on the number
of frames and points, not on whether poses repeat). Its ground truth stands in for stage 2:
the true poses, the body posed per frame as the alignments, a shape ``E`` off per component.
Runs the real driver (``run_stage("stage3")``: reading, segmentation, reposing, refinement, D)
in this process and prints its phases' seconds, P∪'s size, the peak resident memory
(``resource.getrusage``) and how far the shape is from the truth before and after.
"""

from __future__ import annotations

import argparse
import json
import resource
import tempfile
import time
from pathlib import Path

import jax.numpy as jnp
import numpy as np
import trimesh

from delta_core.io.jax_cache import enable_compilation_cache
from delta_core.io.model_file import load_model
from delta_core.io.recording import RecordingWriter, open_recording
from delta_core.io.work_folder import Stage2Result, Stage3Result, save_stats
from delta_core.model import rest_vertices
from delta_core.pipeline import run_stage
from delta_core.settings import CoreSettings
from delta_core.stages.displacement import normal_offsets
from delta_core.synth.truth import truth_stage_arrays


def surface_error_mm(model, result: Stage2Result, scan: np.ndarray) -> float:
    rest = rest_vertices(model.fine, jnp.asarray(result.beta), jnp.asarray(result.beta_head),
                         jnp.asarray(result.offsets))
    distances = normal_offsets(scan, np.asarray(rest), np.asarray(model.fine.faces))[3]
    return float(distances.mean() * 1e3)


def repeated(source: Path, out: Path, repeat: int) -> Path:
    """``source`` with each frame written ``repeat`` times in a row (1 ms apart)."""
    with open_recording(source) as rec, RecordingWriter(out, rec.manifest) as writer:
        writer.add_background(rec.background_depth_m(), rec.background_color())
        for i in range(len(rec)):
            depth, color = rec.depth_m(i), rec.color(i)
            for k in range(repeat):
                writer.add_frame(rec.manifest.frames[i].t_ms * repeat + k, depth, color)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("recording", nargs="?", type=Path)
    ap.add_argument("--render", type=int, default=30)
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--beta-error", type=float, default=0.3)
    args = ap.parse_args()
    enable_compilation_cache(CoreSettings().jax_cache_dir)
    tmp = tempfile.TemporaryDirectory()
    path = args.recording
    if path is None:
        from delta_core.synth.generate import SynthSpec, generate

        spec = SynthSpec(motion="turn-walk", frames=args.render, sex="male", seed=2,
                         color_size=(96, 54))
        path = generate(Path(tmp.name) / "rec", spec, load_model("male"))
    gt = path / "ground_truth"
    subject = json.loads((gt / "subject.json").read_text())
    frames = json.loads((gt / "frames.json").read_text())
    model = load_model(subject["sex"])
    wrong = np.asarray(subject["beta"]) + args.beta_error * np.random.default_rng(0).normal(
        size=len(subject["beta"]))
    truth = truth_stage_arrays(model, {**subject, "beta": wrong.tolist()}, frames)
    long = repeated(path, Path(tmp.name) / "long", args.repeat)
    arrays = {k: v if k in ("beta", "beta_head", "offsets") else np.repeat(v, args.repeat, 0)
              for k, v in truth.items()}
    arrays["frames"] = np.arange(len(arrays["frames"]))
    start = Stage2Result(**arrays)
    work = Path(tmp.name) / "work"
    work.mkdir()
    stats = {"sex": model.sex, "fps": 30.0, "frames": len(arrays["frames"])}
    for stage in ("stage1", "stage2"):
        save_stats(work, stage, {"stage": stage, **stats})
    start.save(work)
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    started = time.perf_counter()
    result = run_stage("stage3", long, work)
    total = time.perf_counter() - started
    refined = Stage3Result.load(work)
    scan = np.asarray(trimesh.load(gt / "scan.ply", process=False).vertices)
    t = result["timings"]
    print(f"frames {result['frames_used']}, P∪ {result['fused_points']:,} points, "
          f"sample {result['sample_points']:,}")
    print(f"stage 3: {total:.1f} s (reposing {t['fuse_s']:.1f} s, objective (10) "
          f"{t['refine_s']:.1f} s, displacement map {t['displacement_s']:.1f} s)")
    print(f"peak resident memory {result['peak_memory_mb']:.0f} MiB "
          f"(before the stage {rss_before:.0f} MiB)")
    print(f"shape vs truth, scan-to-body mean: {surface_error_mm(model, start, scan):.2f} mm "
          f"before, {surface_error_mm(model, refined, scan):.2f} mm after")


if __name__ == "__main__":
    main()
