"""Shared by the service benchmarks: a real ``delta serve`` in a temporary data folder."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

REPO = Path(__file__).resolve().parents[1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Gateway:
    """``delta serve --no-worker [--workers N]`` on a free port with its state in ``folder``."""

    def __init__(self, folder: Path, workers: int = 1, **settings: str):
        self.env = {**os.environ, "DELTA_ENV": "test", "DELTA_SECRET_KEY": "bench-secret",
                    "DELTA_DATA_DIR": str(folder), **settings}
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.log = (folder / "serve.log")
        folder.mkdir(parents=True, exist_ok=True)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "delta_cli", "serve", "--no-worker", "--port",
             str(self.port), "--workers", str(workers)], env=self.env, cwd=REPO,
            stdout=self.log.open("w"), stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(self.base + "/healthz").status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.2)
        raise TimeoutError(f"gateway did not start: {self.log.read_text()[-2000:]}")

    def key(self, scope: str) -> str:
        out = subprocess.run([sys.executable, "-m", "delta_cli", "keys", "create", "bench",
                              "--scope", scope], env=self.env, cwd=REPO, check=True,
                             capture_output=True, text=True)
        return out.stdout.split()[0]

    def stop(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(10)
