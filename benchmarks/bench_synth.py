"""Speed and realism of ``delta synth`` on the CPU.

Generates a recording (default: ``static8``, 8 frames, full 1920x1080 colour, noisy) and prints
the set-up time, seconds per frame, and the sensor-model sanity figures the shared fixtures
quote: distance of the background-subtracted depth points to the true posed surface (median,
95th percentile, mm) and the share of the body's pixels that hold a measurement.

    .venv/bin/python benchmarks/bench_synth.py [--motion static8] [--frames 8] [--clean]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np


def realism(root: Path) -> tuple[float, float, float]:
    """(median mm, p95 mm, measured share) over the frames of a generated recording."""
    import open3d as o3d
    import trimesh

    from delta_core.geometry.background import background_model, foreground_mask
    from delta_core.geometry.camera import backproject
    from delta_core.io.recording import open_recording
    from delta_core.synth.generate import DEPTH_INTRINSICS, DEPTH_SIZE
    from delta_core.synth.render import pixel_grid_rays

    gt = root / "ground_truth"
    scan = trimesh.load(gt / "scan.ply", process=False)
    verts, faces = np.asarray(scan.vertices), np.asarray(scan.faces, dtype=np.uint32)
    with np.load(gt / "scan_skin.npz") as z:
        joints, weights = z["joints"], z["weights"]
    frames = json.loads((gt / "frames.json").read_text())["frames"]
    rays = pixel_grid_rays(DEPTH_INTRINSICS, *DEPTH_SIZE).reshape(-1, 3)
    rays6 = np.concatenate([np.zeros_like(rays), rays], axis=1).astype(np.float32)
    dist, measured, body = [], 0, 0
    with open_recording(root) as rec:
        bg = background_model(rec.background_depth_m(), DEPTH_INTRINSICS)
        for f in frames:
            m = np.asarray(f["skin_matrices"])
            posed = np.einsum("vkab,vb->vka", m[joints, :, :3], verts) + m[joints, :, 3]
            posed = (weights[:, :, None] * posed).sum(axis=1)
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(posed.astype(np.float32), faces)
            depth = rec.depth_m(f["index"])
            points, _ = backproject(np.where(foreground_mask(depth, bg), depth, 0.0),
                                    DEPTH_INTRINSICS)
            dist.append(scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy())
            on_body = np.isfinite(scene.cast_rays(o3d.core.Tensor(rays6))["t_hit"].numpy())
            measured += int((on_body & (depth.ravel() > 0)).sum())
            body += int(on_body.sum())
    d = np.concatenate(dist) * 1e3
    return float(np.median(d)), float(np.percentile(d, 95)), measured / body


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motion", default="static8")
    parser.add_argument("--frames", type=int, default=8)
    parser.add_argument("--sex", default="female")
    parser.add_argument("--color-size", default="1920x1080")
    parser.add_argument("--clean", action="store_true")
    args = parser.parse_args()

    from delta_core.io.model_file import load_model
    from delta_core.synth.generate import SynthSpec, generate

    w, h = (int(v) for v in args.color_size.split("x"))
    spec = SynthSpec(motion=args.motion, frames=args.frames, sex=args.sex, seed=0,
                     color_size=(w, h), clean=args.clean)
    model = load_model(args.sex)
    stamps: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), time.process_time()
        root = generate(Path(tmp) / "rec", spec, model,
                        progress=lambda done, total: stamps.append(time.perf_counter()))
        total, cpu = time.perf_counter() - t0, time.process_time() - c0
        per_frame = (stamps[-1] - stamps[0]) / max(len(stamps) - 1, 1)
        print(f"synth {args.motion} x{args.frames} colour {w}x{h} "
              f"{'clean' if args.clean else 'noisy'}: total {total:.1f} s, set-up + first "
              f"frame {stamps[0] - t0:.1f} s, {per_frame:.2f} s/frame after; CPU {cpu:.1f} s "
              f"(all threads)")
        median, p95, share = realism(root)
        print(f"foreground points to the true surface: median {median:.2f} mm, p95 {p95:.2f} "
              f"mm; body pixels measured {100 * share:.1f} %")


if __name__ == "__main__":
    main()
