"""``delta tenants create|list|set|disable|purge|retention``: the operator's management of
tenants (organisations) in the job database; the same as ``/v1/tenants`` with an operator key.
"""

from __future__ import annotations

import argparse


def _days(text: str) -> int | None:
    """A number of days >= 1, or ``never`` (keep forever)."""
    if text == "never":
        return None
    try:
        days = int(text)
    except ValueError:
        days = 0
    if days < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of days >= 1 or 'never'")
    return days


#: Tenant settings on the command line; an option not given leaves its setting as it is.
SETTINGS = ("name", "recording_retention_days", "avatar_retention_days", "anonymise_faces")


def _settings_arguments(p: argparse.ArgumentParser) -> None:
    keep = argparse.SUPPRESS
    p.add_argument("--name", default=keep, help="display name (default: the id)")
    p.add_argument("--recording-retention-days", type=_days, metavar="N|never", default=keep,
                   help="delete raw recordings N days after their session was created")
    p.add_argument("--avatar-retention-days", type=_days, metavar="N|never", default=keep,
                   help="delete avatars N days after they were made")
    p.add_argument("--anonymise-faces", action=argparse.BooleanOptionalAction, default=keep,
                   help="downloads blur the face unless a request asks otherwise")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("tenants", help="create, list, change, disable or purge tenants")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    c = actions.add_parser("create", help="create a tenant")
    c.add_argument("id", help="a slug: lower-case letters, digits, dashes (its storage prefix)")
    _settings_arguments(c)
    c.set_defaults(func=_create)
    ls = actions.add_parser("list", help="list tenants and their privacy settings")
    ls.set_defaults(func=_list)
    s = actions.add_parser("set", help="change a tenant's settings")
    s.add_argument("id")
    _settings_arguments(s)
    s.set_defaults(func=_set)
    d = actions.add_parser("disable", help="stop every key of a tenant (its data is kept)")
    d.add_argument("id")
    d.set_defaults(func=_disable)
    pg = actions.add_parser("purge", help="offboard a tenant: delete all its data and keys")
    pg.add_argument("id")
    pg.add_argument("--yes", action="store_true", required=True,
                    help="confirm: everything of the tenant is deleted for good")
    pg.set_defaults(func=_purge)
    r = actions.add_parser("retention", help="apply every tenant's retention now (what the "
                           "Celery beat task does)")
    r.set_defaults(func=_retention)


def _changes(args: argparse.Namespace) -> dict:
    """The settings given on the command line (``never`` clears a retention period)."""
    return {field: getattr(args, field) for field in SETTINGS if hasattr(args, field)}


def _show(t) -> str:
    def days(n: int | None) -> str:
        return f"{n} d" if n else "kept"

    state = f"disabled {t.disabled_at:%Y-%m-%d %H:%M}" if t.disabled_at else "active"
    return (f"{t.id}\t{t.name}\trecordings {days(t.recording_retention_days)}\t"
            f"avatars {days(t.avatar_retention_days)}\t"
            f"faces {'blurred' if t.anonymise_faces else 'kept'}\t{state}")


def _create(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services import audit
    from services.db import transaction
    from services.tenants import create_tenant

    changes = _changes(args)
    with transaction(job_db()) as db:
        tenant = create_tenant(db, args.id, changes.pop("name", None), **changes)
        audit.record(db, tenant.id, None, "tenant.create", "tenant", tenant.id)
        print(_show(tenant))
    return 0


def _list(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.tenants import list_tenants

    with transaction(job_db()) as db:
        for tenant in list_tenants(db):
            print(_show(tenant))
    return 0


def _set(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services import audit
    from services.db import transaction
    from services.tenants import get_tenant, update_tenant

    with transaction(job_db()) as db:
        tenant = update_tenant(get_tenant(db, args.id), **_changes(args))
        audit.record(db, tenant.id, None, "tenant.update", "tenant", tenant.id, **_changes(args))
        print(_show(tenant))
    return 0


def _disable(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services import audit
    from services.db import transaction
    from services.tenants import disable_tenant

    with transaction(job_db()) as db:
        tenant = disable_tenant(db, args.id)
        audit.record(db, tenant.id, None, "tenant.disable", "tenant", tenant.id)
        print(_show(tenant))
    return 0


def _storage():
    from pydantic import ValidationError

    from delta_core.errors import ConfigError
    from services.settings import ServiceSettings
    from services.storage import open_storage

    try:
        settings = ServiceSettings()
    except ValidationError as exc:
        raise ConfigError(exc.errors()[0]["msg"]) from None
    return settings, open_storage(settings)


def _purge(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.deletion import purge_tenant
    from services.tenants import get_tenant

    settings, store = _storage()
    with transaction(job_db()) as db:
        tenant = get_tenant(db, args.id)
        removed = purge_tenant(db, store, tenant, settings.data_dir / "uploads")
        print(f"purged {tenant.id}: {removed} stored object(s) deleted, keys revoked, disabled")
    return 0


def _retention(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.models import utcnow
    from services.retention import apply_retention, sweep_orphans

    _, store = _storage()
    factory = job_db()
    with transaction(factory) as db:
        report = apply_retention(db, store, utcnow())
    orphans = sweep_orphans(factory, store)
    print(f"retention: {len(report.recordings)} recording(s), {len(report.avatars)} avatar(s), "
          f"{report.objects} stored object(s) deleted; {orphans} orphaned object(s)")
    return 0
