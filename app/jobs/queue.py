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
from typing import Protocol

from redis import Redis
from redis.backoff import ExponentialWithJitterBackoff
from redis.exceptions import ConnectionError as RedisConnectionError
from redis.exceptions import RedisError
from redis.exceptions import TimeoutError as RedisTimeoutError
from redis.retry import Retry
from rq import Queue
from rq.serializers import JSONSerializer

from app.core.config import Settings
from app.core.job_names import RUN_TASK, RUN_TASKS, lone_job_id
from app.services.problems import ServiceUnavailable

RETRY_BASE_S, RETRY_CAP_S, RETRIES = 0.05, 0.5, 4
"""redis-py's own retry of a command whose connection failed: waits of up to 0.1, 0.2, 0.4 and
0.5 s (with jitter), so a blip (a Redis restart of about a second, a dropped connection) costs
one slower call instead of an error, while a longer outage still answers 503 in a couple of
seconds. Longer outages are the worker's own reconnect loop's business (`worker.__main__`)."""


def new_redis_connection(url: str, timeout_s: float) -> Redis:
    """A client with its own pool (RQ's worker raises its pool's socket timeout to cover a
    blocking dequeue, which must not reach the calls that have to fail fast)."""
    return Redis.from_url(
        url,
        socket_connect_timeout=timeout_s,
        socket_timeout=timeout_s,
        socket_keepalive=True,
        retry=Retry(ExponentialWithJitterBackoff(base=RETRY_BASE_S, cap=RETRY_CAP_S), RETRIES),
        retry_on_error=[RedisConnectionError, RedisTimeoutError],
    )


@lru_cache(maxsize=4)
def redis_connection(url: str, timeout_s: float) -> Redis:
    """The process's shared client (every call fails within about timeout_s x RETRIES + 2 s)."""
    return new_redis_connection(url, timeout_s)


def queue(settings: Settings) -> Queue:
    connection = redis_connection(settings.redis_url, settings.redis_timeout_s)
    return Queue(settings.queue_name, connection=connection, serializer=JSONSerializer)


BUNDLED_KINDS = frozenset({"simulation"})
BUNDLE_SPREAD = 4
"""Bundles a batch is cut into at least (while it has that many tasks)."""
BUNDLE_TIMEOUT_MARGIN_S = 60


class Bundleable(Protocol):
    """What :func:`plan_bundles` reads of a job (``repo.NewJob`` in the service, stand-ins in tests)."""

    @property
    def kind(self) -> str: ...
    @property
    def task_ids(self) -> Sequence[str]: ...


def plan_bundles(jobs: Sequence[Bundleable], bundle_max: int) -> list[list[str]]:
    """The task ids of the jobs (anything with `kind` and `task_ids`), grouped as they will be
    queued: simulations in bundles of up to bundle_max, in order; every other task alone."""
    short = [tid for job in jobs if job.kind in BUNDLED_KINDS for tid in job.task_ids]
    alone = [[tid] for job in jobs if job.kind not in BUNDLED_KINDS for tid in job.task_ids]
    size = max(1, min(bundle_max, math.ceil(len(short) / BUNDLE_SPREAD)))
    return [short[i : i + size] for i in range(0, len(short), size)] + alone


def queue_job_id(bundle: Sequence[str], attempt: int = 1) -> str:
    """The RQ job id of a bundle: its first task's, as if that task were alone."""
    return lone_job_id(bundle[0], attempt)


def enqueue_bundles(settings: Settings, bundles: Sequence[Sequence[str]], attempt: int = 1) -> None:
    """Put the bundles on the queue, all in one transaction; raises ServiceUnavailable when Redis
    cannot be reached. A bundle's RQ timeout covers all its tasks; each task keeps its own
    JOB_TIMEOUT_S inside it (`worker.jobs.run_tasks`)."""
    _enqueue(settings, [(bundle, attempt) for bundle in bundles])


def enqueue_attempts(settings: Settings, tasks: Sequence[tuple[str, int]], marker: str | None = None) -> None:
    """Put each (task id, attempt) on the queue alone (RQ job ``<task id>-<attempt>``), all in one
    transaction: one round trip however many (the reaper's rebuild of a backlog after a Redis
    restart). `marker`: a key set in the same transaction, so it exists only if they were queued."""
    _enqueue(settings, [([tid], attempt) for tid, attempt in tasks], marker)


def _enqueue(settings: Settings, bundles: Sequence[tuple[Sequence[str], int]], marker: str | None = None) -> None:
    if not bundles and marker is None:
        return
    try:
        q = queue(settings)
        with q.connection.pipeline() as pipe:
            for bundle, attempt in bundles:
                lone = len(bundle) == 1
                q.enqueue_call(
                    RUN_TASK if lone else RUN_TASKS,
                    args=(bundle[0],) if lone else (list(bundle),),
                    job_id=queue_job_id(bundle, attempt),
                    timeout=settings.job_timeout_s
                    if lone
                    else settings.job_timeout_s * len(bundle) + BUNDLE_TIMEOUT_MARGIN_S,
                    result_ttl=600,
                    failure_ttl=86_400,
                    pipeline=pipe,
                )
            if marker is not None:  # last: RQ's enqueue may WATCH, which must come before any command
                pipe.set(marker, "1")
            pipe.execute()
    except RedisError as exc:
        raise ServiceUnavailable(f"the job queue (Redis) cannot be reached: {exc}") from exc


# Worker presence. RQ's own registration (a set of names, a hash per worker) is written once at a
# worker's start, so a Redis restart erased it for good and /v1/ready answered 503 while workers
# ran. Instead each worker refreshes a key of its own every TASK_HEARTBEAT_INTERVAL_S from a
# thread of its own (`worker.__main__.Presence`), with a TTL of TASK_HEARTBEAT_TIMEOUT_S: a
# restart erases it for one refresh at most, and a killed worker stops counting after the same
# silence that makes its task count as lost.


def _presence_set(settings: Settings) -> str:
    return f"damper:workers:{settings.queue_name}"


def presence_key(settings: Settings, worker_name: str) -> str:
    return f"damper:worker:{settings.queue_name}:{worker_name}"


def announce_worker(settings: Settings, worker_name: str) -> None:
    """Mark the worker alive for the next TASK_HEARTBEAT_TIMEOUT_S."""
    with redis_connection(settings.redis_url, settings.redis_timeout_s).pipeline() as pipe:
        pipe.set(presence_key(settings, worker_name), "1", px=max(1, round(settings.task_heartbeat_timeout_s * 1000)))
        pipe.sadd(_presence_set(settings), worker_name)
        pipe.execute()


def withdraw_worker(settings: Settings, worker_name: str) -> None:
    """The worker stopped: it no longer counts (a killed one stops counting when its key expires)."""
    with redis_connection(settings.redis_url, settings.redis_timeout_s).pipeline() as pipe:
        pipe.delete(presence_key(settings, worker_name))
        pipe.srem(_presence_set(settings), worker_name)
        pipe.execute()


def live_workers(settings: Settings) -> int:
    """Workers whose presence key is alive (names whose key expired are dropped from the set)."""
    connection = redis_connection(settings.redis_url, settings.redis_timeout_s)
    names = sorted(connection.smembers(_presence_set(settings)))
    if not names:
        return 0
    with connection.pipeline(transaction=False) as pipe:
        for name in names:
            # bytes: these clients do not decode replies (the type allows str as well)
            pipe.exists(presence_key(settings, name.decode() if isinstance(name, bytes) else name))
        alive = pipe.execute()
    gone = [name for name, here in zip(names, alive, strict=True) if not here]
    if gone:
        connection.srem(_presence_set(settings), *gone)
    return len(names) - len(gone)
