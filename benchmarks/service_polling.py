"""Latency of job-status polling (``GET /v1/jobs/{id}``) with many concurrent pollers, each
polling one of ``--jobs`` real queued jobs every ``--interval`` seconds like a dashboard.

Target on the 2-core development machine: p99 < 50 ms with 200 pollers. With
``--conditional`` each poller sends the ETag of its last answer as If-None-Match, as a dashboard
should, and an unchanged job answers 304 without a body. The gateway's settings come from the
environment: ``DELTA_DATABASE_URL`` and ``DELTA_BROKER_URL`` for PostgreSQL and Redis;
``--workers`` is ``delta serve --workers``. The CPU per request is the gateway's processes'
CPU time over the requests answered, which other load on the machine hardly changes.

    .venv/bin/python benchmarks/service_polling.py [--pollers 200] [--interval 1] [--seconds 20]
        [--jobs 20] [--conditional] [--workers 1]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import statistics
import tempfile
import time
from collections import Counter
from pathlib import Path
from urllib.parse import urlparse

import httpx
import psutil
from service_common import Gateway


def queued_jobs(gw: Gateway, key: str, n: int) -> list[str]:
    """Real queued jobs: sessions with a tiny recording, finalised (no worker runs them)."""
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from delta_core.io.recording import pack_recording
    from tests.services.conftest import write_recording

    folder = Path(tempfile.mkdtemp(prefix="delta-bench-rec-"))
    archive = pack_recording(write_recording(folder / "rec"), folder / "rec.tar")
    h = {"X-API-Key": key}
    ids = []
    for _ in range(n):
        sid = httpx.post(gw.base + "/v1/sessions", json={}, headers=h).json()["id"]
        httpx.put(f"{gw.base}/v1/sessions/{sid}/recording", content=archive.read_bytes(),
                  headers=h).raise_for_status()
        r = httpx.post(f"{gw.base}/v1/sessions/{sid}/finalise", headers=h, timeout=60)
        r.raise_for_status()
        ids.append(r.json()["id"])
    return ids


class Poller:
    """One keep-alive HTTP/1.1 connection speaking just enough HTTP for GET: a light client,
    so that the figures measure the gateway rather than the client's own CPU."""

    def __init__(self, host: str, port: int, path: str, key: str, conditional: bool = False):
        self.addr, self.request = (host, port), (
            f"GET {path} HTTP/1.1\r\nHost: {host}\r\nX-API-Key: {key}\r\n").encode()
        self.conditional, self.etag = conditional, b""

    async def open(self) -> None:
        self.reader, self.writer = await asyncio.open_connection(*self.addr)

    async def get(self) -> int:
        match = b"If-None-Match: " + self.etag + b"\r\n" if self.etag else b""
        self.writer.write(self.request + match + b"\r\n")
        head = await self.reader.readuntil(b"\r\n\r\n")
        fields = dict(line.split(b":", 1) for line in head.split(b"\r\n")[1:] if b":" in line)
        fields = {k.strip().lower(): v.strip() for k, v in fields.items()}
        await self.reader.readexactly(int(fields.get(b"content-length", b"0")))
        if self.conditional and b"etag" in fields:
            self.etag = fields[b"etag"]
        return int(head.split(b" ", 2)[1])

    async def run(self, interval: float, until: float, out: list[float],
                  errors: list[int]) -> None:
        await asyncio.sleep(random.uniform(0, interval))  # pollers are not in lockstep
        while time.perf_counter() < until:
            t0 = time.perf_counter()
            code = await self.get()
            out.append(time.perf_counter() - t0)
            if code not in (200, 304):
                errors.append(code)
            await asyncio.sleep(interval)


async def run(base: str, key: str, job_ids: list[str], pollers: int, interval: float,
              seconds: float, server: psutil.Process, conditional: bool = False,
              workers: int = 1) -> None:
    url = urlparse(base)
    clients = [Poller(url.hostname, url.port, f"/v1/jobs/{job_ids[i % len(job_ids)]}", key,
                      conditional) for i in range(pollers)]
    for c in clients:  # connect one by one, check each answers
        await c.open()
        assert await c.get() == 200
    lat: list[float] = []
    errors: list[int] = []
    until = time.perf_counter() + seconds
    tree = [server, *server.children(recursive=True)]  # --workers: uvicorn's processes
    cpu0, own0 = _cpu(tree), psutil.Process().cpu_times()
    await asyncio.gather(*(c.run(interval, until, lat, errors) for c in clients))
    cpu1, own1 = _cpu(tree), psutil.Process().cpu_times()
    for c in clients:
        c.writer.close()
    q = statistics.quantiles(lat, n=100)
    server_ms = (cpu1 - cpu0) / len(lat) * 1e3
    client_ms = (own1.user + own1.system - own0.user - own0.system) / len(lat) * 1e3
    kind = "conditional pollers" if conditional else "pollers"
    print(f"{pollers} {kind} every {interval:g} s, {len(lat)} requests in {seconds:.0f} s "
          f"({len(lat) / seconds:.0f}/s), {len(errors)} errors {dict(Counter(errors))}: "
          f"p50 {q[49] * 1e3:.1f} ms, "
          f"p99 {q[98] * 1e3:.1f} ms, max {max(lat) * 1e3:.1f} ms; CPU per request: gateway "
          f"{server_ms:.2f} ms, this client {client_ms:.2f} ms; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {workers} gateway "
          f"process{'es' if workers > 1 else ''}", flush=True)


def _cpu(processes: list[psutil.Process]) -> float:
    """User + system CPU seconds of ``processes`` so far."""
    return sum(t.user + t.system for t in (p.cpu_times() for p in processes))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pollers", type=int, default=200)
    ap.add_argument("--interval", type=float, default=1.0)
    ap.add_argument("--jobs", type=int, default=20)
    ap.add_argument("--seconds", type=float, default=20)
    ap.add_argument("--conditional", action="store_true",
                    help="send If-None-Match with the last ETag (304 when unchanged)")
    ap.add_argument("--workers", type=int, default=1, help="delta serve --workers")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="delta-bench-") as tmp:
        gw = Gateway(Path(tmp) / "data", workers=args.workers, DELTA_RATE_LIMIT_PER_S="100000",
                     DELTA_RATE_LIMIT_BURST="100000")
        try:
            key = gw.key("read")
            job_ids = queued_jobs(gw, gw.key("upload"), args.jobs)
            asyncio.run(run(gw.base, key, job_ids, args.pollers, args.interval, args.seconds,
                            psutil.Process(gw.proc.pid), args.conditional, args.workers))
        finally:
            gw.stop()


if __name__ == "__main__":
    main()
