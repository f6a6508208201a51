"""``delta evaluate DIR --recording RECORDING``: accuracy against the recording's ground truth
(registration error of the avatar, tracking error of the joints) and a heat-map PNG.

The report is written to ``DIR/evaluation.json``; ``--json`` prints it on stdout as well (one
document, nothing else there), the summary lines otherwise."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path

from delta_cli.common import add_json_flag, load_settings, note, print_json


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("evaluate", help="compare a reconstruction with ground truth")
    p.add_argument("dir", type=Path, help="output folder of `delta reconstruct`")
    p.add_argument("--recording", type=Path, required=True, help="the recording it came from")
    p.add_argument("--heat-map", type=Path, help="PNG path (default DIR/error_heat_map.png)")
    add_json_flag(p, "the report (as DIR/evaluation.json)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    if not args.json:
        _summary(_evaluate(args), args.dir)
        return 0
    with contextlib.redirect_stdout(sys.stderr):  # stdout holds the one JSON document
        report = _evaluate(args)
    print_json(report)
    note(f"report: {args.dir / 'evaluation.json'}")
    return 0


def _evaluate(args: argparse.Namespace) -> dict:
    """The report (also written to ``DIR/evaluation.json``) and its heat map."""
    import numpy as np
    import trimesh
    from PIL import Image

    from delta_core.errors import DeltaError
    from delta_core.evaluation import (
        displaced_registration,
        heat_map_image,
        register,
        scan_skeleton,
        tracking_error,
    )
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.io.recording import open_recording
    from delta_core.io.work_folder import latest_result
    from delta_core.pipeline import load_fitted
    from delta_core.settings import CoreSettings

    enable_compilation_cache(load_settings(CoreSettings).jax_cache_dir)
    model, avatar, stats = load_fitted(args.dir / "work")
    with open_recording(args.recording) as rec:
        gt = rec.ground_truth_dir()
        if gt is None or not (gt / "scan.ply").is_file():
            raise DeltaError(f"{args.recording}: no ground_truth/scan.ply to evaluate against")
        scan = trimesh.load(gt / "scan.ply", process=False)
        frames_doc = json.loads((gt / "frames.json").read_text()) \
            if (gt / "frames.json").is_file() else None
    skeleton = scan_skeleton(frames_doc) if frames_doc else None
    reg = register(model, avatar.beta, avatar.beta_head, np.asarray(scan.vertices),
                   np.asarray(scan.faces), offsets=avatar.offsets, scan_joints=skeleton)
    report = {"registration": {"scan_to_avatar_mm": reg.scan_to_avatar_mm,
                               "avatar_to_scan_mm": reg.avatar_to_scan_mm,
                               "symmetric_mean_mm": reg.symmetric_mean_mm,
                               "height_difference_mm": reg.height_difference_mm,
                               "rest_pose_height_difference_mm":
                                   reg.rest_height_difference_mm,
                               "max_joint_change_deg": reg.max_joint_change_deg,
                               "started_from_scan_skeleton": skeleton is not None}}
    if avatar.displacement is not None:
        report["registration_with_displacement"] = displaced_registration(
            model, reg, avatar.displacement, np.asarray(scan.vertices), np.asarray(scan.faces))
    if frames_doc is not None:
        fitted = latest_result(args.dir / "work")
        names = list(model.joint_names)
        order = [frames_doc["joints"].index(n) for n in names if n in frames_doc["joints"]]
        keep = [names.index(frames_doc["joints"][k]) for k in order]
        est = {int(i): fitted.joints[k][keep] for k, i in enumerate(fitted.frames)}
        true = {int(f["index"]): np.asarray(f["joints_m"])[order] for f in frames_doc["frames"]}
        report["tracking"] = tracking_error(est, true)
    heat = args.heat_map or args.dir / "error_heat_map.png"
    Image.fromarray(heat_map_image(np.asarray(scan.vertices), np.asarray(scan.faces),
                                   reg.scan_errors_m)).save(heat)
    report["heat_map"] = str(heat)
    (args.dir / "evaluation.json").write_text(json.dumps(report, indent=1))
    return report


def _summary(report: dict, folder: Path) -> None:
    """The report in a few lines."""
    r = report["registration"]
    print(f"registration (scan→avatar): mean {r['scan_to_avatar_mm']['mean']:.2f} mm, median "
          f"{r['scan_to_avatar_mm']['median']:.2f}, p95 {r['scan_to_avatar_mm']['p95']:.2f}")
    print(f"avatar→scan mean {r['avatar_to_scan_mm']['mean']:.2f} mm; symmetric "
          f"{r['symmetric_mean_mm']:.2f} mm; height difference "
          f"{r['height_difference_mm']:+.1f} mm (rest pose "
          f"{r['rest_pose_height_difference_mm']:+.1f}); max joint change "
          f"{r['max_joint_change_deg']:.1f}°")
    if "registration_with_displacement" in report:
        d = report["registration_with_displacement"]
        fwd, rev = d["scan_to_avatar_mm"], d["avatar_to_scan_mm"]
        print(f"with D (subdivided once): scan→avatar mean {fwd['mean']:.2f} mm, median "
              f"{fwd['median']:.2f}, p95 {fwd['p95']:.2f}; avatar→scan {rev['mean']:.2f} "
              f"(without D at the same vertices "
              f"{d['undisplaced_avatar_to_scan_mm']['mean']:.2f}); symmetric "
              f"{d['symmetric_mean_mm']:.2f}")
    if "tracking" in report and report["tracking"]["frames"]:
        t = report["tracking"]
        print(f"tracking: mean {t['mean_mm']:.1f} mm over {t['frames']} frames, worst frame "
              f"{t['worst_frame']} {t['worst_frame_mean_mm']:.1f} mm, max joint "
              f"{t['max_joint_mm']:.1f} mm")
    print(f"heat map: {report['heat_map']}; report: {folder / 'evaluation.json'}")
