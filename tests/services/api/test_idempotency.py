"""An Idempotency-Key makes a retried create safe: the same request answers what the first
did, a different one 422, per API key; non-2xx answers are not kept."""

from __future__ import annotations

import pytest
from sqlalchemy import func, select

from services.models import IdempotencyRecord, ScanSession

pytestmark = pytest.mark.unit


def _sessions(gw) -> int:
    with gw.client.app.state.db() as db:
        return db.scalar(select(func.count()).select_from(ScanSession))


def test_the_same_request_with_the_same_key_creates_one_session(gateway):
    gw = gateway
    h = gw.h(**{"Idempotency-Key": "create-1"})
    first = gw.client.post("/v1/sessions", json={"label": "kiosk-3"}, headers=h)
    again = gw.client.post("/v1/sessions", json={"label": "kiosk-3"}, headers=h)
    assert first.status_code == again.status_code == 201
    assert again.json() == first.json() and again.headers["idempotent-replayed"] == "true"
    assert "idempotent-replayed" not in first.headers
    assert again.headers["x-request-id"] != first.headers["x-request-id"]
    assert _sessions(gw) == 1
    # another body with the same key: refused, nothing made
    r = gw.client.post("/v1/sessions", json={"label": "kiosk-4"}, headers=h)
    assert r.status_code == 422 and r.json()["code"] == "idempotency-key-reused"
    assert r.headers["content-type"] == "application/problem+json"
    # another API key's same key is its own
    other = gw.client.post("/v1/sessions", json={"label": "kiosk-3"},
                           headers=gw.h("admin", **{"Idempotency-Key": "create-1"}))
    assert other.status_code == 201 and other.json()["id"] != first.json()["id"]
    assert _sessions(gw) == 2


def test_a_refused_request_is_not_kept_and_bad_keys_are_refused(gateway):
    gw = gateway
    h = gw.h(**{"Idempotency-Key": "k-2"})
    assert gw.client.post("/v1/sessions", json={"subject_sex": "x"}, headers=h
                          ).status_code == 422
    with gw.client.app.state.db() as db:
        assert db.scalar(select(func.count()).select_from(IdempotencyRecord)) == 0
    assert gw.client.post("/v1/sessions", json={"subject_sex": "x"}, headers=h
                          ).json()["code"] == "validation-error"  # answered anew
    r = gw.client.post("/v1/sessions", json={}, headers=gw.h(**{"Idempotency-Key": "a b"}))
    assert r.status_code == 400 and "Idempotency-Key" in r.json()["detail"]
    assert gw.client.post("/v1/sessions", json={}, headers={"Idempotency-Key": "k"}
                          ).status_code == 401


def test_a_finalise_retried_with_its_key_queues_one_job(gateway, recording_tar):
    gw = gateway
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    assert gw.client.put(f"/v1/sessions/{sid}/recording", content=recording_tar.read_bytes(),
                         headers=gw.h()).status_code == 200
    h = gw.h(**{"Idempotency-Key": f"finalise-{sid}"})
    first = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=h)
    again = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=h)
    assert first.status_code == again.status_code == 202
    assert again.json()["id"] == first.json()["id"]
    without = gw.client.post(f"/v1/sessions/{sid}/finalise", headers=gw.h())
    assert without.status_code == 409  # without the key: the session is finalised already


def test_the_openapi_declares_the_header_where_it_is_taken(gateway):
    paths = gateway.client.get("/openapi.json").json()["paths"]
    for path in ("/v1/sessions", "/v1/sessions/{session_id}/finalise"):
        op = paths[path]["post"]
        assert "Idempotency-Key" in {p["name"] for p in op["parameters"]}
        assert "409" in op["responses"] and "422" in op["responses"]
    assert "Idempotency-Key" not in {p["name"] for p in paths["/v1/keys"]["post"]["parameters"]}
