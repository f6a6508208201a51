"""``/v1/webhooks`` (admin keys): the caller's tenant's webhook endpoints: register one (its
signing secret is shown once, in that answer), list, read, delete, and read its delivery log.
The events are POSTed by the workers (``services.worker.webhooks``), never by a request."""

from __future__ import annotations

import re
from datetime import datetime
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query
from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from services import audit, webhooks
from services.api import examples
from services.api.deps import AdminKey, DbDep
from services.api.schemas import MAX_OFFSET, ErrorPublic, IdPath, Text

router = APIRouter(prefix="/v1/webhooks", tags=["webhooks"],
                   responses={400: {"model": ErrorPublic}, 401: {"model": ErrorPublic},
                              403: {"model": ErrorPublic}, 404: {"model": ErrorPublic},
                              429: {"model": ErrorPublic}})


#: What a webhook URL may be: http(s), a host name or IPv4 address, an optional port, then
#: printable ASCII without spaces (``services.webhooks.check_url`` has the last word).
URL_PATTERN = r"^https?://[A-Za-z0-9._~-]+(:[0-9]{1,4})?([/?#][!-~]*)?$"
_URL = re.compile(URL_PATTERN)


def _webhook_url(url: str) -> str:
    """``url`` when it matches :data:`URL_PATTERN` (the OpenAPI states it) and
    ``check_url`` takes it; else why not, in words."""
    if not url.startswith(("http://", "https://")):
        raise ValueError(f"url must start with http:// or https:// (got {url[:80]!r})")
    if "@" in url.split("/", 3)[2]:
        raise ValueError("url must not contain a user name or password")
    if not _URL.match(url):
        raise ValueError("url must be http(s)://, a host name or IPv4 address, an optional "
                         "port of up to 4 digits, then printable ASCII without spaces (got "
                         f"{url[:80]!r})")
    try:
        return webhooks.check_url(url)
    except webhooks.WebhookError as exc:
        raise ValueError(str(exc)) from None


#: A webhook URL of a request body.
WebhookUrl = Annotated[Text, Field(max_length=webhooks.MAX_URL_LENGTH,
                                   json_schema_extra={"pattern": URL_PATTERN}),
                       AfterValidator(_webhook_url)]
#: An event type a webhook may ask for.
EventType = Literal[webhooks.EVENT_TYPES]  # type: ignore[valid-type]


class WebhookCreate(BaseModel):
    model_config = ConfigDict(extra="forbid",
                              json_schema_extra={"examples": [examples.WEBHOOK_CREATE]})
    url: WebhookUrl = Field(description="Where events are POSTed: an http:// or https:// "
                            "URL.")
    events: list[EventType] | None = Field(
        None, description=f"Event types sent to it, of {', '.join(webhooks.EVENT_TYPES)}; "
        "absent or empty: all.")
    description: Text | None = Field(None, max_length=200,
                                     description="Free text, e.g. which app receives it.")


class WebhookPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [examples.WEBHOOK_PUBLIC]})
    id: str
    tenant_id: str
    url: str
    events: list[str]
    description: str | None
    created_at: datetime


class NewWebhook(WebhookPublic):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.NEW_WEBHOOK]})
    secret: str = Field(description="Signs every delivery (Delta-Signature): shown this once.")


class AttemptPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [examples.WEBHOOK_ATTEMPT]})
    attempt: int = Field(description="1 for the first POST of the delivery.")
    at: datetime
    status_code: int | None = Field(description="The endpoint's answer; null: none (a "
                                    "connection error or timeout).")
    error: str | None = Field(description="Why the attempt failed; null: a 2xx.")
    duration_ms: int
    next_retry_at: datetime | None = Field(description="When it is tried again; null: not.")


class DeliveryPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.WEBHOOK_DELIVERY]})
    id: str
    event_id: str
    event_type: str
    state: Literal["pending", "succeeded", "failed", "cancelled"]
    attempts: int
    next_attempt_at: datetime | None
    last_status: int | None
    last_error: str | None
    created_at: datetime
    finished_at: datetime | None
    log: list[AttemptPublic] = Field(description="Its attempts, oldest first.")
    payload: dict[str, Any] = Field(description="The event as sent (the body).")


class DeliveryList(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.WEBHOOK_DELIVERY_LIST]})
    items: list[DeliveryPublic]
    total: int
    limit: int
    offset: int


def delivery_public(delivery, attempts, event) -> DeliveryPublic:
    return DeliveryPublic(
        id=delivery.id, event_id=delivery.event_id, event_type=event.type,
        state=delivery.state, attempts=delivery.attempts,
        next_attempt_at=delivery.next_attempt_at, last_status=delivery.last_status,
        last_error=delivery.last_error, created_at=delivery.created_at,
        finished_at=delivery.finished_at,
        log=[AttemptPublic.model_validate(a) for a in attempts], payload=event.payload)


@router.post("", status_code=201, summary="Register a webhook endpoint of this tenant "
             "(admin); the answer holds its signing secret, shown only this once.")
def create(body: WebhookCreate, db: DbDep, caller: AdminKey) -> NewWebhook:
    row = webhooks.create_endpoint(db, caller.tenant_id, body.url, body.events,
                                   body.description)
    audit.record(db, caller.tenant_id, caller, "webhook.create", "webhook", row.id,
                 url=row.url, events=row.events)
    db.commit()
    return NewWebhook.model_validate({**WebhookPublic.model_validate(row).model_dump(),
                                      "secret": row.secret})


@router.get("", summary="This tenant's webhook endpoints, never their secrets (admin).")
def list_all(db: DbDep, caller: AdminKey) -> list[WebhookPublic]:
    return [WebhookPublic.model_validate(r)
            for r in webhooks.list_endpoints(db, caller.tenant_id)]


@router.get("/{webhook_id}", summary="A webhook endpoint of this tenant (admin).")
def read(webhook_id: IdPath, db: DbDep, caller: AdminKey) -> WebhookPublic:
    return WebhookPublic.model_validate(webhooks.get_endpoint(db, webhook_id,
                                                              caller.tenant_id))


@router.delete("/{webhook_id}", summary="Delete a webhook endpoint of this tenant (admin): "
               "nothing more is sent to it, its pending deliveries are cancelled, its log "
               "stays readable.")
def delete(webhook_id: IdPath, db: DbDep, caller: AdminKey) -> WebhookPublic:
    row = webhooks.delete_endpoint(db, webhook_id, caller.tenant_id)
    audit.record(db, caller.tenant_id, caller, "webhook.delete", "webhook", row.id)
    db.commit()
    return WebhookPublic.model_validate(row)


@router.get("/{webhook_id}/deliveries", summary="The delivery log of a webhook endpoint of "
            "this tenant, newest first: each event sent, its state and every attempt "
            "(admin).")
def list_deliveries(webhook_id: IdPath, db: DbDep, caller: AdminKey,
                    limit: Annotated[int, Query(ge=1, le=500)] = 50,
                    offset: Annotated[int, Query(ge=0, le=MAX_OFFSET)] = 0) -> DeliveryList:
    rows, attempts, events, total = webhooks.deliveries(db, webhook_id, caller.tenant_id,
                                                        limit, offset)
    return DeliveryList(items=[delivery_public(d, attempts[d.id], events[d.event_id])
                               for d in rows], total=total, limit=limit, offset=offset)
