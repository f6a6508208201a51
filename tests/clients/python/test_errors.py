"""The SDK reads the gateway's RFC 9457 problems (code, request id, field errors, Retry-After)
and still reads the older ``{"detail": ...}`` bodies and non-JSON answers."""

import httpx
import pytest
from delta_client import DeltaClient, DeltaClientError

pytestmark = pytest.mark.unit

PROBLEM = {"type": "/problems/validation-error", "title": "Invalid request", "status": 422,
           "detail": "body.label: String should have at most 200 characters",
           "instance": "/v1/sessions", "code": "validation-error", "request_id": "r-1",
           "errors": [{"loc": ["body", "label"], "msg": "too long", "type": "string_too_long"}]}


def _refusal(response: httpx.Response) -> DeltaClientError:
    with (DeltaClient("http://delta.test", "dk_secret",
                      transport=httpx.MockTransport(lambda _: response)) as api,
          pytest.raises(DeltaClientError) as refused):
        api.create_session(label="x")
    return refused.value


def test_a_problem_gives_its_code_request_id_and_field_errors():
    err = _refusal(httpx.Response(422, json=PROBLEM,
                                  headers={"Content-Type": "application/problem+json",
                                           "X-Request-ID": "r-1"}))
    assert err.status == 422 and err.detail == PROBLEM["detail"]
    assert err.code == "validation-error" and err.title == "Invalid request"
    assert err.type == "/problems/validation-error" and err.request_id == "r-1"
    assert err.errors[0]["loc"] == ["body", "label"] and not err.retryable
    assert "request r-1" in str(err)


def test_a_rate_limit_problem_is_retryable_after_its_retry_after():
    body = {**PROBLEM, "status": 429, "code": "rate-limited", "errors": None,
            "detail": "rate limit exceeded"}
    err = _refusal(httpx.Response(429, json=body, headers={"Retry-After": "7"}))
    assert err.retryable and err.retry_after_s == 7.0 and err.code == "rate-limited"
    assert err.errors == []


def test_older_bodies_and_plain_text_still_make_errors():
    err = _refusal(httpx.Response(404, json={"detail": "no session 's1'"},
                                  headers={"X-Request-ID": "r-2"}))
    assert err.detail == "no session 's1'" and err.code is None and err.request_id == "r-2"
    err = _refusal(httpx.Response(502, text="Bad Gateway"))
    assert err.detail == "Bad Gateway" and err.body == {} and err.retryable
    assert err.request_id is None and err.retry_after_s is None


def test_creates_send_the_idempotency_key_only_when_given():
    sent = []

    def handler(request: httpx.Request) -> httpx.Response:
        sent.append(request.headers.get("idempotency-key"))
        return httpx.Response(201, json={"id": "s1"})

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        assert api.create_session(idempotency_key="k-1") == "s1"
        assert api.create_session() == "s1"
    assert sent == ["k-1", None]
