import pytest

from services.api.routes.dashboard import DASHBOARD_DIR

pytestmark = pytest.mark.unit


def test_me_names_the_key_and_its_scopes(gateway):
    gw = gateway
    me = gw.client.get("/v1/me", headers=gw.h("read")).json()
    assert me["name"] == "test-read" and me["scopes"] == ["read"] and me["tenant_id"]
    assert gw.client.get("/v1/me", headers=gw.h("upload")).json()["scopes"] == ["upload"]
    bearer = {"Authorization": f"Bearer {gw.keys['admin']}"}
    assert gw.client.get("/v1/me", headers=bearer).json()["scopes"] == ["admin"]
    r = gw.client.get("/v1/me", headers={"X-API-Key": "dk_nope_nope"})
    assert r.status_code == 401 and r.json()["detail"] == "unknown or revoked API key"


def test_the_dashboard_is_served_same_origin_only(gateway):
    gw = gateway
    r = gw.client.get("/", follow_redirects=False)
    assert r.status_code == 307 and r.headers["location"] == "/dashboard/"
    page = gw.client.get("/dashboard/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert page.text == (DASHBOARD_DIR / "index.html").read_text()
    csp = page.headers["content-security-policy"]
    assert "default-src 'self'" in csp and "script-src 'self'" in csp and "http" not in csp
    js = gw.client.get("/dashboard/app.js")
    assert js.status_code == 200 and "javascript" in js.headers["content-type"]
    assert gw.client.get("/dashboard/style.css").headers["content-type"].startswith("text/css")


def test_nothing_outside_the_build_is_served(gateway):
    gw = gateway
    for path in ("/dashboard/nope.js", "/dashboard/../routes/dashboard.py",
                 "/dashboard/%2e%2e/routes/dashboard.py", "/dashboard/..%2Fapp.py"):
        r = gw.client.get(path)
        assert r.status_code == 404, path
        assert "def " not in r.text
