"""``/v1/webhooks`` (#24): a tenant's admin registers, lists, reads and deletes its endpoints
and reads their delivery log; bad input answers 400 with a problem naming it."""

import pytest

from services import jobs
from services.db import transaction
from services.models import Job, ScanSession
from tests.services.api.conftest import make_gateway
from tests.services.api.test_tenancy import Tenants

pytestmark = pytest.mark.unit

HOOK = "https://apps.example/delta-hook"


@pytest.fixture()
def tenants(tmp_path):
    gw = make_gateway(tmp_path)
    with gw.client:
        yield Tenants(gw)


def test_an_admin_registers_an_endpoint_and_sees_its_secret_once(tenants):
    c = tenants.client
    r = c.post("/v1/webhooks", json={"url": HOOK, "events": ["avatar.ready"],
                                     "description": "the shop app"}, headers=tenants.h("a"))
    assert r.status_code == 201, r.text
    made = r.json()
    assert made["tenant_id"] == "a" and made["url"] == HOOK
    assert made["events"] == ["avatar.ready"] and made["secret"].startswith("whsec_")
    everything = c.post("/v1/webhooks", json={"url": HOOK}, headers=tenants.h("a")).json()
    assert everything["events"] == ["job.stage_completed", "avatar.ready", "job.failed"]
    listed = c.get("/v1/webhooks", headers=tenants.h("a")).json()
    assert [w["id"] for w in listed] == [made["id"], everything["id"]]
    assert all("secret" not in w for w in listed)
    read = c.get(f"/v1/webhooks/{made['id']}", headers=tenants.h("a")).json()
    assert "secret" not in read and read["description"] == "the shop app"
    actions = [e["action"] for e in c.get("/v1/audit", params={"object_id": made["id"]},
                                          headers=tenants.h("a")).json()["items"]]
    assert actions == ["webhook.create"]


def test_another_tenants_endpoints_answer_like_missing_ones(tenants):
    c = tenants.client
    made = c.post("/v1/webhooks", json={"url": HOOK}, headers=tenants.h("a")).json()
    assert c.get("/v1/webhooks", headers=tenants.h("b")).json() == []
    for method, path in (("GET", ""), ("DELETE", ""), ("GET", "/deliveries")):
        theirs = c.request(method, f"/v1/webhooks/{made['id']}{path}", headers=tenants.h("b"))
        missing = c.request(method, f"/v1/webhooks/0123456789abcdef{path}",
                            headers=tenants.h("b"))
        assert theirs.status_code == missing.status_code == 404
        assert theirs.json()["detail"].startswith("no webhook endpoint")


@pytest.mark.parametrize("scope", ["upload", "read"])
def test_only_admin_keys_manage_endpoints(tenants, scope):
    r = tenants.client.post("/v1/webhooks", json={"url": HOOK}, headers=tenants.h("a", scope))
    assert r.status_code == 403
    assert tenants.client.get("/v1/webhooks", headers=tenants.h("a", scope)).status_code == 403


@pytest.mark.parametrize(("body", "status", "says"), [
    ({"url": "ftp://apps.example/x"}, 422, "url must start with http:// or https://"),
    ({"url": "apps.example/x"}, 422, "url must start with http:// or https://"),
    ({"url": "https://me:pw@apps.example/x"}, 422, "user name or password"),
    ({"url": "https://apps.example:99999/x"}, 422, "port of up to 4 digits"),
    ({"url": HOOK, "events": ["job.done"]}, 422, "events.0: Input should be 'job.stage_"),
    ({"url": HOOK, "events": "avatar.ready"}, 422, "events"),
    ({"events": ["avatar.ready"]}, 422, "url"),
    ({"url": HOOK, "secret": "mine"}, 422, "secret"),
])
def test_bad_input_answers_a_problem_naming_it(tenants, body, status, says):
    r = tenants.client.post("/v1/webhooks", json=body, headers=tenants.h("a"))
    assert r.status_code == status, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert says in r.json()["detail"]
    assert tenants.client.get("/v1/webhooks", headers=tenants.h("a")).json() == []


def test_the_delivery_log_shows_each_event_and_a_deleted_endpoint_gets_no_more(tenants):
    c = tenants.client
    made = c.post("/v1/webhooks", json={"url": HOOK, "events": ["job.failed"]},
                  headers=tenants.h("a")).json()
    with transaction(c.app.state.db) as db:
        db.add(ScanSession(id="s1", tenant_id="a", state="finalised"))
        db.flush()
        for job_id in ("j1", "j2"):
            db.add(Job(id=job_id, tenant_id="a", session_id="s1", state="running",
                       plan=["stage1", "export"]))
    with transaction(c.app.state.db) as db:
        jobs.fail_job(db, "j1", "stage1", "stage1: no person found")
    log = c.get(f"/v1/webhooks/{made['id']}/deliveries", headers=tenants.h("a")).json()
    assert log["total"] == 1
    (delivery,) = log["items"]
    assert delivery["event_type"] == "job.failed" and delivery["state"] == "pending"
    assert delivery["attempts"] == 0 and delivery["log"] == []
    assert delivery["payload"]["data"]["error"] == "stage1: no person found"
    assert delivery["payload"]["id"] == delivery["event_id"]
    gone = c.delete(f"/v1/webhooks/{made['id']}", headers=tenants.h("a"))
    assert gone.status_code == 200
    assert c.get(f"/v1/webhooks/{made['id']}", headers=tenants.h("a")).status_code == 404
    assert c.get("/v1/webhooks", headers=tenants.h("a")).json() == []
    with transaction(c.app.state.db) as db:
        jobs.fail_job(db, "j2", "stage1", "stage1: no person found")
    log = c.get(f"/v1/webhooks/{made['id']}/deliveries", headers=tenants.h("a")).json()
    assert log["total"] == 1 and log["items"][0]["state"] == "cancelled"
    bad = c.get(f"/v1/webhooks/{made['id']}/deliveries", params={"limit": 0},
                headers=tenants.h("a"))
    assert bad.status_code == 422
