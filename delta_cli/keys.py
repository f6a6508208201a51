"""``delta keys create|list|revoke``: manage the gateway's API keys in the job database.

A key belongs to a tenant: ``--tenant`` names one made with ``delta tenants create``; without
it the key is of the default tenant (made on first use)."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("keys", help="create, list or revoke API keys")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    c = actions.add_parser("create", help="create a key and print it (shown only once)")
    c.add_argument("name", help="who uses it, e.g. kiosk-3 or dashboard")
    c.add_argument("--scope", action="append", required=True,
                   choices=("upload", "read", "admin", "operator"),
                   help="a scope the key grants (admin holds upload and read; operator manages "
                   "tenants); repeat for several")
    c.add_argument("--tenant", help="the tenant the key belongs to (default: the default "
                   "tenant)")
    c.set_defaults(func=_create)
    ls = actions.add_parser("list", help="list keys (never the secrets)")
    ls.add_argument("--tenant", help="only this tenant's keys")
    ls.set_defaults(func=_list)
    r = actions.add_parser("revoke", help="revoke a key by its id")
    r.add_argument("id", help="the key's id (the part after dk_)")
    r.set_defaults(func=_revoke)


def job_db():
    """A session factory of the configured job database (tables made if missing)."""
    from pydantic import ValidationError

    from delta_core.errors import ConfigError
    from services.db import init_db, make_engine, session_factory
    from services.settings import ServiceSettings

    try:
        settings = ServiceSettings()
    except ValidationError as exc:
        raise ConfigError(exc.errors()[0]["msg"]) from None
    engine = make_engine(settings.database_url)
    init_db(engine)
    return session_factory(engine)


def _create(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import create_key

    with transaction(job_db()) as db:
        row, key = create_key(db, args.name, args.scope, args.tenant)
        print(f"{key}\t(id {row.id}, tenant {row.tenant_id}, scopes {row.scopes}; store it now, "
              "it is not shown again)")
    return 0


def _list(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import list_keys

    with transaction(job_db()) as db:
        for row in list_keys(db, args.tenant):
            state = f"revoked {row.revoked_at:%Y-%m-%d %H:%M}" if row.revoked_at else "active"
            print(f"{row.id}\t{row.tenant_id}\t{row.name}\t{row.scopes}\t"
                  f"{row.created_at:%Y-%m-%d %H:%M}\t{state}")
    return 0


def _revoke(args: argparse.Namespace) -> int:
    from services.db import transaction
    from services.keys import revoke_key

    with transaction(job_db()) as db:
        row = revoke_key(db, args.id)
        print(f"revoked {row.id} ({row.name})")
    return 0
