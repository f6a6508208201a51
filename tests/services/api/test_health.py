import httpx
import pytest

pytestmark = pytest.mark.integration


def test_serve_answers_health_and_ready(delta_serve):
    r = httpx.get(delta_serve + "/healthz")
    assert r.status_code == 200 and r.json()["status"] == "ok"
    r = httpx.get(delta_serve + "/readyz")
    assert r.status_code == 200 and r.json()["problems"] == []
    assert httpx.get(delta_serve + "/openapi.json").json()["info"]["title"] == "Delta"
