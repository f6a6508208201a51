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


@pytest.mark.slow
def test_serve_workers_runs_that_many_gateway_processes(delta_env, tmp_path):
    port, log = free_port(), tmp_path / "serve.log"
    proc = subprocess.Popen([sys.executable, "-m", "delta_cli", "serve", "--no-worker",
                             "--workers", "2", "--port", str(port)],
                            env=delta_env, stdout=log.open("w"), stderr=subprocess.STDOUT)
    try:
        wait_http(f"http://127.0.0.1:{port}/healthz", proc=proc)
        gateways = [c for c in psutil.Process(proc.pid).children()
                    if "multiprocessing" in " ".join(c.cmdline())
                    and "resource_tracker" not in " ".join(c.cmdline())]
        assert len(gateways) == 2
        for _ in range(20):
            wait_http(f"http://127.0.0.1:{port}/healthz", proc=proc)
        proc.send_signal(signal.SIGTERM)
        proc.wait(30)
        gone, alive = psutil.wait_procs(gateways, timeout=20)
        assert not alive, "a gateway process outlived delta serve"
        assert "GET /healthz" in log.read_text()  # each process logs like the parent
    finally:
        if proc.poll() is None:
            proc.kill()


def test_serve_refuses_fewer_than_one_worker(delta_env):
    out = subprocess.run([sys.executable, "-m", "delta_cli", "serve", "--workers", "0"],
                         env=delta_env, capture_output=True, text=True, timeout=60)
    assert out.returncode != 0 and "--workers must be at least 1" in out.stderr
    assert "Traceback" not in out.stderr
