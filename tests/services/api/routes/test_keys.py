import pytest

from tests.services.api.conftest import make_gateway
from tests.services.api.test_tenancy import Tenants

pytestmark = pytest.mark.unit


@pytest.fixture()
def tenants(tmp_path):
    gw = make_gateway(tmp_path)
    with gw.client:
        yield Tenants(gw)


def test_admins_manage_the_keys_of_their_own_tenant_only(tenants):
    c = tenants.client
    r = c.post("/v1/keys", json={"name": "kiosk-9", "scopes": ["upload"]},
               headers=tenants.h("a"))
    assert r.status_code == 201, r.text
    made = r.json()
    assert made["tenant_id"] == "a" and made["key"].startswith(f"dk_{made['id']}_")
    assert c.get("/v1/jobs", headers={"X-API-Key": made["key"]}).status_code == 200
    listed = c.get("/v1/keys", headers=tenants.h("a")).json()
    assert made["id"] in {k["id"] for k in listed} and all("key" not in k for k in listed)
    assert made["id"] not in {k["id"] for k in c.get("/v1/keys", headers=tenants.h("b")).json()}
    theirs = c.delete(f"/v1/keys/{made['id']}", headers=tenants.h("b"))
    missing = c.delete("/v1/keys/0123456789abcdef", headers=tenants.h("b"))
    assert theirs.status_code == missing.status_code == 404
    assert c.post("/v1/keys", json={"name": "x", "scopes": ["operator"]},
                  headers=tenants.h("a")).status_code == 422
    assert c.post("/v1/keys", json={"name": "x", "scopes": ["read"]},
                  headers=tenants.h("a", "upload")).status_code == 403
    revoked = c.delete(f"/v1/keys/{made['id']}", headers=tenants.h("a")).json()
    assert revoked["revoked_at"]
    c.app.state.keys._keys.clear()  # the gateway's 5 s key cache
    assert c.get("/v1/jobs", headers={"X-API-Key": made["key"]}).status_code == 401
    actions = [e["action"] for e in c.get("/v1/audit", params={"object_id": made["id"]},
                                          headers=tenants.h("a")).json()["items"]]
    assert actions == ["key.revoke", "key.create"]
