"""What the SDK raises: the service's refusals carry its HTTP status and JSON error body."""

from __future__ import annotations

from typing import Any

#: Statuses worth trying again later: locked by a concurrent request, rate limited, and
#: the gateway or one of its backends being down or overloaded.
RETRYABLE_STATUSES = frozenset({408, 423, 429, 500, 502, 503, 504})


class DeltaClientError(Exception):
    """The service refused a request: ``status``, its one-line ``detail`` and the whole JSON
    ``body`` (``{}`` when the answer was not JSON)."""

    def __init__(self, status: int, detail: str, body: dict[str, Any] | None = None):
        super().__init__(f"HTTP {status}: {detail}")
        self.status, self.detail, self.body = status, detail, body or {}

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
