"""What the deployment tests read: the resolved compose file, the Kubernetes manifests, and the
settings class each kind of container runs with."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

# the throw-away PostgreSQL server (fixtures ``postgres_server``, ``postgres_url``) is in
# tests/conftest.py; its helpers are importable from here too
from tests.conftest import PG_BIN, fresh_database, postgres_cluster  # noqa: F401

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
K8S = REPO / "deploy" / "k8s"

#: Values for the variables docker-compose.yml requires from .env.
COMPOSE_SECRETS = {"DELTA_SECRET_KEY": "compose-test-secret", "DELTA_S3_ACCESS_KEY": "ak",
                   "DELTA_S3_SECRET_KEY": "sk", "POSTGRES_PASSWORD": "pg-test"}


def compose(*args: str, env_file: dict[str, str] | None = None, tmp: Path,
            project: Path | None = None) -> subprocess.CompletedProcess:
    """``docker-compose -f docker-compose.yml ARGS`` with a bare environment: variables from
    ``env_file`` (written to ``tmp``) or from ``project``/.env, the project directory."""
    cmd = [str(BIN / "docker-compose"), "-f", str(REPO / "docker-compose.yml")]
    if env_file is not None:
        path = tmp / "compose.env"
        path.write_text("".join(f"{k}={v}\n" for k, v in env_file.items()))
        cmd += ["--env-file", str(path)]
    if project is not None:
        cmd += ["--project-directory", str(project)]
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(tmp)}
    return subprocess.run([*cmd, *args], capture_output=True, text=True, env=env, timeout=60)


def dotenv_from_example(folder: Path) -> Path:
    """``folder/.env`` made as the compose instructions say: .env.example with the variables
    compose requires filled in."""
    lines = []
    for line in (REPO / ".env.example").read_text().splitlines():
        key = line.lstrip("# ").split("=", 1)[0]
        lines.append(f"{key}={COMPOSE_SECRETS[key]}" if key in COMPOSE_SECRETS else line)
    (folder / ".env").write_text("\n".join(lines) + "\n")
    return folder / ".env"


@pytest.fixture(scope="session")
def compose_config(tmp_path_factory) -> dict:
    """The compose model after interpolation, with every profile (the GPU worker included),
    for a .env made from .env.example."""
    tmp = tmp_path_factory.mktemp("compose")
    dotenv_from_example(tmp)
    out = compose("--profile", "gpu", "config", "--format", "json", tmp=tmp, project=tmp)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def k8s_documents() -> list[tuple[str, dict]]:
    """``(file name, object)`` for every object of every manifest in deploy/k8s."""
    docs = []
    for path in sorted(K8S.glob("*.yaml")):
        if path.name == "kustomization.yaml":
            continue
        docs += [(path.name, d) for d in yaml.safe_load_all(path.read_text()) if d]
    return docs


@pytest.fixture(scope="session")
def k8s() -> list[tuple[str, dict]]:
    return k8s_documents()


def settings_class(command: list[str]):
    """The settings class of the process ``command`` starts (``delta serve|worker|beat|db``)."""
    from services.api.settings import ApiSettings
    from services.settings import ServiceSettings
    from services.worker.settings import WorkerSettings

    return {"serve": ApiSettings, "worker": WorkerSettings, "beat": WorkerSettings,
            "db": ServiceSettings}[command[1]]


def env_file_values(path: Path) -> dict[str, str]:
    """``KEY=value`` lines of an env file (comments and blank lines skipped)."""
    pairs = (line.split("=", 1) for line in path.read_text().splitlines()
             if line.strip() and not line.lstrip().startswith("#"))
    return {k.strip(): v.strip() for k, v in pairs}


def load_settings(cls, env: dict[str, str], monkeypatch):
    """``cls`` read from exactly ``env`` (no other DELTA_ variable, no .env file)."""
    for key in list(os.environ):
        if key.startswith("DELTA_"):
            monkeypatch.delenv(key)
    for key, value in env.items():
        monkeypatch.setenv(key, str(value))
    return cls(_env_file=None)


@pytest.fixture(scope="session")
def probe_status(tmp_path_factory):
    """``path -> HTTP status`` of the real gateway app (embedded defaults in a temporary
    folder: local storage, SQLite, SQLite broker, so /readyz can answer 200)."""
    from fastapi.testclient import TestClient

    from services.api.app import create_app
    from services.api.settings import ApiSettings

    data = tmp_path_factory.mktemp("gateway")
    settings = ApiSettings(_env_file=None, env="test", secret_key="probe-test-secret",
                           data_dir=data, database_url=f"sqlite:///{data / 'db.sqlite'}",
                           broker_url=f"sqla+sqlite:///{data / 'broker.sqlite'}",
                           storage_url=f"file://{data / 'objects'}")
    client = TestClient(create_app(settings))
    return lambda path: client.get(path).status_code

