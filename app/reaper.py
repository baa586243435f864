"""Recovery of work a worker lost: tasks whose heartbeat stopped (worker killed) go back on the
queue while they have attempts left, else fail with a readable reason; so do queued tasks that a
worker took in a bundle and did not live to claim. Queued tasks whose RQ job will never run them
(Redis restarted and forgot it, or a worker died between taking it from Redis and claiming the
task) are put on the queue again. Safe to run from the API and every worker at once: each state
change is a conditional update. A pass that finds nothing only reads: it takes the write lock
only when a task is lost, and it checks the queued tasks against Redis when the marker key says
Redis lost its data, else every FORGOTTEN_CHECK_EVERY passes (with a backlog of thousands of
tasks that check is the pass's main cost)."""

from __future__ import annotations

import logging
import threading
from datetime import timedelta

from redis.exceptions import RedisError
from rq import Worker
from rq.job import Job as RqJob
from sqlalchemy import select
from sqlalchemy.exc import SQLAlchemyError

from . import queue
from .config import Settings
from .jobs import lone_job_id
from .storage import repo
from .storage.db import session_scope
from .storage.models import Task, utc_now

log = logging.getLogger(__name__)


REDIS_MARKER = "damper:reaper-marker"
"""A key the reapers keep in Redis: gone means Redis lost its data, and every queued task must be
checked against it at once; while it is there, the check runs every FORGOTTEN_CHECK_EVERY passes."""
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
    redis_lost_data = connection.set(REDIS_MARKER, "1", nx=True)
    orphans = _forgotten_by_redis(settings) if check_forgotten or redis_lost_data else []
    if orphans:
        with session_scope(settings.database_url) as session:
            repo.carried_by(session, [(tid, lone_job_id(tid, attempt)) for tid, attempt in orphans])
    for tid, attempt in requeue + orphans:
        queue.enqueue_tasks(settings, [tid], attempt=attempt)
    return len(requeue) + len(orphans)


WAITING = frozenset({b"queued", b"deferred", b"scheduled", b"created"})
"""RQ job states in which the job will still be run."""


def _forgotten_by_redis(settings: Settings) -> list[tuple[str, int]]:
    """Queued tasks, not taken by any worker, whose RQ job will never run them: (task id, attempt).
    That is an RQ job Redis no longer has (Redis restarted), one that ended without claiming the
    task, or one a worker started and died on before its claim reached the database (RQ still
    says "started", but the worker's key is gone: RQ lets it expire WORKER_TTL after the last beat)."""
    cutoff = utc_now() - timedelta(seconds=settings.task_heartbeat_timeout_s)
    with session_scope(settings.database_url, write=False) as session:
        queued = session.execute(
            select(Task.id, Task.attempts, Task.queue_job).join(repo.Job, repo.Job.id == Task.job_id)
            .where(Task.status == repo.QUEUED, Task.heartbeat_at.is_(None), repo.Job.created_at < cutoff)
        ).all()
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
            pipe.exists(Worker.redis_worker_namespace_prefix + worker.decode())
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
            except (RedisError, SQLAlchemyError) as exc:
                log.warning("reaper pass skipped: %s", exc)

    def stop(self) -> None:
        self.stopping.set()
