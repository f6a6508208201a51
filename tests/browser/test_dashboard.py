"""The dashboard in headless chromium against a real gateway with its embedded worker: sign in
with the keyboard, watch a job reach done without reloading, the viewer draws the avatar and
plays its motion, a GLB downloaded through the page validates, and the page logs no errors.

``DELTA_SCREENSHOTS=DIR`` also saves the screenshots of the README there."""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import pytest

from tests.services.conftest import Service

pytestmark = [pytest.mark.browser, pytest.mark.slow]

CHROMIUM = Path("/usr/bin/chromium")
REPO = Path(__file__).resolve().parents[2]
VALIDATOR = REPO / "tools" / "gltf-validator"
JOB_TIMEOUT_MS = 600_000
BACKGROUND = np.array([0x1D, 0x23, 0x29])  # the viewer's clear colour (web/src/viewer.js)
LAPTOP, TABLET = {"width": 1280, "height": 900}, {"width": 820, "height": 1180}


def _env(folder: Path) -> dict[str, str]:
    """Service processes with state in ``folder``; the model files and JAX's compilation cache
    are linked from this machine's data folder (what ``delta setup`` and earlier runs made), so
    stage 1 needs no minutes of compiling."""
    from delta_core.settings import CoreSettings

    real, data = CoreSettings(), folder / "data"
    data.mkdir(parents=True)
    for name in ("assets", "models", "jax-cache"):
        if (real.data_dir / name).exists():
            (data / name).symlink_to(real.data_dir / name)
    env = dict(os.environ)
    env.update(DELTA_ENV="test", DELTA_SECRET_KEY="test-secret-not-default",
               DELTA_DATA_DIR=str(data), PYTHONUNBUFFERED="1", DELTA_UNTIL_STAGE="stage1")
    env.pop("DELTA_DEBUG", None)
    return env


def _queue(svc: Service, archive: Path) -> str:
    """Upload ``archive`` through the API and queue its job; returns the job id."""
    h = {"X-API-Key": svc.key("upload")}
    sid = httpx.post(svc.base + "/v1/sessions", json={"label": "tiny"}, headers=h).json()["id"]
    r = httpx.put(f"{svc.base}/v1/sessions/{sid}/recording", content=archive.read_bytes(),
                  headers=h, timeout=120)
    assert r.status_code == 200, r.text
    r = httpx.post(f"{svc.base}/v1/sessions/{sid}/finalise", headers=h, timeout=120)
    assert r.status_code == 202, r.text
    return r.json()["id"]


@pytest.fixture(scope="module")
def service(tmp_path_factory) -> Iterator[Service]:
    """The gateway with an embedded worker (SQLite, local folder) and two recordings: a short
    synthetic one (3 frames, 45° apart; ``archive``), uploaded through the dashboard, and a
    tiny one (``tiny``) queued behind it and cancelled before the worker gets to it."""
    from delta_core.io.recording import pack_recording
    from tests.services.conftest import write_recording

    if not CHROMIUM.exists():
        pytest.skip("chromium is not installed (deploy/setup.sh test installs it)")
    folder = tmp_path_factory.mktemp("dashboard")
    env = _env(folder)
    svc = Service(env, folder / "svc")
    svc.archive = folder / "rec.tar.zst"
    subprocess.run([sys.executable, "-m", "delta_cli", "synth", "--motion", "static8",
                    "--frames", "3", "--color-size", "480x270", str(svc.archive)], env=env,
                   check=True, timeout=300, capture_output=True)
    svc.tiny = pack_recording(write_recording(folder / "tiny"), folder / "tiny.tar")
    try:
        svc.serve()
        yield svc
    finally:
        svc.stop()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=[
            "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])
        yield chromium
        chromium.close()


class Page:
    """A page of a fresh browser context and what its console said."""

    def __init__(self, browser, viewport: dict[str, int], downloads: bool = False):
        self.context = browser.new_context(viewport=viewport, accept_downloads=downloads)
        self.page = self.context.new_page()
        self.errors: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error"
                     else None)
        self.page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))


@pytest.fixture(scope="module")
def laptop(browser, service) -> Iterator[Page]:
    """One page for the whole story (signed in once), as a person would use it."""
    page = Page(browser, LAPTOP, downloads=True)
    yield page
    page.context.close()


def canvas_pixels(page) -> np.ndarray:
    from PIL import Image

    png = page.locator("#avatar-canvas").screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def drawn_fraction(pixels: np.ndarray) -> float:
    """Share of the canvas that is not the clear colour."""
    return float((np.abs(pixels - BACKGROUND).sum(-1) > 40).mean())


def shoot(page, name: str) -> None:
    folder = os.environ.get("DELTA_SCREENSHOTS")
    if folder:
        page.screenshot(path=str(Path(folder) / name), full_page=True)


def test_a_wrong_key_is_refused_in_plain_words(browser, service):
    p = Page(browser, TABLET)
    try:
        p.page.goto(service.base + "/")
        p.page.fill("#api-key", "dk_0000_not-a-key")
        p.page.keyboard.press("Enter")
        alert = p.page.locator("#sign-in-error")
        alert.wait_for(state="visible")
        assert "not accepted" in alert.inner_text()
        assert p.page.evaluate("sessionStorage.length") == 0
    finally:
        p.context.close()


def test_sign_in_upload_and_watch_the_job_reach_done(laptop, service):
    page = laptop.page
    page.goto(service.base + "/")
    assert page.url.endswith("/dashboard/")
    page.keyboard.type(service.key("read", "upload"))  # the key field has the focus
    page.keyboard.press("Enter")
    page.locator("#key-name").wait_for()
    assert "read, upload" in page.locator("#key-name").inner_text()
    # an upload key may upload: the job's page follows the new job
    page.locator("summary", has_text="New reconstruction").click()
    page.set_input_files("#recording-file", str(service.archive))
    page.fill("#recording-label", "browser test")
    page.click("#upload")
    page.wait_for_url("**/dashboard/#/jobs/*", timeout=120_000)
    service.job_id = page.url.rsplit("/", 1)[1]
    page.locator("#job-state").wait_for()
    assert page.locator("#job-state").get_attribute("data-state") in ("queued", "running")
    # and cancel: a second job, queued behind the first
    service.spare_id = _queue(service, service.tiny)
    page.locator("text=← All jobs").click()
    job = page.locator(f'.job[data-job="{service.job_id}"]')
    job.wait_for()
    page.locator(f'.job[data-job="{service.spare_id}"] .job-link').click()
    page.locator("#cancel").click()
    page.locator('#job-state[data-state="cancelled"]').wait_for()
    assert page.locator("#retry").is_visible()
    page.locator("text=← All jobs").click()
    page.locator(f'.job[data-job="{service.spare_id}"] .badge[data-state="cancelled"]').wait_for()
    page.evaluate("window.__same_page = true")
    seen: set[str] = set()
    bars, shot = [], False
    deadline = time.monotonic() + JOB_TIMEOUT_MS / 1000
    while time.monotonic() < deadline:
        state = job.locator(".badge").get_attribute("data-state")
        seen.add(state)
        if state == "running" and not bars:
            bars = job.locator(".stage progress").all()
            assert [b.get_attribute("aria-label").split(":")[0] for b in bars] == [
                "Pose and shape", "Export"]
            assert "so far" in job.locator(".job-time").inner_text()
        if bars and not shot and float(bars[0].get_attribute("value")) > 0:
            shot = True
            shoot(page, "dashboard-jobs.png")
        if state in ("succeeded", "failed", "cancelled"):
            break
        page.wait_for_timeout(500)
    assert state == "succeeded", (job.inner_text(), service.logs())
    assert seen & {"queued", "running"}, seen  # it changed under our eyes, live
    assert page.evaluate("window.__same_page") is True  # without a reload
    assert job.locator(".stage progress").evaluate_all("bs => bs.map(b => b.value)") == [100, 100]
    assert "took" in job.locator(".job-time").inner_text()
    assert not laptop.errors, laptop.errors


def _add_texture(service: Service) -> None:
    """Put a texture map in the job's work folder, where stage 2 will leave one (``texture.png``,
    see ``delta_core.pipeline``): exports made from now on carry it. Red and blue stripes."""
    from PIL import Image

    from services.models import DEFAULT_TENANT
    from services.tenants import job_work_prefix

    stripes = np.zeros((256, 256, 3), np.uint8)
    stripes[:, :, 0] = np.where((np.arange(256) // 16) % 2, 230, 20)[None, :]
    stripes[:, :, 2] = 255 - stripes[:, :, 0]
    work = Path(service.env["DELTA_DATA_DIR"]) / "objects" / job_work_prefix(DEFAULT_TENANT,
                                                                            service.job_id)
    assert (work / "stage1.npz").is_file()
    Image.fromarray(stripes).save(work / "texture.png")


def test_the_viewer_draws_the_avatar_and_plays_its_motion(laptop, service):
    page = laptop.page
    _add_texture(service)
    page.locator(f'.job[data-job="{service.job_id}"] .job-link').focus()
    page.keyboard.press("Enter")
    canvas = page.locator("#avatar-canvas[data-ready=true]")
    canvas.wait_for(timeout=120_000)
    page.locator("#measurements").wait_for()
    page.locator("#preview[src]").wait_for()
    first = canvas_pixels(page)
    assert drawn_fraction(first) > 0.03, "the canvas shows no avatar"
    assert page.locator("#frame-label").inner_text() == "1 / 3"
    # the frame scrubber, by keyboard: the last frame is turned 90° from the first
    page.locator("#frame").focus()
    page.keyboard.press("End")
    assert canvas.get_attribute("data-frame") == "2"
    page.wait_for_timeout(200)
    last = canvas_pixels(page)
    assert drawn_fraction(last) > 0.03
    assert np.abs(last - first).sum(-1).astype(bool).mean() > 0.01
    # play: frames advance by themselves; paused, the picture is of the frame shown
    page.locator("#play").click()
    frames = set()
    for _ in range(40):
        frames.add(canvas.get_attribute("data-frame"))
        page.wait_for_timeout(25)
    page.locator("#play").click()
    assert len(frames) >= 2, frames
    assert page.locator("#play").get_attribute("aria-pressed") == "false"
    # the canvas by keyboard: full stop and comma step frames, space plays and pauses
    page.locator("#avatar-canvas").focus()
    for key, step in ((".", 1), (",", -1)):
        before = int(canvas.get_attribute("data-frame"))
        page.keyboard.press(key)
        assert int(canvas.get_attribute("data-frame")) == max(0, min(2, before + step)), key
    page.keyboard.press(" ")
    assert page.locator("#play").get_attribute("aria-pressed") == "true"
    page.keyboard.press(" ")
    assert page.locator("#play").get_attribute("aria-pressed") == "false"
    # the texture toggle: without it the body is white; it has no normal map (stage 3)
    textured = canvas_pixels(page)
    drawn = textured[np.abs(textured - BACKGROUND).sum(-1) > 40]
    red_minus_blue = drawn[:, 0] - drawn[:, 2]
    assert (red_minus_blue > 60).mean() > 0.1 and (red_minus_blue < -60).mean() > 0.1
    page.locator("#toggle-texture").uncheck()
    page.wait_for_timeout(200)
    plain = canvas_pixels(page)
    body = np.abs(plain - BACKGROUND).sum(-1) > 40
    assert np.abs(plain[body] - textured[body]).sum(-1).mean() > 30
    assert np.ptp(plain[body].mean(0)) < 30  # grey: no colour left
    page.locator("#toggle-texture").check()
    # the coverage overlay: the quality estimate's map painted over the body in the texture's
    # layout (green seen well, yellow too little, red never), not the red and blue stripes
    page.locator("#toggle-coverage:not([disabled])").wait_for()
    page.locator("#toggle-coverage").check()
    page.wait_for_timeout(200)
    painted = canvas_pixels(page)
    body = np.abs(painted - BACKGROUND).sum(-1) > 40
    assert np.abs(painted[body] - textured[body]).sum(-1).mean() > 30
    seen = painted[body].astype(int)
    assert ((seen[:, 1] - seen[:, 2]) > 40).mean() > 0.2  # green or yellow, which stripes lack
    page.locator("#toggle-coverage").uncheck()
    page.wait_for_timeout(200)
    assert np.abs(canvas_pixels(page)[body] - textured[body]).sum(-1).mean() < 10
    assert page.locator("#toggle-normal").is_disabled()
    assert "no normal map" in page.locator("#viewer-note").inner_text()
    stats = page.locator('.stage-stats[data-stage="stage1"]').inner_text()
    assert "Frames used" in stats and "Mean residual (mm)" in stats
    shoot(page, "dashboard-job.png")
    assert not laptop.errors, laptop.errors


def test_a_downloaded_glb_validates(laptop, service, tmp_path):
    page = laptop.page
    page.select_option("#dl-format", "glb")
    page.check("#dl-animation")
    with page.expect_download(timeout=300_000) as download:
        page.click("#download")
    path = tmp_path / "avatar.glb"
    download.value.save_as(path)
    assert path.read_bytes()[:4] == b"glTF"
    assert "Downloaded" in page.locator("#download-status").inner_text()
    node = shutil.which("node")
    if node is None or not (VALIDATOR / "node_modules" / "gltf-validator").is_dir():
        pytest.skip("the glTF-Validator is not installed (deploy/setup.sh test installs it)")
    run = subprocess.run([node, str(VALIDATOR / "validate.js"), str(path)],
                         capture_output=True, text=True, timeout=120)
    report = json.loads(run.stdout)[0]
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"][:5]
    assert report["info"]["animationCount"] == 1 and report["info"]["hasSkins"]
    assert not laptop.errors, laptop.errors


def test_a_read_key_on_a_tablet(browser, service):
    p = Page(browser, TABLET)
    try:
        p.page.goto(service.base + "/dashboard/")
        p.page.fill("#api-key", service.key("read"))
        p.page.keyboard.press("Enter")
        p.page.locator(".job").first.wait_for()
        assert p.page.locator("#upload-form").count() == 0
        p.page.goto(f"{service.base}/dashboard/#/jobs/{service.spare_id}")
        p.page.locator('#job-state[data-state="cancelled"]').wait_for()
        assert p.page.locator("#retry, #cancel").count() == 0  # upload actions only for upload
        p.page.goto(f"{service.base}/dashboard/#/jobs/{service.job_id}")
        p.page.locator("#avatar-canvas[data-ready=true]").wait_for(timeout=120_000)
        assert p.page.evaluate("document.documentElement.scrollWidth <= innerWidth")
        box = p.page.locator("#avatar-canvas").bounding_box()
        assert box["width"] > 0.8 * TABLET["width"]  # one column: the viewer spans the page
        assert drawn_fraction(canvas_pixels(p.page)) > 0.03
        assert not p.errors, p.errors
    finally:
        p.context.close()
