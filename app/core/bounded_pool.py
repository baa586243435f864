"""A bounded pool of reader processes: uploads are parsed here, never in the API process.

    BoundedPool(workers, queue_max, timeout_s, memory_bytes, preload)
        .run(function, *args)   blocks the calling thread (not the event loop) until the result

Bounded four ways, so that no upload can take the API down:

- **memory**: each process runs with its address space capped at ``memory_bytes``
  (``RLIMIT_AS``, set once when the process starts); an allocation beyond it fails inside the
  child (``MemoryError``), or the child dies, and the API's own memory never sees the file's
  rows;
- **time**: a task running longer than ``timeout_s`` has its process killed and replaced
  (``pebble``: ``concurrent.futures`` cannot stop a running task, and a dead child breaks its
  whole ``ProcessPoolExecutor``);
- **processes**: ``workers`` of them, started from a fork server that has the readers imported
  already, so a replacement is ready in milliseconds, and forked from a process without the
  API's threads or sockets;
- **waiting line**: at most ``queue_max`` tasks wait for a process; one more is refused at once
  with :class:`PoolBusy` (the service answers 503 with ``Retry-After``), because a line that
  grows without bound only turns an overload into timeouts for everybody.

What a task returns crosses a pipe by pickle: functions run here return small summaries (a
dyno file's detection report and characterisation), never the arrays.

Errors: :class:`BudgetExceeded` (``limit`` names the setting: ``PARSE_TIMEOUT_S`` or
``PARSE_MEMORY_BYTES``), :class:`PoolBusy` and :class:`PoolBroken`; an exception the task raised
is raised again in the caller as it was (the readers' errors pickle with their fields).
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import resource
import threading
from collections.abc import Callable, Iterable
from typing import TypeVar

from pebble import ProcessExpired, ProcessPool

T = TypeVar("T")


class PoolBusy(Exception):
    """Every process is busy and the waiting line is full; ``retry_after_s`` is a fair wait [s]."""

    def __init__(self, message: str, retry_after_s: int) -> None:
        super().__init__(message)
        self.retry_after_s = retry_after_s


class BudgetExceeded(Exception):
    """A task passed its time or memory budget; ``limit`` is the setting's name."""

    def __init__(self, message: str, limit: str) -> None:
        super().__init__(message)
        self.limit = limit


class PoolBroken(Exception):
    """The reader processes cannot be started; nothing can be read."""


def _limit_memory(memory_bytes: int) -> None:
    """Runs in each new child before any task."""
    resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))


def _ready() -> bool:
    return True


class BoundedPool:
    """See the module docstring. ``preload``: modules the fork server imports once."""

    def __init__(
        self, workers: int, queue_max: int, timeout_s: float, memory_bytes: int, preload: Iterable[str] = ()
    ) -> None:
        self.workers, self.queue_max = workers, queue_max
        self.timeout_s, self.memory_bytes = timeout_s, memory_bytes
        self._preload = list(preload)
        self._pool: ProcessPool | None = None
        self._lock = threading.Lock()
        self._admitted = 0

    def start(self) -> None:
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(self._preload)
        self._pool = ProcessPool(
            max_workers=self.workers, initializer=_limit_memory, initargs=(self.memory_bytes,), context=context
        )
        # The fork server imports the readers (~2 s) on the first task; pay that now, off the
        # requests. A failure shows on the first upload instead.
        self._pool.schedule(_ready)

    def stop(self) -> None:
        if self._pool is not None:
            self._pool.stop()  # type: ignore[no-untyped-call]  # pebble's py.typed leaves stop() unannotated
            self._pool.join(timeout=10)
            self._pool = None

    @property
    def admitted(self) -> int:
        """Tasks running or waiting now [-]."""
        return self._admitted

    def run(self, function: Callable[..., T], *args: object) -> T:
        """``function(*args)`` in a reader process; blocks the calling thread until it ends."""
        if self._pool is None:
            raise RuntimeError("the reader pool is not started")
        with self._lock:
            if self._admitted >= self.workers + self.queue_max:
                raise PoolBusy(
                    f"all {self.workers} file readers (PARSE_WORKERS) are busy and {self.queue_max} files "
                    f"wait already (PARSE_QUEUE_MAX); send the file again later",
                    retry_after_s=max(1, round(self.timeout_s / 4)),
                )
            self._admitted += 1
        try:
            future = self._pool.schedule(function, args=args, timeout=self.timeout_s)
            try:
                return future.result()
            except concurrent.futures.TimeoutError:
                raise BudgetExceeded(
                    f"reading the file took longer than PARSE_TIMEOUT_S = {self.timeout_s} s; its reader was stopped",
                    limit="PARSE_TIMEOUT_S",
                ) from None
            except MemoryError:
                raise BudgetExceeded(
                    f"reading the file needs more memory than PARSE_MEMORY_BYTES = {self.memory_bytes} bytes",
                    limit="PARSE_MEMORY_BYTES",
                ) from None
            except concurrent.futures.BrokenExecutor as exc:
                # Every new reader died before it could take a task (its initializer or the fork
                # server failed): no upload can be read until that is fixed.
                raise PoolBroken(f"the file readers cannot start ({exc})") from None
            except ProcessExpired as exc:
                # Allocations the interpreter cannot turn into MemoryError (a C library's, a thread
                # stack's) end the child instead; nothing else a reader does kills it.
                raise BudgetExceeded(
                    f"the file's reader process ended ({exc}) before it finished, most likely beyond "
                    f"PARSE_MEMORY_BYTES = {self.memory_bytes} bytes",
                    limit="PARSE_MEMORY_BYTES",
                ) from None
        finally:
            with self._lock:
                self._admitted -= 1
