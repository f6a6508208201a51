"""End-to-end: small generated recordings read back, and their ground truth is consistent."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from delta_core.geometry.camera import backproject, project
from delta_core.io.recording import open_recording, validate_recording
from delta_core.synth.generate import (
    DEPTH_INTRINSICS,
    SynthError,
    SynthSpec,
    generate,
)
from delta_core.synth.scene import RoomLayout, SensorPlacement

pytestmark = pytest.mark.slow


def _scan_and_skin(root):
    import trimesh

    scan = trimesh.load(root / "ground_truth" / "scan.ply", process=False)
    with np.load(root / "ground_truth" / "scan_skin.npz") as z:
        joints, weights = z["joints"], z["weights"]
    return np.asarray(scan.vertices, dtype=np.float64), np.asarray(scan.faces), joints, weights


def _posed_scan(root, frame: int) -> tuple[np.ndarray, np.ndarray]:
    verts, faces, joints, weights = _scan_and_skin(root)
    doc = json.loads((root / "ground_truth" / "frames.json").read_text())
    m = np.asarray(doc["frames"][frame]["skin_matrices"])  # (J,3,4)
    per_bone = np.einsum("vkab,vb->vka", m[joints, :, :3], verts) + m[joints, :, 3]
    return (weights[:, :, None] * per_bone).sum(axis=1), faces


def test_recording_reads_back_and_validates(noisy_recording, small_spec):
    with open_recording(noisy_recording) as rec:
        validate_recording(rec, decode=True)
        assert len(rec) == small_spec.frames
        assert rec.manifest.subject.sex == small_spec.sex
        assert rec.color(0).shape == (90, 160, 3)
        assert rec.depth_m(0).shape == (424, 512)
        assert rec.background_depth_m().shape == (424, 512)
    doc = json.loads((noisy_recording / "ground_truth" / "frames.json").read_text())
    assert {"joints", "parents", "joint_definition", "skin_matrices_definition"} <= set(doc)
    assert [f["index"] for f in doc["frames"]] == list(range(small_spec.frames))


def test_clean_back_wall_depth_is_exact(clean_recording):
    """The empty room's back wall, rendered clean, is at the analytic plane depth."""
    with open_recording(clean_recording) as rec:
        depth = rec.background_depth_m()
    placement, layout = SensorPlacement(), RoomLayout()
    cam = placement.camera_from_room()
    # pixel column 300, rows 20..60: the back wall above the poster; plane z_room = back_wall_z
    u, v = np.meshgrid(np.arange(300, 310), np.arange(20, 60))
    rays = np.stack([(u - DEPTH_INTRINSICS.cx) / DEPTH_INTRINSICS.fx,
                     (v - DEPTH_INTRINSICS.cy) / DEPTH_INTRINSICS.fy, np.ones(u.shape)], -1)
    room_dirs = rays @ cam.rotation  # camera -> room directions (rotation is orthonormal)
    centre = cam.inverse().translation
    t = (layout.back_wall_z - centre[2]) / room_dirs[..., 2]
    assert np.abs(depth[v, u] - t).max() <= 0.0005 + 1e-6


def test_clean_foreground_lies_on_the_true_posed_surface(clean_recording):
    """Depth points of the person are on the skinned ground-truth scan (4 weights/vertex)."""
    import open3d as o3d

    with open_recording(clean_recording) as rec:
        depth, background = rec.depth_m(1), rec.background_depth_m()
    person = (depth > 0) & (np.abs(depth - background) > 0.05)
    points, _ = backproject(np.where(person, depth, 0.0), DEPTH_INTRINSICS)
    assert len(points) > 2000
    verts, faces = _posed_scan(clean_recording, 1)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(verts.astype(np.float32), faces.astype(np.uint32))
    dist = scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy()
    assert np.median(dist) < 0.002
    assert np.percentile(dist, 95) < 0.01


def test_noisy_depth_is_kinect_like_around_the_true_surface(noisy_recording):
    """Background-subtracted points scatter by ~1-2 mm around the true surface (Kinect v2 at
    2 m), almost every body pixel is measured, the background has grazing-angle holes."""
    import open3d as o3d

    from delta_core.geometry.background import background_model, foreground_mask

    with open_recording(noisy_recording) as rec:
        background = rec.background_depth_m()
        depth = rec.depth_m(0)
    points, _ = backproject(
        np.where(foreground_mask(depth, background_model(background, DEPTH_INTRINSICS)),
                 depth, 0.0), DEPTH_INTRINSICS)
    verts, faces = _posed_scan(noisy_recording, 0)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(verts.astype(np.float32), faces.astype(np.uint32))
    dist = scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy()
    assert 0.5e-3 < np.median(dist) < 2.5e-3
    assert np.percentile(dist, 95) < 8e-3
    assert 0.0 < (background == 0).mean() < 0.1  # dropouts, no return at grazing floor
    mm = depth[depth > 0].astype(np.float64) * 1000.0
    assert np.allclose(mm, np.round(mm), atol=1e-3)  # whole millimetres


def test_ground_truth_joints_project_onto_the_person(noisy_recording):
    doc = json.loads((noisy_recording / "ground_truth" / "frames.json").read_text())
    with open_recording(noisy_recording) as rec:
        background = rec.background_depth_m()
        for frame in doc["frames"]:
            depth = rec.depth_m(frame["index"])
            joints = np.asarray(frame["joints_m"])
            uv = np.round(project(joints, DEPTH_INTRINSICS)).astype(int)
            inside = ((uv >= 0) & (uv < [512, 424])).all(axis=1)
            assert inside.mean() > 0.9
            u, v = uv[inside].T
            near = [np.abs(depth[max(y - 3, 0):y + 4, max(x - 3, 0):x + 4]
                           - background[max(y - 3, 0):y + 4, max(x - 3, 0):x + 4]).max()
                    for x, y in zip(u, v, strict=True)]
            assert np.mean(np.asarray(near) > 0.1) > 0.9  # on the person, not the room


def test_partial_exit_leaves_the_field_of_view_partly(female_model, small_spec, tmp_path):
    spec = replace(small_spec, motion="partial-exit", frames=4, clean=True, texture_size=64,
                   color_size=(64, 36))
    root = generate(tmp_path / "exit", spec, female_model)
    doc = json.loads((root / "ground_truth" / "frames.json").read_text())
    inside = []
    for frame in doc["frames"]:
        uv = project(np.asarray(frame["joints_m"]), DEPTH_INTRINSICS)
        inside.append(((uv >= 0) & (uv < [512, 424])).all(axis=1).mean())
    assert inside[0] == 1.0
    assert 0.1 < min(inside) < 0.9  # partly out of view, partly still in


def test_same_seed_same_files(female_model, small_spec, tmp_path):
    spec = replace(small_spec, frames=1, motion="free", texture_size=128, color_size=(64, 36))
    a = generate(tmp_path / "a", spec, female_model)
    b = generate(tmp_path / "b", spec, female_model)
    files = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    assert len(files) >= 9
    for rel in files:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    c = generate(tmp_path / "c", replace(spec, seed=spec.seed + 1), female_model)
    assert (a / "frames/000000_depth.png").read_bytes() != (c / "frames/000000_depth.png"
                                                           ).read_bytes()


def test_clean_subject_has_no_detail(clean_recording, noisy_recording):
    clean = json.loads((clean_recording / "ground_truth" / "subject.json").read_text())
    noisy = json.loads((noisy_recording / "ground_truth" / "subject.json").read_text())
    assert clean["detail_rms_mm"] == 0.0
    assert 0.5 < noisy["detail_rms_mm"] < 4.0
    assert clean["beta"] == noisy["beta"]  # same seed, same body shape


@pytest.mark.unit
def test_bad_requests_are_refused():
    with pytest.raises(SynthError, match="unknown motion"):
        SynthSpec(motion="moonwalk").check()
    with pytest.raises(SynthError, match="frames"):
        SynthSpec(frames=0).check()
    with pytest.raises(SynthError, match="seed"):
        SynthSpec(seed=-1).check()
    with pytest.raises(SynthError, match="colour size"):
        SynthSpec(color_size=(4, 4)).check()


@pytest.mark.fixtures
def test_ground_truth_follows_the_shared_fixtures_conventions(noisy_recording, shared_fixtures):
    """Evaluation code written against the shared fixtures reads our ground truth too."""
    ours = json.loads((noisy_recording / "ground_truth" / "frames.json").read_text())
    for fixture in sorted(p for p in shared_fixtures.iterdir() if (p / "ground_truth").is_dir()):
        theirs = json.loads((fixture / "ground_truth" / "frames.json").read_text())
        assert set(theirs) <= set(ours)
        assert ours["joints"] == theirs["joints"] and ours["parents"] == theirs["parents"]
        assert {"index", "t_ms", "joints_m", "skin_matrices"} <= set(ours["frames"][0])
        assert np.asarray(ours["frames"][0]["skin_matrices"]).shape == np.asarray(
            theirs["frames"][0]["skin_matrices"]).shape
        with np.load(fixture / "ground_truth" / "scan_skin.npz") as a, np.load(
                noisy_recording / "ground_truth" / "scan_skin.npz") as b:
            assert set(a.files) == set(b.files)
            assert all(a[k].dtype == b[k].dtype and a[k].shape[1:] == b[k].shape[1:]
                       for k in a.files)
