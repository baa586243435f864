"""How tasks reach the queue (app.jobs.queue): short tasks bundled several to an RQ job when many
arrive at once, every other task alone; and how the reaper recovers a bundle's tasks (a worker
that died before reaching them, an RQ job Redis forgot). Without a running stack: a SQLite file
and the test Redis under a queue name of its own."""

from __future__ import annotations

import uuid
from datetime import timedelta

import pytest
from redis import Redis
from rq import Queue
from rq.job import Job as RqJob
from sqlalchemy import select, update

from app.core.config import Settings
from app.core.job_names import RUN_TASK, RUN_TASKS
from app.jobs import queue, reaper
from app.jobs import writer as job_writer
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Task, utc_now

from .live import migrated_settings


def _job(kind: str, tasks: int = 1) -> repo.NewJob:
    return repo.NewJob(
        team_id="t", kind=kind, request={}, model_version="test", chunks=[(i, i + 1) for i in range(tasks)]
    )


@pytest.mark.parametrize(
    "simulations, bundle_max, sizes",
    [
        (1, 8, [1]),
        (4, 8, [1, 1, 1, 1]),  # a few submits still spread over as many workers
        (5, 8, [2, 2, 1]),
        (20, 8, [5, 5, 5, 5]),
        (50, 8, [8, 8, 8, 8, 8, 8, 2]),
        (50, 1, [1] * 50),  # DISPATCH_BUNDLE_MAX=1: no bundles
    ],
)
def test_simulations_are_bundled_only_when_many_arrive_at_once(simulations, bundle_max, sizes):
    jobs = [_job("simulation") for _ in range(simulations)]
    bundles = queue.plan_bundles(jobs, bundle_max)
    assert [len(b) for b in bundles] == sizes
    assert [tid for b in bundles for tid in b] == [tid for job in jobs for tid in job.task_ids]  # in order


def test_sweep_chunks_and_other_kinds_always_go_alone():
    jobs = [_job("sweep", tasks=6), _job("vehicle"), *(_job("simulation") for _ in range(12))]
    bundles = queue.plan_bundles(jobs, 8)
    alone = [b for b in bundles if b[0].startswith((jobs[0].id, jobs[1].id))]
    assert [len(b) for b in alone] == [1] * 7
    assert sorted(len(b) for b in bundles if b not in alone) == [3, 3, 3, 3]


@pytest.fixture
def settings(tmp_path) -> Settings:
    return migrated_settings(tmp_path, "dispatch", task_heartbeat_timeout_s=30.0)


@pytest.fixture
def rq_queue(settings):
    q = Queue(settings.queue_name, connection=Redis.from_url(settings.redis_url))
    yield q
    for rq_id in q.job_ids:
        q.connection.delete(RqJob.key_for(rq_id))
    q.delete()


def _team(settings: Settings) -> str:
    with session_scope(settings.database_url) as session:
        key = repo.create_api_key(session, "alpha")
    with session_scope(settings.database_url, write=False) as session:
        return repo.team_for_key(session, key).id


def _tasks(settings: Settings) -> dict[str, Task]:
    with session_scope(settings.database_url, write=False) as session:
        return {t.id: t for t in session.scalars(select(Task))}


def _submit(settings: Settings, team: str, simulations: int, sweep_tasks: int = 0) -> list[repo.NewJob]:
    jobs = [
        repo.NewJob(team_id=team, kind="simulation", request={}, model_version="test", chunks=[(0, 1)])
        for _ in range(simulations)
    ]
    if sweep_tasks:
        jobs.append(
            repo.NewJob(
                team_id=team,
                kind="sweep",
                request={},
                model_version="test",
                chunks=[(i, i + 1) for i in range(sweep_tasks)],
            )
        )
    job_writer.write_jobs(settings, jobs)
    return jobs


def test_each_task_records_the_rq_job_that_carries_it(settings, rq_queue):
    jobs = _submit(settings, _team(settings), simulations=20, sweep_tasks=2)
    tasks = _tasks(settings)
    assert len(rq_queue.job_ids) == 4 + 2
    for rq_id in rq_queue.job_ids:
        rq_job = RqJob.fetch(rq_id, connection=rq_queue.connection, serializer=queue.JSONSerializer)
        carried = rq_job.args[0] if rq_job.func_name == RUN_TASKS else [rq_job.args[0]]
        assert rq_job.func_name in (RUN_TASK, RUN_TASKS)
        assert all(tasks[tid].queue_job == rq_id for tid in carried)
        if rq_job.func_name == RUN_TASKS:
            assert len(carried) == 5 and rq_job.timeout == 5 * settings.job_timeout_s + queue.BUNDLE_TIMEOUT_MARGIN_S
    assert {tasks[tid].queue_job for tid in jobs[-1].task_ids} == {f"{tid}-1" for tid in jobs[-1].task_ids}


def _age(settings: Settings, seconds: float, **where) -> None:
    """Make the jobs look submitted, and any stamps look taken, `seconds` ago."""
    then = utc_now() - timedelta(seconds=seconds)
    with session_scope(settings.database_url) as session:
        session.execute(update(repo.Job).values(created_at=then))
        session.execute(update(Task).where(Task.heartbeat_at.is_not(None)).values(heartbeat_at=then))


def test_tasks_a_dead_worker_took_in_a_bundle_and_never_claimed_are_queued_again(settings, rq_queue):
    jobs = _submit(settings, _team(settings), simulations=8)
    bundle = [job.task_ids[0] for job in jobs[:2]]  # 8 simulations: bundles of 2
    with session_scope(settings.database_url) as session:  # what a worker does when it starts the bundle
        repo.mark_taken(session, bundle[1:])
        assert repo.claim_task(session, bundle[0]) is not None
    assert reaper.reap_once(settings) == 0  # the worker is alive (its stamps are fresh)
    _age(settings, 60)  # ... and then it went silent
    rq_queue.empty()
    assert reaper.reap_once(settings, check_forgotten=False) == 2
    tasks = _tasks(settings)
    assert (tasks[bundle[0]].status, tasks[bundle[0]].attempts, tasks[bundle[0]].queue_job) == (
        "queued",
        1,
        f"{bundle[0]}-2",
    )
    assert (tasks[bundle[1]].status, tasks[bundle[1]].attempts, tasks[bundle[1]].queue_job) == (
        "queued",
        0,
        f"{bundle[1]}-1",
    )  # it never ran: no attempt used
    assert tasks[bundle[1]].heartbeat_at is None
    assert sorted(rq_queue.job_ids) == sorted([f"{bundle[0]}-2", f"{bundle[1]}-1"])
    assert reaper.reap_once(settings, check_forgotten=False) == 0  # queued once, not again each pass


def test_a_bundle_redis_forgot_is_queued_again_task_by_task_and_once(settings, rq_queue):
    jobs = _submit(settings, _team(settings), simulations=8)
    _age(settings, 60)
    assert reaper.reap_once(settings) == 0  # every bundle is still in Redis
    lost = rq_queue.job_ids[0]
    carried = [tid for tid, t in _tasks(settings).items() if t.queue_job == lost]
    rq_queue.connection.delete(RqJob.key_for(lost))
    rq_queue.remove(lost)
    assert reaper.reap_once(settings) == len(carried) == 2
    tasks = _tasks(settings)
    assert all(tasks[tid].queue_job == f"{tid}-1" and f"{tid}-1" in rq_queue.job_ids for tid in carried)
    assert reaper.reap_once(settings) == 0
    assert len(jobs) == 8


def test_migrations_build_the_schema_the_models_describe(settings):
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    from app.storage.db import get_engine
    from app.storage.models import Base

    with get_engine(settings.database_url).connect() as connection:
        differences = compare_metadata(MigrationContext.configure(connection), Base.metadata)
    assert differences == []


def test_each_task_of_a_bundle_has_its_own_timeout_and_outcome(monkeypatch):
    """A task past JOB_TIMEOUT_S fails (as run_task records it) and the next one still runs."""
    import time

    from rq.timeouts import JobTimeoutException

    from worker import jobs as worker_jobs

    ran: list[str] = []

    def fake_run_task(tid, waiting=()):
        ran.append(tid)
        try:
            if tid == "slow":
                time.sleep(5)
            return "succeeded"
        except JobTimeoutException:
            return "failed"

    monkeypatch.setattr(worker_jobs, "get_settings", lambda: Settings(job_timeout_s=1))
    monkeypatch.setattr(worker_jobs, "run_task", fake_run_task)
    start = time.monotonic()
    assert worker_jobs.run_tasks(["slow", "quick"]) == ["failed", "succeeded"]
    assert ran == ["slow", "quick"] and time.monotonic() - start < 3


def test_a_task_of_a_bundle_that_raises_does_not_stop_the_others(monkeypatch):
    from worker import jobs as worker_jobs

    ran: list[str] = []

    def fake_run_task(tid, waiting=()):
        ran.append((tid, tuple(waiting)))
        if tid == "b":
            raise RuntimeError("broken")
        return "succeeded"

    monkeypatch.setattr(worker_jobs, "get_settings", lambda: Settings(job_timeout_s=5))
    monkeypatch.setattr(worker_jobs, "run_task", fake_run_task)
    with pytest.raises(RuntimeError, match="broken"):
        worker_jobs.run_tasks(["a", "b", "c"])
    assert ran == [("a", ("b", "c")), ("b", ("c",)), ("c", ())]


@pytest.mark.parametrize(
    "status, worker_alive, requeued",
    [
        ("started", False, True),  # a worker took it from Redis and died before its claim was written
        ("started", True, False),  # a live worker is about to claim it
        ("failed", None, True),  # RQ gave up on it (e.g. its cleanup of a dead worker's jobs)
        ("queued", None, False),  # still waiting in the queue
    ],
)
def test_an_rq_job_that_will_never_run_its_task_is_replaced(settings, rq_queue, status, worker_alive, requeued):
    """A worker that died between taking an RQ job and claiming its task is known dead by its
    presence key (gone TASK_HEARTBEAT_TIMEOUT_S after its last refresh): RQ's own worker key lives
    ~7 minutes, and the task waited that long."""
    from rq import Worker

    from app.jobs import queue as app_queue

    jobs = _submit(settings, _team(settings), simulations=1)
    tid = jobs[0].task_ids[0]
    _age(settings, 60)
    worker_name = f"test-worker-{uuid.uuid4().hex}"
    rq_queue.connection.hset(RqJob.key_for(f"{tid}-1"), mapping={"status": status, "worker_name": worker_name})
    rq_queue.connection.set(Worker.redis_worker_namespace_prefix + worker_name, "1", ex=60)  # RQ's, not the test
    if worker_alive:
        app_queue.announce_worker(settings, worker_name)
    if status != "queued":
        rq_queue.remove(f"{tid}-1")
    assert reaper.reap_once(settings) == (1 if requeued else 0)
    assert (f"{tid}-1" in rq_queue.job_ids) == (requeued or status == "queued")
    rq_queue.connection.delete(Worker.redis_worker_namespace_prefix + worker_name)
    app_queue.withdraw_worker(settings, worker_name)
