"""Dispatch through Redis + RQ (JSON serializer). Redis only dispatches: every state and result
lives in the database, so losing Redis loses no result.

A task is put on the queue alone (an RQ job running `worker.jobs.run_task`) or, when many short
tasks are submitted at once, in a bundle: one RQ job running `worker.jobs.run_tasks` over several.
Creating an RQ job costs the API ~0.24 ms of CPU (its hash of ~20 fields, packed by redis-py) and
a worker ~5 ms of RQ bookkeeping; under 50 concurrent submitters that was a quarter of each
submit's time. Only simulations are bundled, each one task bounded by MAX_STEPS_PER_SOLVE; sweep
chunks and the other kinds, which may run for minutes, always go alone so that they spread over
the workers. A batch is cut into at least BUNDLE_SPREAD bundles (so a few submits still run on
as many workers) of at most DISPATCH_BUNDLE_MAX tasks.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache

from redis import Redis
from redis.exceptions import RedisError
from rq import Queue, Worker
from rq.serializers import JSONSerializer

from .config import Settings
from .errors import ServiceUnavailable
from .jobs import RUN_TASK, RUN_TASKS, lone_job_id


@lru_cache(maxsize=4)
def redis_connection(url: str, timeout_s: float) -> Redis:
    return Redis.from_url(url, socket_connect_timeout=timeout_s, socket_timeout=timeout_s)


def queue(settings: Settings) -> Queue:
    connection = redis_connection(settings.redis_url, settings.redis_timeout_s)
    return Queue(settings.queue_name, connection=connection, serializer=JSONSerializer)


BUNDLED_KINDS = frozenset({"simulation"})
BUNDLE_SPREAD = 4
"""Bundles a batch is cut into at least (while it has that many tasks)."""
BUNDLE_TIMEOUT_MARGIN_S = 60


def plan_bundles(jobs: Sequence, bundle_max: int) -> list[list[str]]:
    """The task ids of the jobs (anything with `kind` and `task_ids`), grouped as they will be
    queued: simulations in bundles of up to bundle_max, in order; every other task alone."""
    short = [tid for job in jobs if job.kind in BUNDLED_KINDS for tid in job.task_ids]
    alone = [[tid] for job in jobs if job.kind not in BUNDLED_KINDS for tid in job.task_ids]
    size = max(1, min(bundle_max, math.ceil(len(short) / BUNDLE_SPREAD)))
    return [short[i:i + size] for i in range(0, len(short), size)] + alone


def queue_job_id(bundle: Sequence[str], attempt: int = 1) -> str:
    """The RQ job id of a bundle: its first task's, as if that task were alone."""
    return lone_job_id(bundle[0], attempt)


def enqueue_bundles(settings: Settings, bundles: Sequence[Sequence[str]], attempt: int = 1) -> None:
    """Put the bundles on the queue, all in one transaction; raises ServiceUnavailable when Redis
    cannot be reached. A bundle's RQ timeout covers all its tasks; each task keeps its own
    JOB_TIMEOUT_S inside it (`worker.jobs.run_tasks`)."""
    try:
        q = queue(settings)
        with q.connection.pipeline() as pipe:
            for bundle in bundles:
                lone = len(bundle) == 1
                q.enqueue_call(
                    RUN_TASK if lone else RUN_TASKS,
                    args=(bundle[0],) if lone else (list(bundle),),
                    job_id=queue_job_id(bundle, attempt),
                    timeout=settings.job_timeout_s if lone else
                    settings.job_timeout_s * len(bundle) + BUNDLE_TIMEOUT_MARGIN_S,
                    result_ttl=600,
                    failure_ttl=86_400,
                    pipeline=pipe,
                )
            pipe.execute()
    except RedisError as exc:
        raise ServiceUnavailable(f"the job queue (Redis) cannot be reached: {exc}") from exc


def enqueue_tasks(settings: Settings, task_ids: Sequence[str], attempt: int = 1) -> None:
    """Put each task on the queue alone (RQ job ``<task id>-<attempt>``)."""
    enqueue_bundles(settings, [[tid] for tid in task_ids], attempt)


def live_workers(settings: Settings) -> int:
    q = queue(settings)
    return len(Worker.all(connection=q.connection, queue=q))
