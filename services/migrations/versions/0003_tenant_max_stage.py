"""Tenants may be held to a last reconstruction stage: ``tenants.max_stage`` (nullable text
of 8, a stage name; null: no limit, which every existing tenant keeps).

A database made by ``create_all`` of models that already declare the column (adopted by 0001
as it is) has it; it is then left as it is.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-21
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision: str = "0003"
down_revision: str | None = "0002"
branch_labels: str | None = None
depends_on: str | None = None


def _has_max_stage(bind) -> bool:
    return "max_stage" in {c["name"] for c in sa.inspect(bind).get_columns("tenants")}


def upgrade() -> None:
    if not _has_max_stage(op.get_bind()):
        op.add_column("tenants", sa.Column("max_stage", sa.String(8), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("tenants") as batch:
        batch.drop_column("max_stage")
