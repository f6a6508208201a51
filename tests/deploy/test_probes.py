"""The worker health check of docker-compose.yml and the liveness probe of deploy/k8s (one
command) against a real ``delta worker`` on a real Redis: healthy while it runs, not after."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from tests.deploy.conftest import k8s_documents
from tests.services.conftest import RedisServer, Service

pytestmark = pytest.mark.integration


@pytest.fixture()
def redis_url(tmp_path):
    import shutil

    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (deploy/setup.sh test installs it)")
    server = RedisServer(tmp_path / "redis")
    server.start()
    yield server.url
    server.stop()


def _probe(command: list[str], env: dict[str, str]) -> int:
    assert command[0] == "python"
    return subprocess.run([sys.executable, *command[1:]], env=env, capture_output=True,
                          timeout=60).returncode


def test_worker_probe_answers_while_the_worker_runs(compose_config, redis_url, tmp_path):
    check = compose_config["services"]["worker"]["healthcheck"]["test"]
    assert check[0] == "CMD"
    command = check[1:]
    for _, doc in k8s_documents():
        if doc["kind"] == "Deployment":
            (container,) = doc["spec"]["template"]["spec"]["containers"]
            if container["command"] == ["delta", "worker"]:
                assert container["livenessProbe"]["exec"]["command"] == command
    env = {k: v for k, v in os.environ.items() if not k.startswith("DELTA_")}
    env.update(DELTA_ENV="test", DELTA_SECRET_KEY="probe-test-secret",
               DELTA_DATA_DIR=str(tmp_path / "data"), DELTA_BROKER_URL=redis_url,
               DELTA_QUEUES='["export"]')
    service = Service(env, tmp_path / "service")
    try:
        service.worker()
        deadline = time.monotonic() + 90
        while _probe(command, env) != 0:
            assert time.monotonic() < deadline, service.logs()
            time.sleep(1)
    finally:
        service.stop()
    assert _probe(command, env) != 0
