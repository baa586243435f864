"""Recovery of work a worker lost: tasks whose heartbeat stopped (worker killed) go back on the
queue while they have attempts left, else fail with a readable reason; so do queued tasks that a
worker took in a bundle and did not live to claim. Queued tasks whose RQ job will never run them
(Redis restarted and forgot it, or a worker died between taking it from Redis and claiming the
task) are put on the queue again. Safe to run from the API and every worker at once: each state
change is a conditional update. A pass that finds nothing only reads: it takes the write lock
only when a task is lost, and it checks the queued tasks against Redis when the marker key says
Redis lost its data, else every FORGOTTEN_CHECK_EVERY passes (with a backlog of thousands of
tasks that check is the pass's main cost).

After a restart the queue is rebuilt from the database at the first pass that reaches Redis:
every queued task, however new (the age cut-off of the periodic check, which spares tasks the
API is still queueing, would leave a fresh backlog waiting TASK_HEARTBEAT_TIMEOUT_S; a task
queued twice is run once, since the second run finds it claimed). One reaper rebuilds (a lock
key), and the marker is written in the same transaction as the rebuilt queue, so a pass cut
off half-way leaves the marker absent and the next pass does it again."""

from __future__ import annotations

import contextlib
import logging
import threading
from datetime import timedelta

from redis.exceptions import RedisError
from rq.job import Job as RqJob

from app.core.config import Settings
from app.core.job_names import lone_job_id
from app.jobs import queue
from app.services.problems import ServiceUnavailable
from app.storage import repo
from app.storage.db import DatabaseError, session_scope
from app.storage.models import utc_now

log = logging.getLogger(__name__)


def redis_marker(settings: Settings) -> str:
    """A key the reapers of a queue keep in Redis: gone means Redis lost its data, and every queued
    task must be checked against it at once; while it is there, the check runs every
    FORGOTTEN_CHECK_EVERY passes."""
    return f"damper:reaper-marker:{settings.queue_name}"


def rebuild_lock(settings: Settings) -> str:
    """Held by the one reaper that rebuilds the queue after Redis lost its data."""
    return f"damper:reaper-rebuild:{settings.queue_name}"


REBUILD_LOCK_S = 60
"""How long a rebuild may take before another reaper may start one (its reaper died)."""
FORGOTTEN_CHECK_EVERY = 6


def reap_once(settings: Settings, check_forgotten: bool = True) -> int:
    """One pass; returns how many tasks were put back on the queue."""
    silence = timedelta(seconds=settings.task_heartbeat_timeout_s)
    requeue: list[tuple[str, int]] = []
    with session_scope(settings.database_url, write=False) as session:
        anything_lost = repo.any_lost_tasks(session, silence)
    if anything_lost:
        with session_scope(settings.database_url) as session:
            requeue = repo.reap_lost_tasks(session, silence, settings.task_max_attempts)
    connection = queue.queue(settings).connection
    rebuild = not connection.exists(redis_marker(settings)) and bool(
        connection.set(rebuild_lock(settings), "1", nx=True, ex=REBUILD_LOCK_S)
    )
    try:
        if rebuild:
            orphans = _forgotten_by_redis(settings, min_age=timedelta(0))
        elif check_forgotten:
            orphans = _forgotten_by_redis(settings)
        else:
            orphans = []
        if orphans:
            with session_scope(settings.database_url) as session:
                repo.carried_by(session, [(tid, lone_job_id(tid, attempt)) for tid, attempt in orphans])
        queue.enqueue_attempts(settings, requeue + orphans, marker=redis_marker(settings) if rebuild else None)
    finally:
        if rebuild:  # done or failed: the next pass (this reaper's or another's) may rebuild again
            with contextlib.suppress(RedisError):
                connection.delete(rebuild_lock(settings))
    if rebuild and orphans:
        log.warning("Redis had lost its data: %d queued task(s) put on the queue again", len(orphans))
    return len(requeue) + len(orphans)


WAITING = frozenset({b"queued", b"deferred", b"scheduled", b"created"})
"""RQ job states in which the job will still be run."""


def _forgotten_by_redis(settings: Settings, min_age: timedelta | None = None) -> list[tuple[str, int]]:
    """Queued tasks, not taken by any worker, whose RQ job will never run them: (task id, attempt).
    That is an RQ job Redis no longer has (Redis restarted), one that ended without claiming the
    task, or one a worker started and died on before its claim reached the database (RQ still
    says "started", but the worker's presence key, `app.jobs.queue.presence_key`, is gone: it expires
    TASK_HEARTBEAT_TIMEOUT_S after the worker's last refresh, where RQ's own worker key lives
    WORKER_TTL, ~7 minutes, and kept such a task waiting that long).
    Only tasks of jobs older than min_age (default TASK_HEARTBEAT_TIMEOUT_S) are looked at."""
    if min_age is None:
        min_age = timedelta(seconds=settings.task_heartbeat_timeout_s)
    cutoff = utc_now() - min_age
    with session_scope(settings.database_url, write=False) as session:
        queued = repo.unclaimed_queued_tasks(session, created_before=cutoff)
    carrier_of = {tid: queue_job or lone_job_id(tid, attempts + 1) for tid, attempts, queue_job in queued}
    carriers = sorted(set(carrier_of.values()))
    connection = queue.queue(settings).connection
    with connection.pipeline(transaction=False) as pipe:  # one round trip, however long the backlog
        for carrier in carriers:
            pipe.hmget(RqJob.key_for(carrier), ["status", "worker_name"])
        states = dict(zip(carriers, pipe.execute(), strict=True))
    runners = sorted({worker for status, worker in states.values() if status == b"started" and worker})
    with connection.pipeline(transaction=False) as pipe:
        for worker in runners:
            pipe.exists(queue.presence_key(settings, worker.decode()))
        alive = dict(zip(runners, pipe.execute(), strict=True))

    def will_run(carrier: str) -> bool:
        status, worker = states[carrier]
        return status in WAITING or (status == b"started" and bool(worker) and bool(alive[worker]))

    return [(tid, attempts + 1) for tid, attempts, _ in queued if not will_run(carrier_of[tid])]


class Reaper(threading.Thread):
    """Runs :func:`reap_once` every REAPER_INTERVAL_S until stopped."""

    def __init__(self, settings: Settings) -> None:
        super().__init__(name="damper-reaper", daemon=True)
        self.settings = settings
        self.stopping = threading.Event()

    def run(self) -> None:
        passes = 0
        while not self.stopping.wait(self.settings.reaper_interval_s):
            passes += 1
            try:
                reap_once(self.settings, check_forgotten=passes % FORGOTTEN_CHECK_EVERY == 0)
            except (RedisError, DatabaseError, ServiceUnavailable) as exc:
                log.warning("reaper pass skipped: %s", exc)
            except Exception:  # a bug in a pass must not end the recovery of every later one
                log.exception("reaper pass failed")

    def stop(self) -> None:
        self.stopping.set()
