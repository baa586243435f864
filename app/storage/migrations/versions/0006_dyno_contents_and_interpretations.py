"""dyno_contents: a dyno log's bytes stored once per team and hash; dyno_files rows become its
interpretations (content_id, interpretation_of)

Each existing row keeps its id and becomes the first interpretation of its bytes; the bytes move
to a dyno_contents row of the same id, by SQL alone (no row passes through Python, so no file is
held in memory whatever its size). The downgrade moves them back, and refuses while any bytes have
a second interpretation: the old table had room for one.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-15 14:40:00
"""

import sqlalchemy as sa
from alembic import op

import app.storage.models

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None

# SQLite keeps the old UNIQUE (team_id, content_sha256) without a name; batch mode names it by this
# convention when it reflects the table, so that it can be dropped.
_UNNAMED = {"uq": "uq_%(table_name)s_%(column_0_name)s"}


def _hash_unique_constraint() -> str:
    for constraint in sa.inspect(op.get_bind()).get_unique_constraints("dyno_files"):
        if constraint["column_names"] == ["team_id", "content_sha256"]:
            return constraint["name"] or "uq_dyno_files_team_id"
    raise RuntimeError("dyno_files has no UNIQUE (team_id, content_sha256): not the schema of revision 0005")


def upgrade() -> None:
    op.create_table(
        "dyno_contents",
        sa.Column("id", sa.String(length=32), nullable=False),
        sa.Column("team_id", sa.String(length=32), nullable=False),
        sa.Column("content_sha256", sa.String(length=64), nullable=False),
        sa.Column("size_bytes", sa.Integer(), nullable=False),
        sa.Column("content", sa.LargeBinary(), nullable=False),
        sa.Column("created_at", app.storage.models.UtcDateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(["team_id"], ["teams.id"]),
        sa.PrimaryKeyConstraint("id"),
        sa.UniqueConstraint("team_id", "content_sha256"),
    )
    with op.batch_alter_table("dyno_contents") as batch:
        batch.create_index(batch.f("ix_dyno_contents_team_id"), ["team_id"], unique=False)
    op.execute(
        "INSERT INTO dyno_contents (id, team_id, content_sha256, size_bytes, content, created_at) "
        "SELECT id, team_id, content_sha256, size_bytes, content, created_at FROM dyno_files"
    )
    with op.batch_alter_table("dyno_files") as batch:
        batch.add_column(sa.Column("content_id", sa.String(length=32), nullable=True))
        batch.add_column(sa.Column("interpretation_of", sa.String(length=32), nullable=True))
    op.execute("UPDATE dyno_files SET content_id = id")
    unique = _hash_unique_constraint()
    with op.batch_alter_table("dyno_files", naming_convention=_UNNAMED) as batch:
        batch.drop_constraint(unique, type_="unique")
        batch.alter_column("content_id", existing_type=sa.String(length=32), nullable=False)
        batch.create_foreign_key("fk_dyno_files_content_id", "dyno_contents", ["content_id"], ["id"])
        batch.create_index(batch.f("ix_dyno_files_content_id"), ["content_id"], unique=False)
        batch.drop_column("content")


def downgrade() -> None:
    bind = op.get_bind()
    again = bind.execute(sa.text("SELECT COUNT(*) FROM dyno_files WHERE interpretation_of IS NOT NULL")).scalar_one()
    if again:
        raise RuntimeError(
            f"{again} dyno file(s) are second interpretations of stored bytes; revision 0005 keeps one per "
            "file: delete them (DELETE /v1/dyno-files/{id}) before downgrading"
        )
    with op.batch_alter_table("dyno_files") as batch:
        batch.add_column(sa.Column("content", sa.LargeBinary(), nullable=True))
    op.execute(
        "UPDATE dyno_files SET content = "
        "(SELECT dyno_contents.content FROM dyno_contents WHERE dyno_contents.id = dyno_files.content_id)"
    )
    with op.batch_alter_table("dyno_files") as batch:
        batch.alter_column("content", existing_type=sa.LargeBinary(), nullable=False)
        batch.drop_index(batch.f("ix_dyno_files_content_id"))
        batch.drop_constraint("fk_dyno_files_content_id", type_="foreignkey")
        batch.drop_column("interpretation_of")
        batch.drop_column("content_id")
        # PostgreSQL's own name for the constraint revision 0002 made without one
        batch.create_unique_constraint("dyno_files_team_id_content_sha256_key", ["team_id", "content_sha256"])
    with op.batch_alter_table("dyno_contents") as batch:
        batch.drop_index(batch.f("ix_dyno_contents_team_id"))
    op.drop_table("dyno_contents")
