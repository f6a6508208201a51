"""README picture of stage 2's texture: crops of the ground-truth texture next to the blend on
stage 1's posed model and the final stage-2 blend, at the same texels.

    .venv/bin/python scripts/stage2_texture_figure.py RECORDING WORK_DIR OUT.png [--crops 3]

RECORDING has ``ground_truth/avatar.glb`` (a textured body in the model's UV layout); WORK_DIR
is a work folder after stage 2 (``texture.png``, ``texture_stage1.png``). The crops are the
most detailed windows of the truth (highest contrast) inside the UV charts.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image

from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.io.images import read_texture
from delta_core.io.model_file import load_model

WINDOW = 160   # texels per crop side (of a 2048² map)
SHOWN = 256    # pixels per crop side in the figure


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
    glb = trimesh.load(args.recording / "ground_truth" / "avatar.glb", force="mesh")
    truth = np.asarray(glb.visual.material.baseColorTexture.convert("RGB").resize((size, size)))
    model = load_model(json.loads((args.work / "stage2.json").read_text())["sex"])
    inside = uv_atlas(np.asarray(model.uvs), np.asarray(model.uv_faces), size).covered
    rows = []
    for r, c in detailed_windows(truth, inside, args.crops):
        tiles = [t[r:r + WINDOW, c:c + WINDOW] for t in (truth, initial, final)]
        rows.append(np.concatenate([np.asarray(Image.fromarray(t).resize((SHOWN, SHOWN),
                                                                         Image.NEAREST))
                                    for t in tiles], 1))
    Image.fromarray(np.concatenate(rows, 0)).save(args.out)
    print(f"{args.out}: {len(rows)} crops of {WINDOW}² texels (truth | stage 1 | stage 2)")


if __name__ == "__main__":
    main()
