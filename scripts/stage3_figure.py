"""README picture of stage 3 in the spirit of the paper's Fig. 5: the fused cloud P∪, the body
before (stage 2's shape) and after objective (10), and after it with the displacement map D.

    .venv/bin/python scripts/stage3_figure.py WORK_DIR OUT.png

WORK_DIR is a work folder after stage 3 (``stage2.npz``, ``stage3.npz`` with its
``fused_preview``). Front views, orthographic, y up; D is shown as it shades the surface
(the normal perturbed by D's surface gradient, what the GLB's normal map does).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import jax.numpy as jnp
import numpy as np
import open3d as o3d
from PIL import Image

from delta_core.io.model_file import load_model
from delta_core.io.work_folder import Stage2Result, Stage3Result, load_stats
from delta_core.model import rest_vertices, vertex_normals

HEIGHT = 560
LIGHT = np.array([0.3, 0.5, 1.0]) / np.linalg.norm([0.3, 0.5, 1.0])


def frame_of(points: np.ndarray) -> tuple[np.ndarray, float, int]:
    lo, hi = points.min(0), points.max(0)
    scale = (HEIGHT - 20) / (hi[1] - lo[1])
    return lo - np.array([10 / scale, 10 / scale, 0.0]), scale, int((hi[0] - lo[0]) * scale) + 20


def splat(points: np.ndarray, frame) -> np.ndarray:
    """P∪ as grey dots, nearer points brighter (z-buffered)."""
    lo, scale, width = frame
    img = np.full((HEIGHT, width), 255.0)
    col = ((points[:, 0] - lo[0]) * scale).astype(int)
    row = (HEIGHT - 1 - (points[:, 1] - lo[1]) * scale).astype(int)
    z = points[:, 2]
    shade = 40 + 150 * (z.max() - z) / max(np.ptp(z), 1e-6)
    order = np.argsort(z)  # far first, near last wins
    ok = (col[order] >= 0) & (col[order] < width) & (row[order] >= 0) & (row[order] < HEIGHT)
    img[row[order][ok], col[order][ok]] = shade[order][ok]
    return np.repeat(img[..., None], 3, axis=2).astype(np.uint8)


def shaded(vertices: np.ndarray, faces: np.ndarray, frame, uvs=None, uv_faces=None,
           displacement=None) -> np.ndarray:
    """Ray-cast Lambert shading with interpolated normals, perturbed by D when given."""
    lo, scale, width = frame
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                        o3d.core.Tensor(faces.astype(np.uint32)))
    uu, vv = np.meshgrid(np.arange(width), np.arange(HEIGHT))
    x, y = lo[0] + uu / scale, lo[1] + (HEIGHT - 1 - vv) / scale
    rays = np.stack([x, y, np.full_like(x, 5.0), 0 * x, 0 * x, -np.ones_like(x)], -1)
    hit = scene.cast_rays(o3d.core.Tensor(rays.reshape(-1, 6).astype(np.float32)))
    prim = hit["primitive_ids"].numpy()
    ok = prim != o3d.t.geometry.RaycastingScene.INVALID_ID
    tri = prim[ok].astype(np.int64)
    w = hit["primitive_uvs"].numpy()[ok]
    bary = np.stack([1 - w[:, 0] - w[:, 1], w[:, 0], w[:, 1]], 1)
    vn = np.asarray(vertex_normals(jnp.asarray(vertices, jnp.float32), jnp.asarray(faces)))
    n = np.einsum("nk,nkc->nc", bary, vn[faces[tri]])
    if displacement is not None:
        t = uvs[uv_faces[tri]]  # (N,3,2)
        uv = np.einsum("nk,nkc->nc", bary, t)
        p = vertices[faces[tri]]
        jac = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]], 2) @ np.linalg.pinv(
            np.stack([t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]], 2))  # (N,3,2) dP/du, dP/dv
        size = displacement.shape[0]
        d = np.nan_to_num(displacement)
        col = np.clip((uv[:, 0] * size).astype(int), 1, size - 2)
        row = np.clip(((1 - uv[:, 1]) * size).astype(int), 1, size - 2)
        grad_uv = np.stack([(d[row, col + 1] - d[row, col - 1]) * size / 2,
                            -(d[row + 1, col] - d[row - 1, col]) * size / 2], 1)
        metric = np.einsum("nca,ncb->nab", jac, jac)
        grad = np.einsum("nca,na->nc", jac, np.linalg.solve(metric, grad_uv[..., None])[..., 0])
        n = n - grad
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    img = np.full((HEIGHT * width, 3), 255.0)
    img[ok] = (40 + 200 * np.clip(n @ LIGHT, 0, 1))[:, None] * np.array([0.85, 0.88, 1.0])
    return img.reshape(HEIGHT, width, 3).astype(np.uint8)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("work", type=Path)
    ap.add_argument("out", type=Path)
    args = ap.parse_args()
    sex = load_stats(args.work, "stage3")["sex"]
    model = load_model(sex)
    faces = np.asarray(model.fine.faces)

    def body(result: Stage2Result) -> np.ndarray:
        return np.asarray(rest_vertices(model.fine, jnp.asarray(result.beta),
                                        jnp.asarray(result.beta_head),
                                        jnp.asarray(result.offsets)), np.float64)

    s3 = Stage3Result.load(args.work)
    preview, displacement = s3.fused_preview, s3.displacement
    before, after = body(Stage2Result.load(args.work)), body(s3)
    frame = frame_of(after)
    panels = [splat(preview, frame), shaded(before, faces, frame), shaded(after, faces, frame),
              shaded(after, faces, frame, np.asarray(model.uvs), np.asarray(model.uv_faces),
                     displacement)]
    Image.fromarray(np.concatenate(panels, axis=1)).save(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
