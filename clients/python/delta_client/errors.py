"""What the SDK raises: the service's refusals carry its HTTP status and JSON error body."""

from __future__ import annotations

from typing import Any

#: Statuses worth trying again later: locked by a concurrent request, rate limited, and
#: the gateway or one of its backends being down or overloaded.
RETRYABLE_STATUSES = frozenset({408, 423, 429, 500, 502, 503, 504})


class DeltaClientError(Exception):
    """The service refused a request: ``status``, its one-line ``detail`` and the whole JSON
    ``body`` (``{}`` when the answer was not JSON).

    The gateway's errors are RFC 9457 problems: ``code`` (a stable string such as
    ``not-found`` or ``rate-limited``), ``title``, ``type``, ``request_id`` (quote it when
    reporting a problem) and, for 422, ``errors`` come from the body; ``retry_after_s`` from
    the ``Retry-After`` header. Each is None (``errors``: empty) when the answer lacks it, as
    older gateways' ``{"detail": ...}`` bodies do."""

    def __init__(self, status: int, detail: str, body: dict[str, Any] | None = None, *,
                 request_id: str | None = None, retry_after_s: float | None = None):
        self.status, self.detail, self.body = status, detail, body or {}
        self.request_id = self.body.get("request_id") or request_id
        self.retry_after_s = retry_after_s
        where = f" (request {self.request_id})" if self.request_id else ""
        super().__init__(f"HTTP {status}: {detail}{where}")

    @property
    def code(self) -> str | None:
        return self.body.get("code")

    @property
    def title(self) -> str | None:
        return self.body.get("title")

    @property
    def type(self) -> str | None:
        return self.body.get("type")

    @property
    def errors(self) -> list[dict[str, Any]]:
        """Every invalid input of a 422 (``loc``, ``msg``, ``type``)."""
        errors = self.body.get("errors")
        return errors if isinstance(errors, list) else []

    @property
    def retryable(self) -> bool:
        """Whether the same request may succeed later unchanged."""
        return self.status in RETRYABLE_STATUSES


class ServerUnreachable(DeltaClientError):
    """No HTTP answer at all (refused, reset, timed out); ``status`` is 0. Always retryable."""

    def __init__(self, url: str, reason: Exception):
        super().__init__(0, f"{url} is unreachable: {reason}")
        self.reason = reason

    @property
    def retryable(self) -> bool:
        return True


class JobFailed(DeltaClientError):
    """A job ended ``failed`` or ``cancelled``; ``job`` is its last status."""

    def __init__(self, job: Any):
        super().__init__(200, f"job {job.id} {job.state}: {job.error}")
        self.job = job
