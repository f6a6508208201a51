"""The job database: SQLAlchemy 2 engine and sessions for any URL (SQLite file by default).

SQLite is opened in WAL mode with a busy timeout so that the gateway and the workers, separate
processes, can write to one file. Tables are created at start (``init_db``).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

from services.models import Base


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
    """Create missing tables (idempotent)."""
    Base.metadata.create_all(engine)


def session_factory(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(engine, expire_on_commit=False)


@contextmanager
def transaction(factory: sessionmaker[Session]) -> Iterator[Session]:
    """A session that commits on success and rolls back on any error."""
    with factory() as db, db.begin():
        yield db
