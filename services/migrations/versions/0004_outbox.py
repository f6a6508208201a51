"""The transactional outbox: ``outbox`` holds a job's stages to be sent to the broker, added
in the transaction that records the job and marked sent once the broker took them, so that a
broker outage at finalise delays a job instead of failing it (``services.queue``).

A database made by ``create_all`` of models that already declare the table (adopted by 0001
as it is) has it; it is then left as it is.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-21
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

_TIME = sa.DateTime(timezone=True)  # services.models.UTCDateTime stores this

revision: str = "0004"
down_revision: str | None = "0003"
branch_labels: str | None = None
depends_on: str | None = None


def upgrade() -> None:
    if "outbox" in sa.inspect(op.get_bind()).get_table_names():
        return
    op.create_table(
        "outbox",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column("job_id", sa.String(16), nullable=False),
        sa.Column("stages", sa.JSON, nullable=False),
        sa.Column("created_at", _TIME, nullable=False),
        sa.Column("claimed_until", _TIME, nullable=True),
        sa.Column("sent_at", _TIME, nullable=True),
        sa.Column("attempts", sa.Integer, nullable=False),
        sa.Column("error", sa.Text, nullable=True),
    )
    op.create_index("ix_outbox_job_id", "outbox", ["job_id"])
    op.create_index("ix_outbox_sent_at", "outbox", ["sent_at"])


def downgrade() -> None:
    op.drop_index("ix_outbox_sent_at", "outbox")
    op.drop_index("ix_outbox_job_id", "outbox")
    op.drop_table("outbox")
