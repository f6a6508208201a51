"""Untrusted input that a database cannot hold or a driver cannot bind is refused at the edge
with a 4xx JSON body naming the field, never a 500 (issue #31): NUL characters in ids, names,
labels and query strings, offsets past a 64-bit integer, null for settings that cannot be
null. (On PostgreSQL, which refuses NUL in text: tests/deploy/test_postgres.py.)"""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.unit


def _refused(r, field: str) -> None:
    assert 400 <= r.status_code < 500, (r.status_code, r.text)
    assert r.headers["content-type"] == "application/problem+json"
    assert field in r.json()["detail"], r.json()


@pytest.mark.parametrize("path", [
    "/v1/sessions/{bad}", "/v1/sessions/{bad}/preview.jpg", "/v1/jobs/{bad}",
    "/v1/avatars/{bad}", "/v1/avatars/{bad}/measurements", "/v1/avatars/{bad}.glb"])
def test_a_nul_in_an_id_path_parameter_answers_4xx_json(gateway, path):
    r = gateway.client.get(path.format(bad="abc%00def"), headers=gateway.h("admin"))
    assert r.status_code == 422  # refused by its form, before any database look-up
    _refused(r, "_id")


def test_a_nul_in_ids_of_other_methods_answers_4xx_json(gateway):
    gw = gateway
    _refused(gw.client.delete("/v1/sessions/a%00", headers=gw.h("admin")), "session_id")
    _refused(gw.client.post("/v1/sessions/a%00/finalise", headers=gw.h()), "session_id")
    _refused(gw.client.put("/v1/sessions/a%00/recording", content=b"x", headers=gw.h()),
             "session_id")
    _refused(gw.client.post("/v1/jobs/a%00/cancel", headers=gw.h()), "job_id")
    _refused(gw.client.delete("/v1/keys/a%00", headers=gw.h("admin")), "key_id")
    r = gw.client.delete("/v1/uploads/a%00", headers=gw.h(**{"Tus-Resumable": "1.0.0"}))
    _refused(r, "upload_id")


def test_a_nul_in_a_label_or_name_answers_422_naming_the_field(gateway):
    gw = gateway
    r = gw.client.post("/v1/sessions", json={"label": "kiosk\u00003"}, headers=gw.h())
    assert r.status_code == 422
    _refused(r, "label")
    r = gw.client.post("/v1/keys", json={"name": "a\u0000b", "scopes": ["read"]},
                       headers=gw.h("admin"))
    assert r.status_code == 422
    _refused(r, "name")


def test_a_nul_in_query_strings_and_tus_metadata_answers_4xx(gateway):
    import base64

    gw = gateway
    _refused(gw.client.get("/v1/jobs?session_id=a%00", headers=gw.h("read")), "session_id")
    _refused(gw.client.get("/v1/audit?action=a%00", headers=gw.h("admin")), "action")
    _refused(gw.client.get("/v1/audit?object_id=a%00", headers=gw.h("admin")), "object_id")
    r = gw.client.post("/v1/uploads/", headers=gw.h(**{
        "Tus-Resumable": "1.0.0", "Upload-Length": "10",
        "Upload-Metadata": "session_id " + base64.b64encode(b"ab\x00").decode()}))
    _refused(r, "session_id")


@pytest.mark.parametrize("offset", [str(2**63), str(2**64), "-1", str(2**31 + 1)])
@pytest.mark.parametrize("listing", ["/v1/jobs", "/v1/audit"])
def test_offsets_out_of_range_answer_422(gateway, listing, offset):
    r = gateway.client.get(f"{listing}?offset={offset}", headers=gateway.h("admin"))
    assert r.status_code == 422
    _refused(r, "offset")


def test_the_largest_offset_is_answered(gateway):
    r = gateway.client.get(f"/v1/jobs?offset={2**31}", headers=gateway.h("read"))
    assert r.status_code == 200 and r.json()["items"] == []


@pytest.mark.parametrize("field", ["anonymise_faces", "name"])
def test_null_for_settings_that_cannot_be_null_answers_422(gateway, field):
    gw = gateway
    r = gw.client.patch("/v1/tenant", json={field: None}, headers=gw.h("admin"))
    assert r.status_code == 422
    _refused(r, field)
    r = gw.client.patch("/v1/tenant", json={"name": "a\u0000b"}, headers=gw.h("admin"))
    _refused(r, "name")
    # a null retention period still clears it; absent fields stay as they are
    r = gw.client.patch("/v1/tenant", json={"avatar_retention_days": None},
                        headers=gw.h("admin"))
    assert r.status_code == 200 and r.json()["anonymise_faces"] is False


@pytest.mark.parametrize("days", [10**24, 2**63, 36501])
def test_a_retention_period_past_a_century_answers_422_not_an_overflow(gateway, days):
    """A huge ``avatar_retention_days`` once reached ``timedelta`` and answered 500
    (OverflowError); the settings are bounded to 36500 days."""
    for path in ("/v1/tenant", "/v1/tenants/default"):
        r = gateway.client.patch(path, json={"avatar_retention_days": days},
                                 headers=gateway.h("admin"))
        assert r.status_code in (403, 422), (path, r.status_code, r.text)
        if r.status_code == 422:
            _refused(r, "avatar_retention_days")
    r = gateway.client.patch("/v1/tenant", json={"avatar_retention_days": 36500},
                             headers=gateway.h("admin"))
    assert r.status_code == 200 and r.json()["avatar_retention_days"] == 36500


@pytest.mark.parametrize("body", [{"anonymise_faces": 0}, {"anonymise_faces": "yes"},
                                  {"recording_retention_days": "30"},
                                  {"recording_retention_days": True},
                                  {"recording_retention_days": 30.5}])
def test_a_json_value_of_another_type_is_refused_not_coerced(gateway, body):
    """The schema says boolean or integer: 0, "yes", "30" and true are not (pydantic's lax
    mode used to read them as such)."""
    r = gateway.client.patch("/v1/tenant", json=body, headers=gateway.h("admin"))
    assert r.status_code == 422, r.text
    _refused(r, next(iter(body)))


def test_an_integer_written_with_a_zero_fraction_is_an_integer(gateway):
    r = gateway.client.patch("/v1/tenant", json={"recording_retention_days": 30.0},
                             headers=gateway.h("admin"))
    assert r.status_code == 200 and r.json()["recording_retention_days"] == 30


def test_a_webhook_url_the_schema_refuses_answers_422(gateway):
    for url in ("", "ftp://example.org/x", "http://exa mple.org/", "http://example.org:99999/"):
        r = gateway.client.post("/v1/webhooks", json={"url": url}, headers=gateway.h("admin"))
        assert r.status_code == 422, (url, r.text)
        _refused(r, "url")
    r = gateway.client.post("/v1/webhooks", json={"url": "http://x", "events": ["nope"]},
                            headers=gateway.h("admin"))
    assert r.status_code == 422
    _refused(r, "events")
