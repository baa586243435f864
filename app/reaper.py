"""Recovery of work a worker lost: tasks whose heartbeat stopped (worker killed) go back on the
queue while they have attempts left, else fail with a readable reason; queued tasks that Redis
forgot (Redis restarted) are put on the queue again. Safe to run from the API and every worker
at once: each state change is a conditional update."""

from __future__ import annotations

import logging
import threading
from datetime import timedelta

from redis.exceptions import RedisError
from rq.job import Job as RqJob
from sqlalchemy import select
from sqlalchemy.exc import SQLAlchemyError

from . import queue
from .config import Settings
from .storage import repo
from .storage.db import session_scope
from .storage.models import Task, utc_now

log = logging.getLogger(__name__)


def reap_once(settings: Settings) -> int:
    """One pass; returns how many tasks were put back on the queue."""
    with session_scope(settings.database_url) as session:
        lost = repo.reap_lost_tasks(session, timedelta(seconds=settings.task_heartbeat_timeout_s),
                                    settings.task_max_attempts)
        requeue = [(t.id, t.attempts + 1) for t in lost]
    orphans = _forgotten_by_redis(settings)
    for tid, attempt in requeue + orphans:
        queue.enqueue_tasks(settings, [tid], attempt=attempt)
    return len(requeue) + len(orphans)


def _forgotten_by_redis(settings: Settings) -> list[tuple[str, int]]:
    cutoff = utc_now() - timedelta(seconds=settings.task_heartbeat_timeout_s)
    with session_scope(settings.database_url, write=False) as session:
        queued = session.execute(
            select(Task.id, Task.attempts).join(repo.Job, repo.Job.id == Task.job_id)
            .where(Task.status == repo.QUEUED, repo.Job.created_at < cutoff)
        ).all()
    connection = queue.queue(settings).connection
    return [(tid, attempts + 1) for tid, attempts in queued if not RqJob.exists(f"{tid}-{attempts + 1}", connection)]


class Reaper(threading.Thread):
    """Runs :func:`reap_once` every REAPER_INTERVAL_S until stopped."""

    def __init__(self, settings: Settings) -> None:
        super().__init__(name="damper-reaper", daemon=True)
        self.settings = settings
        self.stopping = threading.Event()

    def run(self) -> None:
        while not self.stopping.wait(self.settings.reaper_interval_s):
            try:
                reap_once(self.settings)
            except (RedisError, SQLAlchemyError) as exc:
                log.warning("reaper pass skipped: %s", exc)

    def stop(self) -> None:
        self.stopping.set()
