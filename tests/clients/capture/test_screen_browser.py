"""The kiosk page in headless chromium while a replay plays: the instruction changes, the
coverage figure fills in region by region, the preview shows, the Stop button reaches the
capture, and the page logs no errors."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest
from delta_capture.controls import STOP, Controls
from delta_capture.devices.replay import ReplayDevice
from delta_capture.kiosk import CaptureSettings, capture
from delta_capture.screen import KioskScreen

from tests.clients.capture.test_kiosk import FakeTime

pytestmark = [pytest.mark.browser, pytest.mark.slow]

CHROMIUM = Path("/usr/bin/chromium")
SEEN = "document.querySelectorAll('#figure .region.seen').length"


class PacedTime(FakeTime):
    """Device time that also lets ``real_s`` of wall time pass per wait (the page's polls
    see the replay play)."""

    def __init__(self, real_s: float):
        super().__init__()
        self.real_s = real_s

    def sleep(self, s):
        super().sleep(s)
        time.sleep(self.real_s)


def test_the_kiosk_page_fills_in_as_the_replay_plays(recordings, tmp_path):
    if not CHROMIUM.exists():
        pytest.skip("chromium is not installed (deploy/setup.sh test installs it)")
    from playwright.sync_api import sync_playwright

    controls = Controls()
    with KioskScreen(controls, poll_ms=50) as screen, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), headless=True)
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        errors: list[str] = []
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(f"uncaught: {e}"))
        page.goto(screen.url)
        page.wait_for_function("document.getElementById('instruction').dataset.code === "
                               "'wait'")
        t = PacedTime(real_s=0.12)
        device = ReplayDevice(recordings["full"], clock=t.clock, sleep=t.sleep)
        run = threading.Thread(target=capture, args=(
            device, tmp_path / "out", CaptureSettings(duration_s=60, step_out_s=0,
                                                      countdown_s=0, guidance="live")),
            kwargs={"say": lambda _: None, "sleep": t.sleep, "screen": screen})
        run.start()
        codes, seen = [], []
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            codes.append(page.evaluate("document.getElementById('instruction').dataset.code"))
            seen.append(page.evaluate(SEEN))
            if codes[-1] == "done":
                break
            time.sleep(0.04)
        run.join(30)
        assert codes[-1] == "done", codes
        assert "turn-left" in codes and codes.index("turn-left") < codes.index("done")
        assert seen == sorted(seen) and seen[0] == 0 and seen[-1] == 10  # arms, legs: 2 each
        assert len(set(seen)) >= 4  # filled in step by step
        assert page.evaluate("document.getElementById('preview').naturalWidth") == 256
        page.click("#stop")
        deadline = time.monotonic() + 5
        while (action := controls.poll()) is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert action == STOP
        assert errors == []
        browser.close()
