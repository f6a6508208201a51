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

from tests.services.conftest import REPO, Service

pytestmark = [pytest.mark.integration, pytest.mark.slow]

ST = Path(sys.executable).parent / "st"
HOOKS = Path(__file__).parent / "contract" / "hooks.py"
#: Examples per operation and phase (the coverage phase adds its own boundary cases).
MAX_EXAMPLES = 3
#: Seconds for the whole run (its phases stop generating then; failures found still count).
MAX_TIME_S = 150
#: What refusing invalid input may answer: the usual 4xx, and tus 1.0.0's 412 Precondition
#: Failed for a request without ``Tus-Resumable: 1.0.0``.
REJECTED = [400, 401, 403, 404, 405, 406, 409, 412, 413, 415, 422, 428, 429]
MISSING_HEADER = [400, 401, 403, 406, 412, 415, 422]
#: Valid by the schema is not always valid by content, where JSON Schema cannot say it: the
#: bytes of a recording archive (422 invalid-recording), the base64 UTF-8 text of tus's
#: Upload-Metadata (400). Everything else that matches the schema is accepted.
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
include-path = "/v1/sessions/{{{{session_id}}}}/recording"
include-method = "PUT"
checks.positive_data_acceptance.expected-statuses = {ACCEPTED + [422]}

[[operations]]
include-path = "/v1/uploads/"
include-method = "POST"
checks.positive_data_acceptance.expected-statuses = {ACCEPTED + [400]}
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
        capture_output=True, text=True, env=env, cwd=REPO, timeout=MAX_TIME_S + 120)
    report = run.stdout + run.stderr
    assert run.returncode == 0, report[-12000:] + "\n" + service.logs()[-3000:]
