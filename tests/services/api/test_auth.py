import pytest

from tests.services.api.conftest import make_gateway

pytestmark = pytest.mark.unit


def test_missing_wrong_and_revoked_keys_are_401_with_json(gateway):
    c = gateway.client
    r = c.get("/v1/jobs")
    assert r.status_code == 401 and "missing API key" in r.json()["detail"]
    r = c.get("/v1/jobs", headers={"X-API-Key": gateway.keys["read"] + "x"})
    assert r.status_code == 401 and "unknown or revoked" in r.json()["detail"]
    from services.db import transaction
    from services.keys import revoke_key

    key_id = gateway.keys["read"].split("_")[1]
    with transaction(c.app.state.db) as db:
        revoke_key(db, key_id)
    assert c.get("/v1/jobs", headers=gateway.h("read")).status_code == 401


def test_scopes_are_checked_and_admin_holds_all(gateway):
    c = gateway.client
    r = c.post("/v1/sessions", json={}, headers=gateway.h("read"))
    assert r.status_code == 403 and "upload" in r.json()["detail"]
    assert c.post("/v1/sessions", json={}, headers=gateway.h("upload")).status_code == 201
    assert c.post("/v1/sessions", json={}, headers=gateway.h("admin")).status_code == 201
    assert c.get("/v1/jobs", headers=gateway.h("read")).status_code == 200
    assert c.get("/v1/avatars/nope", headers=gateway.h("upload")).status_code == 403


def test_bearer_header_is_accepted(gateway):
    r = gateway.client.get("/v1/jobs", headers={"Authorization": f"Bearer {gateway.keys['read']}"})
    assert r.status_code == 200 and r.json()["total"] == 0


def test_rate_limit_per_key(tmp_path):
    gw = make_gateway(tmp_path, rate_limit_per_s=0.01, rate_limit_burst=3)
    codes = [gw.client.get("/v1/jobs", headers=gw.h("read")).status_code for _ in range(5)]
    assert codes == [200, 200, 200, 429, 429]
    r = gw.client.get("/v1/jobs", headers=gw.h("read"))
    assert "rate limit" in r.json()["detail"] and r.json()["code"] == "rate-limited"
    # a token comes back after 1 / 0.01 = 100 s; the bucket is full after 300 s
    assert 99 <= int(r.headers["retry-after"]) <= 100
    assert r.headers["ratelimit-limit"] == "3" and r.headers["ratelimit-remaining"] == "0"
    assert 297 <= int(r.headers["ratelimit-reset"]) <= 300
    assert r.headers["ratelimit-policy"] == "3;w=300"
    assert gw.client.get("/v1/jobs", headers=gw.h("admin")).status_code == 200  # its own bucket


def test_cors_allows_only_the_dashboard_origin(tmp_path):
    gw = make_gateway(tmp_path, cors_origins=["https://dash.example.org"])
    pre = {"Access-Control-Request-Method": "GET", "Access-Control-Request-Headers": "x-api-key"}
    ok = gw.client.options("/v1/jobs", headers={"Origin": "https://dash.example.org", **pre})
    assert ok.headers["access-control-allow-origin"] == "https://dash.example.org"
    bad = gw.client.options("/v1/jobs", headers={"Origin": "https://evil.example", **pre})
    assert "access-control-allow-origin" not in bad.headers
