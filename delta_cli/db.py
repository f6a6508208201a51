"""``delta db upgrade|current|revision``: the job database's schema, the Alembic revisions of
``services/migrations``.

``upgrade`` applies the revisions up to the head, once, before the services start (a one-shot
step in docker-compose.yml and deploy/k8s; ``delta serve`` does it too); a database made before
migrations is adopted by the first revision. ``current`` prints the revision the database is at
and exits 1 when it is not the head. ``revision`` writes a new revision file for a change of
``services/models.py`` (with ``--autogenerate``, what the models declare against a database at
the head): for developers, in a source checkout.
"""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("db", help="upgrade the job database's schema or show its revision")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    u = actions.add_parser("upgrade", help="apply the schema revisions up to the head")
    u.add_argument("--revision", default="head", help="stop at this revision (default: head)")
    u.set_defaults(func=_upgrade)
    c = actions.add_parser("current", help="print the database's revision (exit 1 if not the "
                                           "head)")
    c.set_defaults(func=_current)
    r = actions.add_parser("revision", help="write a new revision file (developers)")
    r.add_argument("-m", "--message", required=True, help="what the revision changes")
    r.add_argument("--autogenerate", action="store_true",
                   help="fill it with what the models declare and the database lacks")
    r.set_defaults(func=_revision)


def _engine():
    from delta_cli.common import load_settings
    from services.db import make_engine
    from services.settings import ServiceSettings

    settings = load_settings(ServiceSettings)
    return make_engine(settings.database_url)


def _upgrade(args: argparse.Namespace) -> int:
    from services.db import upgrade

    engine = _engine()
    try:
        before, after = upgrade(engine, args.revision)
    finally:
        engine.dispose()
    if before == after:
        print(f"delta: database schema at {after}, nothing to do")
    else:
        print(f"delta: database schema upgraded from {before or 'none'} to {after}")
    return 0


def _current(args: argparse.Namespace) -> int:
    from services.db import schema_revisions

    engine = _engine()
    try:
        current, head = schema_revisions(engine)
    finally:
        engine.dispose()
    print(f"{current or 'none'} ({'head' if current == head else f'the head is {head}'})")
    return 0 if current == head else 1


def _revision(args: argparse.Namespace) -> int:
    from alembic import command
    from alembic.util import CommandError

    from delta_core.errors import DeltaError
    from services.db import alembic_config, head_revision, migration_connection

    engine = _engine()
    config = alembic_config(engine.url)
    try:
        with migration_connection(engine) as conn:
            config.attributes["connection"] = conn
            command.revision(config, args.message, autogenerate=args.autogenerate,
                             rev_id=f"{int(head_revision()) + 1:04d}")  # 0001, 0002, ...
    except CommandError as exc:
        raise DeltaError(f"cannot write a revision: {exc}") from None
    finally:
        engine.dispose()
    return 0
