"""Alembic environment: the URL comes from the caller (``damper db upgrade``), never from a file."""

from alembic import context

from app.storage.db import get_engine
from app.storage.models import Base

url = context.config.get_main_option("sqlalchemy.url")
with get_engine(url).connect() as connection:
    context.configure(connection=connection, target_metadata=Base.metadata, render_as_batch=True)
    with context.begin_transaction():
        context.run_migrations()
