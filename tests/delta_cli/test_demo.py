"""``delta serve --demo``: a synthetic recording goes through the real service."""

import importlib.util
import os
import signal
import subprocess
import sys
import time

import pytest

from tests.conftest import free_port

pytestmark = [pytest.mark.integration, pytest.mark.slow]
HAS_PIPELINE = importlib.util.find_spec("delta_core.pipeline") is not None


def test_demo_reports_the_outcome_of_its_job(service_env, tmp_path):
    log, port = tmp_path / "serve.log", free_port()
    proc = subprocess.Popen([sys.executable, "-m", "delta_cli", "serve", "--demo", "--port",
                             str(port)], env=service_env, stdout=log.open("w"),
                            stderr=subprocess.STDOUT, start_new_session=True)
    try:
        # with the pipeline, until a worker runs the job (the end to end tests see it finish)
        goal = ": stage1 running" if HAS_PIPELINE else "pipeline is not available"
        deadline = time.monotonic() + 300
        while goal not in log.read_text():
            text = log.read_text()
            assert "demo: failed" not in text, text[-3000:]
            assert proc.poll() is None and time.monotonic() < deadline, text[-3000:]
            time.sleep(1)
        assert "demo: uploaded session" in log.read_text()
    finally:  # the worker is busy with the demo's job: stop the whole group
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(30)
