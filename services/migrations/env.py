"""Alembic's environment for the job database. ``services.db.upgrade`` (``delta db upgrade``)
runs it with the connection it opened and locked (``config.attributes["connection"]``);
without one, a connection is opened and locked the same way to the configuration's
``sqlalchemy.url``. SQLite is altered in batch mode (a table is copied to change it). Online
only: a revision may read the database it changes."""

from __future__ import annotations

from alembic import context
from alembic.util import CommandError
from sqlalchemy import Connection

from services.db import make_engine, migration_connection
from services.models import Base


def run_migrations(connection: Connection) -> None:
    context.configure(connection=connection, target_metadata=Base.metadata,
                      render_as_batch=connection.dialect.name == "sqlite")
    with context.begin_transaction():
        context.run_migrations()


if context.is_offline_mode():
    raise CommandError("the job database's revisions run online only (no --sql)")
if (shared := context.config.attributes.get("connection")) is not None:
    run_migrations(shared)
else:
    engine = make_engine(context.config.get_main_option("sqlalchemy.url"))
    try:
        with migration_connection(engine) as conn:
            run_migrations(conn)
    finally:
        engine.dispose()
