"""Fixtures of the service tests: a tiny valid recording built by code, real server processes
(redis-server, SeaweedFS, ``delta serve``, ``delta worker``), and the job database of each
test: SQLite, or with ``DELTA_TEST_DATABASE=postgresql`` a fresh PostgreSQL database
(``tests.conftest.test_database``) that every gateway, worker and seeded job database of the
test uses."""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import TEST_DATABASE, free_port, wait_http


def write_recording(folder: Path, frames: int = 2, size: tuple[int, int] = (64, 48)) -> Path:
    """A small valid recording folder: a flat wall at 2 m with a box in front, ``frames`` long."""
    from delta_core.io.recording import RecordingWriter

    w, h = size
    intr = {"fx": 60.0, "fy": 60.0, "cx": (w - 1) / 2, "cy": (h - 1) / 2,
            "k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0}
    head = {"format": "delta-recording", "version": 1,
            "device": {"kind": "synthetic"}, "subject": {"sex": "female"}, "fps": 30.0,
            "depth": {"width": w, "height": h, "unit_m": 0.001, "intrinsics": intr},
            "color": {"width": w, "height": h, "intrinsics": intr},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.052, 0, 0]}}
    rng = np.random.default_rng(0)
    wall = np.full((h, w), 2.0)
    with RecordingWriter(folder, head, color_suffix=".png") as rec:
        rec.add_background(wall, rng.integers(0, 255, (h, w, 3), dtype=np.uint8))
        for i in range(frames):
            depth = wall.copy()
            depth[h // 4: 3 * h // 4, w // 4 + i: w // 2 + i] = 1.5
            rec.add_frame(i * 33.3, depth, rng.integers(0, 255, (h, w, 3), dtype=np.uint8))
    return folder


def job_database(url: str, **session_fields):
    """A session factory over the database at ``url`` (upgraded to the models' schema) holding
    tenant t1 and its finalised session s1. Under ``DELTA_TEST_DATABASE=postgresql`` a SQLite
    ``url`` stands for the test's database: its PostgreSQL one."""
    from services.db import init_db, make_engine, session_factory, transaction, upgrade
    from services.models import ScanSession, Tenant

    if TEST_DATABASE == "postgresql" and url.startswith("sqlite"):
        url = os.environ["DELTA_DATABASE_URL"]  # tests.conftest._job_database_dimension
    engine = make_engine(url)
    if engine.dialect.name != "sqlite":
        upgrade(engine)  # `delta db upgrade`
    init_db(engine)
    factory = session_factory(engine)
    with transaction(factory) as s:
        s.add(Tenant(id="t1", name="t1"))
        s.flush()
        s.add(ScanSession(id="s1", state="finalised", recording_key="r.tar", tenant_id="t1",
                          **session_fields))
    return factory


@pytest.fixture()
def recording_tar(tmp_path: Path) -> Path:
    """A valid ``.tar`` recording archive."""
    from delta_core.io.recording import pack_recording

    return pack_recording(write_recording(tmp_path / "rec"), tmp_path / "recording.tar")


# --- real server processes -----------------------------------------------------------------

REPO = Path(__file__).resolve().parents[2]
WEED = Path(sys.executable).parent / "weed"


def _stop(proc: subprocess.Popen, grace_s: float = 10) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(grace_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(10)


def _wait(check, timeout_s: float, what: str, proc: subprocess.Popen | None = None) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"{what} exited with {proc.returncode}")
        try:
            if check():
                return
        except Exception:  # not up yet
            pass
        time.sleep(0.2)
    raise TimeoutError(f"{what} not ready within {timeout_s} s")


class RedisServer:
    """A real ``redis-server`` on a free port, data in a temporary folder; can be restarted."""

    def __init__(self, folder: Path):
        self.folder, self.port = folder, free_port()
        self.url = f"redis://127.0.0.1:{self.port}/0"
        self.proc: subprocess.Popen | None = None

    def start(self) -> None:
        import redis

        self.folder.mkdir(parents=True, exist_ok=True)
        self.proc = subprocess.Popen(
            ["redis-server", "--port", str(self.port), "--bind", "127.0.0.1", "--dir",
             str(self.folder), "--appendonly", "yes", "--save", ""],
            stdout=(self.folder / "redis.log").open("a"), stderr=subprocess.STDOUT)
        _wait(lambda: redis.Redis.from_url(self.url).ping(), 20, "redis-server", self.proc)

    def stop(self) -> None:
        if self.proc is not None:
            _stop(self.proc)


@pytest.fixture()
def redis_server(tmp_path: Path) -> Iterator[RedisServer]:
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (deploy/setup.sh test installs it)")
    server = RedisServer(tmp_path / "redis")
    server.start()
    yield server
    server.stop()


@dataclass(frozen=True)
class S3Server:
    endpoint: str
    access_key: str
    secret_key: str
    bucket: str


class SeaweedFS:
    """A real SeaweedFS (master, volume, filer, S3 gateway) on free ports, data in ``folder``;
    can be stopped (SIGKILL, as a crash or a lost node) and started again on the same ports
    and data."""

    access_key, secret_key, bucket = "delta-test", "delta-test-secret", "delta"

    def __init__(self, folder: Path):
        self.folder = folder
        (folder / "data").mkdir(parents=True)
        (folder / "s3.json").write_text(json.dumps({"identities": [{
            "name": "delta", "actions": ["Admin", "Read", "Write", "List", "Tagging"],
            "credentials": [{"accessKey": self.access_key, "secretKey": self.secret_key}]}]}))
        ports = {f: free_port() for f in ("master", "volume", "filer", "s3")}
        self.args = [str(WEED), "server", f"-dir={folder / 'data'}", "-ip=127.0.0.1",
                     "-ip.bind=127.0.0.1", "-s3", f"-s3.config={folder / 's3.json'}",
                     "-volume.max=8", "-master.volumeSizeLimitMB=256",
                     f"-s3.port.iceberg={free_port()}", f"-s3.port.lance={free_port()}"]
        for name, port in ports.items():
            self.args += [f"-{name}.port={port}", f"-{name}.port.grpc={free_port()}"]
        # a key for server-side encryption (SSE-S3), so that DELTA_S3_SSE=AES256 can be tested
        self.sse = {"WEED_S3_SSE_KEY": secrets.token_hex(32)}
        self.endpoint = f"http://127.0.0.1:{ports['s3']}"
        self.proc: subprocess.Popen | None = None

    def client(self):
        import boto3

        return boto3.client("s3", endpoint_url=self.endpoint, aws_access_key_id=self.access_key,
                            aws_secret_access_key=self.secret_key, region_name="us-east-1")

    def start(self) -> None:
        self.proc = subprocess.Popen(self.args, stdout=(self.folder / "weed.log").open("a"),
                                     stderr=subprocess.STDOUT, env={**os.environ, **self.sse})
        client = self.client()

        def bucket_ready() -> bool:
            with contextlib.suppress(client.exceptions.BucketAlreadyOwnedByYou,
                                     client.exceptions.BucketAlreadyExists):
                client.create_bucket(Bucket=self.bucket)  # made by an earlier start
            client.put_object(Bucket=self.bucket, Key="probe", Body=b"ok")
            client.delete_object(Bucket=self.bucket, Key="probe")
            return True

        _wait(bucket_ready, 90, "SeaweedFS S3", self.proc)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGKILL)
            self.proc.wait(10)

    def env(self) -> dict[str, str]:
        """The settings that point a gateway or worker at this store."""
        return {"DELTA_STORAGE_URL": f"s3://{self.bucket}/delta",
                "DELTA_S3_ENDPOINT_URL": self.endpoint, "DELTA_S3_ACCESS_KEY": self.access_key,
                "DELTA_S3_SECRET_KEY": self.secret_key}

    def objects(self) -> list[str]:
        """Every object's key in the bucket."""
        pages = self.client().get_paginator("list_objects_v2").paginate(Bucket=self.bucket)
        return [o["Key"] for page in pages for o in page.get("Contents", [])]


@pytest.fixture()
def seaweedfs(tmp_path: Path) -> Iterator[S3Server]:
    """A real SeaweedFS (see ``SeaweedFS``) for one test."""
    server = SeaweedFS(tmp_path / "seaweedfs")
    try:
        server.start()
        yield S3Server(server.endpoint, server.access_key, server.secret_key, server.bucket)
    finally:
        server.stop()


class Service:
    """``delta serve`` (and optionally separate ``delta worker`` processes) on one environment."""

    def __init__(self, env: dict[str, str], folder: Path):
        self.env, self.folder = env, folder
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.procs: list[subprocess.Popen] = []
        folder.mkdir(parents=True, exist_ok=True)

    def cli(self, *args: str) -> str:
        out = subprocess.run([sys.executable, "-m", "delta_cli", *args], env=self.env,
                             capture_output=True, text=True, timeout=60, check=True, cwd=REPO)
        return out.stdout

    def key(self, *scopes: str) -> str:
        args = [a for s in scopes for a in ("--scope", s)]
        return self.cli("keys", "create", "test", *args).split()[0]

    def _spawn(self, name: str, *args: str) -> subprocess.Popen:
        log = (self.folder / f"{name}.log").open("a")
        proc = subprocess.Popen([sys.executable, "-m", "delta_cli", *args], env=self.env,
                                stdout=log, stderr=subprocess.STDOUT, cwd=REPO,
                                start_new_session=True)
        self.procs.append(proc)
        return proc

    def serve(self, *args: str) -> subprocess.Popen:
        proc = self._spawn("serve", "serve", "--port", str(self.port), *args)
        wait_http(self.base + "/healthz", proc=proc)
        return proc

    def worker(self) -> subprocess.Popen:
        return self._spawn("worker", "worker")

    def beat(self) -> subprocess.Popen:
        """``delta beat``: the periodic sweeps (outbox, lost workers, retention)."""
        return self._spawn("beat", "beat")

    def kill(self, proc: subprocess.Popen) -> None:
        """SIGKILL ``proc`` and its children (a prefork worker's pool)."""
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)

    def logs(self) -> str:
        return "\n".join(f"--- {p.name}\n{p.read_text()[-4000:]}"
                         for p in sorted(self.folder.glob("*.log")))

    def stop(self) -> None:
        """SIGTERM every process group, then SIGKILL what is left (a worker finishing a stage,
        an embedded worker among them): tests leave nothing running."""
        for proc in reversed(self.procs):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in self.procs:
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(20)
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


def _service_env(tmp_path: Path) -> dict[str, str]:
    """What ``service_env`` holds, for ``tmp_path`` (module-scoped stacks use it too)."""
    from delta_core.settings import CoreSettings

    real, data = CoreSettings(), tmp_path / "data"
    data.mkdir()
    real.jax_cache_dir.mkdir(parents=True, exist_ok=True)
    for name in ("assets", "models", real.jax_cache_dir.name):
        if (real.data_dir / name).exists():
            (data / name).symlink_to(real.data_dir / name)
    env = dict(os.environ)
    env.update(DELTA_ENV="test", DELTA_SECRET_KEY="test-secret-not-default",
               DELTA_DATA_DIR=str(data), PYTHONUNBUFFERED="1",
               # the service tests reconstruct to stage 1 (stages 2 and 3 are tested in the core)
               DELTA_UNTIL_STAGE="stage1")
    env.pop("DELTA_DEBUG", None)
    return env


@pytest.fixture()
def service_env(tmp_path: Path, on_test_database: str | None) -> dict[str, str]:
    """Environment of service processes whose state is in ``tmp_path`` (the job database too,
    or the test's PostgreSQL database under ``DELTA_TEST_DATABASE=postgresql``); the
    body-model assets, model files and JAX's compilation cache are linked from this machine's
    data folder (what ``delta setup`` made), so workers reuse compiled solvers."""
    return _service_env(tmp_path)
