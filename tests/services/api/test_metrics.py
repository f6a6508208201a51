import pytest

pytestmark = pytest.mark.unit


def test_metrics_count_requests_by_route_and_jobs_by_state(gateway):
    gw = gateway
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    for _ in range(3):
        gw.client.get(f"/v1/sessions/{sid}", headers=gw.h())
    gw.client.get("/v1/sessions/nope", headers=gw.h())
    text = gw.client.get("/metrics").text
    assert ('delta_http_requests_total{method="GET",route="/v1/sessions/{session_id}",'
            'status="200"} 3.0') in text
    assert 'route="/v1/sessions/{session_id}",status="404"} 1.0' in text
    assert 'delta_jobs{state="queued"} 0.0' in text
    assert "delta_http_request_duration_seconds_bucket" in text
    assert sid not in text
