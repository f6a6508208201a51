"""``delta serve --demo``: a synthetic recording goes through the real service."""

import importlib.util
import subprocess
import sys
import time

import pytest

from tests.conftest import free_port

pytestmark = [pytest.mark.integration, pytest.mark.slow]
HAS_PIPELINE = importlib.util.find_spec("delta_core.pipeline") is not None


def test_demo_reports_the_outcome_of_its_job(service_env, tmp_path):
    log = tmp_path / "serve.log"
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "delta_core", "serve", "--demo", "--port",
                             str(port)], env=service_env, stdout=log.open("w"),
                            stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + (1800 if HAS_PIPELINE else 300)
        while "demo: avatar ready" not in log.read_text() and " failed" not in log.read_text():
            assert proc.poll() is None and time.monotonic() < deadline, log.read_text()[-3000:]
            time.sleep(1)
        text = log.read_text()
        assert "demo: uploaded session" in text
        if HAS_PIPELINE:
            assert f"http://127.0.0.1:{port}/v1/avatars/" in text, text[-3000:]
        else:
            assert "pipeline is not available" in text, text[-3000:]
    finally:
        proc.terminate()
        proc.wait(30)
