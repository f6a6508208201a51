"""deploy/k8s: every object passes the Kubernetes (kubernetes-validate, strict) or KEDA (its
CRD's models) schema, and the manifests agree with the settings, queues, probes and images."""

from __future__ import annotations

import copy
import json

import kubernetes_validate
import pytest
import yaml

from services.queue import QUEUES
from tests.deploy.conftest import (
    K8S,
    compose,
    env_file_values,
    k8s_documents,
    load_settings,
    settings_class,
)

pytestmark = pytest.mark.unit

KUBERNETES_VERSIONS = ("1.29.0", "1.34.0")


def _of(k8s, kind: str) -> dict[str, dict]:
    return {d["metadata"]["name"]: d for _, d in k8s if d["kind"] == kind}


def _container(deployment: dict) -> dict:
    (container,) = deployment["spec"]["template"]["spec"]["containers"]
    return container


def _validate_keda(doc: dict) -> None:
    """Validate against KEDA's CRD models; fields the models do not know are refused."""
    from cloudcoil.models.keda import v1alpha1

    model = getattr(v1alpha1, doc["kind"]).model_validate(doc)
    again = model.model_dump(mode="json", by_alias=True, exclude_unset=True)
    assert again == doc, f"{doc['kind']} {doc['metadata']['name']}: unknown or mistyped fields"


@pytest.mark.parametrize("version", KUBERNETES_VERSIONS)
@pytest.mark.parametrize("index", range(len(k8s_documents())))
def test_every_object_passes_its_schema(version, index):
    name, doc = k8s_documents()[index]
    if doc["apiVersion"].startswith("keda.sh/"):
        _validate_keda(doc)
    else:
        kubernetes_validate.validate(doc, version, strict=True)


def test_the_validators_refuse_a_misspelt_field():
    deployments = _of(k8s_documents(), "Deployment")
    bad = copy.deepcopy(deployments["delta-gateway"])
    bad["spec"]["template"]["spec"]["containers"][0]["livenesProbe"] = {}
    with pytest.raises(kubernetes_validate.ValidationError):
        kubernetes_validate.validate(bad, KUBERNETES_VERSIONS[0], strict=True)
    scaled = copy.deepcopy(_of(k8s_documents(), "ScaledObject")["delta-worker-stage1"])
    scaled["spec"]["minReplicas"] = 0
    with pytest.raises(AssertionError, match="unknown or mistyped"):
        _validate_keda(scaled)


def test_kustomization_lists_every_manifest_and_the_secret_example_is_complete():
    kustomization = yaml.safe_load((K8S / "kustomization.yaml").read_text())
    files = {p.name for p in K8S.glob("*.yaml")} - {"kustomization.yaml"}
    assert set(kustomization["resources"]) == files
    (generator,) = kustomization["secretGenerator"]
    assert generator["name"] == "delta-secrets" and generator["envs"] == ["secrets.env"]
    example = env_file_values(K8S / "secrets.env.example")
    assert set(example) == {"DELTA_SECRET_KEY", "DELTA_DATABASE_URL", "DELTA_BROKER_URL",
                            "DELTA_S3_ACCESS_KEY", "DELTA_S3_SECRET_KEY", "REDIS_ADDRESS",
                            "REDIS_PASSWORD"}
    secret = {"apiVersion": "v1", "kind": "Secret", "metadata": {"name": generator["name"]},
              "stringData": example}
    kubernetes_validate.validate(secret, KUBERNETES_VERSIONS[0], strict=True)


def test_one_config_map_per_settings_class_and_each_pod_s_settings_load(k8s, monkeypatch):
    from services.api.settings import ApiSettings
    from services.settings import ServiceSettings
    from services.worker.settings import WorkerSettings

    maps = {n: d["data"] for n, d in _of(k8s, "ConfigMap").items()}
    shared = set(ServiceSettings.model_fields)
    own = {"delta-config": shared,
           "delta-gateway-config": set(ApiSettings.model_fields) - shared,
           "delta-worker-config": set(WorkerSettings.model_fields) - shared}
    assert set(maps) == set(own)
    for name, data in maps.items():
        for key in data:
            assert key.startswith("DELTA_") and key[6:].lower() in own[name], f"{name}: {key}"
    secrets = env_file_values(K8S / "secrets.env.example")
    assert {k[6:].lower() for k in secrets if k.startswith("DELTA_")} <= own["delta-config"]
    secrets.update(DELTA_SECRET_KEY="k8s-test-secret",
                   DELTA_DATABASE_URL="postgresql+psycopg://delta:pw@db:5432/delta",
                   DELTA_BROKER_URL="redis://redis:6379/0", DELTA_S3_ACCESS_KEY="ak",
                   DELTA_S3_SECRET_KEY="sk")
    for name, deployment in _of(k8s, "Deployment").items():
        container = _container(deployment)
        cls = settings_class(container["command"])
        refs = [next(iter(r.values()))["name"] for r in container["envFrom"]]
        mine = "delta-gateway-config" if cls is ApiSettings else "delta-worker-config"
        assert refs == ["delta-config", mine, "delta-secrets"], name
        env = {**maps["delta-config"], **maps[mine], **secrets,
               **{e["name"]: e["value"] for e in container.get("env", [])}}
        for key in env:
            if key.startswith("DELTA_"):
                assert key[6:].lower() in cls.model_fields, f"{name}: {key} is not a setting"
        settings = load_settings(cls, env, monkeypatch)
        assert settings.env == "production"
        # the image's data folder, except for beat, which keeps only its schedule
        assert str(settings.data_dir) == ("/var/lib/delta-beat" if name == "delta-beat"
                                          else "/data")


def test_the_gateway_upgrades_the_schema_in_an_init_container_before_it_serves(
        k8s, monkeypatch):
    from services.settings import ServiceSettings

    deployments = _of(k8s, "Deployment")
    gateway = deployments["delta-gateway"]["spec"]["template"]["spec"]
    (migrate,) = gateway["initContainers"]
    assert migrate["command"] == ["delta", "db", "upgrade"]
    assert migrate["image"] == _container(deployments["delta-gateway"])["image"]
    assert settings_class(migrate["command"]) is ServiceSettings
    refs = [next(iter(r.values()))["name"] for r in migrate["envFrom"]]
    assert refs == ["delta-config", "delta-secrets"]
    url = "postgresql+psycopg://delta:pw@db:5432/delta"
    env = {**_of(k8s, "ConfigMap")["delta-config"]["data"],
           **env_file_values(K8S / "secrets.env.example"),
           "DELTA_SECRET_KEY": "k8s-test-secret", "DELTA_DATABASE_URL": url}
    settings = load_settings(ServiceSettings, env, monkeypatch)
    assert settings.env == "production" and settings.database_url == url
    for name, deployment in deployments.items():  # the others only check the schema
        if name != "delta-gateway":
            assert "initContainers" not in deployment["spec"]["template"]["spec"], name


def test_one_worker_deployment_scaled_object_and_budget_per_queue(k8s):
    deployments, scaled = _of(k8s, "Deployment"), _of(k8s, "ScaledObject")
    budgets = _of(k8s, "PodDisruptionBudget")
    workers = {n: d for n, d in deployments.items() if _container(d)["command"][1] == "worker"}
    by_queue = {}
    for name, deployment in workers.items():
        env = {e["name"]: e["value"] for e in _container(deployment)["env"]}
        (queue,) = json.loads(env["DELTA_QUEUES"])
        by_queue[queue] = name
        assert "replicas" not in deployment["spec"], f"{name}: KEDA owns the replica count"
        (trigger,) = scaled[name]["spec"]["triggers"]
        assert scaled[name]["spec"]["scaleTargetRef"]["name"] == name
        assert trigger["type"] == "redis" and trigger["metadata"]["listName"] == queue
        assert trigger["authenticationRef"]["name"] in _of(k8s, "TriggerAuthentication")
        labels = deployment["spec"]["template"]["metadata"]["labels"]
        selector = budgets[name]["spec"]["selector"]["matchLabels"]
        assert selector.items() <= labels.items()
    assert sorted(by_queue) == sorted(QUEUES)
    assert set(budgets) == set(deployments)
    assert deployments["delta-beat"]["spec"]["replicas"] == 1
    assert deployments["delta-beat"]["spec"]["strategy"] == {"type": "Recreate"}
    assert budgets["delta-gateway"]["spec"]["minAvailable"] == 1
    assert deployments["delta-gateway"]["spec"]["replicas"] > 1


def test_fitting_stages_run_on_gpu_nodes_and_the_export_on_cpu(k8s):
    for name, deployment in _of(k8s, "Deployment").items():
        spec, container = deployment["spec"]["template"]["spec"], _container(deployment)
        gpu = name in {f"delta-worker-{s}" for s in ("stage1", "stage2", "stage3")}
        assert (container["image"] == "delta:gpu") is gpu
        assert ("nvidia.com/gpu" in container["resources"].get("limits", {})) is gpu
        if gpu:
            assert container["resources"]["limits"]["nvidia.com/gpu"] == 1
            assert spec["nodeSelector"] == {"nvidia.com/gpu.present": "true"}
            assert {"key": "nvidia.com/gpu", "operator": "Exists",
                    "effect": "NoSchedule"} in spec["tolerations"]
        else:
            assert "nodeSelector" not in spec and "tolerations" not in spec


def test_gateway_probes_point_at_the_real_endpoints_on_its_port(k8s, probe_status):
    gateway = _of(k8s, "Deployment")["delta-gateway"]
    container = _container(gateway)
    (port,) = container["ports"]
    config = _of(k8s, "ConfigMap")["delta-gateway-config"]["data"]
    assert port["containerPort"] == int(config["DELTA_PORT"])
    probes = {k: container[k]["httpGet"] for k in ("startupProbe", "livenessProbe",
                                                   "readinessProbe")}
    assert probes["livenessProbe"]["path"] == "/healthz"
    assert probes["readinessProbe"]["path"] == "/readyz"
    for probe in probes.values():
        assert probe["port"] == port["name"]
        assert probe_status(probe["path"]) == 200
    service = _of(k8s, "Service")["delta-gateway"]
    assert service["spec"]["ports"][0]["targetPort"] == port["name"]
    assert service["spec"]["selector"].items() <= \
        gateway["spec"]["template"]["metadata"]["labels"].items()
    ingress = _of(k8s, "Ingress")["delta-gateway"]
    backend = ingress["spec"]["rules"][0]["http"]["paths"][0]["backend"]["service"]
    assert backend == {"name": "delta-gateway", "port": {"name": "http"}}


def test_limits_agree_with_the_settings(k8s):
    config = {k: v for d in _of(k8s, "ConfigMap").values() for k, v in d["data"].items()}
    stage_limit = int(config["DELTA_STAGE_TIME_LIMIT_S"])
    assert int(config["DELTA_VISIBILITY_TIMEOUT_S"]) > stage_limit
    for deployment in _of(k8s, "Deployment").values():
        if _container(deployment)["command"][1] == "worker":  # it finishes its stage first
            assert deployment["spec"]["template"]["spec"][
                "terminationGracePeriodSeconds"] > stage_limit
    body = _of(k8s, "Ingress")["delta-gateway"]["metadata"]["annotations"][
        "nginx.ingress.kubernetes.io/proxy-body-size"]
    assert body.endswith("m") and int(body[:-1]) >= int(config["DELTA_MAX_UPLOAD_MB"])


def test_images_are_the_ones_compose_builds(k8s, tmp_path):
    from tests.deploy.conftest import COMPOSE_SECRETS

    out = compose("--profile", "gpu", "config", "--images", env_file=COMPOSE_SECRETS,
                  tmp=tmp_path)
    built = set(out.stdout.split())
    used = {_container(d)["image"] for d in _of(k8s, "Deployment").values()}
    assert used == {"delta:cpu", "delta:gpu"} and used <= built
