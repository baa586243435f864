"""`python -m worker`: an RQ worker (JSON serializer) on the damper queue.

It runs jobs in its own process (RQ's SimpleWorker) so the compiled solver, loaded once at start,
stays warm; job timeouts still apply. A reaper thread recovers tasks of workers that died."""

from __future__ import annotations

import logging
import os
import socket
import time

import numba
from redis.exceptions import RedisError

from rq import SimpleWorker
from rq.serializers import JSONSerializer

from app.config import get_settings
from app.physics import SineMotion, load_preset, simulate
from app.queue import queue
from app.reaper import Reaper
from app.storage.db import start_checkpointer


RECONNECT_S = 1.0


def warm_up() -> None:
    """Load the compiled solver (from numba's cache, or compile it) before the first job."""
    simulate(load_preset("cane-creek-double-barrel"), motion=SineMotion(amplitude_m=0.01, frequency_hz=1.0,
                                                                        steps_per_cycle=16))


def main() -> None:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    settings = get_settings()
    # Solves are throughput work; a submit waits for its answer. Where a worker shares cores with
    # the API (the one-machine set-up), the API's threads go first: measured on 2 cores with 2 busy
    # workers, a lone submit's p50 fell from 12 to 7 ms and p99 at 200 req/s from 78 to 44 ms.
    os.nice(settings.worker_nice)
    numba.set_num_threads(min(settings.worker_solver_threads, numba.config.NUMBA_NUM_THREADS))
    warm_up()
    q = queue(settings)
    reaper = Reaper(settings)
    reaper.start()
    checkpointer = start_checkpointer(settings.database_url)
    name = f"damper-{socket.gethostname()}-{os.getpid()}"
    try:
        while True:
            worker = SimpleWorker([q], connection=q.connection, serializer=JSONSerializer, name=name)
            try:
                worker.work(with_scheduler=False, logging_level="WARNING")
                return  # a requested shutdown (SIGTERM / SIGINT)
            except RedisError as exc:  # Redis restarted or unreachable: wait and connect again
                logging.getLogger("worker").warning("lost Redis (%s); reconnecting in %.0f s", exc, RECONNECT_S)
                time.sleep(RECONNECT_S)
    finally:
        reaper.stop()
        if checkpointer:
            checkpointer.stop()


if __name__ == "__main__":
    main()
