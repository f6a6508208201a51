"""The checks before upload: each bad recording refused or warned about with its reason, a
good one passing; ``delta-capture`` keeping a refused recording out of the upload queue."""

from __future__ import annotations

import json

import numpy as np
import pytest
from delta_capture import checks
from delta_capture.checks import REFUSE, WARN, CheckReport, Finding, assess, check_recording
from delta_capture.cli import main
from delta_capture.guidance import Body, Coverage, FrameEstimate

from tests.clients.capture import mannequin as mq
from tests.clients.capture.conftest import turn, write_mannequin

pytestmark = pytest.mark.unit


def codes(report_or_findings) -> set[tuple[str, str]]:
    findings = getattr(report_or_findings, "findings", report_or_findings)
    return {(f.level, f.code) for f in findings}


def test_a_full_turn_passes(recordings):
    report = check_recording(recordings["full"])
    assert report.findings == () and not report.blocks()
    assert (report.frames, report.checked) == (25, 25)


def test_a_half_turn_is_warned_about_the_side_never_seen(recordings):
    report = check_recording(recordings["half"])
    assert report.lines() == ["warn: never seen: left"]
    assert report.blocks() and not report.blocks(accept_warnings=True)


def test_a_person_cut_off_in_most_frames_is_warned_about(recordings):
    report = check_recording(recordings["feet"])
    lines = report.lines()
    assert "warn: the person is cut off at the bottom (the feet) in 9 of 9 frames (step back, " \
           "or move to the middle)" in lines
    assert any("cut off at the top (the head)" in line for line in lines)
    assert ("warn", "not-seen") in codes(report) and not report.refusals


def test_other_people_in_view_are_warned_about(recordings):
    report = check_recording(recordings["two"])
    assert report.lines() == ["warn: other people in view in 9 of 9 frames"]


def test_several_people_equally_likely_the_subject_are_refused(tmp_path):
    scenes = [(mq.Person(x_m=-0.7, yaw_deg=y), mq.Person(x_m=0.7)) for y in range(0, 360, 45)]
    report = check_recording(write_mannequin(tmp_path / "twins", scenes))
    assert report.lines() == [
        "refuse: several people about equally near the centre and the sensor in 8 of 8 frames "
        "(only one person, please)"]


def test_too_few_frames_and_nobody_in_view_are_refused(tmp_path):
    report = check_recording(write_mannequin(tmp_path / "empty", [()] * 3))
    assert codes(report) == {(REFUSE, "too-few-frames"), (REFUSE, "no-person")}
    assert "too few frames: 3 (at least 8" in report.lines()[0]
    assert "no person found in 3 of 3 frames" in report.lines()[1]
    assert report.blocks(accept_warnings=True)


def test_most_of_the_body_never_seen_is_refused(tmp_path):
    scenes = [(mq.Person(distance_m=1.3),)] * 8  # facing the sensor, head and feet cut off
    report = check_recording(write_mannequin(tmp_path / "near", scenes))
    assert (REFUSE, "not-seen") in codes(report)
    assert "most of the body was never seen: left, back, right, head, arms, legs" in \
        "\n".join(report.lines())


def test_no_usable_background_shot_is_warned_about(tmp_path):
    scenes = turn(360, 8)
    empty = write_mannequin(tmp_path / "empty-shot", scenes,
                            background=np.zeros(mq.SIZE, np.float32))
    report = check_recording(empty)
    assert report.lines() == ["warn: no usable background shot: it measures 0% of the pixels; "
                              "the person checks were skipped (record the empty scene before "
                              "the person steps in)"]
    occupied = mq.frame(mq.Person(x_m=0.0, distance_m=1.0))  # someone stood in the shot
    report = check_recording(write_mannequin(tmp_path / "occupied", [(mq.Person(x_m=1.0),)] * 8,
                                             background=occupied))
    assert codes(report) == {(WARN, "no-background")}
    assert "the frames see past it in" in report.lines()[0]


def test_a_depth_only_recording_without_a_shot_is_warned_about_and_not_replayed(tmp_path):
    """Format 1.1 (no background shot, no colour): the checks warn and skip the person checks;
    the replay device refuses it with the reason (a capture device gives both)."""
    from delta_capture.devices.replay import ReplayDevice
    from delta_capture.errors import DeviceError
    from delta_recording import RecordingWriter

    from tests.clients.capture.conftest import _head

    head = {k: v for k, v in _head().items() if k not in ("color", "depth_to_color")}
    with RecordingWriter(tmp_path / "bare", head) as rec:
        for i, people in enumerate(turn(360, 8)):
            rec.add_frame(i * 500.0, mq.frame(*people, noise_m=0.004, seed=i))
    report = check_recording(tmp_path / "bare")
    assert codes(report) == {(WARN, "no-background")}
    assert report.lines()[0].startswith("warn: no background shot (format 1.1)")
    with pytest.raises(DeviceError, match="it has no colour"):
        ReplayDevice(tmp_path / "bare")


def test_assess_counts_most_frames_and_the_override_applies_to_warnings_only():
    body = Body(np.ones((2, 2), bool), 4, (0, 0), 2.0, 1.7, 0.5, (0, 1, 0, 1), 0.5)
    cut = FrameEstimate(1, False, body, ("bottom",), "away", 0.0, (2, 2))
    whole = FrameEstimate(1, False, body, (), "away", 0.0, (2, 2))
    seen = Coverage(counts=(3,) * 7)
    assert codes(assess(10, [cut] * 5 + [whole] * 5, seen, None)) == set()  # half: not most
    assert codes(assess(10, [cut] * 6 + [whole] * 4, seen, None)) == {(WARN, "cut-off")}
    report = CheckReport((Finding(WARN, "x", "x"),), 10, 10, seen)
    assert report.blocks() and not report.blocks(accept_warnings=True)
    report = CheckReport((Finding(REFUSE, "y", "y"),), 10, 10, seen)
    assert report.blocks(accept_warnings=True)


def test_at_most_a_few_frames_a_second_are_looked_at(tmp_path, monkeypatch):
    monkeypatch.setattr(checks, "MAX_CHECKED", 4)
    report = check_recording(write_mannequin(tmp_path / "dense", turn(90, 9), step_ms=100.0))
    assert (report.frames, report.checked) == (9, 4)  # 5 per second would be 5


ARGS = ("--no-upload", "--step-out", "0", "--countdown", "0")


def test_delta_capture_keeps_a_refused_recording_out_of_the_queue(tmp_path, capsys):
    half = write_mannequin(tmp_path / "half", turn(180, 9), step_ms=100.0)  # plays in 0.8 s
    spool = tmp_path / "spool"
    rc = main(["--device", "replay", str(half), "--spool", str(spool), *ARGS])
    out, err = capsys.readouterr()
    assert rc == 1 and "warn: never seen: left" in out
    assert "not sent: never seen: left" in err and "--accept-warnings" in err
    assert not list(spool.glob("pending/*"))
    (reason,) = spool.glob("refused/*/reason.txt")
    assert reason.read_text() == "warn: never seen: left\n"
    assert (reason.parent / "recording.tar").stat().st_size > 0

    rc = main(["--device", "replay", str(half), "--spool", str(spool), "--accept-warnings",
               *ARGS])
    out, _ = capsys.readouterr()
    assert rc == 0 and "warn: never seen: left" in out and " queued (" in out
    (entry,) = spool.glob("pending/*/entry.json")
    assert json.loads(entry.read_text())["size"] > 0
