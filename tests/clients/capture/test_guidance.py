"""The live guidance: the estimate on numpy-built depth frames (person, people, view, distance,
arms, orientation), the coverage and its yaw tracking, the instruction logic, and the live
capture of replayed mannequin recordings (auto-stop on coverage, stop and restart)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from delta_capture import guidance as g
from delta_capture.controls import RESTART, STOP, Controls
from delta_capture.devices.replay import ReplayDevice
from delta_capture.kiosk import RESTARTING, STOPPED, CaptureSettings, capture

from tests.clients.capture import mannequin as mq
from tests.clients.capture.test_kiosk import FakeTime

pytestmark = pytest.mark.unit

BACKGROUND = mq.background()


def estimate(*people: mq.Person, background=BACKGROUND, **kw) -> g.FrameEstimate:
    return g.estimate_frame(mq.frame(*people, noise_m=0.004), background, mq.KINECT, **kw)


def test_components_split_on_gaps_and_depth_steps_largest_first():
    depth = np.full((6, 10), 2.0, np.float32)
    depth[:, 6:] = 2.5  # a step: another surface
    mask = np.ones_like(depth, bool)
    mask[:, 3] = False  # a gap
    labels, n = g.components(mask, depth)
    assert n == 3
    assert set(np.unique(labels[:, :3])) == {labels[0, 0]}
    assert labels[0, 4] != labels[0, 7] and labels[0, 0] not in (labels[0, 4], labels[0, 7])
    sizes = [int((labels == k).sum()) for k in (1, 2, 3)]
    assert sizes == sorted(sizes, reverse=True) == [24, 18, 12]
    assert (labels[:, 3] == 0).all()


def test_one_person_facing_the_sensor_in_view_at_a_good_distance():
    e = estimate(mq.Person())
    assert (e.people, e.ambiguous, e.cut_off, e.arms) == (1, False, (), "away")
    assert e.subject.depth_m == pytest.approx(1.93, abs=0.05)  # the body's front
    assert 1.4 < e.subject.height_m < 1.8 and abs(e.axis_deg) < 5
    assert e.subject.centre_px[0] == pytest.approx(mq.KINECT.cx, abs=6)


@pytest.mark.parametrize("yaw", [-60.0, -30.0, 30.0, 60.0, 85.0, 120.0, 150.0])
def test_the_shoulder_axis_follows_the_turn_up_to_a_half_turn(yaw):
    axis = estimate(mq.Person(yaw_deg=yaw)).axis_deg
    assert abs(g._wrap(axis - yaw, 180.0)) < 12.0


def test_arms_against_the_body_raised_and_judged_only_with_the_head_in_view():
    assert estimate(mq.Person(arms="against")).arms == "against"
    assert estimate(mq.Person(arms="raised")).arms == "raised"
    near = estimate(mq.Person(distance_m=1.3))
    assert set(near.cut_off) == {"top", "bottom"} and near.arms is None


def test_edges_the_person_is_cut_off_at():
    assert estimate(mq.Person(x_m=-0.9)).cut_off == ("left",)
    assert estimate(mq.Person(x_m=0.9)).cut_off == ("right",)
    assert estimate(mq.Person(distance_m=3.3)).cut_off == ()


def test_several_people_the_subject_nearest_the_middle_and_the_camera():
    e = estimate(mq.Person(x_m=-0.2), mq.Person(x_m=0.95, distance_m=2.6))
    assert (e.people, e.ambiguous) == (2, False)
    assert e.subject.centre_px[0] < mq.KINECT.cx
    twins = estimate(mq.Person(x_m=-0.7), mq.Person(x_m=0.7))
    assert (twins.people, twins.ambiguous) == (2, True)
    touching = estimate(mq.Person(x_m=-0.5), mq.Person(x_m=0.5))  # hands meet: one blob
    assert touching.people >= 2 and touching.ambiguous


def test_nobody_in_the_empty_room_and_without_a_background_shot_the_room_is_no_person():
    assert not estimate().found and estimate().people == 0
    assert not g.estimate_frame(BACKGROUND, None, mq.KINECT).found


def test_coverage_follows_the_yaw_the_shorter_way_and_counts_regions():
    c, yaws = g.Coverage(), []
    for i, axis in enumerate([0.0, 40.0, 80.0, -60.0, -20.0, 20.0]):  # 0 .. 200 degrees
        body = g.Body(np.ones((2, 2), bool), 4, (0, 0), 2.0, 1.7, 0.5, (0, 1, 0, 1), 0.5)
        e = g.FrameEstimate(1, False, body, ("top",) if i == 0 else (), "away", axis, (2, 2))
        c = g.update_coverage(c, e, t_s=0.5 * i)
        yaws.append(c.yaw_deg)
    assert yaws == pytest.approx([0, 40, 80, 120, 160, 200])
    assert c.rate_deg_s == pytest.approx(80.0 * (1 - 0.5 ** 5))  # smoothed: 80 degrees/s
    assert dict(zip(g.REGIONS, c.counts, strict=True)) == {
        "front": 2, "left": 0, "back": 2, "right": 2, "head": 5, "arms": 3, "legs": 6}
    assert c.missing(2) == ("left",) and c.missing(3) == ("front", "left", "back", "right")
    far = g.FrameEstimate(1, False, replace(body, depth_m=4.0), (), "away", 30.0, (2, 2))
    assert g.update_coverage(c, far, 4.0) == c  # too far: nothing counts


def _estimate(people=1, depth_m=2.0, cut=(), arms="away", found=True, ambiguous=False):
    body = g.Body(np.ones((2, 2), bool), 4, (0, 0), depth_m, 1.7, 0.5, (0, 1, 0, 1), 0.5)
    return g.FrameEstimate(people, ambiguous, body if found else None, cut, arms, 0.0, (2, 2))


def _coverage(seen=(), yaw=0.0, rate=0.0, n=3):
    counts = tuple(n if r in seen else 0 for r in g.REGIONS)
    return g.Coverage(counts, yaw, yaw, 0.0, rate, (yaw, yaw))


@pytest.mark.parametrize("estimate_kw, coverage_kw, code", [
    ({"found": False, "people": 0}, {}, "find"),
    ({"people": 2}, {}, "one-person"),
    ({"people": 2, "found": False, "ambiguous": True}, {}, "one-person"),
    ({"cut": ("bottom",)}, {}, "step-back-feet"),
    ({"cut": ("top", "bottom")}, {}, "step-back-feet"),
    ({"cut": ("top",)}, {}, "step-back-head"),
    ({"cut": ("left",)}, {}, "move-left"),
    ({"cut": ("right",)}, {}, "move-right"),
    ({"depth_m": 1.2}, {}, "step-back"),
    ({"depth_m": 3.0}, {}, "come-closer"),
    ({"arms": "raised"}, {}, "lower-arms"),
    ({"arms": "against"}, {}, "arms-away"),
    ({"arms": "against"}, {"yaw": 90.0}, "turn-left"),  # side-on: arms not judged
    ({}, {}, "turn-left"),
    ({}, {"rate": 100.0}, "slower"),
    ({}, {"rate": -30.0}, "keep-turning"),
    ({}, {"seen": ("front", "left", "back", "right", "head", "legs")}, "face-sensor"),
    ({"found": False, "people": 0}, {"seen": g.REGIONS}, "done"),
])
def test_the_instruction_that_matters_most(estimate_kw, coverage_kw, code):
    assert g.instruct(_estimate(**estimate_kw), _coverage(**coverage_kw)).code == code


def test_steady_instructions_change_only_when_due_twice_in_a_row():
    s = g.Steady().update(g.TURN_LEFT)
    s = s.update(g.SLOWER)
    assert s.shown == g.TURN_LEFT
    s = s.update(g.TURN_LEFT).update(g.SLOWER)
    assert s.shown == g.TURN_LEFT
    assert s.update(g.SLOWER).shown == g.SLOWER
    assert g.Steady().update(g.TURN_LEFT).update(g.DONE).shown == g.DONE


def _live(folder, controls=None, duration_s=60.0, on_say=None):
    t = FakeTime()
    device = ReplayDevice(folder, clock=t.clock, sleep=t.sleep)
    said, notes = [], []

    def say(text):
        said.append(text)
        if on_say:
            on_say(text)

    out = folder.parent / f"{folder.name}-out-{len(list(folder.parent.iterdir()))}"
    capture(device, out, CaptureSettings(duration_s=duration_s, step_out_s=0, countdown_s=0,
                                         guidance="live"),
            say=say, sleep=t.sleep, controls=controls, note=notes.append)
    return out, said, notes


def _frames(folder):
    from delta_recording import parse_manifest

    return len(parse_manifest((folder / "recording.json").read_bytes()).frames)


def test_a_full_turn_is_guided_and_stops_by_itself_once_everything_is_seen(recordings):
    out, said, notes = _live(recordings["full"])
    assert said[2:4] == ["background recorded; step in front of the sensor",
                         g.TURN_LEFT.text]
    assert g.SLOWER.text not in said  # 30 degrees/s
    assert said[-1].startswith(g.DONE.text) and said[-1].endswith("coverage complete)")
    assert notes[-1] == "seen: front, left, back, right, head, arms, legs (7 of 7 regions)"
    assert 12 <= _frames(out) < _frames(recordings["full"])  # stopped before the end


def test_a_half_turn_leaves_a_side_unseen_and_runs_to_the_end(recordings):
    out, said, notes = _live(recordings["half"])
    assert said[-1].endswith("end of the stream)") and g.TURN_LEFT.text in said
    seen = notes[-1].split(": ")[1].split(" (")[0].split(", ")
    assert {"right", "head", "arms", "legs"} <= set(seen) and "left" not in seen
    assert _frames(out) == _frames(recordings["half"])


def test_feet_cut_off_and_two_people_get_their_instruction(recordings):
    _, said, _ = _live(recordings["feet"])
    assert g.FEET_CUT.text in said and g.TURN_LEFT.text not in said
    _, said, _ = _live(recordings["two"])
    assert g.ONE_PERSON.text in said and g.TURN_LEFT.text not in said


def test_the_limit_ends_a_capture_that_never_completes(recordings):
    out, said, _ = _live(recordings["full"], duration_s=1.0)
    assert said[-1].endswith("1 s limit)") and _frames(out) == 3  # 0, 500, 1000 ms


def test_the_operator_stops_the_capture_and_the_recording_is_kept(recordings):
    controls = Controls()
    out, said, _ = _live(recordings["full"], controls, on_say=lambda text: text ==
                         g.TURN_LEFT.text and controls.request(STOP))
    assert STOPPED in said and said[-1].endswith("stopped)")
    assert _frames(out) == 1


def test_the_operator_restarts_and_the_recording_starts_again(recordings):
    controls, asked = Controls(), []

    def restart_once(text):
        if text == g.TURN_LEFT.text and not asked:
            asked.append(text)
            controls.request(RESTART)

    out, said, notes = _live(recordings["full"], controls, on_say=restart_once)
    assert said.count(RESTARTING) == 1 and said.count(g.TURN_LEFT.text) == 2
    assert said[-1].endswith("coverage complete)")
    assert _frames(out) >= 12  # recorded anew, from the frame after the restart
    with pytest.raises(ValueError, match="unknown action"):
        controls.request("pause")


def test_a_stop_before_the_first_frame_says_so(recordings, tmp_path):
    from delta_capture.errors import CaptureError

    controls = Controls()
    controls.request(STOP)
    t = FakeTime()
    with pytest.raises(CaptureError, match="stopped before its first frame"):
        capture(ReplayDevice(recordings["half"], clock=t.clock, sleep=t.sleep),
                tmp_path / "out", CaptureSettings(step_out_s=0, countdown_s=0,
                                                  guidance="live"),
                say=lambda _: None, sleep=t.sleep, controls=controls)
