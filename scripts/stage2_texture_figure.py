"""README picture of stage 2's texture: crops of the ground-truth texture next to the blend on
stage 1's posed model, the final stage-2 blend and the best single view, at the same texels,
and how well each matches the truth.

    .venv/bin/python scripts/stage2_texture_figure.py RECORDING WORK_DIR OUT.png [--crops 3]

RECORDING has ``ground_truth/avatar.glb`` (a textured body in the model's UV layout); WORK_DIR
is a work folder after stage 2 (``texture.png``, ``texture_stage1.png``, ``stage2.npz``). The
crops are the most detailed windows of the truth (highest contrast) inside the UV charts. The
best single view takes each texel from the one frame that sees it most squarely, on that
frame's alignment, unblended: what the colour camera resolves. Printed per crop: the
normalised cross-correlation of each texture with the truth (grey levels, the truth blurred
to about the colour camera's sampling) at the best shift within ``MAX_SHIFT`` texels, and
that shift.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image
from scipy.ndimage import gaussian_filter

from delta_core.geometry.uv_atlas import UvAtlas, uv_atlas
from delta_core.io.images import read_texture
from delta_core.io.model_file import load_model
from delta_core.io.recording import open_recording
from delta_core.io.work_folder import Stage2Result
from delta_core.stages.stage2 import depth_check, to_colour
from delta_core.stages.texture_map import blend_texture

WINDOW = 160   # texels per crop side (of a 2048² map)
SHOWN = 256    # pixels per crop side in the figure
MAX_SHIFT = 24  # texels searched for the best match with the truth
TRUTH_BLUR = 2.5  # texels: the truth's blur before matching (a colour pixel ~3 texels)


def detailed_windows(truth: np.ndarray, inside: np.ndarray, count: int
                     ) -> list[tuple[int, int]]:
    """Top-left corners of ``count`` non-overlapping windows with the largest grey-level
    standard deviation in ``truth (T,T,3)``, each at least 90 % ``inside (T,T)`` the charts."""
    grey = truth.astype(np.float64).mean(-1)
    size = truth.shape[0]
    scored = []
    for r in range(0, size - WINDOW, WINDOW // 4):
        for c in range(0, size - WINDOW, WINDOW // 4):
            if inside[r:r + WINDOW, c:c + WINDOW].mean() >= 0.9:
                scored.append((grey[r:r + WINDOW, c:c + WINDOW].std(), r, c))
    chosen: list[tuple[int, int]] = []
    for _, r, c in sorted(scored, reverse=True):
        if all(abs(r - r2) >= WINDOW or abs(c - c2) >= WINDOW for r2, c2 in chosen):
            chosen.append((r, c))
        if len(chosen) == count:
            break
    return chosen


def best_single_view(recording: Path, work: Path, atlas: UvAtlas, faces: np.ndarray,
                     fallback: np.ndarray) -> np.ndarray:
    """Per texel, the colour from the frame with the largest blend weight on its alignment;
    ``fallback (T,T,3)`` where no frame sees the texel."""
    s2 = Stage2Result.load(work)
    alignments, used = s2.alignments, [int(i) for i in s2.frames]
    best, best_w = fallback.copy(), np.zeros(fallback.shape[:2])
    with open_recording(recording) as rec:
        rig = rec.manifest.rig
        by_index = {f.index: k for k, f in enumerate(rec.manifest.frames)}
        for verts, i in zip(alignments, used, strict=True):
            k = by_index[i]
            one = blend_texture(atlas, faces, [(to_colour(verts, rig), rec.color(k),
                                                depth_check(rec.depth_m(k), rig))], rig.color)
            better = one.weight > best_w
            best[better], best_w[better] = one.srgb[better], one.weight[better]
    return best


def match_to_truth(truth_grey: np.ndarray, texture: np.ndarray, r: int, c: int
                   ) -> tuple[float, int, int]:
    """Best normalised cross-correlation of ``texture``'s window at (r, c) shifted by up to
    ``MAX_SHIFT`` texels against the truth's window: (ncc, row shift, column shift)."""
    def norm(a: np.ndarray) -> np.ndarray:
        return (a - a.mean()) / (a.std() + 1e-9)

    a = norm(truth_grey[r:r + WINDOW, c:c + WINDOW])
    grey = texture.astype(np.float64).mean(-1)
    best = (-1.0, 0, 0)
    for dr in range(-MAX_SHIFT, MAX_SHIFT + 1):
        for dc in range(-MAX_SHIFT, MAX_SHIFT + 1):
            b = grey[max(r + dr, 0):r + dr + WINDOW, max(c + dc, 0):c + dc + WINDOW]
            if b.shape == a.shape:
                best = max(best, (float((a * norm(b)).mean()), dr, dc))
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("work", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--crops", type=int, default=3)
    args = ap.parse_args()
    final = read_texture(args.work / "texture.png")
    initial = read_texture(args.work / "texture_stage1.png")
    size = final.shape[0]
    if initial.shape[0] != size:  # stage 1's map is blended smaller (initial_texture_size)
        initial = np.asarray(Image.fromarray(initial).resize((size, size), Image.BILINEAR))
    glb = trimesh.load(args.recording / "ground_truth" / "avatar.glb", force="mesh")
    truth = np.asarray(glb.visual.material.baseColorTexture.convert("RGB").resize((size, size)))
    model = load_model(json.loads((args.work / "stage2.json").read_text())["sex"])
    atlas = uv_atlas(np.asarray(model.uvs), np.asarray(model.uv_faces), size)
    single = best_single_view(args.recording, args.work, atlas, np.asarray(model.fine.faces),
                              final)
    truth_grey = gaussian_filter(truth.astype(np.float64).mean(-1), TRUTH_BLUR)
    rows = []
    print("crop (row, col): NCC with the truth at the best shift (rows, cols) — "
          "stage 1 | stage 2 | best single view")
    for r, c in detailed_windows(truth, atlas.covered, args.crops):
        scores = [match_to_truth(truth_grey, t, r, c) for t in (initial, final, single)]
        print(f"({r}, {c}): " + " | ".join(f"{v:.2f} at ({dr:+d}, {dc:+d})"
                                           for v, dr, dc in scores))
        tiles = [t[r:r + WINDOW, c:c + WINDOW] for t in (truth, initial, final, single)]
        rows.append(np.concatenate([np.asarray(Image.fromarray(t).resize((SHOWN, SHOWN),
                                                                         Image.NEAREST))
                                    for t in tiles], 1))
    Image.fromarray(np.concatenate(rows, 0)).save(args.out)
    print(f"{args.out}: {len(rows)} crops of {WINDOW}² texels "
          "(truth | stage 1 | stage 2 | best single view)")


if __name__ == "__main__":
    main()
