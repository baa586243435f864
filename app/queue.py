"""Dispatch through Redis + RQ (JSON serializer). Redis only dispatches: every state and result
lives in the database, so losing Redis loses no result."""

from __future__ import annotations

from functools import lru_cache

from redis import Redis
from redis.exceptions import RedisError
from rq import Queue, Worker
from rq.serializers import JSONSerializer

from .config import Settings
from .errors import ServiceUnavailable
from .jobs import RUN_TASK


@lru_cache(maxsize=4)
def redis_connection(url: str, timeout_s: float) -> Redis:
    return Redis.from_url(url, socket_connect_timeout=timeout_s, socket_timeout=timeout_s)


def queue(settings: Settings) -> Queue:
    connection = redis_connection(settings.redis_url, settings.redis_timeout_s)
    return Queue(settings.queue_name, connection=connection, serializer=JSONSerializer)


def enqueue_tasks(settings: Settings, task_ids: list[str], attempt: int = 1) -> None:
    """Put tasks on the queue; raises ServiceUnavailable when Redis cannot be reached."""
    try:
        q = queue(settings)
        with q.connection.pipeline() as pipe:
            for tid in task_ids:
                q.enqueue_call(
                    RUN_TASK,
                    args=(tid,),
                    job_id=f"{tid}-{attempt}",
                    timeout=settings.job_timeout_s,
                    result_ttl=600,
                    failure_ttl=86_400,
                    pipeline=pipe,
                )
            pipe.execute()
    except RedisError as exc:
        raise ServiceUnavailable(f"the job queue (Redis) cannot be reached: {exc}") from exc


def live_workers(settings: Settings) -> int:
    q = queue(settings)
    return len(Worker.all(connection=q.connection, queue=q))
