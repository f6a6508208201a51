"""The HTTP contract against a live gateway: ``delta serve --no-worker`` (uvicorn, SQLite,
local storage, a real key with every scope) probed by schemathesis's ``st run`` with every
check on: no server errors, only declared status codes, content types and headers, bodies
that match their schemas in ``/openapi.json``, invalid input refused, valid input accepted,
undeclared methods answered 405, authentication enforced. Bounded: a few examples per
operation and phase, a time budget for the run."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.services.conftest import Service

pytestmark = [pytest.mark.integration, pytest.mark.slow]

ST = Path(sys.executable).parent / "st"
HOOKS = Path(__file__).parent / "contract" / "hooks.py"
#: Examples per operation and phase (the coverage phase adds its own boundary cases).
MAX_EXAMPLES = 3
#: Seconds for the whole run (its phases stop generating then; failures found still count).
MAX_TIME_S = 40
#: What refusing invalid input may answer: the usual 4xx, and tus 1.0.0's 412 Precondition
#: Failed for a request without ``Tus-Resumable: 1.0.0``.
REJECTED = [400, 401, 403, 404, 405, 406, 409, 412, 413, 415, 422, 428, 429]
MISSING_HEADER = [400, 401, 403, 406, 412, 415, 422]
#: Valid by the schema is not always valid by content, where JSON Schema cannot say it: the
#: bytes of a recording archive (422 invalid-recording when it is stored, finalised or
#: previewed), the base64 UTF-8 text of tus's Upload-Metadata (400), a size within the
#: deployment's limit (413; DELTA_MAX_UPLOAD_MB, tus's Tus-Max-Size). Everything else that
#: matches the schema is accepted.
ACCEPTED = ["2xx", "3xx", 401, 403, 404, 409, 429]
CONFIG = f"""\
max-stream-events = 2
request-timeout = 30
[generation]
max-examples = {{max_examples}}
[checks]
enabled = true
negative_data_rejection.expected-statuses = {REJECTED}
missing_required_header.expected-statuses = {MISSING_HEADER}

[[operations]]
include-path-regex = "^/v1/sessions/{{{{session_id}}}}/(recording|finalise|preview.jpg)$"
checks.positive_data_acceptance.expected-statuses = {ACCEPTED + [413, 422]}

# Offboarding (DELETE) keeps the tenant's row, disabled, so that its id is not reused: a purged
# tenant is still listed, read and its settings changed (with disabled_at), by design.
[[operations]]
include-path-regex = "^/v1/tenants(/{{{{tenant_id}}}})?$"
checks.use_after_free.enabled = false

[[operations]]
include-path = "/v1/uploads/"
include-method = "POST"
checks.positive_data_acceptance.expected-statuses = {ACCEPTED + [400, 413]}
"""


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Service, str]]:
    """The gateway on its own data folder, and a key with every scope."""
    folder = tmp_path_factory.mktemp("contract")
    env = {**os.environ, "DELTA_ENV": "test", "DELTA_SECRET_KEY": "test-secret-not-default",
           "DELTA_DATA_DIR": str(folder / "data"), "PYTHONUNBUFFERED": "1",
           "DELTA_RATE_LIMIT_PER_S": "100000", "DELTA_RATE_LIMIT_BURST": "100000"}
    env.pop("DELTA_DEBUG", None)
    service = Service(env, folder / "logs")
    key = service.key("admin", "operator")
    service.serve("--no-worker")
    try:
        yield service, key
    finally:
        service.stop()


def test_every_operation_keeps_its_contract(live: tuple[Service, str], tmp_path: Path) -> None:
    service, key = live
    config = tmp_path / "schemathesis.toml"
    config.write_text(CONFIG.format(max_examples=MAX_EXAMPLES).replace("'", '"'))
    env = {**os.environ, "SCHEMATHESIS_HOOKS": str(HOOKS),
           "DELTA_CONTRACT_KEY_ID": key.split("_")[1]}
    run = subprocess.run(
        [str(ST), "--config-file", str(config), "--no-color", "run",
         f"{service.base}/openapi.json", "--checks", "all", "-H", f"X-API-Key: {key}",
         "--phases", "examples,coverage,fuzzing,stateful", "--max-time", str(MAX_TIME_S),
         "--seed", "20261221", "--workers", "1"],
        capture_output=True, text=True, env=env, cwd=tmp_path, timeout=MAX_TIME_S + 120)
    report = run.stdout + run.stderr
    (tmp_path / "report.txt").write_text(report)
    assert run.returncode == 0, report[-12000:] + "\n" + service.logs()[-3000:]


#: openapi-python-client's settings: no post-generation hooks (ruff would be looked up on
#: PATH), a package name of our own, tus chunks read as plain bytes.
GENERATOR_CONFIG = """\
post_hooks: []
package_name_override: delta_generated
content_type_overrides:
  application/offset+octet-stream: application/octet-stream
"""


def test_a_client_generated_from_the_openapi_round_trips_a_session(
        live: tuple[Service, str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """openapi-python-client makes a client from the live ``/openapi.json`` (offline, into
    tmp_path); it creates a session, reads it, finds it in the list, deletes it, and reads
    an error as a Problem."""
    import httpx

    service, key = live
    spec = tmp_path / "openapi.json"
    spec.write_text(httpx.get(f"{service.base}/openapi.json", timeout=30).text)
    config = tmp_path / "generator.yaml"
    config.write_text(GENERATOR_CONFIG)
    out = tmp_path / "client" / "delta_generated"
    gen = subprocess.run(
        [sys.executable, "-m", "openapi_python_client", "generate", "--path", str(spec),
         "--output-path", str(out), "--meta", "none", "--config", str(config)],
        capture_output=True, text=True, timeout=120)
    assert gen.returncode == 0, gen.stdout + gen.stderr
    assert "Endpoint will not be generated" not in gen.stdout, gen.stdout
    monkeypatch.syspath_prepend(str(out.parent))
    from delta_generated import AuthenticatedClient
    from delta_generated.api.sessions import (
        sessions_create_session,
        sessions_delete_session,
        sessions_get_session,
        sessions_list_sessions,
    )
    from delta_generated.models import Problem, SessionCreate, SessionList, SessionPublic

    client = AuthenticatedClient(base_url=service.base, token=key, prefix="",
                                 auth_header_name="X-API-Key", raise_on_unexpected_status=True)
    with client as c:
        made = sessions_create_session.sync(client=c, body=SessionCreate(label="generated"))
        assert isinstance(made, SessionPublic) and made.state == "open"
        read = sessions_get_session.sync(made.id, client=c)
        assert isinstance(read, SessionPublic)
        assert (read.id, read.label, read.created_at) == (made.id, "generated", made.created_at)
        listed = sessions_list_sessions.sync(client=c, label="generated")
        assert isinstance(listed, SessionList) and [s.id for s in listed.items] == [made.id]
        gone = sessions_delete_session.sync_detailed(made.id, client=c)
        assert gone.status_code == 204
        missing = sessions_get_session.sync(made.id, client=c)
        assert isinstance(missing, Problem)
        assert (missing.status, missing.code) == (404, "not-found")
        assert missing.request_id
