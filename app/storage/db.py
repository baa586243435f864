"""Engines and sessions.

SQLite (the single-machine default) is shared by the API and several worker processes: WAL mode,
a busy timeout, and write transactions that take the write lock when they begin (BEGIN IMMEDIATE).
A deferred transaction that reads and then writes can fail at once with "database is locked" when
another connection wrote in between (SQLite does not retry a snapshot upgrade), and its retries
back off up to 100 ms; taking the lock first makes writers queue instead. Read-only scopes stay
deferred so that reads never wait for writers. PostgreSQL needs none of this.

SQLite's own wait for a busy write lock is a sleep that grows (1, 2, 5, 10, 15 ... 100 ms): a
writer that finds the lock taken by a 1 ms transaction often sleeps 5-20 ms. So write scopes on a
SQLite file first take an exclusive flock on a side file (`<db>.writelock`), which the kernel hands
to the next waiter the moment it is released; SQLite then finds its lock free. A process that dies
holding it loses it with its descriptors.

SQLite checkpoints the WAL into the database file inside the commit that fills it past 1000
pages, so one commit in every few dozen took tens of milliseconds while holding the writer lock.
Automatic checkpoints are off; every API and worker process runs a `Checkpointer` thread that
checkpoints passively (never waiting for readers or writers) every CHECKPOINT_INTERVAL_S.
"""

from __future__ import annotations

import fcntl
import json
import logging
import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

import orjson
from sqlalchemy import Engine, create_engine, event, text
from sqlalchemy.exc import DataError, OperationalError, ProgrammingError, SQLAlchemyError
from sqlalchemy.orm import Session, sessionmaker

if TYPE_CHECKING:
    import sqlite3

    from sqlalchemy import Connection
    from sqlalchemy.pool import ConnectionPoolEntry

log = logging.getLogger(__name__)

# Only this package speaks SQL: the rest of the service catches these names, never SQLAlchemy's.
DatabaseError = SQLAlchemyError
"""Any failure of the database: unreachable, locked past its timeout, a refused statement."""
UNUSABLE_DATABASE = (OperationalError, ProgrammingError)
"""What a database that cannot be opened or has no schema raises (the CLI names DATABASE_URL)."""
__all__ = ["UNUSABLE_DATABASE", "DataError", "DatabaseError", "Session", "ping", "session_scope"]


def _json_dumps(value: object) -> str:
    # orjson: five to ten times faster than the stdlib on a job's 7 kB of inputs and on a sweep's
    # rows, and it writes NaN and infinities as null, as json_ready does (the stdlib writes NaN,
    # which is not JSON). What it refuses (an integer beyond 64 bits) goes to the stdlib.
    try:
        return orjson.dumps(value, option=orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS).decode()
    except TypeError:
        return json.dumps(value)


JSON_CODEC = {"json_serializer": _json_dumps, "json_deserializer": orjson.loads}


@lru_cache(maxsize=16)
def get_engine(url: str, write: bool = True) -> Engine:
    if not url.startswith("sqlite"):
        return _server_engine(url)
    _ensure_sqlite_folder(url)
    engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30}, **JSON_CODEC)
    begin = "BEGIN IMMEDIATE" if write else "BEGIN"

    @event.listens_for(engine, "connect")
    def _pragmas(dbapi_connection: sqlite3.Connection, _record: ConnectionPoolEntry) -> None:
        dbapi_connection.isolation_level = None  # SQLAlchemy's "begin" event below opens transactions
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA busy_timeout=30000")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.execute("PRAGMA wal_autocheckpoint=0")  # the Checkpointer does it, outside the writer lock
        cursor.close()

    @event.listens_for(engine, "begin")
    def _begin(connection: Connection) -> None:
        connection.exec_driver_sql(begin)

    return engine


@lru_cache(maxsize=8)
def _server_engine(url: str) -> Engine:
    return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=20, **JSON_CODEC)


def _sqlite_file(url: str) -> str | None:
    path = url.split("///", 1)[-1]
    return path if url.startswith("sqlite") and path and path != ":memory:" else None


def _ensure_sqlite_folder(url: str) -> None:
    path = _sqlite_file(url)
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)


class WriterLock:
    """An exclusive flock over the writers of one SQLite file, across threads and processes;
    re-entrant within a thread (each thread has its own descriptor, so threads exclude each other)."""

    def __init__(self, path: str) -> None:
        self.path = path
        self._local = threading.local()

    @contextmanager
    def held(self) -> Iterator[None]:
        local = self._local
        depth = getattr(local, "depth", 0)
        if depth == 0:
            if getattr(local, "fd", None) is None:
                local.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            fcntl.flock(local.fd, fcntl.LOCK_EX)
        local.depth = depth + 1
        try:
            yield
        finally:
            local.depth -= 1
            if local.depth == 0:
                fcntl.flock(local.fd, fcntl.LOCK_UN)


@lru_cache(maxsize=16)
def writer_lock(url: str) -> WriterLock | None:
    path = _sqlite_file(url)
    if path is None:
        return None
    _ensure_sqlite_folder(url)
    return WriterLock(path + ".writelock")


CHECKPOINT_INTERVAL_S = 1.0


class Checkpointer(threading.Thread):
    """Copies the WAL of a SQLite file into the database every CHECKPOINT_INTERVAL_S (PASSIVE)."""

    def __init__(self, url: str, interval_s: float = CHECKPOINT_INTERVAL_S) -> None:
        super().__init__(name="sqlite-checkpointer", daemon=True)
        self.url, self.interval_s = url, interval_s
        self.stopping = threading.Event()

    def run(self) -> None:
        while not self.stopping.wait(self.interval_s):
            self.checkpoint()

    def checkpoint(self) -> tuple[int, int, int] | None:
        """(busy, WAL frames, frames checkpointed) as SQLite reports them; None if it failed."""
        try:
            connection = get_engine(self.url, False).raw_connection()  # outside any transaction
            try:
                return tuple(connection.cursor().execute("PRAGMA wal_checkpoint(PASSIVE)").fetchone())
            finally:
                connection.close()
        except Exception as exc:  # a missed checkpoint is made up by the next one
            log.warning("WAL checkpoint of %s failed: %s", self.url, exc)
            return None

    def stop(self) -> None:
        self.stopping.set()
        self.join(5.0)
        self.checkpoint()


def start_checkpointer(url: str) -> Checkpointer | None:
    """A running Checkpointer for a SQLite file; None for a server database."""
    if _sqlite_file(url) is None:
        return None
    checkpointer = Checkpointer(url)
    checkpointer.start()
    return checkpointer


@lru_cache(maxsize=16)
def _factory(url: str, write: bool) -> sessionmaker[Session]:
    return sessionmaker(get_engine(url, write), expire_on_commit=False)


@contextmanager
def session_scope(url: str, *, write: bool = True) -> Iterator[Session]:
    """A session whose transaction commits on success and rolls back on any error. Pass
    ``write=False`` for a scope that only reads."""
    lock = writer_lock(url) if write else None
    with lock.held() if lock else nullcontext():
        session = _factory(url, write)()
        try:
            yield session
            session.commit()
        except BaseException:
            session.rollback()
            raise
        finally:
            session.close()


def ping(url: str) -> None:
    """One round trip to the database; DatabaseError when it does not answer."""
    with session_scope(url, write=False) as session:
        session.execute(text("SELECT 1"))
