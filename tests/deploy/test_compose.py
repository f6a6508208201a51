"""docker-compose.yml: accepted by ``docker compose config`` and consistent with the services'
settings, queues and probes."""

from __future__ import annotations

import json
import os
import subprocess

import pytest
import yaml

from services.queue import QUEUES
from tests.deploy.conftest import (
    BIN,
    COMPOSE_SECRETS,
    REPO,
    compose,
    env_file_values,
    load_settings,
    settings_class,
)

pytestmark = pytest.mark.unit

DELTA_SERVICES = ("gateway", "worker", "worker-gpu", "beat", "migrate")


def test_compose_config_accepts_the_file_with_and_without_the_gpu_profile(tmp_path):
    for profile in ([], ["--profile", "gpu"]):
        out = compose(*profile, "config", "--quiet", env_file=COMPOSE_SECRETS, tmp=tmp_path)
        assert out.returncode == 0, out.stderr
    names = compose("config", "--services", env_file=COMPOSE_SECRETS, tmp=tmp_path)
    assert set(names.stdout.split()) == {"gateway", "worker", "beat", "redis", "seaweedfs",
                                         "s3-bucket", "postgres", "migrate"}


@pytest.mark.parametrize("missing", sorted(COMPOSE_SECRETS))
def test_a_missing_secret_is_refused_by_name(tmp_path, missing):
    env = {k: v for k, v in COMPOSE_SECRETS.items() if k != missing}
    out = compose("config", "--quiet", env_file=env, tmp=tmp_path)
    assert out.returncode != 0
    assert f"required variable {missing} is missing" in out.stderr


def test_every_delta_variable_compose_sets_is_a_setting_of_that_service(compose_config):
    own = yaml.safe_load((REPO / "docker-compose.yml").read_text())["services"]
    for name in DELTA_SERVICES:
        cls = settings_class(compose_config["services"][name]["command"])
        for key in own[name]["environment"]:
            if key.startswith("DELTA_"):
                assert key[6:].lower() in cls.model_fields, f"{name}: {key} is not a setting"


def test_every_delta_variable_of_the_env_file_is_a_setting():
    from delta_core.settings import CoreSettings
    from services.api.settings import ApiSettings
    from services.worker.settings import WorkerSettings

    known = {*CoreSettings.model_fields, *ApiSettings.model_fields, *WorkerSettings.model_fields}
    for key in env_file_values(REPO / ".env.example"):
        if key.startswith("DELTA_"):
            assert key[6:].lower() in known, f".env.example: {key} is not a setting"


def test_each_service_s_settings_load_and_compose_s_values_win_over_the_env_file(
        compose_config, monkeypatch):
    for name in DELTA_SERVICES:
        service = compose_config["services"][name]
        env = service["environment"]
        settings = load_settings(settings_class(service["command"]), env, monkeypatch)
        assert settings.env == "production" and str(settings.data_dir) == "/data"
        assert settings.database_url.startswith("postgresql+psycopg://delta:pg-test@postgres")
        assert settings.broker_url == "redis://redis:6379/0"
        assert settings.storage_url == "s3://delta"
        assert env["DELTA_MAX_UPLOAD_MB"] == "2048"  # the rest of .env comes through


def test_workers_consume_known_queues_and_together_all_of_them(compose_config):
    consumed = set()
    for name in ("worker", "worker-gpu"):
        queues = json.loads(compose_config["services"][name]["environment"]["DELTA_QUEUES"])
        assert set(queues) <= set(QUEUES)
        consumed |= set(queues)
    assert consumed == set(QUEUES)


def test_gpu_worker_is_a_profile_on_the_nvidia_runtime_with_the_cuda_image(compose_config):
    gpu = compose_config["services"]["worker-gpu"]
    assert gpu["profiles"] == ["gpu"]
    assert gpu["runtime"] == "nvidia"
    assert gpu["deploy"]["resources"]["reservations"]["devices"] == [
        {"capabilities": ["gpu"], "driver": "nvidia", "count": 1}]
    assert gpu["build"]["args"] == {"LOCK": "deploy/requirements-gpu.lock",
                                    "JAX_PLATFORMS": "cuda"}
    assert gpu["image"] != compose_config["services"]["worker"]["image"]


def test_the_schema_is_upgraded_once_before_the_services_that_use_the_database_start(
        compose_config):
    services = compose_config["services"]
    migrate = services["migrate"]
    assert migrate["command"] == ["delta", "db", "upgrade"]
    assert migrate["restart"] == "no"  # one-shot: done when it exits 0
    assert migrate["depends_on"]["postgres"]["condition"] == "service_healthy"
    assert migrate["environment"]["DELTA_DATABASE_URL"] == \
        services["gateway"]["environment"]["DELTA_DATABASE_URL"]
    for name in DELTA_SERVICES:
        if name != "migrate":
            assert services[name]["depends_on"]["migrate"]["condition"] == \
                "service_completed_successfully", name


def test_gateway_health_check_asks_both_probes_on_its_port(compose_config, probe_status):
    gateway = compose_config["services"]["gateway"]
    check = " ".join(gateway["healthcheck"]["test"])
    assert f"127.0.0.1:{gateway['environment']['DELTA_PORT']}" in check
    assert gateway["ports"][0]["target"] == int(gateway["environment"]["DELTA_PORT"])
    for path in ("/healthz", "/readyz"):
        assert path in check
        assert probe_status(path) == 200


def test_long_running_services_have_health_checks_and_only_named_volumes(compose_config):
    for name, service in compose_config["services"].items():
        if name not in ("s3-bucket", "migrate", "beat"):  # one-shot jobs; beat: no endpoint
            assert "healthcheck" in service, f"{name} has no health check"
        for volume in service.get("volumes", []):
            assert volume["type"] == "volume", f"{name} mounts a {volume['type']}"
            assert volume["source"] in compose_config["volumes"]


def test_compose_config_refuses_a_misspelt_key(tmp_path):
    text = (REPO / "docker-compose.yml").read_text()
    assert "    healthcheck:\n" in text
    bad = tmp_path / "docker-compose.yml"
    bad.write_text(text.replace("    healthcheck:\n", "    healthckeck:\n", 1))
    dotenv = tmp_path / "compose.env"
    dotenv.write_text("".join(f"{k}={v}\n" for k, v in COMPOSE_SECRETS.items()))
    out = subprocess.run([str(BIN / "docker-compose"), "-f", str(bad), "--env-file",
                          str(dotenv), "config", "--quiet"], capture_output=True, text=True,
                         env={"PATH": os.environ.get("PATH", ""), "HOME": str(tmp_path)},
                         timeout=60)
    assert out.returncode != 0 and "healthckeck" in out.stderr
