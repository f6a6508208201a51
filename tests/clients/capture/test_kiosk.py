"""The replay device and the kiosk flow: paced playback, guided prompts, the written
recording."""

import numpy as np
import pytest
from delta_capture import protocol
from delta_capture.devices import open_device
from delta_capture.devices.replay import ReplayDevice
from delta_capture.errors import DeviceError
from delta_capture.kiosk import CaptureSettings, capture

from tests.services.conftest import write_recording

pytestmark = pytest.mark.unit


class FakeTime:
    def __init__(self):
        self.now, self.sleeps = 100.0, []

    def clock(self):
        return self.now

    def sleep(self, s):
        self.sleeps.append(s)
        self.now += s


def test_replay_plays_frames_when_due_with_the_recordings_calibration(tmp_path):
    folder = write_recording(tmp_path / "rec", frames=4)
    t = FakeTime()
    dev = ReplayDevice(folder, clock=t.clock, sleep=t.sleep)
    c = dev.info.calibration
    assert (dev.info.kind, dev.info.fps, c.depth_size, c.depth_unit_m) == ("synthetic", 30.0,
                                                                          (64, 48), 0.001)
    assert c.translation_m == (0.052, 0.0, 0.0) and dev.subject_sex == "female"
    got = list(dev.frames())
    assert [f.t_ms for f in got] == pytest.approx([0.0, 33.3, 66.6, 99.9])
    assert t.sleeps == pytest.approx([0.0333, 0.0333, 0.0333])
    assert got[1].depth.dtype == np.uint16 and got[1].depth.max() == 2000
    assert dev.background().depth.min() == 2000


def test_kiosk_capture_guides_and_stops_at_the_duration(tmp_path):
    from delta_core.io.recording import open_recording, validate_recording

    folder = write_recording(tmp_path / "rec", frames=40)  # 1.3 s at 30 fps
    t = FakeTime()
    dev = ReplayDevice(folder, clock=t.clock, sleep=t.sleep)
    said = []
    out = capture(dev, tmp_path / "out", CaptureSettings(duration_s=1.0, step_out_s=2.0,
                                                         countdown_s=2, sex="male"),
                  say=said.append, sleep=t.sleep)
    with open_recording(out) as rec:
        validate_recording(rec, decode=True)
        assert len(rec) == 31  # frames at 0 .. 999 ms
        assert rec.manifest.subject.sex == "male" and rec.manifest.device.replay_of == "rec"
    prompts = [s for s in said if s in {p.text for p in protocol.PROTOCOL}]
    assert prompts == [p.text for p in protocol.PROTOCOL]
    assert said.index(protocol.STEP_OUT) < said.index("starting in 2") < said.index(prompts[0])
    assert said[-1].startswith(protocol.DONE)


def test_replay_names_what_is_wrong(tmp_path):
    with pytest.raises(DeviceError, match="needs a recording folder"):
        open_device("replay", None)
    with pytest.raises(DeviceError, match="not one"):
        open_device("replay", str(tmp_path / "missing"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(DeviceError, match="no recording.json"):
        open_device("replay", str(tmp_path / "empty"))
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "recording.json").write_text('{"format": "x"}')
    with pytest.raises(DeviceError, match=r"cannot replay .*other: recording\.json: format "
                                          r"'x' is not 'delta-recording'"):
        open_device("replay", str(tmp_path / "other"))
