"""Every error is an RFC 9457 problem with a stable code and the request id; every response
carries X-Request-ID, rate-limited ones their RateLimit fields."""

from __future__ import annotations

import pytest

from services.errors import PROBLEMS

pytestmark = pytest.mark.unit

MEMBERS = {"type", "title", "status", "detail", "instance", "code", "request_id"}


def _problem(r, status: int, code: str) -> dict:
    assert r.status_code == status, (r.status_code, r.text)
    assert r.headers["content-type"] == "application/problem+json"
    body = r.json()
    assert set(body) >= MEMBERS, body
    assert body["status"] == status and body["code"] == code
    assert body["type"] == f"/problems/{code}" and body["title"] == PROBLEMS[code].title
    assert isinstance(body["detail"], str) and body["detail"]
    assert body["request_id"] == r.headers["x-request-id"]
    return body


def test_errors_of_every_kind_are_problems(gateway):
    gw, c = gateway, gateway.client
    body = _problem(c.get("/v1/jobs"), 401, "unauthenticated")
    assert body["instance"] == "/v1/jobs"
    _problem(c.get("/v1/jobs", headers={"X-API-Key": "dk_nope_nope"}), 401, "unauthenticated")
    _problem(c.post("/v1/sessions", json={}, headers=gw.h("read")), 403, "forbidden")
    _problem(c.get("/v1/jobs/abc", headers=gw.h("read")), 404, "not-found")
    _problem(c.get("/v1/no-such-route"), 404, "not-found")
    _problem(c.put("/healthz"), 405, "method-not-allowed")
    body = _problem(c.post("/v1/sessions", json={"subject_sex": "x"}, headers=gw.h()), 422,
                    "validation-error")
    assert body["errors"][0]["loc"] == ["body", "subject_sex"]
    sid = c.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    _problem(c.post(f"/v1/sessions/{sid}/finalise", headers=gw.h()), 409, "conflict")


def test_every_problem_type_is_described_by_the_gateway(gateway):
    c = gateway.client
    listed = {p["code"]: p for p in c.get("/problems").json()}
    assert set(listed) == set(PROBLEMS)
    page = c.get("/problems/rate-limited").json()
    assert page["status"] == 429 and page["type"] == "/problems/rate-limited"
    _problem(c.get("/problems/nope"), 404, "not-found")


def test_an_unexpected_exception_is_a_500_problem_with_the_request_id(tmp_path, caplog):
    from fastapi.testclient import TestClient

    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path)

    @gw.client.app.get("/boom")
    def boom() -> None:
        raise RuntimeError("kaput")

    with TestClient(gw.client.app, raise_server_exceptions=False) as c:
        r = c.get("/boom", headers={"X-Request-ID": "req-500"})
    body = _problem(r, 500, "internal-error")
    assert body["request_id"] == "req-500" and "req-500" in body["detail"]
    assert "kaput" not in body["detail"]  # the message stays in the log
    logged = [rec for rec in caplog.records if getattr(rec, "request_id", None) == "req-500"]
    assert logged and logged[0].exc_info is not None


def test_a_valid_request_id_is_echoed_an_invalid_one_replaced(gateway):
    c = gateway.client
    assert c.get("/healthz", headers={"X-Request-ID": "kiosk-3.42:a_b"}).headers[
        "x-request-id"] == "kiosk-3.42:a_b"
    for bad in ("x" * 129, "has space", "new\\nline", ""):
        rid = c.get("/healthz", headers={"X-Request-ID": bad}).headers["x-request-id"]
        assert rid != bad and len(rid) == 32 and int(rid, 16) >= 0
    a, b = (c.get("/healthz").headers["x-request-id"] for _ in range(2))
    assert a != b


def test_rate_limited_routes_send_ratelimit_fields(tmp_path):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, rate_limit_per_s=1.0, rate_limit_burst=10)
    remaining = []
    for _ in range(3):
        r = gw.client.get("/v1/jobs", headers=gw.h("read"))
        assert r.headers["ratelimit-limit"] == "10"
        assert r.headers["ratelimit-policy"] == "10;w=10"
        remaining.append(int(r.headers["ratelimit-remaining"]))
        assert 0 < int(r.headers["ratelimit-reset"]) <= 10
    assert remaining == [9, 8, 7]
    assert "ratelimit-limit" not in gw.client.get("/healthz").headers  # not rate-limited
