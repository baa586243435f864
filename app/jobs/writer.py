"""Accepting jobs: write them, then put their tasks on the queue, many submissions at a time.

A submit is answered 202 only once its job and tasks are committed and its tasks are on the
queue. One transaction and one Redis pipeline a submit made 50 concurrent submitters queue for
SQLite's single write lock (and PostgreSQL's commits) one by one, each holding it while the GIL
went elsewhere. Here one writer thread per API process takes whatever submits are waiting,
writes them in one transaction (two multi-row INSERTs), queues all their tasks in one pipeline
(short ones bundled several to an RQ job: `app.jobs.queue`), then answers them all: group commit.
Nothing waits on purpose: an idle writer writes a lone submit at once, and a busy one's next
batch is what arrived while it wrote the last.

A batch whose tasks cannot be queued is removed again and every submit in it answers 503, as
one submit alone would: a job is never left stored and unqueued.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import queue as thread_queue
import threading
from collections.abc import Sequence

from app.core.config import Settings
from app.jobs import queue
from app.storage import repo
from app.storage.db import session_scope

log = logging.getLogger(__name__)

Submit = tuple[repo.NewJob, asyncio.AbstractEventLoop, "asyncio.Future[None]"]
"""A job waiting to be written, the event loop of the request that waits, and what it awaits."""


def write_jobs(settings: Settings, jobs: Sequence[repo.NewJob]) -> None:
    """Store the jobs and queue their tasks, all or none; raises ServiceUnavailable when Redis
    cannot take the tasks (the jobs are removed again first)."""
    bundles = queue.plan_bundles(jobs, settings.dispatch_bundle_max)
    carriers = {tid: queue.queue_job_id(bundle) for bundle in bundles for tid in bundle}
    with session_scope(settings.database_url) as session:
        repo.insert_jobs(session, jobs, carriers)
    try:
        queue.enqueue_bundles(settings, bundles)
    except Exception:
        with session_scope(settings.database_url) as session:
            repo.delete_jobs(session, [job.id for job in jobs])
        raise


class JobWriter:
    """The API process's writer thread; `await writer.accept(job)` returns once the job is stored
    and queued, or raises what stopped it."""

    def __init__(self, settings: Settings, max_batch: int | None = None) -> None:
        self.settings = settings
        self.max_batch = max_batch or settings.submit_batch_max
        self._inbox: thread_queue.SimpleQueue[Submit | None] = thread_queue.SimpleQueue()  # None: stop
        self._thread: threading.Thread | None = None
        self._start_lock = threading.Lock()

    async def accept(self, job: repo.NewJob) -> repo.NewJob:
        self._ensure_running()
        loop = asyncio.get_running_loop()
        done: asyncio.Future[None] = loop.create_future()
        self._inbox.put((job, loop, done))
        await done
        return job

    def stop(self, timeout_s: float = 10.0) -> None:
        if self._thread is not None:
            self._inbox.put(None)
            self._thread.join(timeout_s)
            self._thread = None

    def _ensure_running(self) -> None:
        if self._thread is None or not self._thread.is_alive():
            with self._start_lock:
                if self._thread is None or not self._thread.is_alive():
                    self._thread = threading.Thread(target=self._run, name="damper-job-writer", daemon=True)
                    self._thread.start()

    def _run(self) -> None:
        while True:
            first = self._inbox.get()
            if first is None:
                return
            batch = [first]
            while len(batch) < self.max_batch:
                try:
                    item = self._inbox.get_nowait()
                except thread_queue.Empty:
                    break
                if item is None:
                    self._inbox.put(None)  # answer this batch first, then stop
                    break
                batch.append(item)
            self._write(batch)

    def _write(self, batch: list[Submit]) -> None:
        error: BaseException | None = None
        try:
            write_jobs(self.settings, [job for job, _, _ in batch])
        except BaseException as exc:  # every submit in the batch gets the error; the writer goes on
            error = exc
            if not isinstance(exc, Exception):
                log.exception("job writer: %d submit(s) failed", len(batch))
        for _, loop, done in batch:
            with contextlib.suppress(RuntimeError):  # that request's event loop closed (shutdown): nobody waits
                loop.call_soon_threadsafe(_settle, done, error)


def _settle(done: asyncio.Future[None], error: BaseException | None) -> None:
    if done.done():  # the client went away and the request was canceled
        return
    if error is None:
        done.set_result(None)
    else:
        done.set_exception(error)
