"""The pipeline finds the person without a clean background shot and refuses what it cannot
fit: the recording reader's sensor and person checks, the subject's masks shared by the
stages, and the quality gate after stage 1, on small ``delta synth`` recordings."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from delta_core import pipeline
from delta_core.errors import FitError, RecordingError, SubjectError
from delta_core.fit_gate import judge_stage1
from delta_core.geometry.person import BY_BACKGROUND, BY_PLANES
from delta_core.io.work_folder import load_stats
from delta_core.synth.generate import SynthSpec, generate

#: Small recordings: three A-pose views, a small colour image (the fit reads the depth).
SMALL = {"motion": "static8", "frames": 3, "seed": 1, "color_size": (192, 108),
         "texture_size": 256}


@pytest.fixture(scope="module")
def recordings(tmp_path_factory, female_model):
    """``make(name, **scene)``: a small female recording of the scene, made once per module."""
    root, made = tmp_path_factory.mktemp("recordings"), {}

    def make(name: str, **scene) -> Path:
        if name not in made:
            made[name] = generate(root / name, SynthSpec(**SMALL, **scene), female_model)
        return made[name]

    return make


@pytest.fixture(scope="module")
def stage1(recordings, tmp_path_factory):
    """``fit(name, **scene)``: stage 1's statistics of that recording, fitted once."""
    root, done = tmp_path_factory.mktemp("work"), {}

    def fit(name: str, **scene) -> dict:
        if name not in done:
            done[name] = pipeline.run_stage("stage1", recordings(name, **scene), root / name,
                                            sex="female")
        return done[name]

    return fit


# --- refusals before any fitting ----------------------------------------------------------

@pytest.mark.slow
def test_ambiguous_people_are_refused_with_the_reason(recordings, tmp_path):
    with pytest.raises(SubjectError, match="which one is the subject is unclear"):
        pipeline.run_stage("stage1", recordings("ambiguous", people=2, ambiguous=True),
                           tmp_path / "work")
    assert not (tmp_path / "work" / "stage1.json").exists()


@pytest.mark.slow
def test_a_child_sized_body_is_refused_naming_the_stature(recordings, tmp_path):
    with pytest.raises(SubjectError, match=r"measures 1\.\d\d m tall, outside the supported "
                                           r"adult range 1\.40-2\.10 m"):
        pipeline.run_stage("stage1", recordings("child", scale=0.7), tmp_path / "work")


@pytest.mark.slow
def test_non_square_depth_pixels_are_refused(recordings, tmp_path):
    with pytest.raises(RecordingError, match="non-square pixels"):
        pipeline.run_stage("stage1", recordings("nonsquare", intrinsics="nonsquare"),
                           tmp_path / "work")


# --- fitted from the planes-and-clusters masks --------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("background", ["empty", "stale"])
def test_without_a_usable_shot_the_fit_matches_the_clean_one(stage1, background):
    """The same subject and frames with an empty or stale background shot: found by planes
    and clusters, fitted as well as with the clean shot (stature within 3 cm, residual within
    2 mm), and the stats say why the shot was not used."""
    clean = stage1("clean")
    other = stage1(background, background=background)
    assert clean["person"]["method"] == BY_BACKGROUND
    person = other["person"]
    assert person["method"] == BY_PLANES and not person["background"]["usable"]
    assert any(BY_PLANES in w for w in other["warnings"])
    assert other["frames_used"] == clean["frames_used"] == 3
    assert abs(other["fitted_stature_m"] - clean["fitted_stature_m"]) < 0.03
    assert other["mean_residual_mm"] < clean["mean_residual_mm"] + 2.0
    assert abs(person["stature_estimate_m"] - clean["person"]["stature_estimate_m"]) < 0.03


@pytest.mark.slow
def test_a_depth_only_recording_without_a_shot_gives_an_untextured_avatar(recordings,
                                                                          tmp_path):
    """Format 1.1 without a background shot and without colour (``delta synth --background
    none --no-color``): the person is found by planes and clusters (the statistics say so),
    stage 1 fits the true stature, stage 2 hands stage 1's fit on without a texture, stage 3
    refines it, and the avatar says it is untextured; its GLB has no colour texture (stage 3's
    normal map only)."""
    import json

    rec, work = recordings("bare", background="none", color=False), tmp_path / "work"
    truth = json.loads((rec / "ground_truth" / "subject.json").read_text())["stature_m"]
    s1 = pipeline.run_stage("stage1", rec, work, sex="female")
    person = s1["person"]
    assert person["method"] == BY_PLANES and person["background"] == {
        "usable": False, "reason": "there is no background shot"}
    assert s1["color"] is False and s1["background_shot"] is False
    assert pipeline.UNTEXTURED in s1["warnings"]
    assert s1["frames_used"] == 3 and abs(s1["fitted_stature_m"] - truth) < 0.03
    s2 = pipeline.run_stage("stage2", rec, work)
    assert s2["textured"] is False and "no colour" in s2["skipped"]
    assert not (work / "texture.png").exists() and not (work / "texture_stage1.png").exists()
    s3 = pipeline.run_stage("stage3", rec, work)
    assert s3["frames_used"] == 3 and np.isfinite(s3["mean_residual_mm"])
    paths = pipeline.write_outputs(work, tmp_path / "out")
    doc = json.loads(paths["json"].read_text())
    assert doc["textured"] is False and pipeline.UNTEXTURED in doc["warnings"]
    assert any(BY_PLANES in w for w in doc["warnings"])
    glb = paths["glb"].read_bytes()
    length = int.from_bytes(glb[12:16], "little")
    gltf = json.loads(glb[20:20 + length])
    assert [image["name"] for image in gltf.get("images", [])] == ["normal_map"]
    assert all("baseColorTexture" not in m.get("pbrMetallicRoughness", {})
               for m in gltf["materials"])


@pytest.mark.slow
def test_of_two_people_the_central_one_is_fitted_and_the_other_reported(stage1):
    clean, two = stage1("clean"), stage1("two", people=2)
    assert two["person"]["people"] == 2 and len(two["person"]["others"]) == 1
    assert any("2 people in view" in w for w in two["warnings"])
    assert abs(two["fitted_stature_m"] - clean["fitted_stature_m"]) < 0.03
    assert two["mean_residual_mm"] < clean["mean_residual_mm"] + 2.0


@pytest.mark.slow
def test_the_later_stages_read_the_masks_stage_1_stored(recordings, monkeypatch, tmp_path):
    """The subject's masks saved as stage 1 saves them are what reading the recording for a
    later stage takes (no person finding again): the same pixels, method and clouds."""
    rec_dir, work = recordings("two", people=2), tmp_path / "work"
    work.mkdir()
    with pipeline._read_recording(rec_dir, find=True) as rec:
        masks, method = rec.subject.masks.copy(), rec.subject.method
        rec.subject.save(work, [f.index for f in rec.recording.manifest.frames])

    def no_finding(*args, **kwargs):
        raise AssertionError("person finding ran again")

    monkeypatch.setattr(pipeline, "find_subject", no_finding)
    with pipeline._read_recording(rec_dir, work) as rec:
        np.testing.assert_array_equal(rec.subject.masks, masks)
        assert rec.subject.method == method
        clouds = [f.cloud for f in rec.frames()]
    assert all(0 < len(c) <= masks[k].sum() for k, c in enumerate(clouds))


# --- the quality gate ---------------------------------------------------------------------

def _stats(residual_mm: float, inliers: float, fitted_m: float = 1.63,
           estimate_m: float | None = 1.62, used: int = 8) -> dict:
    return {"frames": 8, "frames_used": used, "fitted_stature_m": fitted_m,
            "person": {"stature_estimate_m": estimate_m},
            "fits": [{"residual_mm": residual_mm, "inlier_ratio": inliers}] * used}


@pytest.mark.unit
def test_the_gate_passes_good_fits_warns_about_marginal_ones_and_refuses_wrong_ones():
    good = judge_stage1(_stats(6.0, 0.97))
    assert good.refusal is None and good.warnings == ()
    marginal = judge_stage1(_stats(16.0, 0.75))
    assert marginal.refusal is None and "only in part" in marginal.warnings[0]
    wrong = judge_stage1(_stats(38.0, 0.09))
    assert wrong.refusal.startswith("the fit does not explain the depth: median residual "
                                    "38 mm, 9% of the points explained")
    assert "not of this person" in judge_stage1(_stats(6.0, 0.97, fitted_m=1.95)).refusal
    # a child fitted as a small adult (benchmarks/gate_inputs.py, child-unrefused): +12 %
    child = judge_stage1(_stats(3.5, 0.99, fitted_m=1.31, estimate_m=1.175))
    assert child.refusal == ("the fitted body is 1.31 m tall, the person measures 1.18 m on "
                             "the depth images: the fit is not of this person")
    near = judge_stage1(_stats(3.5, 0.99, fitted_m=1.70, estimate_m=1.62))  # +4.9 %
    assert near.refusal is None and near.warnings == (
        "the fitted body is 1.70 m tall, the person measures 1.62 m on the depth images",)
    assert judge_stage1(_stats(6.0, 0.97, estimate_m=None)).refusal is None
    assert "frames could be fitted" in judge_stage1(_stats(6.0, 0.97, used=3)).refusal


@pytest.mark.slow
def test_the_gate_refuses_a_fit_forced_onto_the_wall(recordings, stage1, monkeypatch,
                                                     tmp_path):
    """The subject's masks moved onto the wall beside the person (a segmentation that took
    the room for the person): stage 1 fits what it is given, the gate refuses it, and stage 1
    leaves no result behind."""
    stage1("clean")  # the good fit of the same recording passes (it ran the gate)
    real = pipeline.find_subject

    def wall(depth, background, intr, **kwargs):
        found = real(depth, background, intr, **kwargs)
        masks = np.zeros_like(found.masks)
        for i, m in enumerate(found.masks):
            rows, cols = np.nonzero(m.any(1))[0], np.nonzero(m.any(0))[0]
            width = cols[-1] - cols[0] + 1
            shift = int(1.3 * width) * (-1 if cols[0] > depth.shape[2] - cols[-1] else 1)
            box = np.zeros_like(m)
            box[rows[0]:rows[-1] + 1, max(cols[0] + shift, 0):cols[-1] + 1 + shift] = True
            masks[i] = box & (depth[i] > 0) & ~m
        return replace(found, masks=masks)

    monkeypatch.setattr(pipeline, "find_subject", wall)
    with pytest.raises(FitError, match="the fit does not explain the depth"):
        pipeline.run_stage("stage1", recordings("clean"), tmp_path / "work", sex="female")
    assert not (tmp_path / "work" / "stage1.json").exists()
    with pytest.raises(FitError):
        load_stats(tmp_path / "work", "stage1")
