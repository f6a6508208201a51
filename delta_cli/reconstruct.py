"""``delta reconstruct RECORDING --out DIR``: the pipeline in-process, with a progress bar per
stage; writes ``avatar.glb``, ``avatar.json``, ``poses.json`` and the stages' work files.

A recording the pipeline refuses (implausible intrinsics, no person or none clearly the
subject, a body outside the supported adults, a fit that does not explain the depth) ends
the command with exit status 1 and the reason on one line; a stage's warnings are printed
after its summary line."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("reconstruct", help="reconstruct an avatar from a recording")
    p.add_argument("recording", type=Path, help="recording folder or .tar/.tar.zst/.zip")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--until", choices=("stage1", "stage2", "stage3"), default="stage1",
                   help="last stage to run (default stage1)")
    p.add_argument("--alignments", action="store_true",
                   help="also write stage 2's per-frame meshes as alignments.zip (PLY files)")
    p.add_argument("--full-resolution", action="store_true", default=None,
                   help="stage 2: E_U also at the colour camera's full resolution (about 2.4x "
                   "the fitting time on a CPU; default DELTA_STAGE2_FULL_RESOLUTION)")
    p.add_argument("--sex", choices=("female", "male"),
                   help="body model (default: the recording's subject.sex, else fit both)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from delta_core.errors import DeltaError
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.pipeline import STAGES, alignment_sequence, run_stage, write_outputs
    from delta_core.settings import CoreSettings

    if not args.recording.exists():
        raise DeltaError(f"{args.recording}: no such recording")
    if args.alignments and STAGES.index(args.until) < STAGES.index("stage2"):
        raise DeltaError("--alignments needs --until stage2 or later")
    enable_compilation_cache(CoreSettings().jax_cache_dir)
    work = args.out / "work"
    for stage in STAGES[: STAGES.index(args.until) + 1]:
        with tqdm(total=100, desc=stage, unit="%", bar_format="{desc}: {bar} {n:.0f}% {postfix}"
                  ) as bar:
            def progress(fraction: float, message: str, bar=bar) -> None:
                bar.n = round(100 * fraction, 1)
                bar.set_postfix_str(message)

            stats = run_stage(stage, args.recording, work, sex=args.sex, progress=progress,
                              full_resolution=args.full_resolution)
            bar.n = 100
        print(f"{stage}: {stats['frames_used']}/{stats['frames']} frames, mean residual "
              f"{stats['mean_residual_mm']:.1f} mm, {stats['timings']['total_s']:.1f} s")
        for warning in stats.get("warnings", ()):
            print(f"{stage}: warning: {warning}")
    paths = write_outputs(work, args.out)
    if args.alignments:
        paths["alignments"] = args.out / "alignments.zip"
        paths["alignments"].write_bytes(alignment_sequence(work))
    for kind, path in paths.items():
        print(f"{kind}: {path}")
    return 0
