"""``delta inspect RECORDING [--sheet PNG]``: summary of a recording and a contact sheet.

The summary gives the frame count, duration, image sizes and, per frame, the measured depth
range and the foreground fraction (after background subtraction). The contact sheet shows
evenly spaced frames as colour-mapped depth beside the colour image.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("inspect", help="summarise a recording (folder or archive), draw a "
                                       "contact sheet")
    p.add_argument("recording", type=Path, help="recording folder, .tar, .tar.zst or .zip")
    p.add_argument("--sheet", type=Path, metavar="PNG", help="write a contact sheet here")
    p.add_argument("--sheet-frames", type=int, default=8, metavar="N",
                   help="frames on the contact sheet (default 8)")
    p.add_argument("--decode", action="store_true",
                   help="decode every image while validating (finds truncated files)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from delta_core.geometry.background import background_model, foreground_mask
    from delta_core.io.images import write_color
    from delta_core.io.previews import recording_sheet
    from delta_core.io.recording import open_recording, validate_recording

    with open_recording(args.recording) as rec:
        validate_recording(rec, decode=args.decode)
        m = rec.manifest
        duration_s = (m.frames[-1].t_ms - m.frames[0].t_ms) / 1000.0
        sex = m.subject.sex or "not given"
        print(f"recording: {args.recording}")
        print(f"format:    {m.format} v{m.version}, device {m.device.kind}"
              f"{f' ({m.device.driver})' if m.device.driver else ''}, subject sex {sex}")
        print(f"frames:    {len(rec)} over {duration_s:.2f} s (declared {m.fps:g} fps), "
              f"{len(m.background)} background shot(s), ground truth "
              f"{'yes' if rec.ground_truth_dir() else 'no'}")
        print(f"depth:     {m.depth.width}x{m.depth.height}, {m.depth.unit_m * 1000:g} mm units; "
              f"colour {m.color.width}x{m.color.height}")
        model = background_model(rec.background_depth_m(), m.depth.intrinsics)
        print(f"{'frame':>6} {'t_ms':>10} {'measured':>9} {'depth range (m)':>16} "
              f"{'foreground':>11}")
        for i, entry in enumerate(m.frames):
            depth = rec.depth_m(i)
            valid = depth[depth > 0]
            near, far = (float(valid.min()), float(valid.max())) if valid.size else (0.0, 0.0)
            fg = foreground_mask(depth, model).mean()
            print(f"{entry.index:>6} {entry.t_ms:>10.1f} {valid.size / depth.size:>8.1%} "
                  f"{near:>7.3f}-{far:<8.3f} {fg:>10.1%}")
        if args.sheet is not None:
            args.sheet.parent.mkdir(parents=True, exist_ok=True)
            write_color(args.sheet, recording_sheet(rec, args.sheet_frames))
            print(f"contact sheet: {args.sheet} ({min(args.sheet_frames, len(rec))} frames)")
    return 0
