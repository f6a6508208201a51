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


def test_a_405_names_every_method_of_the_path_in_allow(gateway):
    """Starlette names only the first route that matched the path; ``Allow`` lists them all
    (GET and DELETE of /v1/avatars/{id} are two routes)."""
    r = gateway.client.request("OPTIONS", "/v1/avatars/abc", headers=gateway.h("admin"))
    _problem(r, 405, "method-not-allowed")
    assert r.headers["allow"] == "DELETE, GET"
    r = gateway.client.put("/v1/tenants", headers=gateway.h("admin"))
    assert r.status_code == 405 and r.headers["allow"] == "GET, POST"


def test_an_undeclared_method_on_a_download_is_405_not_an_invalid_id(gateway):
    """``/v1/avatars/<id>.glb`` is the download's path alone: DELETE there is 405 (it once
    reached DELETE /v1/avatars/{avatar_id} and answered 422 for the dot in the id)."""
    for suffix in ("glb", "obj.zip", "ply"):
        r = gateway.client.delete(f"/v1/avatars/abc.{suffix}", headers=gateway.h("admin"))
        _problem(r, 405, "method-not-allowed")
        assert r.headers["allow"] == "GET"
    r = gateway.client.get("/v1/avatars/abc", headers=gateway.h("read"))
    _problem(r, 404, "not-found")


def test_the_openapi_declares_what_the_gateway_does_with_any_request_id(gateway):
    """Any X-Request-ID is taken (an invalid one replaced), so the OpenAPI must not declare a
    pattern that a client would read as "refused otherwise"."""
    spec = gateway.client.get("/openapi.json").json()
    param = next(p for p in spec["paths"]["/v1/sessions"]["post"]["parameters"]
                 if p["name"] == "X-Request-ID")
    assert param["schema"] == {"type": "string"}
    r = gateway.client.post("/v1/sessions", json={}, headers=gateway.h(**{
        "X-Request-ID": "x" * 300}))
    assert r.status_code == 201 and r.headers["x-request-id"] != "x" * 300


def test_operations_that_read_a_body_or_headers_declare_400(gateway):
    spec = gateway.client.get("/openapi.json").json()
    assert "400" in spec["paths"]["/v1/sessions/{session_id}/recording"]["put"]["responses"]
    assert "400" in spec["paths"]["/v1/uploads/"]["post"]["responses"]
    assert "400" in spec["paths"]["/v1/uploads/{upload_id}"]["patch"]["responses"]
    r = gateway.client.post("/v1/sessions", json={}, headers=gateway.h())
    sid = r.json()["id"]
    r = gateway.client.put(f"/v1/sessions/{sid}/recording", content=b"", headers=gateway.h())
    _problem(r, 400, "bad-request")
