"""``delta-capture`` as a real process against a real ``delta serve``: a replayed recording
ends as a downloaded GLB; an uploader SIGKILLed half-way resumes without resending; a server
that is down for a while delays the upload and loses nothing."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from delta_client import DeltaClient

from tests.conftest import free_port
from tests.services.conftest import Service, write_recording

pytestmark = pytest.mark.integration

#: No waits, the protocol's timed prompts, and no checks before upload (the recordings
#: here are a box in front of a wall, or three frames: tests/clients/capture/test_checks.py
#: has the checks).
NO_WAITS = ("--step-out", "0", "--countdown", "0", "--guidance", "timed", "--no-checks")


def capture(*args: str, spool: Path, **popen) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "delta_capture", "--spool", str(spool),
                             *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, **popen)


def finish(proc: subprocess.Popen, timeout_s: float = 120) -> tuple[int, str]:
    out, _ = proc.communicate(timeout=timeout_s)
    return proc.returncode, out


def queued(tmp_path: Path, spool: Path, frames: int = 30) -> dict:
    """A 1.3 MB recording replayed into the queue (nothing sent); its entry."""
    rec = write_recording(tmp_path / "rec", frames=frames, size=(128, 96))
    rc, out = finish(capture("--device", "replay", str(rec), "--no-upload", *NO_WAITS,
                             spool=spool))
    assert rc == 0, out
    (entry,) = spool.glob("pending/*/entry.json")
    return json.loads(entry.read_text())


def journal_url(spool: Path, timeout_s: float = 60) -> str:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for journal in spool.glob("pending/*/upload.json"):
            return json.loads(journal.read_text())["url"]
        time.sleep(0.05)
    raise TimeoutError("the uploader made no upload")


def wait_offset(api: DeltaClient, url: str, at_least: int, proc: subprocess.Popen) -> int:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()[0]
        offset = api.upload_offset(url)
        if offset >= at_least:
            return offset
        time.sleep(0.05)
    raise TimeoutError(f"upload not at {at_least} bytes")


def sent_entry(spool: Path) -> dict:
    (entry,) = spool.glob("sent/*/entry.json")
    return json.loads(entry.read_text())


@pytest.fixture()
def service(service_env, tmp_path):
    svc = Service(service_env, tmp_path / "service")
    yield svc
    svc.stop()


@pytest.mark.slow
def test_replay_records_uploads_and_downloads_the_glb(service, female_model, tmp_path):
    rec = tmp_path / "synth"
    subprocess.run([sys.executable, "-m", "delta_cli", "synth", str(rec), "--motion",
                    "static8", "--frames", "3", "--color-size", "480x270"], check=True,
                   timeout=300, capture_output=True)
    service.serve()  # its data folder links this machine's JAX cache (see service_env)
    key = service.key("upload", "read")
    spool, out_dir = tmp_path / "spool", tmp_path / "out"
    rc, out = finish(capture("--device", "replay", str(rec), *NO_WAITS, "--server",
                             service.base, "--api-key", key, "--label", "kiosk e2e", "--wait",
                             "--out", str(out_dir), "--wait-timeout", "600", spool=spool),
                     timeout_s=900)
    assert rc == 0, out + service.logs()
    entry = sent_entry(spool)
    assert f"{service.base}/v1/jobs/{entry['job_id']}" in out
    assert "Stand about 2 metres" in out and "job " in out
    (glb,) = out_dir.glob("avatar-*.glb")
    import pygltflib

    gltf = pygltflib.GLTF2.load_from_bytes(glb.read_bytes())
    assert glb.read_bytes()[:4] == b"glTF" and gltf.meshes and gltf.skins
    assert not list(spool.glob("pending/*"))
    with DeltaClient(service.base, key) as api:  # what the SDK reads of the avatar
        avatar = api.avatar(api.job(entry["job_id"]).avatar_id)
        assert avatar.session_id == entry["session_id"] and "glb" in avatar.downloads
        assert api.measurements(avatar.id) == avatar.measurements
        assert len(api.poses(avatar.id)["frames"]) == 3
        coarse = api.download_avatar(avatar.id, tmp_path / "coarse.glb", lod=2)
        assert 0 < coarse.stat().st_size < glb.stat().st_size


def test_uploader_killed_half_way_resumes_without_resending(service, counting_proxy,
                                                              tmp_path):
    service.serve("--no-worker")
    key = service.key("upload", "read")
    spool = tmp_path / "spool"
    size = queued(tmp_path, spool)["size"]
    slow = capture("--upload-only", "--server", service.base, "--api-key", key,
                   "--chunk-kib", "32", "--limit-rate", str(size // 1024 // 6), spool=spool)
    with DeltaClient(service.base, key) as api:
        url = journal_url(spool)
        wait_offset(api, url, size // 2, slow)
        slow.send_signal(signal.SIGKILL)
        slow.wait(10)
        time.sleep(0.5)  # the gateway notices the cut-off request and discards its chunk
        arrived = api.upload_offset(url)
        assert size // 2 <= arrived < size

        proxy = counting_proxy(service.port)
        rc, out = finish(capture("--upload-only", "--server", proxy.base, "--api-key", key,
                                 spool=spool))
        assert rc == 0, out
        assert f"upload resumed at {arrived} of {size} bytes (sent {size - arrived}" in out
        assert size - arrived <= proxy.sent < size - arrived + 16_384  # + request headers
        entry = sent_entry(spool)
        session = api.session(entry["session_id"])
        assert session.state == "finalised" and session.recording_bytes == size
        assert api.job(entry["job_id"]).state == "queued"


def test_server_down_for_a_while_delays_the_upload_and_loses_nothing(service, tmp_path):
    gateway = service.serve("--no-worker")
    key = service.key("upload", "read")
    spool = tmp_path / "spool"
    size = queued(tmp_path, spool)["size"]
    log = (tmp_path / "uploader.log").open("w")
    proc = subprocess.Popen([sys.executable, "-m", "delta_capture", "--spool", str(spool),
                             "--upload-only", "--server", service.base, "--api-key", key,
                             "--chunk-kib", "32", "--limit-rate", str(size // 1024 // 6),
                             "--give-up-after", "120"], stdout=log, stderr=subprocess.STDOUT)
    with DeltaClient(service.base, key) as api:
        wait_offset(api, journal_url(spool), size // 3, proc)
    service.kill(gateway)
    deadline = time.monotonic() + 60
    text = ""
    while text.count("trying again") < 2:
        assert time.monotonic() < deadline and proc.poll() is None, text
        time.sleep(0.2)
        text = (tmp_path / "uploader.log").read_text()
    assert "unreachable" in text
    service.serve("--no-worker")
    assert proc.wait(120) == 0, (tmp_path / "uploader.log").read_text()
    entry = sent_entry(spool)
    with DeltaClient(service.base, key) as api:
        session = api.session(entry["session_id"])
        assert session.state == "finalised" and session.recording_bytes == size
        assert api.job(entry["job_id"]).state == "queued"


def test_unreachable_server_keeps_the_recording_queued(tmp_path):
    spool = tmp_path / "spool"
    queued(tmp_path, spool, frames=2)
    port = free_port()
    rc, out = finish(capture("--upload-only", "--server", f"http://127.0.0.1:{port}",
                             "--api-key", "dk_x", "--give-up-after", "1", spool=spool))
    assert rc == 75, out
    assert "stay queued" in out and "trying again" in out
    assert len(list(spool.glob("pending/*/recording.tar"))) == 1
    with pytest.raises(httpx.ConnectError):
        httpx.get(f"http://127.0.0.1:{port}/healthz")
