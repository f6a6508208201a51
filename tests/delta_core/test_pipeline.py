"""The pipeline's work-folder plumbing, and the stage-2 driver on a short recording."""

import io
import zipfile

import numpy as np
import pytest
import trimesh

from delta_core.errors import FitError
from delta_core.io.work_folder import Stage2Result, latest_result, load_stats, save_stats
from delta_core.pipeline import alignment_sequence, run_stage


@pytest.mark.unit
def test_a_stage_needs_the_ones_before_it(tmp_path):
    with pytest.raises(FitError, match="stage2 needs the result of stage1"):
        run_stage("stage2", tmp_path / "rec", tmp_path / "work")


@pytest.mark.unit
def test_alignments_are_exported_as_one_ply_per_frame(female_model, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    n_v, n_j = len(female_model.fine.template), len(female_model.joint_names)
    alignments = np.random.default_rng(0).normal(0, 1, (2, n_v, 3)).astype(np.float32)
    for stage in ("stage1", "stage2"):
        save_stats(work, stage, {"sex": "female", "fps": 30.0})
    Stage2Result(beta=np.zeros(20), beta_head=np.zeros(20), theta=np.zeros((2, n_j, 3)),
                 trans=np.zeros((2, 3)), joints=np.zeros((2, n_j, 3)), frames=np.array([3, 7]),
                 t_ms=np.array([100.0, 233.3]), offsets=np.zeros((n_v, 3)),
                 alignments=alignments).save(work)
    assert latest_result(work).stage == "stage2"
    with zipfile.ZipFile(io.BytesIO(alignment_sequence(work))) as zf:
        assert zf.namelist() == ["frame_000003.ply", "frame_000007.ply"]
        mesh = trimesh.load(io.BytesIO(zf.read("frame_000007.ply")), file_type="ply",
                            process=False)
    np.testing.assert_allclose(mesh.vertices, alignments[1], atol=1e-6)
    assert len(mesh.faces) == len(female_model.fine.faces)


@pytest.mark.unit
def test_no_alignments_before_stage_2(tmp_path):
    with pytest.raises(FitError, match="no stage-2 alignments"):
        alignment_sequence(tmp_path)


@pytest.mark.slow
def test_stage2_driver_writes_the_avatar_so_far_and_its_parts_agree(female_model, tmp_path):
    """``run_stage("stage2")`` on a short recording from stage-1 files of its true poses
    (the mean of the first shape components only), fitting 3 keyframes of its 4 frames: what
    later stages and exports read, every frame with a pose (the other one stage 1's, its
    alignment the posed personalised model).

    The service's stage 2, per round a part per run of frames then the step over all of
    them (each reading and writing the work folder as a worker would), gives the same
    avatar: equal to float32 rounding of the solves' batches (in one part the two are bit for
    bit equal; in parts of two and one frames the alignments differ by 0.02 mm on average,
    0.8 mm at most)."""
    import shutil

    import pygltflib

    from delta_core.io.images import read_texture
    from delta_core.pipeline import (
        begin_stage2_steps,
        export_avatar,
        stage2_merge,
        stage2_part,
        stage2_split,
    )
    from delta_core.stages.posed import posed_model
    from delta_core.synth.generate import SynthSpec, generate
    from tests.delta_core.conftest import truth_work_folder

    spec = SynthSpec(motion="static8", frames=4, sex="female", seed=3, color_size=(96, 54),
                     texture_size=256)
    recording = generate(tmp_path / "rec", spec, female_model)
    work, parts = tmp_path / "work", tmp_path / "parts"
    truth = truth_work_folder(female_model, recording, work, beta_error=0.3,
                              stages=("stage1",))
    shutil.copytree(work, parts)
    stats = run_stage("stage2", recording, work, keyframes=3)

    z = latest_result(work)
    assert z.stage == "stage2" and load_stats(work, "stage2") == stats
    assert stats["frames_used"] == 4 and len(stats["keyframes"]) == 3
    n_v = female_model.fine.template.shape[0]
    assert z.alignments.shape == (4, n_v, 3) and z.offsets.shape == (n_v, 3)
    (other,) = [k for k, i in enumerate(z.frames) if int(i) not in stats["keyframes"]]
    assert np.array_equal(z.theta[other], truth.theta[other].astype(np.float32))
    posed = posed_model(female_model, z.beta, z.beta_head, z.offsets, z.theta[[other]],
                        z.trans[[other]])
    np.testing.assert_allclose(z.alignments[other], np.asarray(posed)[0], atol=1e-5)
    for key in ("beta", "beta_head", "frames", "t_ms"):
        assert np.array_equal(getattr(z, key), getattr(truth, key))  # carried over from stage 1
    assert z.theta.shape == truth.theta.shape and z.joints.shape == truth.joints.shape
    # each alignment lies on its frame's data and near the true surface
    assert stats["mean_residual_mm"] < 4.0
    assert np.linalg.norm(z.alignments - truth.alignments, axis=-1).mean() < 0.006
    pe = stats["photometric_error"]
    assert pe["alignments_final_texture"] < pe["stage1_model_stage1_texture"]
    texture = read_texture(work / "texture.png")
    assert texture.shape == (2048, 2048, 3) and (work / "texture_stage1.png").is_file()
    assert 0.3 < stats["texture_seen_fraction"] < 1.0
    assert set(stats["timings"]) >= {"load_s", "total_s"}
    gltf = pygltflib.GLTF2.load_from_bytes(export_avatar(work, "glb"))
    assert gltf.materials[0].pbrMetallicRoughness.baseColorTexture is not None

    info = begin_stage2_steps(recording, parts, keyframes=3)
    split = stage2_split(info["frames"], 2)
    assert info == {"frames": 3, "rounds": 3} and split == [[0, 1], [2]]
    for rnd in range(info["rounds"]):
        for k in reversed(range(len(split))):  # any order
            stage2_part(recording, parts, rnd, k, split[k])
        in_parts = stage2_merge(recording, parts, rnd, len(split))
        assert (in_parts is None) == (rnd < info["rounds"] - 1)
    assert not (parts / "stage2").exists()
    a, b = Stage2Result.load(work), Stage2Result.load(parts)
    for key in ("alignments", "joints", "offsets"):
        diff = np.abs(getattr(b, key) - getattr(a, key))
        assert diff.mean() < 1e-4 and diff.max() < 0.002, (key, diff.mean(), diff.max())
    assert np.abs(read_texture(parts / "texture.png").astype(int) - texture).mean() < 1.0
    assert in_parts["mean_residual_mm"] == pytest.approx(stats["mean_residual_mm"], abs=0.05)
    assert [r["round"] for r in in_parts["rounds"]] == [1, 2, 3]
    assert all(r["seconds"]["alignments_s"] > 0 for r in in_parts["rounds"])


@pytest.mark.unit
def test_stage2_split_covers_the_frames_in_runs():
    from delta_core.pipeline import stage2_split

    assert stage2_split(5, 2) == [[0, 1], [2, 3], [4]]
    assert stage2_split(3, 8) == [[0, 1, 2]]
    with pytest.raises(ValueError, match="frames_per_part"):
        stage2_split(3, 0)


@pytest.mark.unit
def test_full_resolution_adds_a_round_at_the_colour_cameras_resolution(monkeypatch):
    from delta_core.pipeline import stage2_settings

    assert stage2_settings(False).image_scales == (0, 4, 2)
    full = stage2_settings(True)
    assert full.image_scales == (0, 4, 2, 1) and full.rounds == 4
    monkeypatch.setenv("DELTA_STAGE2_FULL_RESOLUTION", "true")
    assert stage2_settings() == full


@pytest.mark.unit
def test_stage2_keyframes_follow_the_turn_and_the_setting(monkeypatch):
    """From stage 1's root rotations (a full turn), joints and fits: the setting's number of
    frames spread around the body, a frame with a poor fit passed over; ``all``: every one."""
    from delta_core.io.work_folder import Stage1Result
    from delta_core.pipeline import stage2_keyframes

    n = 24
    theta = np.zeros((n, 5, 3))
    theta[:, 0, 1] = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    joints = np.zeros((n, 5, 3))
    joints[:, 0] = [0.0, 0.0, 2.2]
    frames = np.arange(10, 10 + n)
    s1 = Stage1Result(beta=np.zeros(20), beta_head=np.zeros(20), theta=theta,
                      trans=joints[:, 0], joints=joints, frames=frames, t_ms=frames * 33.3)
    fits = [{"index": int(i), "inlier_ratio": 0.9, "residual_mm": 3.0} for i in frames]
    fits[6]["inlier_ratio"] = 0.1  # 90 degrees: its neighbours show nearly the same view
    stats = {"fits": fits[::-1]}  # matched by frame index, not by place
    monkeypatch.setenv("DELTA_STAGE2_KEYFRAMES", "4")
    chosen = stage2_keyframes(stats, s1)
    assert len(chosen) == 4 and 6 not in chosen
    assert np.diff(chosen).min() >= 4  # spread over the turn
    assert stage2_keyframes(stats, s1, count=0) == list(range(n))
    monkeypatch.setenv("DELTA_STAGE2_KEYFRAMES", "all")
    assert stage2_keyframes(stats, s1) == list(range(n))


@pytest.mark.unit
def test_stage3_fuses_the_keyframes_unless_told_all(monkeypatch):
    from types import SimpleNamespace

    from delta_core.pipeline import _stage3_frames

    s2 = SimpleNamespace(frames=np.array([3, 5, 8, 13, 21]))
    assert _stage3_frames({"keyframes": [5, 21]}, s2) == [1, 4]
    assert _stage3_frames({}, s2) == [0, 1, 2, 3, 4]  # a stage 2 from before keyframes
    monkeypatch.setenv("DELTA_STAGE3_FRAMES", "all")
    assert _stage3_frames({"keyframes": [5, 21]}, s2) == [0, 1, 2, 3, 4]


@pytest.mark.unit
def test_an_earlier_stages_avatar_is_exported_from_its_own_result(female_model, tmp_path):
    """A job publishes an avatar per stage: stage 1's stays exportable after stage 2 ran
    (its own poses, and no texture: the texture is stage 2's)."""
    import pygltflib

    from delta_core.io.images import write_color
    from delta_core.io.work_folder import Stage1Result
    from delta_core.pipeline import export_avatar, poses_document

    work = tmp_path / "work"
    work.mkdir()
    n_v, n_j = len(female_model.fine.template), len(female_model.joint_names)
    common = {"beta": np.zeros(20), "beta_head": np.zeros(20), "theta": np.zeros((1, n_j, 3)),
              "frames": np.array([3]), "t_ms": np.array([100.0])}
    Stage1Result(trans=np.zeros((1, 3)), joints=np.zeros((1, n_j, 3)), **common).save(work)
    save_stats(work, "stage1", {"sex": "female", "fps": 30.0})
    with pytest.raises(FitError, match="no stage2 result .completed: stage1"):
        latest_result(work, "stage2")
    Stage2Result(trans=np.ones((1, 3)), joints=np.ones((1, n_j, 3)),
                 offsets=np.zeros((n_v, 3)), alignments=np.zeros((1, n_v, 3)),
                 **common).save(work)
    save_stats(work, "stage2", {"sex": "female", "fps": 30.0})
    write_color(work / "texture.png", np.full((64, 64, 3), 128, np.uint8))
    assert latest_result(work).stage == "stage2"
    assert latest_result(work, "stage1").stage == "stage1"
    assert poses_document(work, "stage1")["frames"][0]["trans_m"] == [0.0, 0.0, 0.0]
    assert poses_document(work)["frames"][0]["trans_m"] == [1.0, 1.0, 1.0]

    def textured(glb: bytes) -> bool:
        gltf = pygltflib.GLTF2.load_from_bytes(glb)
        return gltf.materials[0].pbrMetallicRoughness.baseColorTexture is not None

    assert textured(export_avatar(work, "glb"))
    assert not textured(export_avatar(work, "glb", stage="stage1"))
