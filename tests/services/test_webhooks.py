"""Webhooks (#24): signing and its verification, the checks of an endpoint, and the events a
job's transactions record (``services.webhooks``)."""

from __future__ import annotations

import json
import time
from datetime import timedelta

import pytest
from sqlalchemy import func, select

from delta_cli.webhooks import EVENT_TYPES as CLI_EVENT_TYPES
from services import jobs, webhooks
from services.db import transaction
from services.models import (
    Job,
    WebhookAttempt,
    WebhookDelivery,
    WebhookEndpoint,
    WebhookEvent,
    utcnow,
)
from services.webhooks import WebhookError, verify_signature
from tests.services.conftest import job_database

SECRET = "whsec_test-secret"
BODY = b'{"data":{"job":{"id":"j1"}},"id":"evt_1","type":"job.failed"}'


# --- signing --------------------------------------------------------------------------------


def test_a_signature_made_with_the_secret_verifies():
    header = webhooks.signature_header(SECRET, BODY)
    assert header.startswith("t=") and ",v1=" in header
    verify_signature(SECRET, header, BODY)


def test_the_signature_is_the_hmac_of_the_timestamp_and_the_body():
    import hashlib
    import hmac

    header = webhooks.signature_header(SECRET, BODY, timestamp=1_700_000_000)
    expected = hmac.new(SECRET.encode(), b"1700000000." + BODY, hashlib.sha256).hexdigest()
    assert header == f"t=1700000000,v1={expected}"


def test_a_bad_secret_fails():
    header = webhooks.signature_header(SECRET, BODY)
    with pytest.raises(ValueError, match="no signature matches"):
        verify_signature("whsec_another", header, BODY)


def test_a_tampered_body_fails():
    header = webhooks.signature_header(SECRET, BODY)
    with pytest.raises(ValueError, match="no signature matches"):
        verify_signature(SECRET, header, BODY.replace(b"j1", b"j2"))


def test_a_stale_or_future_timestamp_fails_even_when_signed_right():
    now = time.time()
    old = webhooks.signature_header(SECRET, BODY, timestamp=int(now) - 301)
    with pytest.raises(ValueError, match="beyond the tolerance of 300 s"):
        verify_signature(SECRET, old, BODY, tolerance_s=300, now=now)
    verify_signature(SECRET, old, BODY, tolerance_s=600, now=now)
    future = webhooks.signature_header(SECRET, BODY, timestamp=int(now) + 301)
    with pytest.raises(ValueError, match="tolerance"):
        verify_signature(SECRET, future, BODY, tolerance_s=300, now=now)


def test_a_timestamp_changed_after_signing_fails():
    header = webhooks.signature_header(SECRET, BODY, timestamp=int(time.time()) - 10)
    t, v1 = header.split(",")
    moved = f"t={int(t[2:]) + 5},{v1}"
    with pytest.raises(ValueError, match="no signature matches"):
        verify_signature(SECRET, moved, BODY)


@pytest.mark.parametrize("header", ["", "v1=abc", "t=abc,v1=abc", "t=NOW"])
def test_a_malformed_header_fails(header):
    header = header.replace("NOW", str(int(time.time())))  # ids stay the same for every worker
    with pytest.raises(ValueError, match="malformed"):
        verify_signature(SECRET, header, BODY)


def test_any_of_several_v1_signatures_may_match():
    t = int(time.time())
    good = webhooks.sign(SECRET, t, BODY)
    verify_signature(SECRET, f"t={t},v1={'0' * 64},v1={good}", BODY)


def test_backoff_doubles_up_to_its_maximum():
    assert [webhooks.backoff_s(a, 30, 200) for a in range(1, 6)] == [30, 60, 120, 200, 200]


def test_the_body_is_compact_sorted_json():
    payload = {"type": "avatar.ready", "id": "evt_1", "data": {"b": 1, "a": "é"}}
    body = webhooks.encode(payload)
    assert body == '{"data":{"a":"é","b":1},"id":"evt_1","type":"avatar.ready"}'.encode()
    assert json.loads(body) == payload


# --- what an endpoint may be ----------------------------------------------------------------


@pytest.mark.parametrize("url", ["ftp://h.example/x", "h.example/x", "javascript:alert(1)",
                                 "http:///path", "https://user:pw@h.example/x",
                                 "https://h.example/a b", "http://h.example:99999/",
                                 "https://h.example/" + "x" * 2000])
def test_a_url_that_is_not_plain_http_is_refused(url):
    with pytest.raises(WebhookError):
        webhooks.check_url(url)


def test_http_and_https_urls_are_accepted():
    for url in ("http://127.0.0.1:8080/hook", "https://apps.example/delta?x=1"):
        assert webhooks.check_url(url) == url


def test_event_types_default_to_all_and_unknown_ones_are_named():
    assert webhooks.check_events(None) == list(webhooks.EVENT_TYPES)
    assert webhooks.check_events(["job.failed", "avatar.ready", "job.failed"]) == [
        "avatar.ready", "job.failed"]
    with pytest.raises(WebhookError, match="'job.done'"):
        webhooks.check_events(["job.failed", "job.done"])


def test_the_command_line_offers_the_event_types_of_the_service():
    assert CLI_EVENT_TYPES == webhooks.EVENT_TYPES


# --- events recorded by a job's transactions ------------------------------------------------


@pytest.fixture()
def factory(tmp_path):
    factory = job_database(f"sqlite:///{tmp_path / 'jobs.sqlite'}")
    with transaction(factory) as db:
        db.add(Job(id="j1", tenant_id="t1", session_id="s1", state="running",
                   plan=["stage1", "export"], current_stage="stage1",
                   stages={"stage1": {"state": "running"}}))
    return factory


@pytest.fixture()
def dispatched():
    """What the dispatcher is handed after each commit."""
    calls: list[list[str]] = []
    webhooks.on_commit(calls.append)
    yield calls
    webhooks.on_commit(None)


def _endpoint(factory, events=None, tenant_id="t1") -> str:
    with transaction(factory) as db:
        return webhooks.create_endpoint(db, tenant_id, "http://127.0.0.1:9/h", events).id


def _sent(factory) -> list[tuple[str, str, dict]]:
    with factory() as db:
        rows = db.execute(select(WebhookDelivery.endpoint_id, WebhookEvent.type,
                                 WebhookEvent.payload)
                          .join(WebhookEvent, WebhookEvent.id == WebhookDelivery.event_id)
                          .order_by(WebhookEvent.created_at, WebhookDelivery.id)).all()
    return [tuple(r) for r in rows]


def test_a_stage_and_the_export_record_their_events_for_the_endpoints_that_want_them(
        factory, dispatched):
    everything, failures = _endpoint(factory), _endpoint(factory, ["job.failed"])
    with transaction(factory) as db:
        assert jobs.complete_stage(db, "j1", "stage1", 12.34, {})
    with transaction(factory) as db:
        jobs.claim_stage(db, "j1", "export", 20)
        assert jobs.complete_stage(db, "j1", "export", 1.0, {})
    sent = _sent(factory)
    assert [(e, t) for e, t, _ in sent] == [(everything, "job.stage_completed"),
                                           (everything, "job.stage_completed"),
                                           (everything, "avatar.ready")]
    stage1 = sent[0][2]
    assert set(stage1) == {"id", "type", "created_at", "data"}
    assert stage1["id"].startswith("evt_") and stage1["type"] == "job.stage_completed"
    assert stage1["data"]["stage"] == "stage1" and stage1["data"]["seconds"] == 12.34
    assert stage1["data"]["job"]["id"] == "j1"
    assert stage1["data"]["job"]["stages"]["stage1"] == "done"
    ready = sent[2][2]["data"]
    assert ready["job"]["state"] == "succeeded"
    assert ready["avatar"]["id"] == ready["job"]["avatar_id"]
    assert ready["avatar"]["glb"] == f"/v1/avatars/{ready['avatar']['id']}.glb"
    assert failures not in {e for e, _, _ in sent}
    assert [len(ids) for ids in dispatched] == [1, 2]  # once per committed transaction


def test_a_failed_job_records_job_failed(factory, dispatched):
    _endpoint(factory, ["job.failed"])
    with transaction(factory) as db:
        jobs.fail_job(db, "j1", "stage1", "stage1: no person found")
    ((_, kind, payload),) = _sent(factory)
    assert kind == "job.failed"
    assert payload["data"]["error"] == "stage1: no person found"
    assert payload["data"]["stage"] == "stage1"
    assert payload["data"]["job"]["state"] == "failed"
    assert len(dispatched) == 1


def test_a_rolled_back_transaction_records_and_dispatches_nothing(factory, dispatched):
    _endpoint(factory)
    with pytest.raises(RuntimeError), transaction(factory) as db:
        jobs.complete_stage(db, "j1", "stage1", 1.0, {})
        raise RuntimeError("the worker's transaction fails")
    with transaction(factory) as db:  # a later transaction of the same kind of session
        jobs.record_heartbeat(db, "j1", "stage1")
    assert _sent(factory) == [] and dispatched == []


def test_no_endpoint_no_event(factory, dispatched):
    with transaction(factory) as db:
        jobs.complete_stage(db, "j1", "stage1", 1.0, {})
    with factory() as db:
        assert db.scalar(select(func.count()).select_from(WebhookEvent)) == 0
    assert dispatched == []


def test_another_tenants_and_deleted_endpoints_get_nothing(factory):
    with transaction(factory) as db:
        from services.models import Tenant

        db.add(Tenant(id="t2", name="t2"))
    _endpoint(factory, tenant_id="t2")
    gone = _endpoint(factory)
    with transaction(factory) as db:
        webhooks.delete_endpoint(db, gone, "t1")
    with transaction(factory) as db:
        jobs.complete_stage(db, "j1", "stage1", 1.0, {})
    assert _sent(factory) == []


def _one_delivery(factory) -> str:
    _endpoint(factory)
    with transaction(factory) as db:
        jobs.complete_stage(db, "j1", "stage1", 1.0, {})
    with factory() as db:
        return db.scalar(select(WebhookDelivery.id))


def test_a_delivery_is_held_by_one_worker_at_a_time(factory):
    delivery_id = _one_delivery(factory)
    with transaction(factory) as db:
        first = webhooks.claim(db, delivery_id, hold_s=60)
    with transaction(factory) as db:
        second = webhooks.claim(db, delivery_id, hold_s=60)
    assert isinstance(first, webhooks.Outgoing) and second is None
    assert first.attempt == 1 and first.url == "http://127.0.0.1:9/h"
    assert json.loads(first.body)["type"] == "job.stage_completed"
    with factory() as db:
        assert webhooks.due(db) == []  # held


def test_failed_attempts_back_off_then_give_up_and_each_is_logged(factory):
    delivery_id = _one_delivery(factory)
    waits = []
    for attempt in (1, 2, 3):
        with transaction(factory) as db:
            outgoing = webhooks.claim(db, delivery_id, hold_s=60)
            assert isinstance(outgoing, webhooks.Outgoing) and outgoing.attempt == attempt
        with transaction(factory) as db:
            retry_at = webhooks.record_attempt(db, delivery_id, attempt, 503, "HTTP 503", 7,
                                               max_attempts=3, base_s=10, max_s=15)
        if retry_at is not None:
            waits.append((retry_at - utcnow()).total_seconds())
            with transaction(factory) as db:  # not due yet: the seconds until it is
                assert 0 < webhooks.claim(db, delivery_id, hold_s=60) <= waits[-1]
                db.get(WebhookDelivery, delivery_id).next_attempt_at = utcnow()
    assert retry_at is None
    assert 9 < waits[0] <= 10 and 14 < waits[1] <= 15
    with factory() as db:
        delivery = db.get(WebhookDelivery, delivery_id)
        assert (delivery.state, delivery.attempts, delivery.next_attempt_at) == (
            "failed", 3, None)
        log = db.scalars(select(WebhookAttempt).order_by(WebhookAttempt.attempt)).all()
        assert [(a.attempt, a.status_code, a.error) for a in log] == [
            (1, 503, "HTTP 503"), (2, 503, "HTTP 503"), (3, 503, "HTTP 503")]
        assert [a.next_retry_at is None for a in log] == [False, False, True]
    with transaction(factory) as db:
        assert webhooks.claim(db, delivery_id, hold_s=60) is None  # finished


def test_the_sweeper_finds_deliveries_due_for_its_grace(factory):
    delivery_id = _one_delivery(factory)
    with factory() as db:
        assert webhooks.due(db, grace_s=0) == [delivery_id]
        assert webhooks.due(db, grace_s=60) == []
    with transaction(factory) as db:
        db.get(WebhookDelivery, delivery_id).next_attempt_at = utcnow() - timedelta(minutes=2)
    with factory() as db:
        assert webhooks.due(db, grace_s=60) == [delivery_id]


def test_deleting_an_endpoint_cancels_its_pending_deliveries(factory):
    delivery_id = _one_delivery(factory)
    with factory() as db:
        endpoint_id = db.scalar(select(WebhookEndpoint.id))
    with transaction(factory) as db:
        webhooks.delete_endpoint(db, endpoint_id, "t1")
    with transaction(factory) as db:
        assert webhooks.claim(db, delivery_id, hold_s=60) is None
        assert db.get(WebhookDelivery, delivery_id).state == "cancelled"
        rows, attempts, events, total = webhooks.deliveries(db, endpoint_id, "t1")
        assert total == 1 and rows[0].id == delivery_id  # the log stays readable


def test_the_receivers_copy_in_the_docs_verifies_like_the_service():
    from pathlib import Path

    text = (Path(__file__).parents[2] / "docs" / "webhooks.md").read_text()
    block = next(b.split("\n", 1)[1] for b in text.split("```python")[1:]
                 if "def verify_signature" in b).split("```")[0]
    copied: dict = {}
    exec(compile(block, "docs/webhooks.md", "exec"), copied)  # noqa: S102 (our own docs)
    header = webhooks.signature_header(SECRET, BODY)
    copied["verify_signature"](SECRET, header, BODY)
    for secret, body in (("whsec_another", BODY), (SECRET, BODY + b" ")):
        with pytest.raises(ValueError, match="no signature matches"):
            copied["verify_signature"](secret, header, body)
    stale = webhooks.signature_header(SECRET, BODY, timestamp=int(time.time()) - 301)
    with pytest.raises(ValueError, match="tolerance"):
        copied["verify_signature"](SECRET, stale, BODY)


def test_deleting_a_session_or_purging_a_tenant_deletes_its_webhook_rows(factory, tmp_path):
    from services.deletion import delete_session, purge_tenant
    from services.models import ScanSession, Tenant
    from services.settings import ServiceSettings
    from services.storage import open_storage

    store = open_storage(ServiceSettings(env="test", secret_key="s", data_dir=tmp_path / "d"))
    delivery_id = _one_delivery(factory)
    with transaction(factory) as db:
        outgoing = webhooks.claim(db, delivery_id, hold_s=60)
    with transaction(factory) as db:
        delete_session(db, store, db.get(ScanSession, "s1"), tmp_path / "spool")
    with transaction(factory) as db:  # an attempt that was running meanwhile records nothing
        assert webhooks.record_attempt(db, delivery_id, outgoing.attempt, 200, None, 5, 3, 1,
                                       1) is None
    with factory() as db:
        for table in (WebhookEvent, WebhookDelivery, WebhookAttempt):
            assert db.scalar(select(func.count()).select_from(table)) == 0
        assert db.scalar(select(func.count()).select_from(WebhookEndpoint)) == 1
    with transaction(factory) as db:
        purge_tenant(db, store, db.get(Tenant, "t1"), tmp_path / "spool")
    with factory() as db:
        assert db.scalar(select(func.count()).select_from(WebhookEndpoint)) == 0
