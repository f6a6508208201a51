"""``delta tenants create|list|set|disable|purge|retention``: the operator's management of
tenants (organisations) in the job database; the same as ``/v1/tenants`` with an operator key.

Each action takes ``--json``: one JSON document on stdout instead of the text lines (a tenant
as ``{id, name, recording_retention_days, avatar_retention_days, anonymise_faces, max_stage,
created_at, disabled_at}``, times in ISO 8601, a retention period of null: kept, a
``max_stage`` of null: jobs may run every stage).
"""

from __future__ import annotations

import argparse

from delta_cli.common import add_json_flag, iso, load_settings, print_json

#: What ``--json`` prints of a tenant (see the module docstring).
TENANT = "the tenant's {id, name, recording_retention_days, avatar_retention_days, " \
    "anonymise_faces, max_stage, created_at, disabled_at}"


def _days(text: str) -> int | None:
    """A number of days >= 1, or ``never`` (keep forever)."""
    from services.tenants import MAX_RETENTION_DAYS

    if text == "never":
        return None
    try:
        days = int(text)
    except ValueError:
        days = 0
    if not 1 <= days <= MAX_RETENTION_DAYS:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of days from 1 to "
                                         f"{MAX_RETENTION_DAYS} or 'never'")
    return days


def _stage(text: str) -> str | None:
    """A reconstruction stage, or ``none`` (no limit)."""
    from services.tenants import STAGES

    if text == "none":
        return None
    if text not in STAGES:
        raise argparse.ArgumentTypeError(f"{text!r} is not one of {', '.join(STAGES)} or "
                                         "'none'")
    return text


#: Tenant settings on the command line; an option not given leaves its setting as it is.
SETTINGS = ("name", "recording_retention_days", "avatar_retention_days", "anonymise_faces",
            "max_stage")


def _settings_arguments(p: argparse.ArgumentParser) -> None:
    keep = argparse.SUPPRESS
    p.add_argument("--name", default=keep, help="display name (default: the id)")
    p.add_argument("--recording-retention-days", type=_days, metavar="N|never", default=keep,
                   help="delete raw recordings N days after their session was created")
    p.add_argument("--avatar-retention-days", type=_days, metavar="N|never", default=keep,
                   help="delete avatars N days after they were made")
    p.add_argument("--anonymise-faces", action=argparse.BooleanOptionalAction, default=keep,
                   help="downloads blur the face unless a request asks otherwise")
    p.add_argument("--max-stage", type=_stage, metavar="stage1|stage2|stage3|none",
                   default=keep, help="the last reconstruction stage the tenant's jobs may "
                   "run: a finalise asking for more is refused, the default is capped at it "
                   "(none: no limit)")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("tenants", help="create, list, change, disable or purge tenants")
    actions = p.add_subparsers(title="actions", metavar="ACTION", required=True,
                               parser_class=type(p))
    c = actions.add_parser("create", help="create a tenant")
    c.add_argument("id", help="a slug: lower-case letters, digits, dashes (its storage prefix)")
    _settings_arguments(c)
    add_json_flag(c, TENANT)
    c.set_defaults(func=_create)
    ls = actions.add_parser("list", help="list tenants and their privacy settings")
    add_json_flag(ls, "a list of tenants (as create)")
    ls.set_defaults(func=_list)
    s = actions.add_parser("set", help="change a tenant's settings")
    s.add_argument("id")
    _settings_arguments(s)
    add_json_flag(s, TENANT)
    s.set_defaults(func=_set)
    d = actions.add_parser("disable", help="stop every key of a tenant (its data is kept)")
    d.add_argument("id")
    add_json_flag(d, TENANT)
    d.set_defaults(func=_disable)
    pg = actions.add_parser("purge", help="offboard a tenant: delete all its data and keys")
    pg.add_argument("id")
    pg.add_argument("--yes", action="store_true", required=True,
                    help="confirm: everything of the tenant is deleted for good")
    add_json_flag(pg, "{tenant, objects_deleted}")
    pg.set_defaults(func=_purge)
    r = actions.add_parser("retention", help="apply every tenant's retention now (what the "
                           "Celery beat task does)")
    add_json_flag(r, "{recordings, avatars, objects_deleted, orphans_deleted}")
    r.set_defaults(func=_retention)


def _changes(args: argparse.Namespace) -> dict:
    """The settings given on the command line (``never`` clears a retention period)."""
    return {field: getattr(args, field) for field in SETTINGS if hasattr(args, field)}


def tenant_document(t) -> dict:
    """A tenant's row as JSON."""
    return {"id": t.id, "name": t.name, "recording_retention_days": t.recording_retention_days,
            "avatar_retention_days": t.avatar_retention_days,
            "anonymise_faces": bool(t.anonymise_faces), "max_stage": t.max_stage,
            "created_at": iso(t.created_at), "disabled_at": iso(t.disabled_at)}


def _shown(args: argparse.Namespace, tenant):
    """What to print of ``tenant`` (read while its transaction is open; printed once it is
    committed)."""
    return tenant_document(tenant) if args.json else _show(tenant)


def _print(shown) -> None:
    if isinstance(shown, dict):
        print_json(shown)
    else:
        print(shown)


def _show(t) -> str:
    def days(n: int | None) -> str:
        return f"{n} d" if n else "kept"

    state = f"disabled {t.disabled_at:%Y-%m-%d %H:%M}" if t.disabled_at else "active"
    return (f"{t.id}\t{t.name}\trecordings {days(t.recording_retention_days)}\t"
            f"avatars {days(t.avatar_retention_days)}\t"
            f"faces {'blurred' if t.anonymise_faces else 'kept'}\t"
            f"jobs up to {t.max_stage or 'any stage'}\t{state}")


def _create(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services import audit
    from services.db import transaction
    from services.tenants import create_tenant

    changes = _changes(args)
    with transaction(job_db()) as db:
        tenant = create_tenant(db, args.id, changes.pop("name", None), **changes)
        audit.record(db, tenant.id, None, "tenant.create", "tenant", tenant.id)
        shown = _shown(args, tenant)
    _print(shown)
    return 0


def _list(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services.db import transaction
    from services.tenants import list_tenants

    with transaction(job_db()) as db:
        tenants = list_tenants(db)
        if args.json:
            print_json([tenant_document(t) for t in tenants])
            return 0
        for tenant in tenants:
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
        shown = _shown(args, tenant)
    _print(shown)
    return 0


def _disable(args: argparse.Namespace) -> int:
    from delta_cli.keys import job_db
    from services import audit
    from services.db import transaction
    from services.tenants import disable_tenant

    with transaction(job_db()) as db:
        tenant = disable_tenant(db, args.id)
        audit.record(db, tenant.id, None, "tenant.disable", "tenant", tenant.id)
        shown = _shown(args, tenant)
    _print(shown)
    return 0


def _storage():
    from services.settings import ServiceSettings
    from services.storage import open_storage

    settings = load_settings(ServiceSettings)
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
        doc = tenant_document(tenant)
    if args.json:
        print_json({"tenant": doc, "objects_deleted": removed})
    else:
        print(f"purged {doc['id']}: {removed} stored object(s) deleted, keys revoked, disabled")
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
    if args.json:
        print_json({"recordings": report.recordings, "avatars": report.avatars,
                    "objects_deleted": report.objects, "orphans_deleted": orphans})
        return 0
    print(f"retention: {len(report.recordings)} recording(s), {len(report.avatars)} avatar(s), "
          f"{report.objects} stored object(s) deleted; {orphans} orphaned object(s)")
    return 0
