"""Outbox messages may hold one task message instead of a job's stages: ``outbox.task`` (the
task's name), ``outbox.args`` (its arguments, JSON) and ``outbox.queue`` (the queue it is
sent to), all nullable; a row of a job's stages keeps them null (stage 2's part and merge
messages use them, ``services.queue.hold_task``).

A database made by ``create_all`` of models that already declare the columns (adopted by
0001 as it is) has them; they are then left as they are.

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-21
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision: str = "0007"
down_revision: str | None = "0006"
branch_labels: str | None = None
depends_on: str | None = None

_COLUMNS = (("task", sa.String(64)), ("args", sa.JSON), ("queue", sa.String(16)))


def upgrade() -> None:
    have = {c["name"] for c in sa.inspect(op.get_bind()).get_columns("outbox")}
    for name, kind in _COLUMNS:
        if name not in have:
            op.add_column("outbox", sa.Column(name, kind, nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("outbox") as batch:
        for name, _ in reversed(_COLUMNS):
            batch.drop_column(name)
