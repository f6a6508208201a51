"""The job database on a real PostgreSQL (what docker-compose.yml and deploy/k8s run), through
the psycopg driver the images carry: tables made at start, twice, requests served."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.conftest import free_port
from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.integration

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


@pytest.fixture()
def postgres_url() -> Iterator[str]:
    """A throw-away PostgreSQL cluster on a free loopback port; yields its SQLAlchemy URL."""
    if not (PG_BIN / "initdb").exists():
        pytest.skip("PostgreSQL is not installed (deploy/setup.sh test installs it)")
    folder = Path(tempfile.mkdtemp(prefix="delta-pg-"))  # not under pytest's 0700 folders
    data, port = folder / "data", free_port()
    if os.geteuid() == 0:
        shutil.chown(folder, "postgres")
    try:
        subprocess.run(_as_postgres(str(PG_BIN / "initdb"), "-D", str(data), "-U", "delta",
                                    "--auth=trust", "-E", "UTF8"),
                       check=True, capture_output=True, timeout=120)
        subprocess.run(_as_postgres(str(PG_BIN / "pg_ctl"), "-D", str(data), "-w", "-t", "60",
                                    "-l", str(folder / "log"), "-o",
                                    f"-p {port} -k {folder} -c listen_addresses=127.0.0.1",
                                    "start"), check=True, capture_output=True, timeout=90)
        yield f"postgresql+psycopg://delta@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run(_as_postgres(str(PG_BIN / "pg_ctl"), "-D", str(data), "-m", "immediate",
                                    "stop"), capture_output=True, timeout=60)
        shutil.rmtree(folder, ignore_errors=True)


def test_gateway_runs_on_postgresql(postgres_url, tmp_path):
    gateway = make_gateway(tmp_path, database_url=postgres_url)
    assert gateway.client.get("/readyz").json() == {"status": "ok", "problems": []}
    made = gateway.client.post("/v1/sessions", json={"subject_sex": "female", "label": "pg"},
                               headers=gateway.h("upload"))
    assert made.status_code == 201, made.text
    # a second gateway on the same database (a restart, another replica) finds its tables
    again = make_gateway(tmp_path / "second", database_url=postgres_url)
    read = again.client.get(f"/v1/sessions/{made.json()['id']}", headers=gateway.h("read"))
    assert read.status_code == 200, read.text
    assert read.json()["label"] == "pg"
