"""test_series; correlation_outputs of a series: dyno_file_id and content_sha256 nullable, test_series_id

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-15 14:40:00
"""

import sqlalchemy as sa
from alembic import op

import app.storage.models

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "test_series",
        sa.Column("id", sa.String(length=32), nullable=False),
        sa.Column("team_id", sa.String(length=32), nullable=False),
        sa.Column("name", sa.String(length=200), nullable=False),
        sa.Column("runs", sa.JSON(), nullable=False),
        sa.Column("pvp", sa.JSON(), nullable=False),
        sa.Column("created_at", app.storage.models.UtcDateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(["team_id"], ["teams.id"]),
        sa.PrimaryKeyConstraint("id"),
    )
    with op.batch_alter_table("test_series", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_test_series_team_id"), ["team_id"], unique=False)
    with op.batch_alter_table("correlation_outputs", schema=None) as batch_op:
        batch_op.alter_column("dyno_file_id", existing_type=sa.String(length=32), nullable=True)
        batch_op.alter_column("content_sha256", existing_type=sa.String(length=64), nullable=True)
        batch_op.add_column(sa.Column("test_series_id", sa.String(length=32), nullable=True))
        batch_op.create_index(batch_op.f("ix_correlation_outputs_test_series_id"), ["test_series_id"], unique=False)


def downgrade() -> None:
    with op.batch_alter_table("correlation_outputs", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_correlation_outputs_test_series_id"))
        batch_op.drop_column("test_series_id")
        batch_op.alter_column("content_sha256", existing_type=sa.String(length=64), nullable=False)
        batch_op.alter_column("dyno_file_id", existing_type=sa.String(length=32), nullable=False)
    with op.batch_alter_table("test_series", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_test_series_team_id"))
    op.drop_table("test_series")
