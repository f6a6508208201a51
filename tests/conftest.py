"""Shared test fixtures: free ports, the optional ``../shared`` folder, real server processes,
and the job database the service tests run on.

The job database is a dimension of the suite: ``DELTA_TEST_DATABASE=sqlite`` (the default)
leaves every gateway and worker on its embedded SQLite file; ``DELTA_TEST_DATABASE=postgresql``
gives every test of ``tests/services`` and ``tests/clients`` a fresh, migrated database of one
PostgreSQL cluster per test process (``test_database``), through ``DELTA_DATABASE_URL``, which
the gateways, workers and ``delta`` commands those tests start all read.
"""

from __future__ import annotations

import os
import random
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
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


# --- the job database: SQLite, or a real PostgreSQL (what docker-compose.yml and deploy/k8s run)

#: ``sqlite`` or ``postgresql``: which database the service tests' gateways and workers use.
TEST_DATABASE = os.environ.get("DELTA_TEST_DATABASE", "sqlite").strip().lower() or "sqlite"
if TEST_DATABASE not in ("sqlite", "postgresql"):
    raise pytest.UsageError(f"DELTA_TEST_DATABASE must be sqlite or postgresql, not "
                            f"{TEST_DATABASE!r}")

#: The newest PostgreSQL server Debian's ``postgresql`` package installed, if any.
PG_BIN = max(Path("/usr/lib/postgresql").glob("*/bin"), default=Path("/absent"),
             key=lambda p: int(p.parent.name) if p.parent.name.isdigit() else 0)


def _as_postgres(*cmd: str) -> list[str]:
    """Run as the ``postgres`` system user when root (PostgreSQL refuses to run as root)."""
    if os.geteuid() != 0:
        return list(cmd)
    # util-linux's runuser is in /usr/sbin, which a minimal PATH may lack
    runuser = shutil.which("runuser") or shutil.which("runuser", path="/usr/sbin:/sbin")
    return [runuser or "runuser", "-u", "postgres", "--", *cmd]


@contextmanager
def postgres_cluster() -> Iterator[str]:
    """A throw-away PostgreSQL cluster on a free loopback port; yields the SQLAlchemy URL of
    its ``postgres`` database (skips the test when PostgreSQL is not installed). Durability
    is off (``fsync``, ``synchronous_commit``, ``full_page_writes``): the cluster dies with
    the test run, and the suite's time goes to the code under test."""
    if not (PG_BIN / "initdb").exists():
        pytest.skip("PostgreSQL is not installed (deploy/setup.sh test installs it)")
    folder = Path(tempfile.mkdtemp(prefix="delta-pg-"))  # not under pytest's 0700 folders
    data, port = folder / "data", free_port()
    if os.geteuid() == 0:
        shutil.chown(folder, "postgres")
    options = (f"-p {port} -k {folder} -c listen_addresses=127.0.0.1 -c fsync=off "
               f"-c synchronous_commit=off -c full_page_writes=off -c max_connections=300")
    try:
        subprocess.run(_as_postgres(str(PG_BIN / "initdb"), "-D", str(data), "-U", "delta",
                                    "--auth=trust", "-E", "UTF8", "--no-sync"),
                       check=True, capture_output=True, timeout=120)
        subprocess.run(_as_postgres(str(PG_BIN / "pg_ctl"), "-D", str(data), "-w", "-t", "60",
                                    "-l", str(folder / "log"), "-o", options, "start"),
                       check=True, capture_output=True, timeout=90)
        yield f"postgresql+psycopg://delta@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run(_as_postgres(str(PG_BIN / "pg_ctl"), "-D", str(data), "-m", "immediate",
                                    "stop"), capture_output=True, timeout=60)
        shutil.rmtree(folder, ignore_errors=True)


def _create_database(server_url: str, template: str | None = None) -> str:
    from sqlalchemy import create_engine
    from sqlalchemy.engine import make_url

    name = f"delta_{secrets.token_hex(6)}"
    copy = f" TEMPLATE {template} STRATEGY FILE_COPY" if template else ""
    engine = create_engine(server_url, isolation_level="AUTOCOMMIT")
    try:
        with engine.connect() as conn:
            conn.exec_driver_sql(f"CREATE DATABASE {name}{copy}")
    finally:
        engine.dispose()
    return make_url(server_url).set(database=name).render_as_string(hide_password=False)


def fresh_database(server_url: str) -> str:
    """The URL of a new, empty database on the server of ``server_url``."""
    return _create_database(server_url)


_MIGRATED_TEMPLATES: dict[str, str] = {}


def migrated_database(server_url: str) -> str:
    """The URL of a new database at the schema's head revision (``delta db upgrade``), copied
    from a template migrated once per server and test process."""
    from sqlalchemy.engine import make_url

    from services.db import make_engine, upgrade

    if server_url not in _MIGRATED_TEMPLATES:
        url = _create_database(server_url)
        engine = make_engine(url)
        try:
            upgrade(engine)
        finally:
            engine.dispose()  # a template must have no connection while it is copied
        _MIGRATED_TEMPLATES[server_url] = make_url(url).database
    return _create_database(server_url, template=_MIGRATED_TEMPLATES[server_url])


@pytest.fixture(scope="session")
def postgres_server() -> Iterator[str]:
    """One PostgreSQL cluster for the session (see ``postgres_cluster``)."""
    with postgres_cluster() as url:
        yield url


@pytest.fixture()
def postgres_url(postgres_server: str) -> str:
    """A new, empty database of the session's PostgreSQL cluster."""
    return fresh_database(postgres_server)


@pytest.fixture()
def test_database(request: pytest.FixtureRequest) -> str | None:
    """The URL of the database this test's gateways and workers use under
    ``DELTA_TEST_DATABASE``: None for SQLite (each keeps its file in its data folder), else a
    fresh migrated PostgreSQL database (``migrated_database``)."""
    if TEST_DATABASE == "sqlite":
        return None
    return migrated_database(request.getfixturevalue("postgres_server"))


#: The tests whose gateways and workers run on ``DELTA_TEST_DATABASE``.
_ON_TEST_DATABASE = (REPO / "tests" / "services", REPO / "tests" / "clients")


@pytest.fixture(autouse=True)
def _job_database_dimension(request: pytest.FixtureRequest) -> str | None:
    """Every test of ``tests/services`` and ``tests/clients`` on the database
    ``DELTA_TEST_DATABASE`` names (``on_test_database``)."""
    if TEST_DATABASE == "sqlite" or not any(
            Path(request.path).is_relative_to(folder) for folder in _ON_TEST_DATABASE):
        return None
    return request.getfixturevalue("on_test_database")


@pytest.fixture()
def on_test_database(test_database: str | None, monkeypatch: pytest.MonkeyPatch) -> str | None:
    """Point ``DELTA_DATABASE_URL`` (read by every settings class, so by in-process gateways
    and the processes started with ``os.environ``) at ``test_database``; SQLite: left alone."""
    if test_database is not None:
        monkeypatch.setenv("DELTA_DATABASE_URL", test_database)
    return test_database
