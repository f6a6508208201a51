"""``Idempotency-Key`` on the POSTs that create things: creating a session and finalising one.

A client that sends the header (1 to 255 visible ASCII characters) may send the same request
again, after a timeout or a lost answer, without creating a second session or job: the first
2xx answer is stored in the job database (``services.models.IdempotencyRecord``) for
``TTL_H`` hours and replayed, with ``Idempotent-Replayed: true``, to a request with the same
key, the same API key, method, path and body. The same key with another request answers 422
``idempotency-key-reused``; while the first request is still running, 409
``idempotency-key-in-use``. An answer other than 2xx is not kept: the same request may be
tried again. Keys belong to the API key presented (a digest of it), so two callers never see
each other's answers.

``POST /v1/keys`` takes no idempotency key: its answer holds the new secret, which is stored
nowhere but in that answer.
"""

from __future__ import annotations

import hashlib
import re
from datetime import timedelta

from sqlalchemy import delete, select
from sqlalchemy.exc import IntegrityError
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.api.problems import problem
from services.models import IdempotencyRecord, utcnow

HEADER = "Idempotency-Key"
#: Hours an answer is kept for replay.
TTL_H = 24
#: The operations that take the header: (method, path pattern).
OPERATIONS = (("POST", re.compile(r"^/v1/sessions/?$")),
              ("POST", re.compile(r"^/v1/sessions/[A-Za-z0-9_-]{1,64}/finalise$")))
KEY_PATTERN = r"^[\x21-\x7e]{1,255}$"
_KEY = re.compile(KEY_PATTERN)
#: Bodies larger than this are not hashed (these operations take a few hundred bytes).
MAX_BODY = 64 << 10
#: Answer headers kept for the replay.
KEPT_HEADERS = ("content-type", "location")


def takes_key(method: str, path: str) -> bool:
    return any(method == m and p.match(path) for m, p in OPERATIONS)


def _caller(scope: Scope) -> str | None:
    """A digest of the API key the request presents (None: it presents none)."""
    headers = dict(scope["headers"])
    presented = headers.get(b"x-api-key") or b""
    bearer = headers.get(b"authorization", b"")
    if not presented and bearer[:7].lower() == b"bearer ":
        presented = bearer[7:].strip()
    return hashlib.sha256(presented).hexdigest() if presented else None


def _claim(factory, caller: str, key: str, fingerprint: str, method: str, path: str):
    """("new", id) with a running record made; ("replay", record); ("reused", None) or
    ("in-use", None)."""
    now = utcnow()
    with factory() as db:
        for _ in range(2):
            row = db.scalar(select(IdempotencyRecord).where(IdempotencyRecord.scope == caller,
                                                            IdempotencyRecord.key == key))
            if row is not None and row.expires_at <= now:
                db.delete(row)
                db.commit()
                row = None
            if row is not None:
                if row.fingerprint != fingerprint:
                    return "reused", None
                if row.status is None:
                    return "in-use", None
                db.expunge(row)
                return "replay", row
            row = IdempotencyRecord(scope=caller, key=key, fingerprint=fingerprint,
                                    method=method, path=path, created_at=now,
                                    expires_at=now + timedelta(hours=TTL_H))
            db.add(row)
            try:
                db.commit()
            except IntegrityError:  # a concurrent request claimed it first
                db.rollback()
                continue
            return "new", row.id
    return "in-use", None


def _finish(factory, record_id: int, status: int, headers: dict[str, str],
            body: bytes) -> None:
    with factory() as db:
        if 200 <= status < 300:
            row = db.get(IdempotencyRecord, record_id)
            if row is not None:
                row.status, row.headers = status, headers
                row.body = body.decode("utf-8", "replace")
        else:
            db.execute(delete(IdempotencyRecord).where(IdempotencyRecord.id == record_id))
        db.commit()


class Idempotency:
    """Pure ASGI middleware; inside ``RequestContext`` (problems carry the request id)."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        key = None
        if scope["type"] == "http" and takes_key(scope["method"], scope["path"]):
            key = next((v.decode("latin-1") for k, v in scope["headers"]
                        if k == b"idempotency-key"), None)
        caller = _caller(scope) if key is not None else None
        if key is None or caller is None:  # no key, or no API key: answered 401 anyway
            await self.app(scope, receive, send)
            return
        request = Request(scope)
        if not _KEY.match(key):
            await problem(request, 400, f"{HEADER} must be 1 to 255 visible ASCII "
                          "characters")(scope, receive, send)
            return
        body, more = b"", True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            body += message.get("body", b"")
            more = message.get("more_body", False)
            if len(body) > MAX_BODY:
                await problem(request, 413, f"a request with {HEADER} may have a body of at "
                              f"most {MAX_BODY} bytes")(scope, receive, send)
                return
        fingerprint = hashlib.sha256(b"\0".join(
            [scope["method"].encode(), scope["path"].encode(), body])).hexdigest()
        factory = scope["app"].state.db
        verdict, found = await run_in_threadpool(_claim, factory, caller, key, fingerprint,
                                                 scope["method"], scope["path"])
        if verdict == "reused":
            answer = problem(request, 422, f"this {HEADER} was used for a different request; "
                             "send a new key with a new request", code="idempotency-key-reused")
        elif verdict == "in-use":
            answer = problem(request, 409, f"a request with this {HEADER} is still running; "
                             "try again shortly", code="idempotency-key-in-use",
                             headers={"Retry-After": "1"})
        elif verdict == "replay":
            await _replay(found, send)
            return
        else:
            await self._first(scope, body, send, factory, found)
            return
        await answer(scope, receive, send)

    async def _first(self, scope: Scope, body: bytes, send: Send, factory,
                     record_id: int) -> None:
        sent = False

        async def replayed_receive() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return {"type": "http.disconnect"}

        status, headers, chunks = [500], {}, []

        async def capture(message: Message) -> None:
            if message["type"] == "http.response.start":
                status[0] = message["status"]
                for k, v in message.get("headers", []):
                    name = k.decode("latin-1").lower()
                    if name in KEPT_HEADERS:
                        headers[name] = v.decode("latin-1")
            elif message["type"] == "http.response.body":
                chunks.append(message.get("body", b""))
            await send(message)

        try:
            await self.app(scope, replayed_receive, capture)
        finally:
            await run_in_threadpool(_finish, factory, record_id, status[0], headers,
                                    b"".join(chunks))


async def _replay(record: IdempotencyRecord, send: Send) -> None:
    headers = [(k.encode("latin-1"), v.encode("latin-1"))
               for k, v in (record.headers or {}).items()]
    headers.append((b"idempotent-replayed", b"true"))
    await send({"type": "http.response.start", "status": record.status, "headers": headers})
    await send({"type": "http.response.body", "body": (record.body or "").encode("utf-8")})


PARAMETER = {"name": HEADER, "in": "header", "required": False,
             "description": f"Makes a retry of this request safe: the same key with the same "
             f"request within {TTL_H} h answers what the first one did (Idempotent-Replayed: "
             "true) instead of creating another; with a different request 422.",
             "schema": {"type": "string", "pattern": KEY_PATTERN, "maxLength": 255}}


def declare(spec: dict) -> dict:
    """``spec`` with the header, the replay marker and the 409 on the operations above."""
    for path, item in spec.get("paths", {}).items():
        for method, op in item.items():
            if not isinstance(op, dict) or not takes_key(method.upper(),
                                                         re.sub(r"\{[^}]+\}", "x", path)):
                continue
            op.setdefault("parameters", []).append(PARAMETER)
            for code, response in op.get("responses", {}).items():
                if code.startswith("2"):
                    response.setdefault("headers", {})["Idempotent-Replayed"] = {
                        "description": "true: this is the stored answer of an earlier "
                        "request with the same Idempotency-Key.", "schema": {"type": "string"}}
            op["responses"].setdefault("409", {})
    return spec
