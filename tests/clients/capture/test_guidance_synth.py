"""The guidance and the checks on the project's own synthetic recordings (``delta synth``:
the body model rendered with the Kinect v2's noise), made once per session: a turn in 45
degree steps passes, the head cut off and two people in the room are said and warned about."""

from __future__ import annotations

import pytest
from delta_capture import guidance as g
from delta_capture.checks import check_recording
from delta_capture.devices.replay import ReplayDevice
from delta_capture.kiosk import CaptureSettings, capture

from tests.clients.capture.test_kiosk import FakeTime

pytestmark = [pytest.mark.unit, pytest.mark.slow]

#: name -> the synthetic scene: 8 frames of a turn, 3 of the others (the checks then also
#: refuse too few frames).
SCENES = {"turn": {"frames": 8}, "cut-off": {"frames": 3, "cut_off": True},
          "two": {"frames": 3, "people": 2}}


@pytest.fixture(scope="session")
def synth(tmp_path_factory, female_model):
    """The scenes as ``delta synth --motion static8 --color-size 192x108`` writes them (in
    this process: the model is loaded once)."""
    from delta_core.synth.generate import SynthSpec, generate

    root = tmp_path_factory.mktemp("synth-guidance")
    return {name: generate(root / name, SynthSpec(motion="static8", color_size=(192, 108),
                                                  **fields), female_model)
            for name, fields in SCENES.items()}


def _said(folder):
    t = FakeTime()
    said = []
    capture(ReplayDevice(folder, clock=t.clock, sleep=t.sleep), folder.parent /
            f"{folder.name}-out", CaptureSettings(step_out_s=0, countdown_s=0, guidance="live"),
            say=said.append, sleep=t.sleep, note=lambda _: None)
    return said


def test_a_turn_of_the_body_model_is_followed_all_the_way_round(synth):
    report = check_recording(synth["turn"])
    assert report.findings == ()
    assert all(report.coverage.count(side) >= 1 for side in ("front", "left", "back", "right"))
    assert 300 <= report.coverage.yaw_deg <= 330  # 315 degrees after 7 steps of 45
    assert g.TURN_LEFT.text in _said(synth["turn"])


def test_the_head_cut_off_is_said_and_warned_about(synth):
    assert g.HEAD_CUT.text in _said(synth["cut-off"])
    lines = check_recording(synth["cut-off"]).lines()
    assert any("cut off at the top (the head)" in line for line in lines)


def test_two_people_are_asked_to_be_one(synth):
    assert g.ONE_PERSON.text in _said(synth["two"])
    assert "warn: other people in view in 3 of 3 frames" in check_recording(synth["two"]).lines()
