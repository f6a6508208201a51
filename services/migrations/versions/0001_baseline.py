"""Baseline: the schema as services/models.py declared it when migrations began; made on an
empty database, adopted on one made before migrations.

Before migrations every process made the tables at start (``create_all``) and added the
columns a table lacked by hand (``ALTER TABLE ... ADD COLUMN``: nullable, without index or
foreign key). Such a database has tables but no ``alembic_version``. This revision makes the
tables that are absent (all of them on an empty database) and brings each table that is there
to the baseline below, once (Alembic then records the revision):

- a missing column is added; where the baseline wants NOT NULL, the rows that have no value
  get the one ``FILLS`` names (rows from before tenants belong to the default tenant, which is
  made if absent; a job from before plans gets an empty plan, which runs the whole pipeline),
  and NOT NULL is set; a NOT NULL column with empty rows and no known value stops the upgrade;
- missing indexes and foreign keys are made (on SQLite by copying the table: batch mode).

A table made whole by ``create_all`` of the current models is already the baseline and is left
as it is. The tables are written out here, not imported from the models, so that this revision
keeps meaning the same schema as the models change. Downgrade drops every table.

Revision ID: 0001
Revises:
Create Date: 2026-12-21
"""

from __future__ import annotations

from datetime import UTC, datetime

import sqlalchemy as sa
from alembic import op
from alembic.util import CommandError

revision: str = "0001"
down_revision: str | None = None
branch_labels: str | None = None
depends_on: str | None = None

BASELINE = sa.MetaData()
_TIME = sa.DateTime(timezone=True)  # services.models.UTCDateTime stores this

sa.Table(
    "tenants", BASELINE,
    sa.Column("id", sa.String(40), primary_key=True),
    sa.Column("name", sa.String(200), nullable=False),
    sa.Column("recording_retention_days", sa.Integer),
    sa.Column("avatar_retention_days", sa.Integer),
    sa.Column("anonymise_faces", sa.Boolean, nullable=False),
    sa.Column("created_at", _TIME, nullable=False),
    sa.Column("disabled_at", _TIME),
)
sa.Table(
    "api_keys", BASELINE,
    sa.Column("id", sa.String(16), primary_key=True),
    sa.Column("tenant_id", sa.String(40), sa.ForeignKey("tenants.id"), nullable=False,
              index=True),
    sa.Column("name", sa.String(200), nullable=False),
    sa.Column("scopes", sa.String(100), nullable=False),
    sa.Column("key_hash", sa.String(64), nullable=False),
    sa.Column("created_at", _TIME, nullable=False),
    sa.Column("revoked_at", _TIME),
)
sa.Table(
    "scan_sessions", BASELINE,
    sa.Column("id", sa.String(16), primary_key=True),
    sa.Column("tenant_id", sa.String(40), sa.ForeignKey("tenants.id"), nullable=False,
              index=True),
    sa.Column("state", sa.String(16), nullable=False, index=True),
    sa.Column("subject_sex", sa.String(8)),
    sa.Column("label", sa.String(200)),
    sa.Column("recording_key", sa.String(300)),
    sa.Column("recording_bytes", sa.BigInteger),
    sa.Column("recording_deleted_at", _TIME),
    sa.Column("created_by", sa.String(16)),
    sa.Column("created_at", _TIME, nullable=False),
    sa.Column("updated_at", _TIME, nullable=False),
)
sa.Table(
    "uploads", BASELINE,
    sa.Column("id", sa.String(32), primary_key=True),
    sa.Column("tenant_id", sa.String(40), sa.ForeignKey("tenants.id"), nullable=False,
              index=True),
    sa.Column("session_id", sa.String(16), sa.ForeignKey("scan_sessions.id"), nullable=False,
              index=True),
    sa.Column("length", sa.BigInteger, nullable=False),
    sa.Column("offset", sa.BigInteger, nullable=False),
    sa.Column("meta", sa.JSON, nullable=False),
    sa.Column("completed_at", _TIME),
    sa.Column("created_at", _TIME, nullable=False),
)
sa.Table(
    "jobs", BASELINE,
    sa.Column("id", sa.String(16), primary_key=True),
    sa.Column("tenant_id", sa.String(40), sa.ForeignKey("tenants.id"), nullable=False,
              index=True),
    sa.Column("session_id", sa.String(16), sa.ForeignKey("scan_sessions.id"), nullable=False,
              index=True),
    sa.Column("state", sa.String(16), nullable=False, index=True),
    sa.Column("plan", sa.JSON, nullable=False),
    sa.Column("current_stage", sa.String(16)),
    sa.Column("stages", sa.JSON, nullable=False),
    sa.Column("error", sa.Text),
    sa.Column("attempts", sa.Integer, nullable=False),
    sa.Column("avatar_id", sa.String(16)),
    sa.Column("created_at", _TIME, nullable=False, index=True),
    sa.Column("updated_at", _TIME, nullable=False),
    sa.Column("finished_at", _TIME),
)
sa.Table(
    "stage_parts", BASELINE,
    sa.Column("job_id", sa.String(16), primary_key=True),
    sa.Column("stage", sa.String(16), primary_key=True),
    sa.Column("round", sa.Integer, primary_key=True),
    sa.Column("part", sa.Integer, primary_key=True),
    sa.Column("worker", sa.String(200), nullable=False),
    sa.Column("seconds", sa.Float, nullable=False),
    sa.Column("finished_at", _TIME, nullable=False),
)
sa.Table(
    "avatars", BASELINE,
    sa.Column("id", sa.String(16), primary_key=True),
    sa.Column("tenant_id", sa.String(40), sa.ForeignKey("tenants.id"), nullable=False,
              index=True),
    sa.Column("job_id", sa.String(16), sa.ForeignKey("jobs.id"), nullable=False, unique=True),
    sa.Column("session_id", sa.String(16), sa.ForeignKey("scan_sessions.id"), nullable=False,
              index=True),
    sa.Column("glb_key", sa.String(300), nullable=False),
    sa.Column("work_prefix", sa.String(300), nullable=False),
    sa.Column("measurements", sa.JSON, nullable=False),
    sa.Column("stats", sa.JSON, nullable=False),
    sa.Column("created_at", _TIME, nullable=False),
)
sa.Table(
    "audit_events", BASELINE,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column("tenant_id", sa.String(40), nullable=False, index=True),
    sa.Column("key_id", sa.String(16)),
    sa.Column("action", sa.String(40), nullable=False, index=True),
    sa.Column("object_kind", sa.String(20), nullable=False),
    sa.Column("object_id", sa.String(40), nullable=False),
    sa.Column("detail", sa.JSON, nullable=False),
    sa.Column("at", _TIME, nullable=False, index=True),
)

#: The tenant of rows from before tenants (``services.models.DEFAULT_TENANT``).
DEFAULT_TENANT = "default"
#: ``(table, column) -> value`` for rows of a database made before migrations that have no
#: value in a column the baseline wants NOT NULL: the columns tables gained after they were
#: first made.
FILLS: dict[tuple[str, str], object] = {
    **{(table, "tenant_id"): DEFAULT_TENANT
       for table in ("api_keys", "scan_sessions", "uploads", "jobs", "avatars")},
    ("jobs", "plan"): [],
}


def upgrade() -> None:
    present = set(sa.inspect(op.get_bind()).get_table_names())
    for table in BASELINE.sorted_tables:
        if table.name in present:
            _adopt(table)
        else:
            table.create(op.get_bind())  # with its indexes


def downgrade() -> None:
    for table in reversed(BASELINE.sorted_tables):
        op.drop_table(table.name)


def _adopt(table: sa.Table) -> None:
    """Bring ``table``, made before migrations, to the baseline (see the module docstring)."""
    bind = op.get_bind()
    have = sa.inspect(bind)
    columns = {c["name"]: c for c in have.get_columns(table.name)}
    for column in table.columns:
        if column.name not in columns:
            op.add_column(table.name, sa.Column(column.name, column.type, nullable=True))
    loose = [c for c in table.columns
             if not c.nullable and (c.name not in columns or columns[c.name]["nullable"])]
    for column in loose:
        _fill(table, column)
    indexes = {tuple(i["column_names"]) for i in have.get_indexes(table.name)}
    keys = {(tuple(k["constrained_columns"]), k["referred_table"])
            for k in have.get_foreign_keys(table.name)}
    with op.batch_alter_table(table.name) as batch:
        for column in loose:
            batch.alter_column(column.name, existing_type=column.type, nullable=False)
        for index in table.indexes:
            if tuple(index.columns.keys()) not in indexes:
                batch.create_index(index.name, list(index.columns.keys()))
        for key in table.foreign_key_constraints:
            mine = tuple(key.column_keys)
            if (mine, key.referred_table.name) not in keys:
                name = f"{table.name}_{'_'.join(mine)}_fkey"  # what PostgreSQL calls it
                batch.create_foreign_key(name, key.referred_table.name, list(mine),
                                         [e.column.name for e in key.elements])


def _fill(table: sa.Table, column: sa.Column) -> None:
    """Give the rows of ``table`` without a value in ``column`` the one ``FILLS`` names."""
    bind = op.get_bind()
    empty = column.is_(None)
    if bind.execute(sa.select(sa.func.count()).select_from(table).where(empty)).scalar() == 0:
        return
    if (table.name, column.name) not in FILLS:
        raise CommandError(f"{table.name}.{column.name} is empty in some rows and must not be: "
                           "not a table Delta made?")
    value = FILLS[table.name, column.name]
    if value == DEFAULT_TENANT and column.name == "tenant_id":
        tenants = BASELINE.tables["tenants"]
        if bind.execute(sa.select(tenants.c.id).where(tenants.c.id == DEFAULT_TENANT)).first() \
                is None:
            bind.execute(sa.insert(tenants).values(id=DEFAULT_TENANT, name=DEFAULT_TENANT,
                                                   anonymise_faces=False,
                                                   created_at=datetime.now(UTC)))
    bind.execute(sa.update(table).where(empty).values({column.name: value}))
