"""A recording the pipeline refuses, through the real service: the job fails in stage 1 and
its error is the reason a person reads, not an internal error."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from tests.services.conftest import Service
from tests.services.test_end_to_end import kiosk, wait_job

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def test_a_child_sized_body_fails_the_job_with_the_reason(service_env, tmp_path: Path):
    """A child-sized body (``delta synth --scale 0.7``): refused by person finding before any
    fitting, the stature named in the job's error."""
    archive = tmp_path / "child.tar.zst"
    subprocess.run([sys.executable, "-m", "delta_cli", "synth", "--motion", "static8",
                    "--frames", "2", "--color-size", "192x108", "--scale", "0.7",
                    str(archive)], check=True, timeout=600)
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()  # gateway + embedded worker
        job = wait_job(svc.base, svc.key("read"), kiosk(svc, archive))
        assert job["state"] == "failed", (job, svc.logs())
        assert job["stages"]["stage1"]["state"] == "failed"
        error = job["error"]
        assert error.startswith("stage1: refused: the person measures 1."), error
        assert "outside the supported adult range 1.40-2.10 m" in error
        assert "internal error" not in error
        listed = httpx.get(f"{svc.base}/v1/jobs/{job['id']}",
                           headers={"X-API-Key": svc.key("read")}).json()
        assert listed["error"] == error and listed.get("avatar_id") is None
    finally:
        svc.stop()
