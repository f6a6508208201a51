"""``delta webhooks create|list|delete|deliveries``: a tenant's webhook endpoints in the job
database, and their delivery log, for operators (tenants use ``/v1/webhooks``).

An endpoint belongs to a tenant: ``--tenant`` names one made with ``delta tenants create``;
without it, the default tenant. ``create`` prints the endpoint's id and signing secret (the
only time the secret is shown); ``--json`` on each action prints one JSON document instead
(times in ISO 8601)."""

from __future__ import annotations

import argparse

from delta_cli.common import add_json_flag, iso, note, print_json

EVENT_TYPES = ("job.stage_completed", "avatar.ready", "job.failed")  # services.webhooks


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("webhooks", help="register, list or delete webhook endpoints; read "
                       "their delivery log")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    c = actions.add_parser("create", help="register an endpoint URL; prints its id and "
                           "signing secret (shown only once)")
    c.add_argument("url", help="where events are POSTed (http:// or https://)")
    c.add_argument("--event", action="append", choices=EVENT_TYPES,
                   help="an event type sent to it; repeat for several (default: all)")
    c.add_argument("--description", help="free text, e.g. which app receives it")
    c.add_argument("--tenant", help="the tenant whose events it gets (default: the default "
                   "tenant)")
    add_json_flag(c, "{id, tenant, url, events, description, created_at, secret}")
    c.set_defaults(func=_create)
    ls = actions.add_parser("list", help="list endpoints (never their secrets)")
    ls.add_argument("--tenant", help="only this tenant's endpoints")
    add_json_flag(ls, "a list of {id, tenant, url, events, description, created_at}")
    ls.set_defaults(func=_list)
    d = actions.add_parser("delete", help="delete an endpoint: nothing more is sent to it, "
                           "its pending deliveries are cancelled, its log is kept")
    d.add_argument("id", help="the endpoint's id")
    add_json_flag(d, "the endpoint's {id, tenant, url, events, description, created_at, "
                  "deleted_at}")
    d.set_defaults(func=_delete)
    log = actions.add_parser("deliveries", help="an endpoint's delivery log, newest first: "
                             "each event, its state and every attempt")
    log.add_argument("id", help="the endpoint's id")
    log.add_argument("--limit", type=int, default=20, help="at most this many deliveries "
                     "(default 20)")
    add_json_flag(log, "a list of {id, event_id, event_type, state, attempts, "
                  "next_attempt_at, last_status, last_error, created_at, finished_at, log: "
                  "[{attempt, at, status_code, error, duration_ms, next_retry_at}]}")
    log.set_defaults(func=_deliveries)


def endpoint_document(row) -> dict:
    """An endpoint's row as JSON (never its secret)."""
    return {"id": row.id, "tenant": row.tenant_id, "url": row.url, "events": list(row.events),
            "description": row.description, "created_at": iso(row.created_at),
            "deleted_at": iso(row.deleted_at)}


def _create(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.tenants import default_tenant, get_tenant
    from services.webhooks import create_endpoint

    with transaction(job_db()) as db:
        tenant = get_tenant(db, args.tenant) if args.tenant else default_tenant(db)
        row = create_endpoint(db, tenant.id, args.url, args.event, args.description)
        doc, secret = endpoint_document(row), row.secret
    if args.json:
        del doc["deleted_at"]
        print_json({**doc, "secret": secret})
    else:
        print(f"{doc['id']}\t{secret}", flush=True)
    note(f"endpoint {doc['id']} of tenant {doc['tenant']} gets {', '.join(doc['events'])}; "
         "store the secret now, it is not shown again")
    return 0


def _list(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.webhooks import list_endpoints

    with transaction(job_db()) as db:
        rows = list_endpoints(db, args.tenant)
        docs = [endpoint_document(row) for row in rows]
    if args.json:
        print_json([{k: v for k, v in d.items() if k != "deleted_at"} for d in docs])
        return 0
    for d in docs:
        print(f"{d['id']}\t{d['tenant']}\t{d['url']}\t{','.join(d['events'])}\t"
              f"{d['created_at'][:16].replace('T', ' ')}")
    return 0


def _delete(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.webhooks import delete_endpoint

    with transaction(job_db()) as db:
        doc = endpoint_document(delete_endpoint(db, args.id))
    if args.json:
        print_json(doc)
    else:
        print(f"deleted {doc['id']} ({doc['url']})")
    return 0


def _deliveries(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from delta_core.errors import ConfigError
    from services.db import transaction
    from services.webhooks import deliveries

    if args.limit < 1:
        raise ConfigError(f"--limit must be at least 1 (got {args.limit})")
    with transaction(job_db()) as db:
        rows, attempts, events, _total = deliveries(db, args.id, limit=args.limit)
        docs = [{"id": d.id, "event_id": d.event_id, "event_type": events[d.event_id].type,
                 "state": d.state, "attempts": d.attempts,
                 "next_attempt_at": iso(d.next_attempt_at), "last_status": d.last_status,
                 "last_error": d.last_error, "created_at": iso(d.created_at),
                 "finished_at": iso(d.finished_at),
                 "log": [{"attempt": a.attempt, "at": iso(a.at), "status_code": a.status_code,
                          "error": a.error, "duration_ms": a.duration_ms,
                          "next_retry_at": iso(a.next_retry_at)} for a in attempts[d.id]]}
                for d in rows]
    if args.json:
        print_json(docs)
        return 0
    for d in docs:
        print(f"{d['id']}\t{d['event_type']}\t{d['event_id']}\t{d['state']}\t"
              f"{d['attempts']} attempt(s)")
        for a in d["log"]:
            answer = a["status_code"] if a["status_code"] is not None else "-"
            retry = f"\tnext {a['next_retry_at']}" if a["next_retry_at"] else ""
            print(f"  #{a['attempt']}\t{a['at']}\t{answer}\t{a['duration_ms']} ms\t"
                  f"{a['error'] or 'ok'}{retry}")
    return 0
