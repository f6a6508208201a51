"""Scan sessions say why their recording was refused or rejected: ``scan_sessions.error``
(nullable text; the state ``rejected`` needs no change, states are free text of 16).

A database made by ``create_all`` of models that already declare the column (adopted by 0001
as it is) has it; it is then left as it is.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-21
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision: str = "0002"
down_revision: str | None = "0001"
branch_labels: str | None = None
depends_on: str | None = None


def _has_error(bind) -> bool:
    return "error" in {c["name"] for c in sa.inspect(bind).get_columns("scan_sessions")}


def upgrade() -> None:
    if not _has_error(op.get_bind()):
        op.add_column("scan_sessions", sa.Column("error", sa.Text, nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("scan_sessions") as batch:
        batch.drop_column("error")
