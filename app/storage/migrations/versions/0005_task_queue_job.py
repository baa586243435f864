"""tasks.queue_job: the RQ job that carries a queued task (one RQ job may carry several)

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-13 08:50:00
"""

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("tasks") as batch:
        batch.add_column(sa.Column("queue_job", sa.String(length=80), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("tasks") as batch:
        batch.drop_column("queue_job")
