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
    from delta_core.synth.scene import BACKGROUNDS, DEPTH_CAMERAS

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
                   help="no sensor noise and no personal detail beyond the model's shape space "
                        "(but --regional-cm)")
    p.add_argument("--regional-cm", type=float, default=0.0, metavar="CM",
                   help="large smooth fields beyond the shape space: belly, chest, buttocks, "
                        "thighs, hips, upper back and shoulders bulge by up to CM each, left "
                        "and right apart (0-8, default 0)")
    scenes = p.add_argument_group("test scenes for finding the person and for real captures")
    scenes.add_argument("--background", choices=BACKGROUNDS, default="clean",
                        help="clean: the empty room; empty: all zeros; stale: the room from "
                             "another camera pose; occupied: the subject stands in it; none: "
                             "no background shot (format 1.1) (default clean)")
    scenes.add_argument("--no-color", dest="color", action="store_false",
                        help="depth only: no colour stream and no colour images (format 1.1; "
                             "the avatar is untextured)")
    scenes.add_argument("--people", type=int, default=1, metavar="N",
                        help="people in the room, the subject included (1-4, default 1)")
    scenes.add_argument("--ambiguous", action="store_true",
                        help="with --people 2: both equally far left and right of the view's "
                             "centre")
    scenes.add_argument("--held-object", action="store_true",
                        help="the subject holds a box in front of the body")
    scenes.add_argument("--cut-off", action="store_true",
                        help="the sensor closer and pitched down: the head out of view")
    scenes.add_argument("--intrinsics", choices=tuple(DEPTH_CAMERAS), default="kinect-v2",
                        help="depth camera: kinect-v2, or nonsquare (fx/fy = 1.47, pixels no "
                             "depth sensor has)")
    scenes.add_argument("--scale", type=float, default=1.0,
                        help="the subject's size (0.5-1.3; 0.7: child-sized, outside the "
                             "body model's adult range)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import time

    from delta_core.io.model_file import load_model
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(motion=args.motion, frames=args.frames, sex=args.sex, seed=args.seed,
                     color_size=args.color_size, clean=args.clean, background=args.background,
                     people=args.people, ambiguous=args.ambiguous,
                     held_object=args.held_object, cut_off=args.cut_off,
                     intrinsics=args.intrinsics, scale=args.scale,
                     regional_cm=args.regional_cm, color=args.color)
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
