"""Redis taken away from a running stack (a private redis-server, SIGKILLed and started again
empty): the workers outlive it, come back on their own, re-register and take the work the
database still holds; `/v1/ready` tells the truth within 10 s of Redis returning.

Issue 10 saw every busy worker exit after an outage of about a second (136 of 155 acknowledged
jobs left queued with no worker) and `/v1/ready` answer 503 "no live worker" for good after any
restart."""

from __future__ import annotations

import shutil
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest
import redis
from rq import Queue, Worker
from sqlalchemy import select

from .live import RedisServer, make_stack, wait_for

PRESET = "cane-creek-double-barrel"
OUTAGE_S = 5.0
READY_AFTER_REDIS_S = 10.0
"""The issue's bound: `/v1/ready` is 200 this long after Redis returns, while workers live."""

# 15,625 configurations x 4000 steps in chunks of 500: 32 tasks of a few seconds each on two workers.
SWEEP = {
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 4000},
    "vary": {
        "settings.ls_compression_clicks": list(range(25)),
        "settings.hs_compression_turns": [0, 1, 2, 3, 4],
        "settings.ls_rebound_clicks": list(range(25)),
        "settings.hs_rebound_turns": [0, 1, 2, 3, 4],
    },
}
SWEEP_ROWS = 25 * 5 * 25 * 5
BACKLOG_JOBS = 155
BACKLOG_SIMULATION = {
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 20_000},
}


def _start(tmp_path, workers: int, server: RedisServer):
    stack, cleanup = make_stack(tmp_path, redis_url=server.url, SWEEP_CHUNK_CONFIGURATIONS="500")
    stack.start_api()
    for _ in range(workers):
        stack.start_worker()
    return stack, cleanup


@pytest.fixture
def redis_server(tmp_path):
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (scripts/services.sh installs it)")
    server = RedisServer(tmp_path)
    server.start()
    yield server
    server.stop()


@pytest.fixture
def chaos_stack(tmp_path, redis_server):
    """API and two workers on the private Redis, ready."""
    stack, cleanup = _start(tmp_path, 2, redis_server)
    try:
        stack.wait_ready(2)
        yield stack, redis_server
    finally:
        stack.stop()
        cleanup()
        _print_logs(tmp_path)


def _print_logs(tmp_path) -> None:
    """The processes' last log lines (pytest shows them only when the test failed)."""
    import sys

    for log in sorted(tmp_path.glob("*.log")):
        tail = log.read_text(errors="replace").splitlines()[-25:]
        print(f"--- last lines of {log.name}:", *tail, sep="\n    ", file=sys.stderr)


def _ready(client: httpx.Client, workers: int) -> bool:
    try:
        answer = client.get("/v1/ready", timeout=5)
    except httpx.HTTPError:
        return False
    return answer.status_code == 200 and answer.json()["workers"] >= workers


def _rq_workers(stack, server: RedisServer) -> int:
    connection = server.client()
    try:
        return len(Worker.all(connection=connection, queue=Queue(stack.env["QUEUE_NAME"], connection=connection)))
    except redis.RedisError:  # still coming back: none seen yet
        return 0


def _subscribers(stack, server: RedisServer) -> int:
    channel = f"damper:job-ended:{stack.env['QUEUE_NAME']}"
    try:
        return dict(server.client().pubsub_numsub(channel)).get(channel.encode(), 0)
    except redis.RedisError:
        return 0


def _final(client: httpx.Client, job_id: str, timeout_s: float = 300) -> dict:
    """The job once it has ended (long polls until then), or as it is when timeout_s ran out."""
    deadline = time.monotonic() + timeout_s
    job = client.get(f"/v1/jobs/{job_id}").json()
    while job["status"] in ("queued", "running") and time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 30}).json()
    return job


def _outage(server: RedisServer, seconds: float) -> None:
    server.stop()
    time.sleep(seconds)
    server.start()


def test_a_sweep_runs_through_a_five_second_redis_outage(chaos_stack, tmp_path):
    """Guards against busy workers exiting when Redis goes away (the SimpleWorker's constructor
    and RQ's own loop, which quits on an unhandled error, were outside any reconnect), and
    against `/v1/ready` staying 503 after a restart because RQ's registration keys were gone."""
    stack, server = chaos_stack
    with stack.client() as client:
        job_id = client.post("/v1/sweeps", json=SWEEP).json()["id"]
        wait_for(lambda: client.get(f"/v1/jobs/{job_id}").json()["progress"] > 0, 120, "a first chunk to finish")
        before = client.get(f"/v1/jobs/{job_id}").json()
        assert before["status"] == "running" and before["progress"] < 0.5, before  # the outage hits the sweep

        _outage(server, OUTAGE_S)
        wait_for(lambda: _ready(client, 2), READY_AFTER_REDIS_S, "/v1/ready 200 with both workers")
        assert [worker.poll() for worker in stack.workers] == [None, None]  # no worker exited

        job = _final(client, job_id)
        assert job["status"] == "succeeded", job
        rows = client.get(f"/v1/sweeps/{job_id}/result").json()["rows"]
    assert [row["index"] for row in rows] == list(range(SWEEP_ROWS))
    assert [worker.poll() for worker in stack.workers] == [None, None]
    wait_for(lambda: _rq_workers(stack, server) == 2, 10, "both workers registered with RQ again")
    wait_for(lambda: _subscribers(stack, server) >= 1, 10, "the API listening for job events again")


def test_a_worker_started_while_redis_is_down_comes_up_when_it_returns(tmp_path, redis_server):
    """Guards against a worker that exits at start when Redis does not answer yet (the
    SimpleWorker's constructor talks to Redis outside any retry), and, once up, against one that
    an outage while it is idle leaves waiting for minutes (RQ's own retry grows to 60 s)."""
    stack, cleanup = _start(tmp_path, 0, redis_server)
    try:
        redis_server.stop()
        worker = stack.start_worker()
        log = tmp_path / "worker0.log"
        wait_for(lambda: log.exists() and "waiting for Redis" in log.read_text(), 120, "the worker to wait for Redis")
        time.sleep(OUTAGE_S)
        assert worker.poll() is None
        redis_server.start()
        with stack.client() as client:
            wait_for(lambda: _ready(client, 1), READY_AFTER_REDIS_S, "/v1/ready 200 with the late worker")
            job_id = client.post("/v1/simulations", json=BACKLOG_SIMULATION).json()["id"]
            job = _final(client, job_id, 60)
            assert job["status"] == "succeeded", job

            _outage(redis_server, OUTAGE_S)  # now while it is idle
            wait_for(lambda: _ready(client, 1), READY_AFTER_REDIS_S, "/v1/ready 200 after an idle outage")
            again = client.post("/v1/simulations", json=BACKLOG_SIMULATION).json()["id"]
            assert _final(client, again, 60)["status"] == "succeeded"
        assert worker.poll() is None
    finally:
        stack.stop()
        cleanup()
        _print_logs(tmp_path)


def test_a_backlog_queued_through_a_restart_all_finishes(chaos_stack):
    """Guards against acknowledged jobs left queued after a restart (the issue saw 136 of 155
    with no worker left): the queue is rebuilt from the database, however new the jobs."""
    stack, server = chaos_stack
    with stack.client() as client:
        with ThreadPoolExecutor(8) as pool:  # concurrent submits: the API's writer bundles some of them
            answers = list(
                pool.map(lambda _: client.post("/v1/simulations", json=BACKLOG_SIMULATION), range(BACKLOG_JOBS))
            )
        assert [a.status_code for a in answers] == [202] * BACKLOG_JOBS
        job_ids = [a.json()["id"] for a in answers]
        queued = sum(client.get(f"/v1/jobs/{job_id}").json()["status"] == "queued" for job_id in job_ids)
        assert queued > BACKLOG_JOBS // 2, queued  # a backlog, not a drained queue, meets the restart

        _outage(server, OUTAGE_S)
        wait_for(lambda: _ready(client, 2), READY_AFTER_REDIS_S, "/v1/ready 200 with both workers")

        statuses = [_final(client, job_id)["status"] for job_id in job_ids]
    assert statuses == ["succeeded"] * BACKLOG_JOBS
    assert [worker.poll() for worker in stack.workers] == [None, None]


# Without a running stack: the reaper's rebuild and the presence keys, against the private Redis.


@pytest.fixture
def queue_settings(tmp_path, redis_server):
    from app.core.config import Settings
    from app.storage.migrate import upgrade

    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    # A heartbeat timeout far longer than the test: the periodic check would not look at its jobs.
    return Settings(
        database_url=url,
        redis_url=redis_server.url,
        queue_name=f"test-chaos-{uuid.uuid4().hex[:8]}",
        task_heartbeat_timeout_s=300.0,
        redis_timeout_s=1.0,
    )


def test_the_first_reaper_pass_after_a_restart_queues_every_task_again_however_new(queue_settings, redis_server):
    """Guards against a backlog left queued after a restart: the marker pass looked only at jobs
    older than TASK_HEARTBEAT_TIMEOUT_S, so jobs submitted just before the restart waited for
    a later periodic check (and only one reaper ever saw the marker missing)."""
    from app.jobs import reaper
    from app.jobs import writer as job_writer
    from app.storage import repo
    from app.storage.db import session_scope

    with session_scope(queue_settings.database_url) as session:
        repo.create_api_key(session, "alpha")
        team = session.scalars(select(repo.Team.id)).one()
    jobs = [
        repo.NewJob(team_id=team, kind="simulation", request={}, model_version="test", chunks=[(0, 1)])
        for _ in range(6)
    ]
    job_writer.write_jobs(queue_settings, jobs)  # in bundles, as concurrent submits are
    assert reaper.reap_once(queue_settings, check_forgotten=False) == 0  # all of them are in Redis

    redis_server.stop()
    redis_server.start()  # empty: every RQ job, and whatever a worker held, is gone
    assert reaper.reap_once(queue_settings, check_forgotten=False) == 6
    rq_queue = Queue(queue_settings.queue_name, connection=redis_server.client())
    assert sorted(rq_queue.job_ids) == sorted(f"{job.task_ids[0]}-1" for job in jobs)
    assert reaper.reap_once(queue_settings, check_forgotten=False) == 0  # rebuilt once, not at every pass


def test_a_worker_counts_while_its_presence_key_lives(queue_settings, redis_server):
    """Guards against /v1/ready counting RQ's registration, which a restart erased for good."""
    from app.jobs import queue

    queue.announce_worker(queue_settings, "w1")
    queue.announce_worker(queue_settings, "w2")
    assert queue.live_workers(queue_settings) == 2
    redis_server.stop()
    redis_server.start()
    assert queue.live_workers(queue_settings) == 0  # until each worker's next refresh ...
    queue.announce_worker(queue_settings, "w1")
    assert queue.live_workers(queue_settings) == 1  # ... which puts it back
    queue.announce_worker(queue_settings, "w2")
    redis_server.client().delete(queue.presence_key(queue_settings, "w2"))  # as its TTL would, once it died
    assert queue.live_workers(queue_settings) == 1
    assert redis_server.client().smembers(f"damper:workers:{queue_settings.queue_name}") == {b"w1"}
    queue.withdraw_worker(queue_settings, "w1")
    assert queue.live_workers(queue_settings) == 0
