"""The shared sample recordings read, back-project and segment correctly, scored against their
ground truth: ``scan.ply`` posed into each frame by ``scan_skin.npz`` and the per-bone
``skin_matrices`` of ``frames.json`` (posed = sum_k w_k (R_k x + t_k))."""

import json

import numpy as np
import open3d as o3d
import pytest
import trimesh

from delta_core.geometry.background import background_model
from delta_core.geometry.cloud import frame_cloud
from delta_core.io.recording import open_recording, validate_recording

pytestmark = [pytest.mark.fixtures, pytest.mark.slow]

RECORDINGS = ["static8-m101", "rotate-f102", "dance-m103"]


def posed_body(gt_dir, frame_pos):
    """The ground-truth surface in frame ``frame_pos`` as an open3d raycasting scene."""
    mesh = trimesh.load(gt_dir / "scan.ply", process=False)
    frames = json.loads((gt_dir / "frames.json").read_text())
    assert "sum_k w_k (R_k x + t_k)" in frames["skin_matrices_definition"]
    skin = np.load(gt_dir / "scan_skin.npz")
    bones = np.asarray(frames["frames"][frame_pos]["skin_matrices"])[skin["joints"].astype(int)]
    per_bone = np.einsum("vkab,vb->vka", bones[..., :3], np.asarray(mesh.vertices)) + bones[..., 3]
    posed = np.sum(skin["weights"][..., None] * per_bone, axis=1)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(posed.astype(np.float32)),
                        o3d.core.Tensor(np.asarray(mesh.faces, dtype=np.uint32)))
    return scene


def body_depth(scene, rays):
    """Depth (H, W) of the body along the depth camera's rays (z = 1), 0 where it is absent."""
    height, width = rays.shape[:2]
    origins_dirs = np.concatenate([np.zeros((height * width, 3)), rays.reshape(-1, 3)], axis=1)
    hit = scene.cast_rays(o3d.core.Tensor(origins_dirs.astype(np.float32)))["t_hit"].numpy()
    return np.where(np.isfinite(hit), hit, 0.0).reshape(height, width)


@pytest.mark.parametrize("name", RECORDINGS)
def test_foreground_points_lie_on_the_true_surface(shared_fixtures, name):
    with open_recording(shared_fixtures / name) as rec:
        validate_recording(rec)
        model = background_model(rec.background_depth_m(), rec.manifest.depth.intrinsics)
        errors, measured, lost = [], [], []
        for i in sorted({0, len(rec) // 2, len(rec) - 1}):
            depth = rec.depth_m(i)
            cloud = frame_cloud(depth, rec.color(i), model, rec.manifest)
            body = posed_body(rec.ground_truth_dir(), i)
            distance = body.compute_distance(o3d.core.Tensor(cloud.points)).numpy()
            errors.append(distance * 1000)
            truth = body_depth(body, model.rays)
            on_body = truth > 0
            sees_body = on_body & (depth > 0) & (np.abs(depth - truth) < 0.03)
            foreground = np.zeros_like(on_body)
            foreground[cloud.pixels[:, 1], cloud.pixels[:, 0]] = True
            measured.append(sees_body.sum() / on_body.sum())
            lost.append((sees_body & ~foreground).sum() / sees_body.sum())
            assert cloud.color_valid.mean() > 0.9
    mm = np.concatenate(errors)
    # the fixture README: median 1.3 mm, 95th percentile ~4.2 mm, ~96 % of body pixels measured
    assert np.median(mm) < 1.6
    assert np.percentile(mm, 95) < 4.8
    assert (mm > 20).mean() < 0.002  # flying pixels and floor are gone
    assert min(measured) > 0.88
    assert max(lost) < 0.03  # few true-body pixels are lost to the segmentation
