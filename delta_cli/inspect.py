"""``delta inspect RECORDING [--sheet PNG]``: summary of a recording and a contact sheet.

The summary gives the frame count, duration, image sizes and, per frame, the measured depth
range and the share of the image the service takes for the person. Then what the service will
think of the recording: whether the background shot is usable (and why not), how the person
was found, how many people are in view, whether the subject is cut off by the image edges,
their stature, the depth camera's intrinsics, and whether the service would refuse the
recording. The contact sheet shows evenly spaced frames as colour-mapped depth beside the
colour image.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from delta_cli.common import add_json_flag, print_json


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("inspect", help="summarise a recording (folder or archive), draw a "
                                       "contact sheet")
    p.add_argument("recording", type=Path, help="recording folder, .tar, .tar.zst or .zip")
    p.add_argument("--sheet", type=Path, metavar="PNG", help="write a contact sheet here")
    p.add_argument("--sheet-frames", type=int, default=8, metavar="N",
                   help="frames on the contact sheet (default 8)")
    add_json_flag(p, "the summary: {recording, format, version, device, "
                  "frames, duration_s, fps, depth, color, per_frame, verdict [{kind, text}], "
                  "refused, sheet}")
    p.add_argument("--decode", action="store_true",
                   help="decode every image while validating (finds truncated files)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import numpy as np

    from delta_core.geometry.person import find_subject
    from delta_core.geometry.sensor_checks import check_intrinsics
    from delta_core.io.images import write_color
    from delta_core.io.previews import recording_sheet
    from delta_core.io.recording import open_recording, validate_recording

    say = (lambda line: None) if args.json else print
    doc: dict = {"recording": str(args.recording)}
    with open_recording(args.recording) as rec:
        validate_recording(rec, decode=args.decode)
        m = rec.manifest
        duration_s = (m.frames[-1].t_ms - m.frames[0].t_ms) / 1000.0
        sex = m.subject.sex or "not given"
        say(f"recording: {args.recording}")
        say(f"format:    {m.format} v{m.version}.{m.minor_version}, device {m.device.kind}"
            f"{f' ({m.device.driver})' if m.device.driver else ''}, subject sex {sex}")
        say(f"frames:    {len(rec)} over {duration_s:.2f} s (declared {m.fps:g} fps), "
            f"{len(m.background)} background shot(s), ground truth "
            f"{'yes' if rec.ground_truth_dir() else 'no'}")
        colour = (f"colour {m.color.width}x{m.color.height}" if m.has_color
                  else "no colour (the avatar will be untextured)")
        say(f"depth:     {m.depth.width}x{m.depth.height}, {m.depth.unit_m * 1000:g} mm units; "
            f"{colour}")
        doc.update(format=m.format, version=f"{m.version}.{m.minor_version}",
                   device=m.device.kind, driver=m.device.driver, subject_sex=m.subject.sex,
                   frames=len(rec), duration_s=round(duration_s, 3), fps=m.fps,
                   background_shots=len(m.background),
                   ground_truth=bool(rec.ground_truth_dir()),
                   depth={"width": m.depth.width, "height": m.depth.height,
                          "unit_m": m.depth.unit_m},
                   color={"width": m.color.width, "height": m.color.height}
                   if m.has_color else None, per_frame=[])
        intr = m.depth.intrinsics
        frames = np.stack([depth for _, depth, _ in rec.frames(color=False)])
        found = find_subject(frames, rec.background_depth_m(), intr)
        say(f"{'frame':>6} {'t_ms':>10} {'measured':>9} {'depth range (m)':>16} "
            f"{'foreground':>11}")
        for entry, depth, mask in zip(m.frames, frames, found.masks, strict=True):
            valid = depth[depth > 0]
            near, far = (float(valid.min()), float(valid.max())) if valid.size else (0.0, 0.0)
            say(f"{entry.index:>6} {entry.t_ms:>10.1f} {valid.size / depth.size:>8.1%} "
                f"{near:>7.3f}-{far:<8.3f} {mask.mean():>10.1%}")
            doc["per_frame"].append({"index": entry.index, "t_ms": entry.t_ms,
                                     "measured": round(valid.size / depth.size, 4),
                                     "depth_min_m": near, "depth_max_m": far,
                                     "foreground": round(float(mask.mean()), 4)})
        verdict = _verdict(found, check_intrinsics(m.depth.width, m.depth.height, intr.fx,
                                                   intr.fy, intr.cx, intr.cy))
        for line in verdict:
            say(line)
        doc["verdict"] = [{"kind": kind, "text": text.strip()}
                          for kind, text in (line.split(":", 1) for line in verdict)]
        doc["refused"] = any(line.startswith("refuse:") for line in verdict)
        if args.sheet is not None:
            args.sheet.parent.mkdir(parents=True, exist_ok=True)
            write_color(args.sheet, recording_sheet(rec, args.sheet_frames))
            say(f"contact sheet: {args.sheet} ({min(args.sheet_frames, len(rec))} frames)")
            doc["sheet"] = str(args.sheet)
    if args.json:
        print_json(doc)
    return 0


def _verdict(found, sensor) -> list[str]:
    """What the service will think: lines on the background shot, the people, the subject's
    view and stature, the intrinsics and the outcome (``found`` a ``SubjectMasks``,
    ``sensor`` a ``SensorCheck``)."""
    from delta_core.geometry.person import STATURE_RANGE_M

    bg = found.background
    lines = [f"background: {'usable' if bg.usable else 'not usable'}: {bg.reason}",
             f"person:    found by {found.method}; {found.people} "
             f"{'person' if found.people == 1 else 'people'} in view"
             + ("; ambiguous which one is the subject" if found.ambiguous else "")]
    cut = ", ".join(found.cut_off)
    lines.append(f"view:      {'cut off at the ' + cut + ' edge' if cut else 'in view'}")
    lo, hi = STATURE_RANGE_M
    lines.append(f"stature:   {found.stature_estimate_m:.2f} m (supported {lo:.2f}-{hi:.2f} m)"
                 if found.stature_estimate_m is not None else "stature:   not measured")
    lines.append(f"sensor:    {'plausible' if sensor.ok else 'not plausible'} intrinsics "
                 f"({sensor.fov_deg:.0f} degree horizontal field of view)")
    lines += [f"note:      {text}" for text in (*found.warnings, *sensor.warnings)]
    refusals = [r for r in (found.refusal, *sensor.refusals) if r]
    lines += [f"refuse:    {text}" for text in refusals]
    lines.append("verdict:   the service would refuse this recording" if refusals
                 else "verdict:   the service would fit this recording")
    return lines
