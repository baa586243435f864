"""`python -m worker`: an RQ worker (JSON serializer) on the damper queue.

It runs jobs in its own process (RQ's SimpleWorker) so the compiled solver, loaded once at start,
stays warm; job timeouts still apply. A reaper thread recovers tasks of workers that died.

The worker outlives Redis. Every Redis call is retried by redis-py for about a second
(`app.jobs.queue.new_redis_connection`); past that, RQ's loop ends (RQ quits its loop on any error it
does not handle itself) and this module's loop waits for Redis with a capped backoff and starts
a new RQ worker under a new name, so a worker never exits because Redis went away, whether it was
idle, busy or still starting. Only SIGTERM / SIGINT end it. A presence thread marks the process
alive in Redis (`app.jobs.queue.announce_worker`, what `/v1/ready` counts) and puts RQ's registration
back after a restart erased it."""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import socket
import threading
import time
from types import FrameType
from typing import Any

import numba
from redis import Redis
from redis.exceptions import RedisError
from rq import Queue, SimpleWorker, worker_registration
from rq.serializers import JSONSerializer

from app.core.config import Settings, get_settings
from app.jobs import queue
from app.jobs.reaper import Reaper
from app.physics import SineMotion, load_preset, simulate
from app.storage.db import start_checkpointer

log = logging.getLogger("worker")

RECONNECT_FIRST_S = 0.25
RECONNECT_MAX_S = 2.0
"""Waits between attempts to reach Redis again: short, because an idle worker is cheap to wake and
every second of it after Redis is back is a second the queue waits."""
PUBSUB_POLL_S = 1.0
"""How often RQ's pub/sub thread looks for a command (`DamperWorker.subscribe`)."""
STEADY_S = 30.0
"""An RQ worker that ran this long before its loop ended starts the backoff afresh."""


class DamperWorker(SimpleWorker):
    """RQ's SimpleWorker with its dequeue retry capped at RECONNECT_MAX_S (RQ's default grows to
    60 s, so an idle worker could wait a minute after Redis returned), and which tells this
    module's loop when a stop was asked for (a signal) and when it wrote its own death (so the
    presence thread does not register it again)."""

    max_connection_wait_time = RECONNECT_MAX_S

    def __init__(self, *args: Any, stopping: threading.Event, **kwargs: Any) -> None:
        self.stopping = stopping
        self.registration_lock = threading.Lock()
        self.dead = False
        super().__init__(*args, **kwargs)

    # rq's Worker carries no annotations: its methods are untyped calls for mypy
    def request_stop(self, signum: int, frame: FrameType | None) -> None:
        self.stopping.set()
        super().request_stop(signum, frame)  # type: ignore[no-untyped-call]

    def _install_signal_handlers(self) -> None:
        super()._install_signal_handlers()  # type: ignore[no-untyped-call]
        if self.stopping.is_set():  # a signal that came while this module's handlers were in place
            self._stop_requested = True

    def subscribe(self) -> None:
        """RQ's, with its pub/sub thread (RQ's commands to a worker) polling every
        PUBSUB_POLL_S instead of 60 s: stopping the worker joins that thread, so an idle
        worker took up to a minute to exit on SIGTERM (and every test stack 15 s to stop)."""
        self.pubsub = self.connection.pubsub()
        self.pubsub.subscribe(**{self.pubsub_channel_name: self.handle_payload})
        # rq sets the attribute to None in __init__ without a type, so mypy takes None for its type
        self.pubsub_thread = self.pubsub.run_in_thread(  # type: ignore[assignment]
            sleep_time=PUBSUB_POLL_S, daemon=True, exception_handler=self._pubsub_exception_handler
        )

    def register_death(self) -> None:
        with self.registration_lock:
            self.dead = True
            super().register_death()  # type: ignore[no-untyped-call]  # rq's Worker is unannotated


def warm_up() -> None:
    """Load the compiled solver (from numba's cache, or compile it) before the first job."""
    simulate(
        load_preset("cane-creek-double-barrel"),
        motion=SineMotion(amplitude_m=0.01, frequency_hz=1.0, steps_per_cycle=16),
    )


class Presence(threading.Thread):
    """Every TASK_HEARTBEAT_INTERVAL_S: marks the current RQ worker alive (`app.jobs.queue`), and
    registers it with RQ again when Redis lost its registration (a restart), so RQ's tools and
    the reaper's check of a started job's worker see it. Never raises: a missed refresh is tried
    again at the next interval."""

    def __init__(self, settings: Settings) -> None:
        super().__init__(name="damper-presence", daemon=True)
        self.settings = settings
        # The shared client, whose calls fail fast: the RQ worker's own has its socket timeout
        # raised above RQ's blocking dequeue.
        self.connection = queue.redis_connection(settings.redis_url, settings.redis_timeout_s)
        self.stopping = threading.Event()
        self.worker: DamperWorker | None = None
        self._failing = False

    def follow(self, worker: DamperWorker | None) -> None:
        """Announce this RQ worker from now on (None: none, while Redis is away)."""
        previous, self.worker = self.worker, worker
        if previous is not None and (worker is None or previous.name != worker.name):
            with contextlib.suppress(RedisError):  # its key expires on its own
                queue.withdraw_worker(self.settings, previous.name)

    def run(self) -> None:
        while True:
            self.refresh()
            if self.stopping.wait(self.settings.task_heartbeat_interval_s):
                return

    def refresh(self) -> None:
        worker = self.worker
        if worker is None:
            return
        try:
            queue.announce_worker(self.settings, worker.name)
            self._register_again(worker)
        except Exception as exc:
            if not self._failing:
                log.warning(
                    "presence of %s not refreshed (%s); trying every %.1f s",
                    worker.name,
                    exc,
                    self.settings.task_heartbeat_interval_s,
                )
            self._failing = True
            return
        if self._failing:
            log.info("presence of %s refreshed again", worker.name)
        self._failing = False

    def _register_again(self, worker: DamperWorker) -> None:
        with worker.registration_lock:
            if worker.dead or worker.birth_date is None:  # not started yet, or already stopped
                return
            with self.connection.pipeline() as pipe:
                for name in worker.queue_names():
                    pipe.sismember(worker_registration.WORKERS_BY_QUEUE_KEY % name, worker.key)
                pipe.hexists(worker.key, "birth")  # RQ's own heartbeat recreates the hash without it
                if all(pipe.execute()):
                    return
            with self.connection.pipeline() as pipe:
                pipe.hset(worker.key, mapping=worker.serialize())
                worker_registration.register(worker, pipe)
                pipe.expire(worker.key, worker.worker_ttl + 60)
                pipe.execute()
            log.info("registered %s with RQ again (Redis had lost its registration)", worker.name)

    def stop(self) -> None:
        self.stopping.set()
        self.join(5)
        self.follow(None)


def _forget(worker: DamperWorker, connection: Redis) -> None:
    """Remove what an RQ worker whose loop ended left in Redis (its teardown may not have reached
    Redis), so that no RQ job it had started looks owned by a live worker to the reaper, and stop
    its pub/sub thread."""
    if worker.pubsub_thread is not None:
        worker.pubsub_thread.stop()
    try:
        with connection.pipeline() as pipe:
            worker_registration.unregister(worker, pipe)
            pipe.delete(worker.key, worker.executions_key)
            pipe.execute()
    except RedisError as exc:
        log.warning("could not remove %s's keys from Redis (%s); they expire on their own", worker.name, exc)


def _wait_for_redis(connection: Redis, stopping: threading.Event) -> bool:
    """Block until Redis answers (True) or a stop is asked for (False), with a capped backoff."""
    wait_s = RECONNECT_FIRST_S
    said = False
    while not stopping.is_set():
        try:
            connection.ping()
            if said:
                log.info("Redis is back")
            return True
        except RedisError as exc:
            if not said:
                log.warning("waiting for Redis (%s); trying every %.2f-%.1f s", exc, RECONNECT_FIRST_S, RECONNECT_MAX_S)
                said = True
        stopping.wait(wait_s)
        wait_s = min(RECONNECT_MAX_S, wait_s * 2)
    return False


def _install_stop_handlers(stopping: threading.Event) -> None:
    """Outside RQ's loop (which installs its own), SIGTERM / SIGINT just ask the loop to stop."""
    for signum in (signal.SIGTERM, signal.SIGINT):
        signal.signal(signum, lambda *_: stopping.set())


def serve(settings: Settings, stopping: threading.Event) -> None:
    """Run RQ workers one after another until a stop is asked for; see the module docstring."""
    connection = queue.new_redis_connection(settings.redis_url, settings.redis_timeout_s)
    presence = Presence(settings)
    presence.start()
    base_name = f"damper-{socket.gethostname()}-{os.getpid()}"
    incarnation, pause_s = 0, RECONNECT_FIRST_S
    try:
        while _wait_for_redis(connection, stopping):
            incarnation += 1
            began = time.monotonic()
            worker: DamperWorker | None = None
            try:
                # A name per RQ worker: RQ refuses to start one whose name still has a live key.
                worker = DamperWorker(
                    [Queue(settings.queue_name, connection=connection, serializer=JSONSerializer)],
                    connection=connection,
                    serializer=JSONSerializer,
                    name=f"{base_name}.{incarnation}",
                    stopping=stopping,
                )
                presence.follow(worker)
                presence.refresh()
                worker.work(with_scheduler=False, logging_level="WARNING")
                outcome = "its loop ended"
            except (RedisError, OSError) as exc:
                outcome = f"lost Redis ({exc})"
            finally:
                _install_stop_handlers(stopping)
            if stopping.is_set():
                return
            presence.follow(None)
            if worker is not None and _wait_for_redis(connection, stopping):
                _forget(worker, connection)
            pause_s = RECONNECT_FIRST_S if time.monotonic() - began > STEADY_S else min(RECONNECT_MAX_S, pause_s * 2)
            log.warning(
                "RQ worker %s: %s; starting another in %.2f s", worker.name if worker else base_name, outcome, pause_s
            )
            stopping.wait(pause_s)
    finally:
        presence.stop()


def main() -> None:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    settings = get_settings()
    stopping = threading.Event()
    _install_stop_handlers(stopping)
    # Solves are throughput work; a submit waits for its answer. Where a worker shares cores with
    # the API (the one-machine set-up), the API's threads go first: measured on 2 cores with 2 busy
    # workers, a lone submit's p50 fell from 12 to 7 ms and p99 at 200 req/s from 78 to 44 ms.
    os.nice(settings.worker_nice)
    # numba.config sets its settings from the environment at import: mypy sees none of them
    numba.set_num_threads(min(settings.worker_solver_threads, numba.config.NUMBA_NUM_THREADS))  # type: ignore[attr-defined]
    warm_up()
    reaper = Reaper(settings)
    reaper.start()
    checkpointer = start_checkpointer(settings.database_url)
    try:
        serve(settings, stopping)
    finally:
        reaper.stop()
        if checkpointer:
            checkpointer.stop()


if __name__ == "__main__":
    main()
