"""Wake-ups for long polls: a worker that ends a task (and the API that cancels a job) publishes
the job's id on a Redis channel; each API process listens and wakes the `?wait=` polls of that
job, which then read its state from the database as before.

Best effort on purpose: the database stays the only source of truth, and a long poll still
re-reads on its own schedule (5 ms growing to 250 ms), so a message lost while Redis restarts
only costs latency; the listener itself outlives any outage (it subscribes again once Redis
answers). Without it a job that ends after a second of polling was seen up to 250 ms
late: the sweep benchmark's times came in steps of a quarter second.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections import defaultdict

import redis.asyncio as aioredis
from redis.exceptions import RedisError

from app.core.config import Settings
from app.jobs import queue

log = logging.getLogger(__name__)
RECONNECT_S = 1.0
HEALTH_CHECK_S = 5.0


def channel(settings: Settings) -> str:
    return f"damper:job-ended:{settings.queue_name}"


def publish_job_event(settings: Settings, job_id: str) -> None:
    """Tell every API process that the job's state changed (a task ended, or it was canceled)."""
    try:
        queue.redis_connection(settings.redis_url, settings.redis_timeout_s).publish(channel(settings), job_id)
    except RedisError as exc:  # the polls find out on their own schedule
        log.debug("job event for %s not published: %s", job_id, exc)


class JobEvents:
    """One subscriber per API process; `await events.wait(job_id, timeout_s)` returns when a
    message for the job arrives or the timeout passes, whichever is first."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self._waiting: dict[str, set[asyncio.Event]] = defaultdict(set)
        self._task: asyncio.Task[None] | None = None

    def start(self) -> None:
        self._task = asyncio.get_running_loop().create_task(self._listen(), name="job-events")

    async def stop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._task
            self._task = None

    async def wait(self, job_id: str, timeout_s: float) -> bool:
        """True when woken by a message for the job, False when the timeout passed first."""
        event = asyncio.Event()
        self._waiting[job_id].add(event)
        try:
            await asyncio.wait_for(event.wait(), timeout_s)
            return True
        except TimeoutError:
            return False
        finally:
            waiters = self._waiting.get(job_id)
            if waiters is not None:
                waiters.discard(event)
                if not waiters:
                    del self._waiting[job_id]

    def _wake(self, job_id: str) -> None:
        for event in self._waiting.get(job_id, ()):
            event.set()

    async def _listen(self) -> None:
        lost = False
        while True:
            # The health check pings an idle subscription, so a connection that died without a
            # word (a Redis host gone, not restarted) is found within it instead of never.
            client = aioredis.Redis.from_url(
                self.settings.redis_url,
                socket_connect_timeout=self.settings.redis_timeout_s,
                socket_keepalive=True,
                health_check_interval=HEALTH_CHECK_S,
            )
            try:
                async with client.pubsub(ignore_subscribe_messages=True) as pubsub:
                    await pubsub.subscribe(channel(self.settings))
                    if lost:
                        log.info("job events: listening again")
                        lost = False
                    while True:
                        message = await pubsub.get_message(timeout=1.0)
                        if message is not None:
                            data = message["data"]
                            self._wake(data.decode() if isinstance(data, bytes) else str(data))
            except (RedisError, OSError) as exc:
                if not lost:
                    log.warning("job events: lost Redis (%s); listening again every %.0f s", exc, RECONNECT_S)
                lost = True
            except asyncio.CancelledError:
                raise
            except Exception:  # the listener lives as long as the process: anything else, log and go on
                log.exception("job events: listener failed; listening again in %.0f s", RECONNECT_S)
            finally:
                with contextlib.suppress(RedisError, OSError):
                    await client.aclose()
            await asyncio.sleep(RECONNECT_S)
