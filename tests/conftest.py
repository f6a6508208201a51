"""Shared test fixtures: free ports, the optional ``../shared`` folder, real server processes."""

from __future__ import annotations

import os
import random
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


_HANDED_OUT: set[int] = set()


def _ephemeral_low() -> int:
    """The lowest port the kernel gives outgoing connections (Linux; 32768 elsewhere)."""
    try:
        return int(Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return 32768


def free_port() -> int:
    """A TCP port nothing listens on, below the kernel's ephemeral range and not handed out
    before in this run. (A port the kernel picked for ``bind(0)`` is ephemeral: between
    closing the probe and a server binding it, any outgoing connection may take it as its
    local port — SeaweedFS once failed to start that way.) Under pytest-xdist each worker
    draws from its own slice of that range, so two workers never race for one port."""
    low, high = 15000, max(_ephemeral_low(), 15001)
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    worker = int(os.environ.get("PYTEST_XDIST_WORKER", "gw0").removeprefix("gw") or 0)
    width = (high - low) // max(workers, 1)
    low, high = low + worker * width, low + (worker + 1) * width
    rng = random.Random()
    for _ in range(1000):
        port = rng.randrange(low, high)
        if port in _HANDED_OUT:
            continue
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
        _HANDED_OUT.add(port)
        return port
    raise RuntimeError(f"no free TCP port in {low}-{high}")


def wait_http(url: str, timeout_s: float = 60.0, proc: subprocess.Popen | None = None) -> None:
    """Poll ``url`` until it answers 200; fail early if ``proc`` exits."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"process exited with {proc.returncode} before {url} answered")
        try:
            if httpx.get(url, timeout=2).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    raise TimeoutError(f"{url} did not answer within {timeout_s} s")


@pytest.fixture(scope="session", autouse=True)
def jax_compilation_cache() -> Path:
    """Compiled solvers are reused across tests and test runs (as ``delta`` itself does)."""
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.settings import CoreSettings

    return enable_compilation_cache(CoreSettings().jax_cache_dir)


def _built_model(sex: str):
    from delta_core.errors import AssetError
    from delta_core.io.model_file import load_model

    try:
        return load_model(sex)
    except AssetError as exc:
        pytest.skip(f"no built model files: {exc}")


@pytest.fixture(scope="session")
def female_model():
    """The built female Delta model; skips when ``delta setup`` has not built it."""
    return _built_model("female")


@pytest.fixture(scope="session")
def male_model():
    """The built male Delta model; skips when ``delta setup`` has not built it."""
    return _built_model("male")


@pytest.fixture(scope="session")
def shared_fixtures() -> Path:
    """``../shared/fixtures``; tests that use it are skipped on a fresh clone without it."""
    path = SHARED / "fixtures"
    if not path.is_dir():
        pytest.skip("../shared/fixtures is absent (fresh clone)")
    return path


@pytest.fixture()
def delta_env(tmp_path: Path) -> dict[str, str]:
    """Environment for a service process whose state lives in ``tmp_path``."""
    env = dict(os.environ)
    env.update(DELTA_ENV="test", DELTA_SECRET_KEY="test-secret-not-default",
               DELTA_DATA_DIR=str(tmp_path / "data"))
    return env


@pytest.fixture()
def delta_serve(delta_env: dict[str, str], tmp_path: Path) -> Iterator[str]:
    """A real ``delta serve`` process on a free port; yields its base URL."""
    port = free_port()
    log = (tmp_path / "serve.log").open("w")
    proc = subprocess.Popen([sys.executable, "-m", "delta_cli", "serve", "--port", str(port)],
                            env=delta_env, stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    try:
        wait_http(base + "/healthz", proc=proc)
        yield base
    finally:
        proc.terminate()
        proc.wait(10)
