"""``delta inspect RECORDING [--sheet PNG]``: summary of a recording and a contact sheet.

The summary gives the frame count, duration, image sizes and, per frame, the measured depth
range and the foreground fraction (after background subtraction). The contact sheet shows
evenly spaced frames as colour-mapped depth beside the colour image.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

#: Depth colour map anchors (near -> far), a perceptually ordered blue-green-yellow ramp.
_RAMP = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]],
                 dtype=np.float64)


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


def colorize_depth(depth_m: np.ndarray, near_m: float, far_m: float) -> np.ndarray:
    """(H, W) metres -> (H, W, 3) uint8: near blue to far yellow, black where unmeasured."""
    t = np.clip((depth_m - near_m) / max(far_m - near_m, 1e-6), 0, 1) * (len(_RAMP) - 1)
    knots = np.arange(len(_RAMP))
    rgb = np.stack([np.interp(t, knots, _RAMP[:, c]) for c in range(3)], axis=-1)
    rgb[depth_m <= 0] = 0
    return rgb.astype(np.uint8)


def thumbnail(rgb: np.ndarray, width: int) -> np.ndarray:
    """Shrink (H, W, 3) uint8 by an integer box filter to at most ``width`` pixels wide."""
    factor = max(1, -(-rgb.shape[1] // width))
    h, w = rgb.shape[0] // factor * factor, rgb.shape[1] // factor * factor
    blocks = rgb[:h, :w].reshape(h // factor, factor, w // factor, factor, 3)
    return blocks.mean(axis=(1, 3)).round().astype(np.uint8)


def contact_sheet(tiles: list[tuple[np.ndarray, np.ndarray]], columns: int = 2) -> np.ndarray:
    """Lay out (depth tile, colour tile) pairs side by side, ``columns`` pairs per row."""
    height = max(max(d.shape[0], c.shape[0]) for d, c in tiles)
    cells = []
    for depth, color in tiles:
        cell = np.zeros((height, depth.shape[1] + color.shape[1], 3), np.uint8)
        cell[:depth.shape[0], :depth.shape[1]] = depth
        cell[:color.shape[0], depth.shape[1]:] = color
        cells.append(cell)
    while len(cells) % columns:
        cells.append(np.zeros_like(cells[0]))
    rows = [np.concatenate(cells[k:k + columns], axis=1) for k in range(0, len(cells), columns)]
    return np.concatenate(rows, axis=0)


def _run(args: argparse.Namespace) -> int:
    from delta_core.geometry.background import background_model, foreground_mask
    from delta_core.io.images import write_color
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
        ranges = []
        for i, entry in enumerate(m.frames):
            depth = rec.depth_m(i)
            valid = depth[depth > 0]
            near, far = (float(valid.min()), float(valid.max())) if valid.size else (0.0, 0.0)
            ranges.append((near, far))
            fg = foreground_mask(depth, model).mean()
            print(f"{entry.index:>6} {entry.t_ms:>10.1f} {valid.size / depth.size:>8.1%} "
                  f"{near:>7.3f}-{far:<8.3f} {fg:>10.1%}")
        if args.sheet is not None:
            near = min(r[0] for r in ranges if r[1] > 0) if any(r[1] for r in ranges) else 0.0
            far = max(r[1] for r in ranges)
            picks = np.unique(np.linspace(0, len(rec) - 1, min(args.sheet_frames, len(rec)))
                              .round().astype(int))
            tiles = []
            for i in picks:
                depth_tile = colorize_depth(rec.depth_m(int(i)), near, far)
                tiles.append((depth_tile, thumbnail(rec.color(int(i)), depth_tile.shape[1])))
            args.sheet.parent.mkdir(parents=True, exist_ok=True)
            write_color(args.sheet, contact_sheet(tiles))
            print(f"contact sheet: {args.sheet} ({len(picks)} frames)")
    return 0
