"""The quality estimate: expected errors that widen as coverage falls, the rescan advice, the
UV coverage map, and ``quality.json`` / ``coverage.png`` of a work folder made from a small
``delta synth`` recording's true poses (and, slow, written by stage 1 itself)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from delta_core import pipeline
from delta_core.geometry.coverage import REGIONS, Coverage
from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.io.quality import COVERAGE_FILE, MAP_SIZE, QUALITY_FILE, write_quality
from delta_core.io.work_folder import Stage1Result, save_stats
from delta_core.model import rest_joints, rest_vertices
from delta_core.quality import (
    MEASUREMENT_REGIONS,
    ErrorModel,
    arm_abduction_deg,
    coverage_map,
    estimate_quality,
    expected_errors,
    vertex_confidence,
)
from delta_core.synth.generate import SynthSpec, generate
from delta_core.synth.truth import truth_stage_arrays

GOOD_FIT = {"frames": 8, "frames_used": 8,
            "fits": [{"index": i, "residual_mm": 2.7, "inlier_ratio": 0.999} for i in range(8)]}


def shares(covered: float, **override: float) -> dict[str, dict]:
    """Region shares with every region ``covered`` (and seen) as given, some overridden."""
    out = {}
    for name in REGIONS:
        c = override.get(name, covered)
        out[name] = {"covered": c, "seen": c, "mean_frames": 4 * c, "area_m2": 0.1}
    return out


def test_intervals_widen_as_coverage_falls():
    widths = []
    for c in (0.6, 0.45, 0.3, 0.15, 0.0):  # below what a complete turn covers
        errors = expected_errors(shares(c), 2.7)
        assert set(errors) == set(MEASUREMENT_REGIONS)
        widths.append([errors[m]["interval_90_mm"][1] for m in sorted(errors)])
        for e in errors.values():
            assert e["interval_90_mm"][0] == -e["interval_90_mm"][1] < 0
    widths = np.array(widths)
    assert np.all(np.diff(widths, axis=0) > 0)  # every measurement, at every step
    # only the regions a measurement depends on widen it
    back = expected_errors(shares(1.0, torso_back=0.0), 2.7)
    full = expected_errors(shares(1.0), 2.7)
    assert back["waist_girth"]["typical_mm"] > full["waist_girth"]["typical_mm"]
    assert back["arm_length"]["typical_mm"] == full["arm_length"]["typical_mm"]
    # a fit that explains the depth worse widens everything
    loose = expected_errors(shares(1.0), 4 * ErrorModel().residual_ref_mm)
    assert all(loose[m]["typical_mm"] > full[m]["typical_mm"] for m in full)


def test_the_advice_names_what_was_missing():
    stats = {"stage1": GOOD_FIT}
    good = estimate_quality("stage1", shares(0.9), stats, 45.0)
    assert good["rescan_advised"] is False and good["reasons"] == []
    no_back = estimate_quality("stage1", shares(0.9, torso_back=0.0), stats, 45.0)
    assert no_back["rescan_advised"] and "the back was never seen" in no_back["reasons"]
    arms = estimate_quality("stage1", shares(0.9), stats, 5.0)
    assert any(r.startswith("the arms were against the body") for r in arms["reasons"])
    few = {"stage1": {**GOOD_FIT, "frames": 8, "frames_used": 2, "fits": GOOD_FIT["fits"][:2]}}
    assert "few frames could be fitted (2 of 8)" in estimate_quality(
        "stage1", shares(0.9), few, 45.0)["reasons"]
    json.dumps(good)  # JSON-able


def test_arm_abduction_tells_an_a_pose_from_arms_down(female_model):
    rest = rest_vertices(female_model.fine, np.zeros(1, np.float32))
    joints = np.asarray(rest_joints(female_model.fine, rest))[None]
    a_pose = arm_abduction_deg(joints, female_model.joint_names)
    assert 25.0 < a_pose < 70.0
    names = list(female_model.joint_names)
    down = joints.copy()
    for shoulder, elbow in (("LeftArm", "LeftForeArm"), ("RightArm", "RightForeArm")):
        s, e = names.index(shoulder), names.index(elbow)
        length = np.linalg.norm(joints[0, e] - joints[0, s])
        down[0, e] = joints[0, s] + [0.0, -length, 0.0]  # hanging straight down (y up)
    assert arm_abduction_deg(down, female_model.joint_names) < 5.0


def test_the_map_is_red_where_never_seen_and_green_where_seen_well(female_model):
    faces = np.asarray(female_model.fine.faces)
    atlas = uv_atlas(np.asarray(female_model.uvs), np.asarray(female_model.uv_faces), 64)
    n = int(female_model.fine.template.shape[0])
    never = coverage_map(atlas, faces, vertex_confidence(Coverage(
        8, np.zeros(n, np.int32), np.zeros(n, np.int32), np.zeros(n, np.float32))))
    well = coverage_map(atlas, faces, vertex_confidence(Coverage(
        8, np.full(n, 8, np.int32), np.full(n, 8, np.int32), np.ones(n, np.float32))))
    inside = atlas.covered
    assert never.shape == (64, 64, 4) and np.all(never[..., 3][inside] == 255)
    assert np.all(never[..., 3][~inside] == 0)
    assert np.all(never[..., 0][inside] > never[..., 1][inside])  # red
    assert np.all(well[..., 1][inside] > well[..., 0][inside])  # green


# --- from a recording ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def recording(tmp_path_factory, female_model) -> Path:
    """Eight A-pose views 45° apart (a small colour image: the estimate reads the depth)."""
    spec = SynthSpec(motion="static8", frames=8, seed=3, color_size=(96, 54), texture_size=128)
    return generate(tmp_path_factory.mktemp("rec") / "static8", spec, female_model)


def truth_stage1(model, recording: Path, work: Path, keep: list[int]) -> None:
    """A stage-1 work folder with the recording's true shape and poses, of frames ``keep``."""
    gt = recording / "ground_truth"
    arrays = truth_stage_arrays(model, json.loads((gt / "subject.json").read_text()),
                                json.loads((gt / "frames.json").read_text()))
    work.mkdir(parents=True)
    Stage1Result(**{k: (v[keep] if k not in ("beta", "beta_head") else v)
                    for k, v in arrays.items() if k not in ("offsets", "alignments")}
                 ).save(work)
    fits = [{"index": int(arrays["frames"][i]), "residual_mm": 2.7, "inlier_ratio": 0.999}
            for i in keep]
    save_stats(work, "stage1", {"stage": "stage1", "sex": model.sex, "fps": 1.0,
                                "frames": len(keep), "frames_used": len(keep), "fits": fits})


@pytest.mark.slow
def test_a_full_turn_needs_no_rescan_and_front_views_do(recording, female_model, tmp_path):
    truth_stage1(female_model, recording, tmp_path / "full", list(range(8)))
    full = write_quality(recording, tmp_path / "full")
    assert full["rescan_advised"] is False, full["reasons"]
    assert full["frames_checked"] == 8
    for name in ("torso_front", "torso_back", "torso_left", "torso_right"):
        assert full["regions"][name]["covered"] > 0.6, name
    assert json.loads((tmp_path / "full" / QUALITY_FILE).read_text()) == full
    image = np.asarray(Image.open(tmp_path / "full" / COVERAGE_FILE))
    assert image.shape == (MAP_SIZE, MAP_SIZE, 4)

    truth_stage1(female_model, recording, tmp_path / "front", [7, 0, 1])  # -45°, 0°, 45°
    front = write_quality(recording, tmp_path / "front")
    assert front["rescan_advised"] is True
    assert "the back was never seen" in front["reasons"]
    assert front["regions"]["torso_front"]["covered"] > 0.6
    wider = [m for m in full["measurements"] if front["measurements"][m]["typical_mm"]
             > full["measurements"][m]["typical_mm"]]
    assert {"waist_girth", "hip_girth", "chest_girth"} <= set(wider)


@pytest.mark.slow
def test_stage1_writes_the_estimate(recording, tmp_path):
    stats = pipeline.run_stage("stage1", recording, tmp_path / "work", sex="female")
    doc = json.loads((tmp_path / "work" / QUALITY_FILE).read_text())
    assert doc["stage"] == "stage1" and doc["fit"]["frames_used"] == stats["frames_used"]
    assert (tmp_path / "work" / COVERAGE_FILE).is_file()
    assert doc["rescan_advised"] is False, doc["reasons"]
