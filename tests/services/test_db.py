"""The job database's schema, on SQLite and on a real PostgreSQL: the revisions make what the
models declare (Alembic's autogenerate comparison finds nothing), a database made before
migrations is adopted with its rows, and a process starting on a database not at the head
upgrades it (SQLite) or refuses, naming its revision."""

from __future__ import annotations

from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from datetime import UTC, datetime

import pytest
import sqlalchemy as sa
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy.orm import Session

from services.db import SchemaError, head_revision, init_db, make_engine, upgrade
from services.models import (
    DEFAULT_TENANT,
    ApiKey,
    AuditEvent,
    Avatar,
    Base,
    IdempotencyRecord,
    Job,
    OutboxMessage,
    ScanSession,
    StagePart,
    Tenant,
    Upload,
    WebhookAttempt,
    WebhookDelivery,
    WebhookEndpoint,
    WebhookEvent,
)
from tests.conftest import fresh_database

T0 = datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC)


@pytest.fixture(params=[pytest.param("sqlite", marks=pytest.mark.unit),
                        pytest.param("postgresql", marks=pytest.mark.integration)])
def engine(request, tmp_path) -> Iterator[sa.Engine]:
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'delta.sqlite'}"
    else:
        url = fresh_database(request.getfixturevalue("postgres_server"))
    engine = make_engine(url)
    yield engine
    engine.dispose()


def differences(engine: sa.Engine) -> list:
    """What Alembic's autogenerate finds between the database and the models."""
    with engine.connect() as conn:
        return compare_metadata(MigrationContext.configure(conn), Base.metadata)


def revision(engine: sa.Engine) -> str | None:
    with engine.connect() as conn:
        return MigrationContext.configure(conn).get_current_revision()


def snapshot(engine: sa.Engine, metadata: sa.MetaData) -> dict[str, list[tuple]]:
    """Every row of ``metadata``'s tables, in the columns it declares."""
    with engine.connect() as conn:
        return {t.name: conn.execute(sa.select(t).order_by(*t.primary_key.columns)).all()
                for t in metadata.sorted_tables}


def test_upgrade_of_an_empty_database_makes_what_the_models_declare(engine):
    assert upgrade(engine) == (None, head_revision())
    assert differences(engine) == []
    assert upgrade(engine) == (head_revision(), head_revision())  # then nothing to do


def test_a_database_made_by_create_all_is_adopted_with_its_rows(engine):
    Base.metadata.create_all(engine)  # what every start did before migrations
    with Session(engine) as db, db.begin():
        db.add(Tenant(id="shop", name="Shop", recording_retention_days=30, created_at=T0))
        db.flush()
        db.add(ApiKey(id="k1", tenant_id="shop", name="kiosk", scopes="upload,read",
                      key_hash="h" * 64, created_at=T0))
        db.add(ScanSession(id="s1", tenant_id="shop", state="finalised", label="a",
                           recording_bytes=2**40, created_at=T0, updated_at=T0))
        db.flush()
        db.add(Upload(id="u" * 32, tenant_id="shop", session_id="s1", length=10, offset=10,
                      meta={"filename": "r.tar"}, completed_at=T0, created_at=T0))
        db.add(Job(id="j1", tenant_id="shop", session_id="s1", state="succeeded",
                   plan=["stage1", "export"], stages={"stage1": {"state": "succeeded"}},
                   avatar_id="a1", created_at=T0, updated_at=T0, finished_at=T0))
        db.flush()
        db.add(Avatar(id="a1", tenant_id="shop", job_id="j1", session_id="s1", glb_key="g",
                      work_prefix="w", measurements={"height_m": 1.7}, created_at=T0))
        db.add(StagePart(job_id="j1", stage="stage2", round=0, part=-1, worker="w1",
                         seconds=1.5, finished_at=T0))
        db.add(AuditEvent(tenant_id="shop", key_id="k1", action="session.create",
                          object_kind="session", object_id="s1", detail={}, at=T0))
        db.add(OutboxMessage(job_id="j1", stages=["stage1", "export"], attempts=1,
                             created_at=T0, sent_at=T0))
        db.add(WebhookEndpoint(id="w1", tenant_id="shop", url="https://h.example/x",
                               events=["avatar.ready"], secret="whsec_x", created_at=T0))
        db.add(WebhookEvent(id="evt_1", tenant_id="shop", type="avatar.ready", job_id="j1",
                            payload={"id": "evt_1"}, created_at=T0))
        db.flush()
        db.add(WebhookDelivery(id="d1", event_id="evt_1", endpoint_id="w1", tenant_id="shop",
                               state="succeeded", attempts=1, created_at=T0))
        db.flush()
        db.add(WebhookAttempt(delivery_id="d1", attempt=1, at=T0, status_code=200,
                              duration_ms=12))
        db.add(IdempotencyRecord(scope="s" * 64, key="k-1", fingerprint="f" * 64,
                                 method="POST", path="/v1/sessions", status=201,
                                 headers={"content-type": "application/json"}, body="{}",
                                 created_at=T0, expires_at=T0))
    before = snapshot(engine, Base.metadata)
    assert all(before.values())
    assert upgrade(engine) == (None, head_revision())
    assert differences(engine) == []
    assert snapshot(engine, Base.metadata) == before


#: Columns the tables gained after they were first made (tenants, retention, job plans).
LATER_COLUMNS = ("tenant_id", "recording_deleted_at", "plan")
#: Tables made after the others.
LATER_TABLES = ("tenants", "stage_parts", "audit_events", "outbox", "webhook_endpoints",
                "webhook_events", "webhook_deliveries", "webhook_attempts", "idempotency_keys")


def _before_tenants() -> sa.MetaData:
    """The first tables: the models without the later tables and columns."""
    old = sa.MetaData()
    for table in Base.metadata.sorted_tables:
        if table.name not in LATER_TABLES:
            sa.Table(table.name, old, *(c._copy() for c in table.columns
                                        if c.name not in LATER_COLUMNS))
    return old


def _old_start_up(engine: sa.Engine) -> None:
    """What every process did at start before migrations: ``create_all``, then each missing
    column added by hand (nullable, no index, no foreign key), ``tenant_id`` filled."""
    Base.metadata.create_all(engine)
    have = sa.inspect(engine)
    with engine.begin() as conn:
        conn.execute(sa.insert(Tenant).values(id=DEFAULT_TENANT, name=DEFAULT_TENANT,
                                              anonymise_faces=False, created_at=T0))
        for table in Base.metadata.sorted_tables:
            present = {c["name"] for c in have.get_columns(table.name)}
            for column in (c for c in table.columns if c.name not in present):
                kind = column.type.compile(dialect=engine.dialect)
                conn.execute(sa.text(f"ALTER TABLE {table.name} ADD COLUMN {column.name} "
                                     f"{kind}"))
                if column.name == "tenant_id":
                    conn.execute(sa.text(f"UPDATE {table.name} SET tenant_id = :t"),
                                 {"t": DEFAULT_TENANT})


@pytest.mark.parametrize("started", [False, True], ids=["as-made", "after-old-start-up"])
def test_a_database_from_before_tenants_is_adopted_with_its_rows(engine, started):
    old = _before_tenants()
    old.create_all(engine)
    t = old.tables
    with engine.begin() as conn:
        conn.execute(sa.insert(t["api_keys"]).values(id="k1", name="old", scopes="read",
                                                     key_hash="h", created_at=T0))
        conn.execute(sa.insert(t["scan_sessions"]).values(
            id="s1", state="finalised", created_by="k1", created_at=T0, updated_at=T0))
        conn.execute(sa.insert(t["uploads"]).values(id="u1", session_id="s1", length=5,
                                                    offset=5, meta={}, created_at=T0))
        conn.execute(sa.insert(t["jobs"]).values(id="j1", session_id="s1", state="succeeded",
                                                 stages={}, attempts=1, created_at=T0,
                                                 updated_at=T0))
        conn.execute(sa.insert(t["avatars"]).values(
            id="a1", job_id="j1", session_id="s1", glb_key="g", work_prefix="w",
            measurements={"height_m": 1.8}, stats={}, created_at=T0))
    if started:
        _old_start_up(engine)
    before = snapshot(engine, old)
    assert upgrade(engine) == (None, head_revision())
    assert differences(engine) == []
    assert snapshot(engine, old) == before
    with Session(engine) as db:
        assert db.get(Tenant, DEFAULT_TENANT) is not None
        for model, key in ((ApiKey, "k1"), (ScanSession, "s1"), (Upload, "u1"), (Job, "j1"),
                           (Avatar, "a1")):
            assert db.get(model, key).tenant_id == DEFAULT_TENANT
        assert db.get(Job, "j1").plan == []  # no plan recorded: the whole pipeline
        assert db.get(ScanSession, "s1").recording_deleted_at is None


def test_adoption_refuses_a_column_it_cannot_fill(engine):
    old = sa.MetaData()
    sa.Table("api_keys", old, sa.Column("id", sa.String(16), primary_key=True),
             sa.Column("name", sa.String(200)))
    old.create_all(engine)
    with engine.begin() as conn:
        conn.execute(sa.insert(old.tables["api_keys"]).values(id="k1"))
    with pytest.raises(SchemaError, match="api_keys.name is empty in some rows"):
        upgrade(engine)
    assert revision(engine) is None  # nothing done: one transaction
    assert "tenants" not in sa.inspect(engine).get_table_names()


def test_start_up_upgrades_sqlite_and_only_checks_other_databases(engine):
    head = head_revision()
    if engine.dialect.name == "sqlite":
        init_db(engine)  # a fresh file just works
        assert revision(engine) == head and differences(engine) == []
    else:
        with pytest.raises(SchemaError) as refused:
            init_db(engine)
        assert str(refused.value) == (f"database schema is at no revision (empty), expected "
                                      f"{head}: run `delta db upgrade`")
        _before_tenants().create_all(engine)
        with pytest.raises(SchemaError, match=r"no revision \(made before migrations\)"):
            init_db(engine)
        upgrade(engine)
    init_db(engine)  # at the head: nothing to do
    assert revision(engine) == head


def test_a_database_upgraded_by_a_newer_delta_is_refused(engine):
    upgrade(engine)
    with engine.begin() as conn:
        conn.execute(sa.text("UPDATE alembic_version SET version_num = 'ffff'"))
    for step in (init_db, upgrade):
        with pytest.raises(SchemaError, match="at ffff, which this version of Delta does not "
                                              "know"):
            step(engine)
    assert revision(engine) == "ffff"


@pytest.mark.unit
def test_sqlite_enforces_foreign_keys_again_after_an_upgrade(tmp_path):
    engine = make_engine(f"sqlite:///{tmp_path / 'delta.sqlite'}")
    _before_tenants().create_all(engine)
    upgrade(engine)  # adoption copies tables with foreign keys off
    with engine.connect() as conn:
        assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
        assert conn.exec_driver_sql("PRAGMA foreign_key_check").all() == []
    with pytest.raises(sa.exc.IntegrityError), engine.begin() as conn:
        conn.execute(sa.insert(ApiKey).values(id="k1", tenant_id="nobody", name="n",
                                              scopes="", key_hash="h", created_at=T0))
    engine.dispose()


def test_processes_starting_together_migrate_once(engine):
    """Replicas (or the gateway and its embedded worker) upgrading at the same moment: one
    migrates, the others wait on its lock and then find nothing to do."""
    engines = [make_engine(engine.url.render_as_string(hide_password=False))
               for _ in range(3)]
    with ThreadPoolExecutor(len(engines)) as pool:
        results = sorted(pool.map(upgrade, engines), key=lambda r: r[0] or "")
    for other in engines:
        other.dispose()
    head = head_revision()
    assert results == [(None, head), (head, head), (head, head)]
    assert differences(engine) == []


def test_outbox_task_columns_upgrade_and_downgrade_with_the_rows_kept(engine):
    """0007 adds the outbox's task message columns (nullable: a row of stages keeps them
    null); its downgrade drops them and keeps the rows."""
    from alembic import command

    from services.db import alembic_config, migration_connection

    assert upgrade(engine, "0006") == (None, "0006")
    with engine.begin() as conn:
        conn.execute(sa.text("INSERT INTO outbox (job_id, stages, created_at, attempts) "
                             "VALUES ('j1', '[\"stage1\"]', :t, 1)"), {"t": T0})
    assert upgrade(engine) == ("0006", head_revision())
    assert differences(engine) == []
    with Session(engine) as db:
        (row,) = db.scalars(sa.select(OutboxMessage)).all()
        assert (row.stages, row.task, row.args, row.queue) == (["stage1"], None, None, None)
    config = alembic_config(engine.url)
    with migration_connection(engine) as conn:
        config.attributes["connection"] = conn
        command.downgrade(config, "0006")
    assert revision(engine) == "0006"
    columns = {c["name"] for c in sa.inspect(engine).get_columns("outbox")}
    assert not columns & {"task", "args", "queue"} and "stages" in columns
    with engine.connect() as conn:
        assert conn.execute(sa.text("SELECT job_id FROM outbox")).scalars().all() == ["j1"]
    assert upgrade(engine) == ("0006", head_revision())
    assert differences(engine) == []
