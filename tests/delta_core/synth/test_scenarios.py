"""The test scenes for finding the person, generated small, and what find_subject makes of
them against the generator's per-pixel truth (``ground_truth/labels.npz``)."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from delta_core.geometry.background import background_model, foreground_mask
from delta_core.geometry.person import BY_BACKGROUND, BY_PLANES, find_subject
from delta_core.geometry.sensor_checks import check_intrinsics
from delta_core.io.recording import open_recording
from delta_core.synth.generate import OBJECT, SUBJECT, SynthError, SynthSpec, generate

pytestmark = pytest.mark.slow

BASE = SynthSpec(motion="static8", frames=3, seed=0, color_size=(96, 54), texture_size=128)
#: Least IoU of the subject's mask with its true measured pixels, in every frame (background
#: subtraction against a clean shot reaches 0.95-0.97: it drops the soles and mixed pixels).
MIN_IOU = 0.92


@pytest.fixture(scope="module")
def scene(female_model, tmp_path_factory):
    """``scene(**changes)``: a recording of ``BASE`` with the changes (generated once), as
    (depth frames (F, H, W), background (H, W), intrinsics, labels (F, H, W), subject.json)."""
    made = {}

    def make(**changes):
        key = tuple(sorted(changes.items()))
        if key not in made:
            root = generate(tmp_path_factory.mktemp("scene") / "rec", replace(BASE, **changes),
                            female_model)
            with open_recording(root) as rec:
                frames = np.stack([rec.depth_m(i) for i in range(len(rec))])
                made[key] = (frames, rec.background_depth_m(), rec.manifest.depth.intrinsics,
                             np.load(root / "ground_truth" / "labels.npz")["labels"],
                             json.loads((root / "ground_truth" / "subject.json").read_text()))
        return made[key]

    return make


def ious(masks: np.ndarray, frames: np.ndarray, labels: np.ndarray,
         label: int = SUBJECT) -> np.ndarray:
    truth = (labels == label) & (frames > 0)
    return (masks & truth).sum(axis=(1, 2)) / (masks | truth).sum(axis=(1, 2))


def test_labels_mark_the_subject_where_the_frames_differ_from_the_clean_shot(scene):
    frames, background, intr, labels, subject = scene()
    model = background_model(background, intr)
    subtracted = np.stack([foreground_mask(f, model) for f in frames])
    assert (ious(subtracted, frames, labels) > 0.94).all()
    assert set(np.unique(labels)) == {0, SUBJECT}
    assert 1.5 < subject["stature_m"] < 1.9 and subject["others"] == []


def test_a_clean_shot_segments_and_whole_scene_depth_alone_finds_the_same_person(scene):
    frames, background, intr, labels, subject = scene()
    with_shot = find_subject(frames, background, intr)
    assert with_shot.method == BY_BACKGROUND and with_shot.refusal is None
    without = find_subject(frames, None, intr)
    assert without.method == BY_PLANES and without.refusal is None
    for found in (with_shot, without):
        assert (ious(found.masks, frames, labels) > MIN_IOU).all()
        assert found.people == 1 and found.cut_off == ()
        assert found.stature_estimate_m == pytest.approx(subject["stature_m"], abs=0.03)


@pytest.mark.parametrize(("background", "reason"), [
    ("empty", "the background shot is empty or nearly: it measures 0% of the pixels"),
    ("stale", "the background shot is of another scene or camera pose"),
    ("occupied", "the frames see past the background shot"),
])
def test_an_unusable_shot_is_named_and_the_person_found_without_it(scene, background, reason):
    frames, shot, intr, labels, subject = scene(background=background)
    found = find_subject(frames, shot, intr)
    assert found.method == BY_PLANES and found.background.reason.startswith(reason)
    assert (ious(found.masks, frames, labels) > MIN_IOU).all()
    assert found.stature_estimate_m == pytest.approx(subject["stature_m"], abs=0.03)
    if background == "empty":  # what happened before: the whole room was the person
        model = background_model(shot, intr)
        assert foreground_mask(frames[0], model).mean() > 0.5


@pytest.mark.parametrize("people", [2, 4])
def test_of_several_people_the_central_nearest_is_the_subject(scene, people):
    frames, background, intr, labels, subject = scene(people=people)
    assert len(subject["others"]) == people - 1
    for shot in (background, None):
        found = find_subject(frames, shot, intr)
        assert found.people == people and not found.ambiguous and found.refusal is None
        assert len(found.others) == people - 1
        assert (ious(found.masks, frames, labels) > MIN_IOU).all()
        for other in subject["others"]:  # a mixed pixel where bodies overlap at most
            theirs = labels == other["label"]
            assert (found.masks & theirs).sum() < 0.001 * theirs.sum()


def test_two_people_equally_off_centre_are_ambiguous(scene):
    frames, background, intr, labels, _ = scene(people=2, ambiguous=True)
    found = find_subject(frames, background, intr)
    assert found.people == 2 and found.ambiguous
    assert "which one is the subject is unclear" in found.refusal


def test_a_held_box_is_left_out_of_the_subject(scene):
    frames, background, intr, labels, _ = scene(held_object=True)
    assert (labels == OBJECT).any()
    for shot in (background, None):
        found = find_subject(frames, shot, intr)
        assert (ious(found.masks, frames, labels) > MIN_IOU).all()
        box = labels == OBJECT
        assert (found.masks & box).sum() < 0.01 * box.sum()  # edge pixels at most
        assert any("something in front of the person" in w for w in found.warnings)


def test_a_subject_with_the_head_out_of_view_is_cut_off(scene):
    frames, background, intr, labels, _ = scene(cut_off=True)
    found = find_subject(frames, None, intr)
    assert found.cut_off == ("top",) and found.stature_estimate_m is None
    assert (ious(found.masks, frames, labels) > MIN_IOU).all()


def test_non_square_pixels_are_refused_by_the_sensor_check(scene):
    frames, background, intr, labels, _ = scene(intrinsics="nonsquare")
    h, w = frames.shape[1:]
    assert not check_intrinsics(w, h, intr.fx, intr.fy, intr.cx, intr.cy).ok
    assert check_intrinsics(w, h, 365.5, 365.5, 255.5, 211.5).ok  # the Kinect v2's
    assert (ious(find_subject(frames, background, intr).masks, frames, labels) > MIN_IOU).all()


def test_a_child_sized_body_is_measured_and_refused(scene):
    frames, background, intr, labels, subject = scene(scale=0.7)
    assert subject["stature_m"] < 1.3
    for shot in (background, None):
        found = find_subject(frames, shot, intr)
        assert found.stature_estimate_m == pytest.approx(subject["stature_m"], abs=0.03)
        assert found.refusal.startswith(f"the person measures {found.stature_estimate_m:.2f} m")
        assert "outside the supported adult range 1.40-2.10 m" in found.refusal


@pytest.mark.unit
@pytest.mark.parametrize(("changes", "message"), [
    ({"background": "wall"}, "--background must be one of clean, empty, stale, occupied, none"),
    ({"people": 5}, "--people must be 1 to 4"),
    ({"ambiguous": True}, "give --people 2"),
    ({"intrinsics": "fisheye"}, "--intrinsics must be one of kinect-v2, nonsquare"),
    ({"scale": 0.3}, "--scale must be 0.5 to 1.3"),
])
def test_impossible_scenes_are_refused(changes, message):
    with pytest.raises(SynthError, match=message):
        replace(BASE, **changes).check()
