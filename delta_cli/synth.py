"""``delta synth OUT``: write a synthetic Kinect v2 recording with ground truth."""

from __future__ import annotations

import argparse
from pathlib import Path

ARCHIVE_SUFFIXES = (".tar", ".tar.zst", ".zip")


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT, e.g. 960x540, not {text!r}") from None
    return w, h


def register(sub: argparse._SubParsersAction) -> None:
    from delta_core.synth.motion import MOTIONS

    p = sub.add_parser("synth", help="write a synthetic RGB-D recording with ground truth")
    p.add_argument("out", type=Path, help="output folder (must not exist or be empty), or an "
                                          "archive path ending in .tar, .tar.zst or .zip")
    p.add_argument("--motion", choices=tuple(MOTIONS), default="turn-walk",
                   help="turn-walk: 360 degree turn then walk closer; static8: A-pose at 45 "
                        "degree steps; free: free arm and leg motion; partial-exit: walks partly "
                        "out of view (default turn-walk)")
    p.add_argument("--frames", type=int, default=30, help="number of frames (default 30)")
    p.add_argument("--sex", choices=("female", "male"), default="female")
    p.add_argument("--seed", type=int, default=0, help="random seed: same seed, same files")
    p.add_argument("--color-size", type=_size, default=(1920, 1080), metavar="WxH",
                   help="colour image size (the Kinect v2 camera scaled; default 1920x1080)")
    p.add_argument("--clean", action="store_true",
                   help="no sensor noise and no personal detail beyond the model's shape space")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import time

    from delta_core.io.model_file import load_model
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(motion=args.motion, frames=args.frames, sex=args.sex, seed=args.seed,
                     color_size=args.color_size, clean=args.clean)
    spec.check()
    t0 = time.monotonic()
    model = load_model(args.sex)

    def progress(done: int, total: int) -> None:
        print(f"\rsynth: frame {done}/{total}", end="" if done < total else "\n", flush=True)

    if args.out.name.lower().endswith(ARCHIVE_SUFFIXES):
        import tempfile

        from delta_core.errors import RecordingError
        from delta_core.io.recording import pack_recording

        if args.out.exists():
            raise RecordingError(f"{args.out}: output archive exists")
        with tempfile.TemporaryDirectory(dir=args.out.parent) as tmp:
            root = pack_recording(generate(Path(tmp) / "rec", spec, model, progress), args.out)
    else:
        root = generate(args.out, spec, model, progress)
    print(f"synth: wrote {root} ({spec.frames} frames, {time.monotonic() - t0:.1f} s)")
    return 0
