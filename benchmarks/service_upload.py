"""Upload throughput of a 200 MB recording over loopback (tus with tuspy, and one plain PUT),
and the gateway's resident memory while it streams (it must stay flat, not grow with the file).

    .venv/bin/python benchmarks/service_upload.py [--mb 200] [--chunk-mb 8]
"""

from __future__ import annotations

import argparse
import os
import tarfile
import tempfile
import threading
import time
from pathlib import Path

import httpx
import psutil
from service_common import Gateway
from tusclient import client as tus


def make_archive(path: Path, mb: int) -> Path:
    """A ``.tar`` holding ``mb`` MiB of random bytes (random: nothing compresses it)."""
    payload = path.with_suffix(".bin")
    with payload.open("wb") as f:
        for _ in range(mb):
            f.write(os.urandom(1 << 20))
    with tarfile.open(path, "w") as tf:
        tf.add(payload, arcname="frames/blob.bin")
    payload.unlink()
    return path


class PeakRss(threading.Thread):
    def __init__(self, pid: int):
        super().__init__(daemon=True)
        self.proc, self.peak, self.stop = psutil.Process(pid), 0, threading.Event()

    def run(self) -> None:
        while not self.stop.is_set():
            self.peak = max(self.peak, self.proc.memory_info().rss)
            time.sleep(0.05)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mb", type=int, default=200)
    ap.add_argument("--chunk-mb", type=int, default=8)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="delta-bench-") as tmp:
        archive = make_archive(Path(tmp) / "recording.tar", args.mb)
        size = archive.stat().st_size
        gw = Gateway(Path(tmp) / "data", DELTA_RATE_LIMIT_PER_S="1000")
        try:
            key = gw.key("upload")
            h = {"X-API-Key": key}
            rss0 = psutil.Process(gw.proc.pid).memory_info().rss
            for method in ("tus", "put"):
                sid = httpx.post(gw.base + "/v1/sessions", json={}, headers=h).json()["id"]
                watch = PeakRss(gw.proc.pid)
                watch.start()
                t0 = time.perf_counter()
                if method == "tus":
                    tus.TusClient(gw.base + "/v1/uploads/", headers=h).uploader(
                        file_path=str(archive), chunk_size=args.chunk_mb << 20,
                        metadata={"session_id": sid}, upload_checksum=True).upload()
                else:
                    with archive.open("rb") as f:
                        r = httpx.put(f"{gw.base}/v1/sessions/{sid}/recording", content=f,
                                      headers={**h, "Content-Length": str(size)}, timeout=600)
                    r.raise_for_status()
                dt = time.perf_counter() - t0
                watch.stop.set()
                watch.join()
                state = httpx.get(f"{gw.base}/v1/sessions/{sid}", headers=h).json()
                assert state["recording_bytes"] == size, state
                label = (f"tus, {args.chunk_mb} MiB chunks, sha1" if method == "tus"
                         else "plain PUT")
                print(f"{label:28s} {size / 2**20:7.1f} MiB in {dt:6.2f} s = "
                      f"{size / 2**20 / dt:7.1f} MiB/s; gateway RSS {rss0 / 2**20:.0f} MiB at "
                      f"rest, peak {watch.peak / 2**20:.0f} MiB", flush=True)
        finally:
            gw.stop()


if __name__ == "__main__":
    main()
