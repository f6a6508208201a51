"""The kiosk screen over HTTP: the page (figure, buttons, no external assets), the state and
the preview as a replay plays, Stop and Restart reaching the capture."""

from __future__ import annotations

import io
import re

import httpx
import numpy as np
import pytest
from delta_capture.controls import RESTART, STOP, Controls
from delta_capture.devices.replay import ReplayDevice
from delta_capture.guidance import REGIONS, TURN_LEFT
from delta_capture.kiosk import CaptureSettings, capture
from delta_capture.screen import KioskScreen, preview_image
from PIL import Image

from tests.clients.capture.test_kiosk import FakeTime

pytestmark = pytest.mark.unit


@pytest.fixture()
def screen():
    controls = Controls()
    with KioskScreen(controls, port=0, poll_ms=100) as s:
        yield s


def test_the_page_has_the_figure_the_instruction_and_the_buttons_and_nothing_external(screen):
    r = httpx.get(screen.url)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    page = r.text
    regions = set(re.findall(r'data-region="([a-z]+)"', page))
    assert regions == {*REGIONS, "trunk"}
    assert 'id="instruction"' in page and 'id="stop"' in page and 'id="restart"' in page
    assert 'src="preview.png"' in page and "setTimeout(tick, 100)" in page
    assert not re.search(r'(src|href)="(https?:)?//', page)  # no external assets


def test_controls_reach_the_capture_and_bad_requests_are_refused(screen):
    assert httpx.post(screen.url + "control", json={"action": "stop"}).status_code == 202
    r = httpx.post(screen.url + "control", data={"action": "restart"})
    assert r.status_code == 202 and r.json() == {"action": "restart"}
    assert [screen.controls.poll(), screen.controls.poll(), screen.controls.poll()] == \
        [STOP, RESTART, None]
    r = httpx.post(screen.url + "control", json={"action": "pause"})
    assert r.status_code == 400 and "stop, restart" in r.json()["detail"]
    assert httpx.post(screen.url + "control", content=b"{", headers={
        "Content-Type": "application/json"}).status_code == 400
    assert httpx.get(screen.url + "nope").status_code == 404
    assert screen.controls.poll() is None


def test_the_preview_is_the_depth_with_the_person_tinted():
    depth = np.full((8, 8), 2.0, np.float32)
    depth[0, 0] = 0.0
    subject = np.zeros((2, 2), bool)
    subject[1, 1] = True  # strided by 4: pixels 4..7
    image = preview_image(depth, subject, subject_stride=4)
    assert image.shape == (4, 4, 3) and image.dtype == np.uint8
    assert (image[0, 0] == 0).all()  # not measured
    grey, person = image[0, 1], image[3, 3]
    assert grey[0] == grey[1] == grey[2] and person[1] > person[0]


def test_the_page_state_follows_a_replay_until_the_coverage_is_complete(screen, recordings):
    """As the replay plays, the state the page polls changes instruction, its coverage grows
    region by region and its preview image changes."""
    t = FakeTime()
    device = ReplayDevice(recordings["full"], clock=t.clock, sleep=t.sleep)
    polled = []

    def poll(_line):  # what the page would see at each line the subject hears
        state = httpx.get(screen.url + "state").json()
        png = httpx.get(screen.url + "preview.png").content
        polled.append((state, png))

    capture(device, recordings["full"].parent / "screen-out",
            CaptureSettings(duration_s=60, step_out_s=0, countdown_s=0, guidance="live"),
            say=poll, sleep=t.sleep, screen=screen, note=poll)
    states = [s for s, _ in polled]
    codes = [s["instruction"]["code"] for s in states]
    assert codes[0] == "wait" and "step-out" in codes and TURN_LEFT.code in codes
    recording = [s for s in states if s["phase"] == "recording"]
    seen = [sum(share >= 1 for share in s["coverage"].values()) for s in recording]
    assert seen == sorted(seen) and seen[0] < 7 and seen[-1] >= 6
    final = httpx.get(screen.url + "state").json()
    assert final["phase"] == "done" and final["complete"] is True
    assert final["coverage"] == {r: 1.0 for r in REGIONS} and final["frames"] >= 12
    assert final["people"] == 1 and 1.8 < final["distance_m"] < 2.1
    previews = [png for s, png in polled if s["phase"] == "recording"]
    assert len(set(previews)) > 1
    image = Image.open(io.BytesIO(previews[-1]))
    assert image.size == (256, 212)
