"""Uploaded files on their way to the reader processes (:mod:`app.core.bounded_pool`).

The API process never parses an upload and never holds one it refuses: the multipart body is
already spooled to disk by Starlette; :func:`staged` copies it to a named temporary file in a
thread, hashing it on the way, so a reader process can open it by name. The parent reads the bytes
back only to store a file its reader accepted. Stored bytes read again with other options go the
same way (:func:`staged_bytes`): written to a named temporary file and let go before the reader
starts, so that the parent holds them once and only while it writes them.

Reader tasks run in a reader process and live in :mod:`app.services.reader_tasks` (re-exported
here), which imports only what reading needs.

:func:`run_reader` runs one and turns the pool's and the readers' bounds into the service's
errors, each naming its setting: a size (decompressed bytes, memory) answers 413, a count (rows,
columns) or the time budget 422, a full waiting line 503 (:class:`ReadersBusy`, with Retry-After),
readers that cannot start 503.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from collections.abc import AsyncIterator, Callable, Iterator
from dataclasses import dataclass
from typing import IO, BinaryIO, Protocol, TypeVar

import anyio.to_thread

from app.core.bounded_pool import BoundedPool, BudgetExceeded, PoolBroken, PoolBusy
from app.core.config import Settings
from app.core.read_limits import ReadLimitExceeded
from app.services.problems import LimitExceeded, PayloadTooLarge, ServiceUnavailable
from app.services.reader_tasks import READER_MODULES
from app.services.reader_tasks import dyno_summary as dyno_summary
from app.services.reader_tasks import setup_sheet_dampers as setup_sheet_dampers

COPY_CHUNK_BYTES = 1 << 20


class ReadersBusy(ServiceUnavailable):
    """Every reader is busy and the waiting line is full; ``retry_after_s`` goes into Retry-After."""


@dataclass(frozen=True)
class StagedUpload:
    """An upload in a named temporary file: ``size_bytes`` [bytes], ``sha256`` (hex) of its bytes."""

    path: str
    size_bytes: int
    sha256: str

    def read_bytes(self) -> bytes:
        with open(self.path, "rb") as f:
            return f.read()


class SpooledUpload(Protocol):
    """What :func:`staged` reads of Starlette's ``UploadFile`` (this layer imports no web framework)."""

    @property
    def file(self) -> BinaryIO: ...


T = TypeVar("T")


def _copy(source: IO[bytes], target: IO[bytes], max_bytes: int) -> tuple[int, str]:
    """Copy at most ``max_bytes + 1`` bytes (one more tells that the file is too large)."""
    digest, size = hashlib.sha256(), 0
    source.seek(0)
    while size <= max_bytes:
        chunk = source.read(min(COPY_CHUNK_BYTES, max_bytes + 1 - size))
        if not chunk:
            break
        digest.update(chunk)
        target.write(chunk)
        size += len(chunk)
    target.flush()
    return size, digest.hexdigest()


@contextlib.asynccontextmanager
async def staged(upload: SpooledUpload, max_bytes: int) -> AsyncIterator[StagedUpload]:
    """The Starlette ``UploadFile`` as a :class:`StagedUpload`, removed on the way out."""
    fd, path = tempfile.mkstemp(prefix="damper-upload-")
    try:
        with os.fdopen(fd, "wb") as target:
            size, digest = await anyio.to_thread.run_sync(_copy, upload.file, target, max_bytes)
        yield StagedUpload(path, size, digest)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)


@contextlib.contextmanager
def staged_bytes(load: Callable[[], bytes]) -> Iterator[str]:
    """The path of a temporary file holding ``load()``, removed on the way out."""
    fd, path = tempfile.mkstemp(prefix="damper-stored-")
    try:
        with os.fdopen(fd, "wb") as target:
            target.write(load())  # the bytes are dropped as soon as they are written
        yield path
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)


def make_pool(settings: Settings) -> BoundedPool:
    return BoundedPool(
        settings.parse_workers,
        settings.parse_queue_max,
        settings.parse_timeout_s,
        settings.parse_memory_bytes,
        preload=READER_MODULES,
    )


def run_reader(pool: BoundedPool, function: Callable[..., T], *args: object) -> T:
    """``function(*args)`` in a reader process, its bounds as the service's errors (module docstring)."""
    try:
        return pool.run(function, *args)
    except ReadLimitExceeded as exc:
        error = PayloadTooLarge if exc.kind == "size" else LimitExceeded
        extra = {"line": exc.line} if exc.line is not None else {}
        raise error(str(exc), limit=exc.limit, **extra) from None
    except BudgetExceeded as exc:
        error = PayloadTooLarge if exc.limit == "PARSE_MEMORY_BYTES" else LimitExceeded
        raise error(str(exc), limit=exc.limit) from None
    except PoolBusy as exc:
        raise ReadersBusy(str(exc), limit="PARSE_QUEUE_MAX", retry_after_s=exc.retry_after_s) from None
    except PoolBroken as exc:
        raise ServiceUnavailable(str(exc)) from None
