"""``delta keys create|list|revoke``: manage the gateway's API keys in the job database.

A key belongs to a tenant: ``--tenant`` names one made with ``delta tenants create``; without
it the key is of the default tenant (made on first use).

``create`` prints the key alone on stdout (``KEY=$(delta keys create ...)``) and its notes on
stderr; ``--json`` on each action prints one JSON document instead (times in ISO 8601)."""

from __future__ import annotations

import argparse

from delta_cli.common import add_json_flag, iso, note, print_json


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("keys", help="create, list or revoke API keys")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    c = actions.add_parser("create", help="create a key and print it alone on stdout (shown "
                           "only once)")
    c.add_argument("name", help="who uses it, e.g. kiosk-3 or dashboard")
    c.add_argument("--scope", action="append", required=True,
                   choices=("upload", "read", "admin", "operator"),
                   help="a scope the key grants (admin holds upload and read; operator manages "
                   "tenants); repeat for several")
    c.add_argument("--tenant", help="the tenant the key belongs to (default: the default "
                   "tenant)")
    add_json_flag(c, "{id, name, scopes, tenant, key, created_at}")
    c.set_defaults(func=_create)
    ls = actions.add_parser("list", help="list keys (never the secrets)")
    ls.add_argument("--tenant", help="only this tenant's keys")
    add_json_flag(ls, "a list of {id, name, scopes, tenant, created_at, revoked_at}")
    ls.set_defaults(func=_list)
    r = actions.add_parser("revoke", help="revoke a key by its id")
    r.add_argument("id", help="the key's id (the part after dk_)")
    add_json_flag(r, "the key's {id, name, scopes, tenant, created_at, revoked_at}")
    r.set_defaults(func=_revoke)


def job_db():
    """A session factory of the configured job database (tables made if missing)."""

    from delta_cli.common import load_settings
    from services.db import init_db, make_engine, session_factory
    from services.settings import ServiceSettings

    settings = load_settings(ServiceSettings)
    engine = make_engine(settings.database_url)
    init_db(engine)
    return session_factory(engine)


def key_document(row) -> dict:
    """A key's row as JSON (never its secret or hash)."""
    return {"id": row.id, "name": row.name, "scopes": sorted(row.scope_set),
            "tenant": row.tenant_id, "created_at": iso(row.created_at),
            "revoked_at": iso(row.revoked_at)}


def _create(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import create_key

    with transaction(job_db()) as db:
        row, key = create_key(db, args.name, args.scope, args.tenant)
        doc = key_document(row)
    if args.json:
        del doc["revoked_at"]
        print_json({**doc, "key": key})
    else:
        print(key, flush=True)
    note(f"key id {row.id}, tenant {row.tenant_id}, scopes {row.scopes}: store it now, it is "
         "not shown again")
    return 0


def _list(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import list_keys

    with transaction(job_db()) as db:
        rows = list_keys(db, args.tenant)
        if args.json:
            print_json([key_document(row) for row in rows])
            return 0
        for row in rows:
            state = f"revoked {row.revoked_at:%Y-%m-%d %H:%M}" if row.revoked_at else "active"
            print(f"{row.id}\t{row.tenant_id}\t{row.name}\t{row.scopes}\t"
                  f"{row.created_at:%Y-%m-%d %H:%M}\t{state}")
    return 0


def _revoke(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import revoke_key

    with transaction(job_db()) as db:
        row = revoke_key(db, args.id)
        if args.json:
            print_json(key_document(row))
        else:
            print(f"revoked {row.id} ({row.name})")
    return 0
