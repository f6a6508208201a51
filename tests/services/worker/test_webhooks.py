"""Webhook deliveries (#24) reach a real HTTP receiver started here: a job's stage completes
in a transaction, a real ``delta worker`` (embedded SQLite broker) POSTs the event, the
receiver's signature check passes, it answers 500 once and the delivery is retried and
logged; an endpoint that does not answer in time fails that attempt."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from services import jobs, webhooks
from services.db import transaction
from services.models import Job, WebhookDelivery, WebhookEndpoint
from services.settings import ServiceSettings
from services.webhooks import verify_signature
from tests.conftest import free_port
from tests.services.conftest import Service, job_database

pytestmark = pytest.mark.integration


class Receiver:
    """An HTTP server on a free port that checks each POST's signature with the secret it is
    given and answers the next of ``statuses`` (then 200), after ``delay_s``."""

    def __init__(self, statuses: list[int], delay_s: float = 0.0):
        self.statuses, self.delay_s = list(statuses), delay_s
        self.secret = ""
        self.received: list[dict] = []
        receiver = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (http.server's name)
                body = self.rfile.read(int(self.headers["Content-Length"]))
                try:
                    verify_signature(receiver.secret, self.headers["Delta-Signature"], body,
                                     tolerance_s=300)
                    verified = None
                except ValueError as exc:
                    verified = str(exc)
                status = receiver.statuses.pop(0) if receiver.statuses else 200
                receiver.received.append({"at": time.monotonic(), "body": body,
                                          "headers": dict(self.headers), "error": verified,
                                          "status": status})
                time.sleep(receiver.delay_s)
                try:
                    self.send_response(status)
                    self.send_header("Content-Length", "2")
                    self.end_headers()
                    self.wfile.write(b"no" if status >= 300 else b"ok")
                except (BrokenPipeError, ConnectionResetError):  # the sender gave up
                    pass

            def log_message(self, *args) -> None:
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", free_port()), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_port}/delta"
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def __enter__(self) -> Receiver:
        self.thread.start()
        return self

    def __exit__(self, *_) -> None:
        self.server.shutdown()
        self.server.server_close()


@pytest.fixture()
def env(service_env: dict[str, str]) -> dict[str, str]:
    return {**service_env, "DELTA_WEBHOOK_BACKOFF_S": "0.5", "DELTA_WEBHOOK_TIMEOUT_S": "1"}


def _settings(env: dict[str, str]) -> ServiceSettings:
    return ServiceSettings(env="test", secret_key=env["DELTA_SECRET_KEY"],
                           data_dir=Path(env["DELTA_DATA_DIR"]))


def _wait_for(check, timeout_s: float, what: str, svc: Service | None = None):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        found = check()
        if found:
            return found
        time.sleep(0.2)
    raise AssertionError(f"{what} within {timeout_s} s" + (f"\n{svc.logs()}" if svc else ""))


@pytest.fixture()
def worker(env, tmp_path) -> Iterator[Service]:
    """A real ``delta worker`` on the export queue (where deliveries go) and stage1's, on the
    SQLite broker of ``env``."""
    from services.queue import create_celery, declare_queues

    declare_queues(create_celery(_settings(env)))  # as delta serve does before its worker
    svc = Service(env, tmp_path / "procs")
    svc._spawn("worker", "worker", "--queues", "stage1,export")
    yield svc
    svc.stop()


@pytest.fixture()
def queued(env) -> Iterator[None]:
    """This process queues the deliveries it commits, as a worker does."""
    from services.queue import create_celery
    from services.worker.webhooks import install

    install(create_celery(_settings(env)))
    yield
    webhooks.on_commit(None)


@pytest.mark.slow
def test_a_delivery_answered_500_is_retried_and_both_attempts_are_logged(env, worker, queued):
    factory = job_database(_settings(env).database_url)
    with transaction(factory) as db:
        db.add(Job(id="j1", tenant_id="t1", session_id="s1", state="running",
                   plan=["stage1", "export"], current_stage="stage1",
                   stages={"stage1": {"state": "running"}}))
    with Receiver([500]) as receiver:
        made = json.loads(worker.cli("webhooks", "create", receiver.url, "--tenant", "t1",
                                     "--event", "job.stage_completed", "--json"))
        receiver.secret = made["secret"]
        with transaction(factory) as db:  # what a worker does as stage 1 ends
            assert jobs.complete_stage(db, "j1", "stage1", 3.5, {})

        def delivered():
            with factory() as db:
                d = db.query(WebhookDelivery).one()
                return d if d.state != "pending" else None

        delivery = _wait_for(delivered, 45, "the delivery did not finish", worker)
    assert delivery.state == "succeeded" and delivery.attempts == 2
    first, second = receiver.received
    assert (first["status"], second["status"]) == (500, 200)
    assert first["error"] is None and second["error"] is None  # both signatures check out
    assert first["body"] == second["body"]
    event = json.loads(second["body"])
    assert event["type"] == "job.stage_completed" and event["data"]["stage"] == "stage1"
    assert event["data"]["job"]["id"] == "j1"
    for got, attempt in ((first, "1"), (second, "2")):
        assert got["headers"]["Delta-Event-Id"] == event["id"]
        assert got["headers"]["Delta-Delivery-Attempt"] == attempt
        assert got["headers"]["Content-Type"] == "application/json"
    assert second["at"] - first["at"] >= 0.5  # the back-off
    with pytest.raises(ValueError, match="no signature matches"):  # a bad secret fails
        verify_signature("whsec_not-this-one", second["headers"]["Delta-Signature"],
                         second["body"])
    log = json.loads(worker.cli("webhooks", "deliveries", made["id"], "--json"))
    (entry,) = log
    assert (entry["event_id"], entry["state"], entry["attempts"]) == (event["id"],
                                                                      "succeeded", 2)
    one, two = entry["log"]
    assert (one["attempt"], one["status_code"], two["attempt"], two["status_code"]) == (
        1, 500, 2, 200)
    assert one["error"].startswith("HTTP 500") and one["next_retry_at"] is not None
    assert two["error"] is None and two["next_retry_at"] is None
    assert one["duration_ms"] >= 0 and two["duration_ms"] >= 0


@pytest.mark.slow
def test_a_job_failing_on_the_worker_is_sent_by_that_worker(env, worker):
    """No beat runs here: the worker's own transaction queues the delivery as it commits."""
    from services.models import ScanSession
    from services.queue import create_celery, stage_signature

    factory = job_database(_settings(env).database_url)
    with transaction(factory) as db:
        db.add(ScanSession(id="s2", tenant_id="t1", state="finalised", recording_key=None))
        db.flush()
        db.add(Job(id="j2", tenant_id="t1", session_id="s2", plan=["stage1", "export"]))
    with Receiver([]) as receiver:
        with transaction(factory) as db:
            receiver.secret = webhooks.create_endpoint(db, "t1", receiver.url,
                                                       ["job.failed"]).secret
        stage_signature(create_celery(_settings(env)), "stage1", "j2").apply_async()
        _wait_for(lambda: receiver.received, 45, "no job.failed arrived", worker)
    (got,) = receiver.received
    assert got["error"] is None
    event = json.loads(got["body"])
    assert event["type"] == "job.failed" and event["data"]["job"]["id"] == "j2"
    assert "recording was deleted" in event["data"]["error"]


def test_an_endpoint_that_answers_too_late_fails_the_attempt(env, tmp_path):
    """The delivery function alone (no broker): a timeout is an error with no status code,
    and the next attempt is scheduled."""
    from services.worker.settings import WorkerSettings
    from services.worker.webhooks import deliver

    settings = WorkerSettings(env="test", secret_key="s", data_dir=tmp_path / "d",
                              webhook_timeout_s=0.3, webhook_backoff_s=60)
    factory = job_database(settings.database_url)
    with transaction(factory) as db:
        db.add(Job(id="j1", tenant_id="t1", session_id="s1", state="running",
                   plan=["stage1", "export"], current_stage="stage1",
                   stages={"stage1": {"state": "running"}}))
    with Receiver([200], delay_s=1.0) as receiver:
        with transaction(factory) as db:
            webhooks.create_endpoint(db, "t1", receiver.url)
        with transaction(factory) as db:
            jobs.fail_job(db, "j1", "stage1", "stage1: no person found")
        with factory() as db:
            delivery_id = db.query(WebhookDelivery.id).scalar()
        outcome, wait_s = deliver(factory, settings, delivery_id)
        assert outcome == "retry" and 59 < wait_s <= 60
        assert deliver(factory, settings, delivery_id)[0] == "not-due"
    with factory() as db:
        endpoint_id = db.query(WebhookEndpoint.id).scalar()
        rows, attempts, _, _ = webhooks.deliveries(db, endpoint_id, "t1")
    (only,) = attempts[rows[0].id]
    assert only.status_code is None and only.error == "timed out after 0.3 s"
    assert only.next_retry_at is not None
