"""Delta's own evaluation set: synthetic subjects in a tuning and a held-out split.

    .venv/bin/python benchmarks/eval_set.py [--split tuning|held-out|both] [--subjects N]
        [--protocols static8,turn-walk,free] [--frames N] [--until stage1|stage2|stage3]
        [--work DIR]

Every subject is made by ``delta synth`` from its seed: the tuning split's seeds are
1000-1049, the held-out split's 2000-2049 (subject ``k`` of a split has seed ``base + k``),
so a setting chosen on the tuning split can be checked on people nobody tuned on. Subject
``k`` is female for even ``k``, male for odd; it carries the sensor noise and the personal
detail of a default ``delta synth`` body plus regional fields beyond the shape space
(``--regional-cm`` 1, 2, 3, 4 or 5 by ``k mod 5``: belly, chest, buttocks, thighs, hips,
upper back, shoulders) and is scaled by 1.00, 0.97 or 1.03 (``k mod 3``), so statures and
shapes reach outside the model's range.

Each recording is reconstructed stage by stage up to ``--until`` and, after every stage, measured
by ``delta evaluate``. The script prints one table per split: per protocol and stage, the
scan→avatar mean error (mean and worst over subjects), the symmetric mean, the stature error
(mean absolute, the share within 4 mm, the worst) and the tracking error (mean joint
error, worst joint of any frame). Recordings and results are kept in ``--work`` (default
``/tmp/delta-eval``) and reused: a second run only measures what is missing, and
``--tables-only`` prints the tables of what is there.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SPLITS = {"tuning": 1000, "held-out": 2000}
MAX_SUBJECTS = 50
PROTOCOL_FRAMES = {"static8": 8, "turn-walk": 30, "free": 20}
STAGES = ("stage1", "stage2", "stage3")
REGIONAL_CM = (1.0, 2.0, 3.0, 4.0, 5.0)
SCALES = (1.0, 0.97, 1.03)
DELTA = [sys.executable, "-m", "delta_cli"]


@dataclass(frozen=True)
class Case:
    """One recording of the set: a split's ``k``-th subject in one protocol."""

    split: str
    k: int
    protocol: str
    frames: int

    @property
    def seed(self) -> int:
        return SPLITS[self.split] + self.k

    @property
    def sex(self) -> str:
        return "female" if self.k % 2 == 0 else "male"

    @property
    def regional_cm(self) -> float:
        return REGIONAL_CM[self.k % len(REGIONAL_CM)]

    @property
    def scale(self) -> float:
        return SCALES[self.k % len(SCALES)]

    @property
    def name(self) -> str:
        return f"{self.split}-{self.seed}-{self.sex}-{self.protocol}-{self.frames}f"

    def synth_args(self, color_size: str) -> list[str]:
        return ["--motion", self.protocol, "--frames", str(self.frames), "--sex", self.sex,
                "--seed", str(self.seed), "--regional-cm", str(self.regional_cm),
                "--scale", str(self.scale), "--color-size", color_size]


def _run(cmd: list[str], log: Path) -> None:
    with log.open("a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        done = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if done.returncode:
        raise RuntimeError(f"{' '.join(cmd)} failed (exit {done.returncode}); see {log}")


def measure(case: Case, until: str, work: Path, color_size: str) -> dict[str, dict]:
    """Synthesise the case's recording (once), run its stages up to ``until`` and evaluate after
    each; the evaluation reports by stage (read back where already measured)."""
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.pipeline import run_stage
    from delta_core.settings import CoreSettings

    folder = work / case.name
    folder.mkdir(parents=True, exist_ok=True)
    log = folder / "log.txt"
    recording = folder / "recording"
    if not (recording / "recording.json").is_file():
        _run([*DELTA, "synth", str(recording), *case.synth_args(color_size)], log)
    out = folder / "avatar"
    reports = {}
    enable_compilation_cache(CoreSettings().jax_cache_dir)
    for stage in STAGES[: STAGES.index(until) + 1]:
        report_path = folder / f"evaluation_{stage}.json"
        if report_path.is_file():
            reports[stage] = json.loads(report_path.read_text())
            continue
        t0 = time.perf_counter()
        run_stage(stage, recording, out / "work", sex=case.sex)
        seconds = time.perf_counter() - t0
        _run([*DELTA, "evaluate", str(out), "--recording", str(recording),
              "--heat-map", str(folder / f"heat_map_{stage}.png")], log)
        report = json.loads((out / "evaluation.json").read_text())
        report["seconds"] = seconds
        report_path.write_text(json.dumps(report, indent=1))
        reports[stage] = report
    return reports


def row(reports: list[dict]) -> dict[str, float]:
    """Aggregate of one protocol and stage over subjects."""
    reg = [r["registration"] for r in reports]
    fwd = np.array([r["scan_to_avatar_mm"]["mean"] for r in reg])
    sym = np.array([r["symmetric_mean_mm"] for r in reg])
    height = np.array([r["height_difference_mm"] for r in reg])
    track = [r["tracking"] for r in reports if r.get("tracking", {}).get("frames")]
    worst = height[np.argmax(np.abs(height))]
    return {"n": len(reports), "fwd_mean": fwd.mean(), "fwd_worst": fwd.max(),
            "sym_mean": sym.mean(), "stature_mean_abs": np.abs(height).mean(),
            "stature_within_4mm": float(np.mean(np.abs(height) <= 4.0)),
            "stature_worst": float(worst),
            "joint_mean": float(np.mean([t["mean_mm"] for t in track])) if track else np.nan,
            "joint_worst": float(np.max([t["max_joint_mm"] for t in track])) if track else np.nan}


def table(split: str, results: dict[tuple[str, str], list[dict]]) -> str:
    """The Markdown table of one split."""
    head = ("| protocol, stage | n | scan→avatar mean / worst (mm) | symmetric (mm) | "
            "stature mean abs / within 4 mm / worst (mm) | joint mean / worst (mm) |\n"
            "|---|---|---|---|---|---|")
    lines = [f"{split}:", "", head]
    for (protocol, stage), reports in results.items():
        if not reports:
            continue
        r = row(reports)
        lines.append(
            f"| {protocol}, {stage} | {r['n']} | {r['fwd_mean']:.2f} / {r['fwd_worst']:.2f} | "
            f"{r['sym_mean']:.2f} | {r['stature_mean_abs']:.1f} / "
            f"{100 * r['stature_within_4mm']:.0f} % / {r['stature_worst']:+.1f} | "
            f"{r['joint_mean']:.1f} / {r['joint_worst']:.0f} |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", choices=(*SPLITS, "both"), default="both")
    ap.add_argument("--subjects", type=int, default=6, help="subjects per split (1-50)")
    ap.add_argument("--protocols", default="static8",
                    help="comma-separated: static8, turn-walk, free (default static8)")
    ap.add_argument("--frames", type=int,
                    help="frames per recording (default static8 8, turn-walk 30, free 20)")
    ap.add_argument("--until", choices=STAGES, default="stage1")
    ap.add_argument("--color-size", default="480x270")
    ap.add_argument("--work", type=Path, default=Path("/tmp/delta-eval"))
    ap.add_argument("--tables-only", action="store_true",
                    help="print the tables of what --work holds; measure nothing")
    args = ap.parse_args()
    protocols = [p.strip() for p in args.protocols.split(",") if p.strip()]
    unknown = [p for p in protocols if p not in PROTOCOL_FRAMES]
    if unknown:
        ap.error(f"unknown protocol(s) {', '.join(unknown)}; choose from "
                 f"{', '.join(PROTOCOL_FRAMES)}")
    if not 1 <= args.subjects <= MAX_SUBJECTS:
        ap.error(f"--subjects must be 1 to {MAX_SUBJECTS}")
    splits = list(SPLITS) if args.split == "both" else [args.split]
    stages = STAGES[: STAGES.index(args.until) + 1]
    for split in splits:
        results: dict[tuple[str, str], list[dict]] = {(p, s): [] for p in protocols
                                                      for s in stages}
        for protocol in protocols:
            for k in range(args.subjects):
                case = Case(split, k, protocol, args.frames or PROTOCOL_FRAMES[protocol])
                if args.tables_only:
                    reports = {s: json.loads(p.read_text()) for s in stages
                               if (p := args.work / case.name / f"evaluation_{s}.json").is_file()}
                else:
                    t0 = time.perf_counter()
                    reports = measure(case, args.until, args.work, args.color_size)
                    h = reports[args.until]["registration"]["height_difference_mm"]
                    print(f"{case.name}: {time.perf_counter() - t0:.0f} s, {args.until} "
                          f"scan→avatar "
                          f"{reports[args.until]['registration']['scan_to_avatar_mm']['mean']:.2f}"
                          f" mm, stature {h:+.1f} mm", flush=True)
                for stage, report in reports.items():
                    results[protocol, stage].append(report)
        print(table(split, results), flush=True)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
