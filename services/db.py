"""The job database: SQLAlchemy 2 engine and sessions for any URL (SQLite file by default).

SQLite is opened in WAL mode with a busy timeout so that the gateway and the workers, separate
processes, can write to one file. Tables are created at start (``init_db``); a database made
before a column existed gets it added (there is no migration framework yet): rows from before
tenants belong to the default tenant.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, create_engine, event, insert, inspect, text
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

from services.models import DEFAULT_TENANT, Base, Tenant, utcnow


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


def init_db(engine: Engine) -> None:
    """Create missing tables and columns (idempotent)."""
    Base.metadata.create_all(engine)
    _add_missing_columns(engine)


def _add_missing_columns(engine: Engine) -> None:
    """Add columns the tables lack (nullable, no constraint); fill ``tenant_id`` with the
    default tenant."""
    have = inspect(engine)
    with engine.begin() as conn:
        for table in Base.metadata.sorted_tables:
            present = {c["name"] for c in have.get_columns(table.name)}
            missing = [c for c in table.columns if c.name not in present]
            for column in missing:
                kind = column.type.compile(dialect=engine.dialect)
                conn.execute(text(f"ALTER TABLE {table.name} ADD COLUMN {column.name} {kind}"))
            if any(c.name == "tenant_id" for c in missing):
                if conn.execute(text("SELECT 1 FROM tenants WHERE id = :t"),
                                {"t": DEFAULT_TENANT}).first() is None:
                    conn.execute(insert(Tenant).values(
                        id=DEFAULT_TENANT, name=DEFAULT_TENANT, anonymise_faces=False,
                        created_at=utcnow()))
                conn.execute(text(f"UPDATE {table.name} SET tenant_id = :t "
                                  "WHERE tenant_id IS NULL"), {"t": DEFAULT_TENANT})


def session_factory(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def transaction(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session that commits on success and rolls back on any error."""
    with factory() as db, db.begin():
        yield db
