"""The quality gate's inputs on good and bad synthetic recordings (``docs/quality.md``).

    nice -n 10 .venv/bin/python benchmarks/gate_inputs.py [--good N] [--frames N]
        [--cases good,empty,...] [--work DIR] [--out FILE]

Makes small ``delta synth`` recordings (``static8``, ``--color-size 192x108``, the Kinect v2
noise model) and runs stage 1 only on each, in this process. Good recordings are the
evaluation set's tuning subjects (``benchmarks/eval_set.py``: seeds 1000 + k, female for even
k, its regional fields and scales); bad ones are tuning subject 0 in a scene that goes wrong:
an empty, stale or missing background shot, no colour, two or four people, a child-sized body,
the head cut off by the image border, a held box, non-square depth pixels. Two more show what
the gate sees when person finding fails: ``whole-scene`` fits every measured pixel (the room
taken for the person, as before person finding existed) and ``child-unrefused`` fits the
child-sized body with person finding's stature refusal lifted.

For each case it prints and writes (``--out``, JSON lines) the gate's inputs
(:func:`delta_core.fit_gate.judge_stage1`: median per-frame residual, median inlier share,
fitted stature / stature measured on the depth, share of frames fitted) and the outcome:
fitted, warned (with the warnings) or refused (with the reason).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from eval_set import REGIONAL_CM, SCALES, SPLITS  # noqa: E402

SMALL = {"motion": "static8", "color_size": (192, 108), "texture_size": 256}
BAD = {
    "empty": {"background": "empty"},
    "stale": {"background": "stale"},
    "no-background": {"background": "none"},
    "no-colour": {"color": False},
    "two-people": {"people": 2},
    "four-people": {"people": 4},
    "child": {"scale": 0.7},
    "child-unrefused": {"scale": 0.7},
    "cut-off": {"cut_off": True},
    "held-object": {"held_object": True},
    "nonsquare": {"intrinsics": "nonsquare"},
    "whole-scene": {},
}


def tuning_subject(k: int) -> dict:
    """``SynthSpec`` fields of the tuning split's subject ``k`` (as ``eval_set.Case``)."""
    return {"seed": SPLITS["tuning"] + k, "sex": "female" if k % 2 == 0 else "male",
            "regional_cm": REGIONAL_CM[k % len(REGIONAL_CM)], "scale": SCALES[k % len(SCALES)]}


def gate_inputs(stats: dict) -> dict:
    """The quality gate's inputs from stage 1's statistics."""
    fits = stats.get("fits") or []
    estimate = (stats.get("person") or {}).get("stature_estimate_m")
    fitted = stats.get("fitted_stature_m")
    return {
        "residual_mm": float(np.nanmedian([f["residual_mm"] for f in fits])) if fits else None,
        "inlier_share": float(np.median([f["inlier_ratio"] for f in fits])) if fits else None,
        "fitted_stature_m": fitted, "measured_stature_m": estimate,
        "stature_gap": (fitted - estimate) / estimate if fitted and estimate else None,
        "fitted_share": stats.get("frames_used", 0) / max(stats.get("frames", 1), 1),
        "method": (stats.get("person") or {}).get("method"),
    }


def run_case(name: str, scene: dict, subject: dict, frames: int, work: Path) -> dict:
    """Stage 1 on one recording; the gate's inputs and the outcome."""
    from delta_core import pipeline
    from delta_core.errors import DeltaError
    from delta_core.io.model_file import load_model
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(**SMALL, frames=frames, **{**subject, **scene})
    rec = work / name / "recording"
    if not (rec / "recording.json").is_file():
        generate(rec, spec, load_model(spec.sex))
    seen: dict = {}
    real_gate, real_find = pipeline.judge_stage1, pipeline.find_subject

    def gate(stats: dict):
        seen.update(stats)
        return real_gate(stats)

    def whole_scene(depth, background, intr, **kwargs):
        found = real_find(depth, background, intr, **kwargs)
        return replace(found, masks=np.asarray(depth) > 0, refusal=None)

    def unrefused(depth, background, intr, **kwargs):
        return replace(real_find(depth, background, intr, **kwargs), refusal=None)

    pipeline.judge_stage1 = gate
    pipeline.find_subject = {"whole-scene": whole_scene,
                             "child-unrefused": unrefused}.get(name, real_find)
    t0 = time.monotonic()
    try:
        stats = pipeline.run_stage("stage1", rec, work / name / "work", sex=spec.sex)
        outcome = {"outcome": "warned" if stats.get("warnings") else "fitted",
                   "warnings": stats.get("warnings", [])}
    except DeltaError as exc:
        outcome = {"outcome": "refused", "reason": str(exc)}
    finally:
        pipeline.judge_stage1, pipeline.find_subject = real_gate, real_find
    row = {"case": name, "seed": spec.seed, "sex": spec.sex, "scale": spec.scale,
           "frames": frames, **outcome, "seconds": round(time.monotonic() - t0, 1)}
    if seen:
        row.update(gate_inputs(seen))
    return row


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--good", type=int, default=4, help="tuning subjects (default 4)")
    parser.add_argument("--frames", type=int, default=3, help="frames per recording")
    parser.add_argument("--cases", default=",".join(["good", *BAD]),
                        help="comma-separated: good and any of " + ", ".join(BAD))
    parser.add_argument("--work", type=Path, default=Path("/tmp/delta-gate"))
    parser.add_argument("--out", type=Path, default=None, help="JSON lines file (appended)")
    args = parser.parse_args()
    todo = []
    for case in args.cases.split(","):
        if case == "good":
            todo += [(f"good-{k}", {}, tuning_subject(k)) for k in range(args.good)]
        elif case in BAD:
            todo.append((case, BAD[case], tuning_subject(0)))
        else:
            parser.error(f"unknown case {case!r}")
    for name, scene, subject in todo:
        row = run_case(name, scene, subject, args.frames, args.work)
        line = json.dumps(row)
        print(line, flush=True)
        if args.out:
            with args.out.open("a") as f:
                f.write(line + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
