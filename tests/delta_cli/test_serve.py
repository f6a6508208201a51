import signal
import subprocess
import sys

import psutil
import pytest

from tests.conftest import free_port, wait_http

pytestmark = pytest.mark.integration


def test_serve_starts_a_worker_and_beat_that_end_with_it(delta_env, tmp_path):
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "delta_cli", "serve", "--port", str(port)],
                            env=delta_env, stdout=(tmp_path / "serve.log").open("w"),
                            stderr=subprocess.STDOUT)
    try:
        wait_http(f"http://127.0.0.1:{port}/healthz", proc=proc)
        children = psutil.Process(proc.pid).children()
        workers = [c for c in children if "worker" in c.cmdline()]
        beats = [c for c in children if "beat" in c.cmdline()]
        assert len(workers) == 1 and len(beats) == 1
        proc.send_signal(signal.SIGTERM)
        proc.wait(20)
        gone, alive = psutil.wait_procs(workers + beats, timeout=20)
        assert not alive, "the embedded worker or beat outlived delta serve"
    finally:
        if proc.poll() is None:
            proc.kill()
