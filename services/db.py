"""The job database: SQLAlchemy 2 engine and sessions for any URL (SQLite file by default), and
its schema, made and changed only by the Alembic revisions in ``services/migrations``.

SQLite is opened in WAL mode with a busy timeout so that the gateway and the workers, separate
processes, can write to one file.

Schema: the code issues no DDL of its own; ``upgrade`` applies the revisions (``delta db
upgrade``: a one-shot step before the services start in docker-compose.yml and deploy/k8s, and
``delta serve`` before it serves). As a process starts, ``init_db`` checks that the database is
at the head revision, and refuses to go on otherwise, naming the revision it found; only a
SQLite file, the embedded default, is upgraded there instead (its start-up migration step), so
that a fresh file just works. Alembic is configured in code (``alembic_config``): no
alembic.ini; SQLite is altered in batch mode.

A database made before migrations (tables made at every start by ``create_all``, columns
added later by ``ALTER TABLE``) has tables but no ``alembic_version``. The baseline revision
adopts it, once: it makes the tables that are absent and brings those present to the baseline
schema (missing columns, filled for the rows already there: those from before tenants belong
to the default tenant; NOT NULL, indexes and foreign keys where they were left out), so that
an adopted database and a new one are alike from then on
(``services/migrations/versions/0001_baseline.py``).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from alembic.util import CommandError
from sqlalchemy import URL, Connection, Engine, create_engine, event, inspect, text
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

from delta_core.errors import DeltaError

#: The Alembic revisions of the job database (package data: they ship in the wheel).
MIGRATIONS = Path(__file__).with_name("migrations")


def make_engine(database_url: str) -> Engine:
    """An engine for ``database_url``; SQLite files get their folder, WAL and a busy timeout."""
    url = make_url(database_url)
    # No cap on overflow connections: a capped pool deadlocks the gateway under load (requests
    # holding a connection wait for a pool thread to serialise their response while every pool
    # thread waits for a connection). Put PgBouncer in front of PostgreSQL to bound them.
    pool = {"pool_size": 10, "max_overflow": -1}
    if url.get_backend_name() != "sqlite":
        return create_engine(url, pool_pre_ping=True, **pool)
    if url.database and url.database != ":memory:":
        Path(url.database).parent.mkdir(parents=True, exist_ok=True)
    engine = create_engine(url, connect_args={"timeout": 30, "check_same_thread": False},
                           **pool)

    @event.listens_for(engine, "connect")
    def _sqlite_pragmas(dbapi_conn, _record) -> None:
        cur = dbapi_conn.cursor()
        cur.execute("PRAGMA journal_mode=WAL")
        cur.execute("PRAGMA busy_timeout=30000")
        cur.execute("PRAGMA foreign_keys=ON")
        cur.close()

    return engine


class SchemaError(DeltaError):
    """The database's schema is not at the revision this code expects, or cannot get there."""


def init_db(engine: Engine) -> None:
    """Make sure the schema is at the head revision before a process uses the database.

    A SQLite file (the embedded default) is upgraded here: that is its start-up migration
    step, so that a fresh file just works. Any other database is only checked: ``SchemaError``
    names the revision it is at when that is not the head (``delta db upgrade`` applies the
    revisions)."""
    with engine.connect() as conn:
        current = MigrationContext.configure(conn).get_current_revision()
        if current == head_revision():
            return
        if engine.dialect.name != "sqlite" or not _known(current):
            raise SchemaError(_schema_problem(conn, current))
    upgrade(engine)


def upgrade(engine: Engine, revision: str = "head") -> tuple[str | None, str | None]:
    """Apply the revisions up to ``revision``; returns the revisions before and after.

    One transaction, one process at a time: SQLite's write lock (``BEGIN IMMEDIATE``) or a
    PostgreSQL advisory lock is taken first, so that replicas starting together migrate once
    (the others then find the schema at the head)."""
    config = alembic_config(engine.url)
    with migration_connection(engine) as conn:
        before = MigrationContext.configure(conn).get_current_revision()
        if not _known(before):
            raise SchemaError(_schema_problem(conn, before))
        config.attributes["connection"] = conn
        try:
            command.upgrade(config, revision)
        except CommandError as exc:
            raise SchemaError(f"cannot upgrade the database: {exc}") from None
        after = MigrationContext.configure(conn).get_current_revision()
    return before, after


def schema_revisions(engine: Engine) -> tuple[str | None, str]:
    """``(current, head)``: the revision the database is at (None: none, that is empty or
    made before migrations) and the one this code expects."""
    with engine.connect() as conn:
        current = MigrationContext.configure(conn).get_current_revision()
    return current, head_revision()


def head_revision() -> str:
    """The revision the models of this code correspond to."""
    head = _scripts().get_current_head()
    assert head is not None, f"no revision in {MIGRATIONS}"
    return head


def alembic_config(database_url: str | URL | None = None) -> Config:
    """Alembic's configuration, built in code (no alembic.ini): the revisions of this
    package's ``migrations`` folder, applied to ``database_url`` when given."""
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    if database_url is not None:
        url = make_url(database_url).render_as_string(hide_password=False)
        config.set_main_option("sqlalchemy.url", url.replace("%", "%%"))  # ConfigParser syntax
    return config


#: The PostgreSQL advisory lock ``upgrade`` holds (any fixed number; "delta" in ASCII).
_MIGRATION_LOCK = 0x64656C7461


@contextmanager
def migration_connection(engine: Engine) -> Iterator[Connection]:
    """A connection in a transaction that holds the migration lock; committed on success.

    On SQLite, foreign keys are not enforced meanwhile: batch mode copies a table to change
    it, and dropping the original would trip them."""
    with engine.connect() as conn:
        sqlite = conn.dialect.name == "sqlite"
        if sqlite:  # only outside a transaction (pysqlite begins one lazily, before DML)
            conn.exec_driver_sql("PRAGMA foreign_keys=OFF")
            conn.commit()
        try:
            with conn.begin():
                if sqlite:
                    conn.exec_driver_sql("BEGIN IMMEDIATE")
                elif conn.dialect.name == "postgresql":
                    conn.execute(text("SELECT pg_advisory_xact_lock(:key)"),
                                 {"key": _MIGRATION_LOCK})
                yield conn
        finally:
            if sqlite:
                conn.exec_driver_sql("PRAGMA foreign_keys=ON")
                conn.commit()


@cache
def _scripts() -> ScriptDirectory:
    return ScriptDirectory.from_config(alembic_config())


def _known(revision: str | None) -> bool:
    """Whether ``revision`` is one of this code's (a newer Delta may have upgraded past it)."""
    if revision is None:
        return True
    try:
        _scripts().get_revision(revision)
    except CommandError:
        return False
    return True


def _schema_problem(conn: Connection, current: str | None) -> str:
    head = head_revision()
    if not _known(current):
        return (f"database schema is at {current}, which this version of Delta does not know "
                f"(a newer one upgraded it), expected {head}")
    if current is None:
        made = "made before migrations" if inspect(conn).get_table_names() else "empty"
        current = f"no revision ({made})"
    return f"database schema is at {current}, expected {head}: run `delta db upgrade`"


def session_factory(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def transaction(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session that commits on success and rolls back on any error."""
    with factory() as db, db.begin():
        yield db
