"""The whole pipeline, stage 1 to the GLB: wall seconds, peak memory and accuracy per stage.

    .venv/bin/python benchmarks/bench_pipeline.py [--frames 60] [--recording DIR] [--out DIR]
        [--until stage3] [--evaluate each|last|none] [--seed 0]

Without ``--recording`` a ``delta synth --motion turn-walk --frames N`` recording is generated
first (not timed; kept in ``--out`` when given). Each stage, then the export (``avatar.glb``,
``avatar.json``, ``poses.json``), runs in a fresh process as a worker would run it (the
persistent compilation cache on), so its wall seconds include starting Python and JAX, and its
CPU seconds (user + system) and peak resident memory are its own (``os.wait4``): on a machine
shared with other work the wall seconds grow with the load (printed), the CPU seconds hardly.
After each stage (``--evaluate each``) the
result so far is compared with the recording's ground truth by ``delta evaluate``: the scan →
avatar registration error (mean, before the displacement map as in the paper, and with it
after stage 3), the height difference and the joint tracking error. The settings come from the
environment as for the CLI (``DELTA_STAGE2_KEYFRAMES``, ``DELTA_STAGE3_FRAMES``, ...). Prints
one table; ``--json`` also writes the figures to ``OUT/bench_pipeline.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

STAGES = ("stage1", "stage2", "stage3")
ROOT = Path(__file__).resolve().parents[1]
DELTA = [str(Path(sys.executable).parent / "delta")]

#: The child that runs one stage (or the export) and prints its statistics' timings as JSON.
STEP = """
import json, sys
from pathlib import Path
from delta_core.io.jax_cache import enable_compilation_cache
from delta_core.settings import CoreSettings
from delta_core import pipeline
enable_compilation_cache(CoreSettings().jax_cache_dir)
step, recording, out = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
if step == "export":
    pipeline.write_outputs(out / "work", out)
    print(json.dumps({}))
else:
    stats = pipeline.run_stage(step, recording, out / "work")
    print(json.dumps({"total_s": stats["timings"].get("total_s"),
                      "frames_used": stats.get("frames_used"),
                      "keyframes": stats.get("keyframes"),
                      "fused_frames": stats.get("fused_frames")}))
"""


def _step(step: str, recording: Path, out: Path) -> dict:
    """One stage or the export in its own process, measured."""
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", STEP, step, str(recording), str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=ROOT)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    stdout, stderr = proc.stdout.read(), proc.stderr.read()
    if os.waitstatus_to_exitcode(status):
        sys.exit(f"{step} failed:\n{stderr[-3000:]}")
    info = json.loads(stdout.strip().splitlines()[-1])
    return {"wall_s": wall, "cpu_s": usage.ru_utime + usage.ru_stime,
            "peak_rss_mib": usage.ru_maxrss / 1024, **info}


def _evaluate(recording: Path, out: Path) -> dict:
    """``delta evaluate``'s headline figures for the result so far."""
    done = subprocess.run([*DELTA, "evaluate", str(out), "--recording", str(recording),
                           "--json"], capture_output=True, text=True, cwd=ROOT)
    if done.returncode:
        sys.exit(f"delta evaluate failed:\n{done.stderr[-3000:]}")
    report = json.loads(done.stdout)
    reg = report["registration"]
    figures = {"scan_to_avatar_mm": reg["scan_to_avatar_mm"]["mean"],
               "height_mm": reg["height_difference_mm"],
               "tracking_mm": (report.get("tracking") or {}).get("mean_mm")}
    if "registration_with_displacement" in report:
        figures["with_d_mm"] = report["registration_with_displacement"][
            "scan_to_avatar_mm"]["mean"]
    return figures


def _cell(x, fmt: str) -> str:
    return "–" if x is None else format(x, fmt)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--recording", type=Path, help="a recording with ground truth")
    ap.add_argument("--out", type=Path, help="where the recording and results stay")
    ap.add_argument("--until", choices=STAGES, default="stage3")
    ap.add_argument("--evaluate", choices=("each", "last", "none"), default="each")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp)
        out.mkdir(parents=True, exist_ok=True)
        recording = args.recording
        if recording is None:
            recording = out / "recording"
            if not (recording / "recording.json").is_file():
                t0 = time.perf_counter()
                subprocess.run([*DELTA, "synth", str(recording), "--motion", "turn-walk",
                                "--frames", str(args.frames), "--seed", str(args.seed)],
                               check=True, capture_output=True, cwd=ROOT)
                print(f"generated {recording} in {time.perf_counter() - t0:.0f} s (not timed)")
        result = out / "result"
        if (result / "work").exists():
            sys.exit(f"{result} holds an earlier run: remove it or name another --out")
        rows, load = [], [os.getloadavg()[0]]
        stages = STAGES[: STAGES.index(args.until) + 1]
        for stage in (*stages, "export"):
            row = {"step": stage, **_step(stage, recording, result)}
            if stage != "export" and (args.evaluate == "each" or
                                      (args.evaluate == "last" and stage == stages[-1])):
                row |= _evaluate(recording, result)
            rows.append(row)
            print(f"{stage}: {row['wall_s']:.1f} s", file=sys.stderr)
        load.append(os.getloadavg()[0])
        poses = json.loads((result / "poses.json").read_text())
        total, cpu = sum(r["wall_s"] for r in rows), sum(r["cpu_s"] for r in rows)
        print(f"\n{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs; "
              f"recording {recording} ({len(poses['frames'])} frames in poses.json); "
              f"DELTA_STAGE2_KEYFRAMES={os.environ.get('DELTA_STAGE2_KEYFRAMES', 'default')}, "
              f"DELTA_STAGE3_FRAMES={os.environ.get('DELTA_STAGE3_FRAMES', 'default')}; "
              f"load average {load[0]:.1f} at the start, {load[1]:.1f} at the end")
        print("| step | wall s | CPU s | its own s | peak RSS MiB | scan→avatar mm | with D mm "
              "| height mm | tracking mm |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['step']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | "
                  f"{_cell(r.get('total_s'), '.1f')} | "
                  f"{r['peak_rss_mib']:.0f} | {_cell(r.get('scan_to_avatar_mm'), '.3f')} | "
                  f"{_cell(r.get('with_d_mm'), '.3f')} | {_cell(r.get('height_mm'), '+.1f')} | "
                  f"{_cell(r.get('tracking_mm'), '.1f')} |")
        print(f"| **total** | **{total:.1f}** | **{cpu:.1f}** | | | | | | |")
        for r in rows:
            if r.get("keyframes"):
                print(f"stage-2 keyframes (frame indices): {r['keyframes']}")
        if args.json:
            (out / "bench_pipeline.json").write_text(json.dumps(
                {"recording": str(recording), "rows": rows, "total_s": total, "cpu_s": cpu,
                 "load_average": load}, indent=1))


if __name__ == "__main__":
    main()
