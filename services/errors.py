"""Errors of the service layer, and the problem types the gateway answers them with.

Lower layers raise the exceptions below; the gateway answers each as an RFC 9457 problem
(``services.api.app``) whose ``code`` is one of ``PROBLEMS``, the command line prints it as one
line. A problem's ``type`` is the relative URI ``/problems/<code>``: the gateway serves each
type's description there (``GET /problems/{code}``), so it resolves against the gateway that
answered, offline too.
"""

from __future__ import annotations

from dataclasses import dataclass

from delta_core.errors import DeltaError


class NotFound(DeltaError):
    """A row is missing, or belongs to another tenant (the same answer)."""


class Conflict(DeltaError):
    """The request clashes with the state of a row (a finalised session, a final job)."""


class Unavailable(DeltaError):
    """A service behind this one (the broker) cannot be reached now; try again later."""


@dataclass(frozen=True)
class ProblemType:
    """One kind of error answer: its HTTP ``status``, a short ``title`` (the same for every
    occurrence) and what a client should do about it (``description``)."""

    code: str
    status: int
    title: str
    description: str

    @property
    def type(self) -> str:
        return f"{PROBLEM_BASE}{self.code}"


#: Where the problem types live, relative to the gateway's origin.
PROBLEM_BASE = "/problems/"

PROBLEMS: dict[str, ProblemType] = {p.code: p for p in (
    ProblemType("bad-request", 400, "Bad request",
                "The request cannot be processed as sent (an empty or truncated body, an "
                "unusable header); `detail` names what."),
    ProblemType("malformed-json", 400, "Malformed JSON body",
                "The body is not valid JSON; `detail` gives the character position."),
    ProblemType("unauthenticated", 401, "Missing or unknown API key",
                "Send a live key as X-API-Key or Authorization: Bearer."),
    ProblemType("forbidden", 403, "Not allowed",
                "The key lacks the scope, or the tenant's limits forbid the request."),
    ProblemType("not-found", 404, "Not found",
                "No such resource for this tenant (another tenant's ids answer the same)."),
    ProblemType("method-not-allowed", 405, "Method not allowed",
                "The resource exists but does not answer this method."),
    ProblemType("conflict", 409, "Conflict with the resource's state",
                "The request clashes with the state of the resource (a finalised session, a "
                "finished job); read it again before deciding."),
    ProblemType("idempotency-key-in-use", 409, "Idempotency key in use",
                "A request with this Idempotency-Key is still being processed; retry later."),
    ProblemType("gone", 410, "Gone",
                "The resource existed but expired (an incomplete upload); start again."),
    ProblemType("precondition-failed", 412, "Precondition failed",
                "A precondition of the request does not hold (a tus version this server does "
                "not speak)."),
    ProblemType("content-too-large", 413, "Content too large",
                "The body is larger than this deployment accepts."),
    ProblemType("unsupported-media-type", 415, "Unsupported media type",
                "The body's Content-Type is not one this operation reads."),
    ProblemType("validation-error", 422, "Invalid request",
                "A parameter or body field is invalid; `errors` lists every problem with its "
                "location."),
    ProblemType("invalid-recording", 422, "Invalid recording",
                "The uploaded recording failed validation; `detail` says why."),
    ProblemType("idempotency-key-reused", 422, "Idempotency key reused",
                "This Idempotency-Key was used before with a different request; use a new key "
                "for a new request."),
    ProblemType("locked", 423, "Locked",
                "Another request is writing to this resource now; retry shortly."),
    ProblemType("checksum-mismatch", 460, "Checksum mismatch",
                "The chunk's Upload-Checksum does not match its bytes; nothing was kept of it."),
    ProblemType("rate-limited", 429, "Rate limit exceeded",
                "Too many requests with this API key; wait Retry-After seconds."),
    ProblemType("internal-error", 500, "Internal server error",
                "The gateway failed; the request_id finds the log lines of this request."),
    ProblemType("unavailable", 503, "Service unavailable",
                "Storage, the database or the broker cannot be reached now; retry after "
                "Retry-After seconds."),
)}

#: The code of an error answer when nothing more specific is known, by HTTP status.
CODE_OF_STATUS = {400: "bad-request", 401: "unauthenticated", 403: "forbidden",
                  404: "not-found", 405: "method-not-allowed", 409: "conflict", 410: "gone",
                  412: "precondition-failed", 413: "content-too-large",
                  415: "unsupported-media-type", 422: "validation-error", 423: "locked",
                  429: "rate-limited", 460: "checksum-mismatch", 500: "internal-error",
                  503: "unavailable"}


def problem_type(status: int, code: str | None = None) -> ProblemType:
    """The problem type of ``code``, else the usual one of ``status`` (a status without one
    gets a type of its own, code ``http-<status>``)."""
    code = code or CODE_OF_STATUS.get(status)
    if code in PROBLEMS:
        return PROBLEMS[code]
    return ProblemType(f"http-{status}", status, f"HTTP {status}", "")
