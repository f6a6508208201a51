"""Recordings like real captures, through the real service (gateway + embedded worker): a
depth-only recording without a background shot (format 1.1) gives an untextured avatar whose
resource says so, and the recordings refused before any fitting fail their job with the
reason a person reads (the child-sized body: ``test_refusals.py``)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from tests.services.conftest import Service
from tests.services.test_end_to_end import kiosk, wait_job

pytestmark = [pytest.mark.integration, pytest.mark.slow]
SMALL = ("--motion", "static8", "--frames", "2", "--color-size", "192x108")


def _synth(tmp_path: Path, name: str, *scene: str) -> Path:
    archive = tmp_path / f"{name}.tar.zst"
    subprocess.run([sys.executable, "-m", "delta_cli", "synth", *SMALL, *scene, str(archive)],
                   check=True, timeout=600)
    return archive


def test_a_depth_only_recording_without_a_shot_succeeds_untextured(service_env, tmp_path):
    """``--background none --no-color`` through stages 1-3 and the export: the job succeeds,
    stage 1 says the person was found by planes and clusters, stage 2 made no texture, and the
    avatar resource says ``textured: false`` with the warnings."""
    archive = _synth(tmp_path, "bare", "--background", "none", "--no-color")
    svc = Service({**service_env, "DELTA_UNTIL_STAGE": "stage3"}, tmp_path / "svc")
    try:
        svc.serve()
        read = svc.key("read")
        job = wait_job(svc.base, read, kiosk(svc, archive), timeout_s=1500)
        assert job["state"] == "succeeded", (job, svc.logs())
        stage1, stage2 = job["stages"]["stage1"]["stats"], job["stages"]["stage2"]["stats"]
        assert stage1["person"]["method"] == "planes and clusters"
        assert stage1["person"]["background"]["reason"] == "there is no background shot"
        assert stage2["textured"] is False and job["stages"]["stage3"]["state"] == "done"
        avatar = httpx.get(f"{svc.base}/v1/avatars/{job['avatar_id']}",
                           headers={"X-API-Key": read}).json()
        assert avatar["stage"] == "stage3" and avatar["textured"] is False
        assert any("the avatar is untextured" in w for w in avatar["warnings"])
        assert any("found by planes and clusters" in w for w in avatar["warnings"])
    finally:
        svc.stop()


def test_recordings_refused_before_fitting_fail_their_jobs_with_the_reason(service_env,
                                                                         tmp_path):
    """Two people equally near the centre and non-square depth pixels: each job fails in
    stage 1 with its reason, no avatar."""
    cases = {"ambiguous": (("--people", "2", "--ambiguous"),
                           "which one is the subject is unclear"),
             "nonsquare": (("--intrinsics", "nonsquare"),
                           "stage1: refused: the depth camera's intrinsics are implausible: "
                           "non-square pixels: fx/fy = 1.47")}
    archives = {name: _synth(tmp_path, name, *scene) for name, (scene, _) in cases.items()}
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()
        read = svc.key("read")
        jobs = {name: kiosk(svc, archive) for name, archive in archives.items()}
        for name, job_id in jobs.items():
            job = wait_job(svc.base, read, job_id)
            assert job["state"] == "failed", (name, job, svc.logs())
            assert job["stages"]["stage1"]["state"] == "failed"
            assert cases[name][1] in job["error"] and "internal error" not in job["error"]
            assert job.get("avatar_id") is None
    finally:
        svc.stop()
