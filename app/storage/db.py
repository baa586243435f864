"""Engines and sessions.

SQLite (the single-machine default) is shared by the API and several worker processes: WAL mode,
a busy timeout, and write transactions that take the write lock when they begin (BEGIN IMMEDIATE).
A deferred transaction that reads and then writes can fail at once with "database is locked" when
another connection wrote in between (SQLite does not retry a snapshot upgrade), and its retries
back off up to 100 ms; taking the lock first makes writers queue instead. Read-only scopes stay
deferred so that reads never wait for writers. PostgreSQL needs none of this.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.orm import Session, sessionmaker


@lru_cache(maxsize=16)
def get_engine(url: str, write: bool = True) -> Engine:
    if not url.startswith("sqlite"):
        return _server_engine(url)
    _ensure_sqlite_folder(url)
    engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30})
    begin = "BEGIN IMMEDIATE" if write else "BEGIN"

    @event.listens_for(engine, "connect")
    def _pragmas(dbapi_connection, _record):
        dbapi_connection.isolation_level = None  # SQLAlchemy's "begin" event below opens transactions
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA busy_timeout=30000")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.close()

    @event.listens_for(engine, "begin")
    def _begin(connection):
        connection.exec_driver_sql(begin)

    return engine


@lru_cache(maxsize=8)
def _server_engine(url: str) -> Engine:
    return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=20)


def _ensure_sqlite_folder(url: str) -> None:
    path = url.split("///", 1)[-1]
    if path and path != ":memory:":
        Path(path).parent.mkdir(parents=True, exist_ok=True)


@lru_cache(maxsize=16)
def _factory(url: str, write: bool) -> sessionmaker[Session]:
    return sessionmaker(get_engine(url, write), expire_on_commit=False)


@contextmanager
def session_scope(url: str, *, write: bool = True) -> Iterator[Session]:
    """A session whose transaction commits on success and rolls back on any error. Pass
    ``write=False`` for a scope that only reads."""
    session = _factory(url, write)()
    try:
        yield session
        session.commit()
    except BaseException:
        session.rollback()
        raise
    finally:
        session.close()
