"""Error answers as RFC 9457 problems, the request id, and the OpenAPI that declares both.

Every error the gateway sends is ``application/problem+json`` (``services.api.schemas.Problem``):
``type`` (``/problems/<code>``), ``title``, ``status``, ``detail`` (one line), ``instance``
(the request's path), ``code`` (one of ``services.errors.PROBLEMS``) and ``request_id``; the
400 of a malformed JSON body and the 422 of an invalid request add ``errors``, every problem
with its location. ``install`` registers the one set of exception handlers:

- ``HTTPException`` from routes and dependencies (Starlette's 404 and 405 included): its
  status, its headers, the usual code of the status; a 405's ``Allow`` names every method
  answered at that path;
- an invalid request: 422 ``validation-error``; a body that is not JSON: 400
  ``malformed-json``;
- the service layer's ``NotFound``, ``Conflict``, ``Unavailable`` and ``RecordingError`` as
  404, 409, 503 (with ``Retry-After``) and 422 ``invalid-recording``; other ``DeltaError`` 400;
- the database unreachable or locked (SQLAlchemy's ``OperationalError``): 503 with
  ``Retry-After``;
- anything else: 500 ``internal-error``, logged with its traceback and request id.

``RequestContext`` (pure ASGI middleware) gives every request an id: the client's
``X-Request-ID`` when it is 1 to 128 of ``A-Z a-z 0-9 . _ : -``, else a new one (32 hex
digits); it is echoed on every response as ``X-Request-ID``, set for the request's log lines
(``services.logs``) and the jobs it queues. It also adds the key's ``RateLimit-*`` fields
(``services.api.ratelimit``) to the responses of rate-limited routes.
"""

from __future__ import annotations

import json
import logging
import re
import uuid
from typing import Any

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.datastructures import MutableHeaders
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from delta_core.errors import DeltaError, RecordingError
from services.api import ratelimit
from services.errors import PROBLEMS, Conflict, NotFound, Unavailable, problem_type
from services.logs import request_id_var

log = logging.getLogger(__name__)

PROBLEM_JSON = "application/problem+json"
REQUEST_ID_HEADER = "X-Request-ID"
REQUEST_ID_PATTERN = r"^[A-Za-z0-9._:-]{1,128}$"
_REQUEST_ID = re.compile(REQUEST_ID_PATTERN)
#: Seconds a client is asked to wait (``Retry-After``) when a service behind is unreachable.
RETRY_AFTER_S = 5
#: Domain errors -> (status, code); the first that matches; other ``DeltaError``: 400.
ERROR_STATUS = ((NotFound, 404, "not-found"), (Conflict, 409, "conflict"),
                (Unavailable, 503, "unavailable"), (RecordingError, 422, "invalid-recording"))


def request_id_of(request: Request) -> str:
    return request.scope.get("state", {}).get("request_id") or uuid.uuid4().hex


def problem(request: Request, status: int, detail: str, *, code: str | None = None,
            headers: dict[str, str] | None = None, **extra: Any) -> Response:
    """The problem answer of ``request``: ``status``, ``detail`` and the type of ``code``
    (default: the usual one of ``status``); ``extra`` members beside."""
    kind = problem_type(status, code)
    rid = request_id_of(request)
    body = {"type": kind.type, "title": kind.title, "status": status, "detail": detail,
            "instance": request.url.path, "code": kind.code, "request_id": rid, **extra}
    # ASCII escapes: the refused input may hold what UTF-8 cannot encode (lone surrogates)
    return Response(json.dumps(body, ensure_ascii=True, default=str), status_code=status,
                    media_type=PROBLEM_JSON,
                    headers={**(headers or {}), REQUEST_ID_HEADER: rid})


def _invalid_request(request: Request, exc: RequestValidationError) -> Response:
    errors = exc.errors()
    first = errors[0]
    where = ".".join(str(p) for p in first.get("loc", ()))
    more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    if first.get("type") == "json_invalid":  # loc is ("body", character position)
        why = (first.get("ctx") or {}).get("error", "")
        detail = (f"body: malformed JSON at character {first['loc'][-1]}"
                  + (f" ({why})" if why else ""))
        return problem(request, 400, detail, code="malformed-json",
                       errors=jsonable_encoder(errors))
    return problem(request, 422, f"{where}: {first['msg']}{more}", code="validation-error",
                   errors=jsonable_encoder(errors))


def _http_error(request: Request, exc: StarletteHTTPException) -> Response:
    detail = exc.detail if isinstance(exc.detail, str) else json.dumps(exc.detail, default=str)
    headers = dict(exc.headers or {})
    if exc.status_code == 405:
        allowed = allowed_methods(request)
        headers["Allow"] = ", ".join(allowed)
        detail = f"{request.method} is not allowed here; allowed: {', '.join(allowed)}"
    return problem(request, exc.status_code, detail, code=getattr(exc, "code", None),
                   headers=headers)


def allowed_methods(request: Request) -> list[str]:
    """Every method some route of the application answers at the request's path (Starlette's
    own 405 names only the first route that matched the path)."""
    from starlette.routing import Match

    try:  # FastAPI >= 0.16x keeps included routers whole: their routes, with the prefix
        from fastapi.routing import iter_route_contexts
    except ImportError:  # older: the routes are copied into the application's router
        iter_route_contexts = iter
    scope = {**request.scope, "method": "GET"}
    found: set[str] = set()
    for route in iter_route_contexts(request.app.router.routes):
        methods = getattr(route, "methods", None)
        if methods and route.matches(scope)[0] != Match.NONE:
            found |= set(methods)
    return sorted(found)


def _delta_error(request: Request, exc: DeltaError) -> Response:
    status, code = next(((s, c) for kind, s, c in ERROR_STATUS if isinstance(exc, kind)),
                        (400, "bad-request"))
    headers = {"Retry-After": str(RETRY_AFTER_S)} if status == 503 else None
    return problem(request, status, str(exc), code=code, headers=headers)


def _database_error(request: Request, exc: Exception) -> Response:
    log.warning("database unavailable: %s", exc, extra={"request_id": request_id_of(request)})
    return problem(request, 503, "the job database is not reachable now (or busy); try again",
                   code="unavailable", headers={"Retry-After": str(RETRY_AFTER_S)})


def _internal_error(request: Request, exc: Exception) -> Response:
    rid = request_id_of(request)
    log.error("%s %s failed", request.method, request.url.path, exc_info=exc,
              extra={"request_id": rid})
    return problem(request, 500, f"internal error ({type(exc).__name__}); quote request id "
                   f"{rid} when reporting it", code="internal-error")


def install(app: FastAPI) -> None:
    """The problem handlers, the request context and the problem types' pages on ``app``."""
    from sqlalchemy.exc import OperationalError

    app.add_exception_handler(RequestValidationError, _invalid_request)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    app.add_exception_handler(DeltaError, _delta_error)
    app.add_exception_handler(OperationalError, _database_error)
    app.add_exception_handler(Exception, _internal_error)
    app.add_middleware(RequestContext)

    @app.get("/problems", include_in_schema=False)
    def problem_types() -> JSONResponse:
        return JSONResponse([_type_page(p) for p in PROBLEMS.values()])

    @app.get("/problems/{code}", include_in_schema=False)
    def problem_type_page(code: str, request: Request) -> Response:
        if code not in PROBLEMS:
            return problem(request, 404, f"no problem type {code!r}")
        return JSONResponse(_type_page(PROBLEMS[code]))


def _type_page(p) -> dict[str, Any]:
    return {"type": p.type, "code": p.code, "status": p.status, "title": p.title,
            "description": p.description}


class RequestContext:
    """Pure ASGI middleware: the request id in, on the response and in the logs; the key's
    rate-limit fields on the response."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        given = next((v.decode("latin-1") for k, v in scope["headers"]
                      if k == b"x-request-id"), "")
        rid = given if _REQUEST_ID.match(given) else uuid.uuid4().hex
        state = scope.setdefault("state", {})
        state["request_id"] = rid

        async def send_with_context(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = MutableHeaders(scope=message)
                headers[REQUEST_ID_HEADER] = rid
                decision = state.get("ratelimit")
                if decision is not None:
                    for name, value in decision.headers().items():
                        if name not in headers:
                            headers[name] = value
            await send(message)

        token = request_id_var.set(rid)
        try:
            await self.app(scope, receive, send_with_context)
        finally:
            request_id_var.reset(token)


# --- the OpenAPI ---------------------------------------------------------------------------

PROBLEM_REF = {"$ref": "#/components/schemas/Problem"}
#: The schema of a download's body (a GLB, a zip, an image).
BINARY = {"type": "string", "format": "binary"}
TEXT = {"type": "string"}
EVENT_STREAM = "text/event-stream"
_HEADER = {"schema": {"type": "string"}}
REQUEST_ID_RESPONSE_HEADER = {"description": "The request's id (the client's X-Request-ID "
                              "when valid, else a new one).", **_HEADER}
RETRY_AFTER = {"description": "Seconds to wait before trying again.",
               "schema": {"type": "integer"}}
RATELIMIT_HEADERS = {name: {"description": text, **_HEADER}
                     for name, text in ratelimit.HEADERS.items()}
#: What every error answer of a status means, for the OpenAPI.
DESCRIPTIONS = {400: "Bad request (a malformed JSON body: code malformed-json)",
                401: "Missing, unknown or revoked API key", 403: "The key lacks the scope",
                404: "Not found (or another tenant's)", 409: "Conflict with the state",
                410: "Gone", 412: "Precondition failed", 413: "Content too large",
                415: "Unsupported media type", 422: "Invalid request", 423: "Locked",
                429: "Rate limit exceeded", 460: "Checksum mismatch",
                500: "Internal error", 503: "Storage, database or broker unreachable"}
REQUEST_ID_PARAMETER = {
    "name": REQUEST_ID_HEADER, "in": "header", "required": False,
    "description": "An id for this request, echoed on the response and logged: 1 to 128 of "
    "A-Z a-z 0-9 . _ : -. Any other value is not refused: the gateway makes an id instead, as "
    "when it is absent.",
    "schema": {"type": "string"}}


def declare_problems(spec: dict) -> dict:
    """``spec`` with what the handlers above send: the ``Problem`` schema, media type
    ``application/problem+json``, on every 4xx and 5xx of every operation; the statuses every
    operation can answer (500; 401, 403, 429 and 503 where a key is needed; 404 with an id in
    the path; 422 with parameters or a body; 400 with a body or header parameters);
    ``Retry-After`` on 429 and 503, the RateLimit fields and ``X-Request-ID`` on every
    response; a binary schema on downloads (a media type other than JSON without one)."""
    schemas = spec.setdefault("components", {}).setdefault("schemas", {})
    schemas.pop("HTTPValidationError", None)
    for item in spec.get("paths", {}).values():
        for method, op in item.items():
            if method not in ("get", "put", "post", "patch", "delete", "head", "options"):
                continue
            op.setdefault("parameters", [])
            if not any(p.get("name") == REQUEST_ID_HEADER for p in op["parameters"]):
                op["parameters"].append(REQUEST_ID_PARAMETER)
            responses = op.setdefault("responses", {})
            secured = bool(op.get("security"))
            params = [p for p in op["parameters"] if p["name"] != REQUEST_ID_HEADER]
            codes = {500}
            if secured:
                codes |= {401, 403, 429, 503}
            if any(p["in"] == "path" for p in params):
                codes.add(404)
            if params or "requestBody" in op:
                codes.add(422)
            headers_read = [p for p in params if p["in"] == "header"]
            if "requestBody" in op or headers_read:  # a body or header it cannot use
                codes.add(400)
            for code in codes:
                responses.setdefault(str(code), {})
            for code, response in responses.items():
                headers = response.setdefault("headers", {})
                headers.setdefault(REQUEST_ID_HEADER, REQUEST_ID_RESPONSE_HEADER)
                if not code.isdigit():
                    continue
                status = int(code)
                if secured and status not in (401, 403, 500):
                    for name, header in RATELIMIT_HEADERS.items():
                        headers.setdefault(name, header)
                if status < 400:
                    if response.get("content") == {"application/json": {"schema": {}}}:
                        del response["content"]  # a Response without a body (tus)
                    for media_type, content in response.get("content", {}).items():
                        if not content.get("schema") and not media_type.endswith("json"):
                            content["schema"] = BINARY if media_type != EVENT_STREAM else TEXT
                    continue
                response["description"] = DESCRIPTIONS.get(status, f"HTTP {status}")
                response["content"] = {PROBLEM_JSON: {"schema": PROBLEM_REF}}
                if status in (429, 503):
                    headers.setdefault("Retry-After", RETRY_AFTER)
                if status == 401:
                    headers.setdefault("WWW-Authenticate", {
                        "description": "Bearer", **_HEADER})
    return spec
