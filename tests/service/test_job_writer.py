"""The submit path's parts, without a running stack: group commit (app.jobs.writer), the SQLite
writer lock and WAL checkpointer (app.storage.db), and the API key cache (app.api.deps)."""

from __future__ import annotations

import asyncio
import os
import threading
import time

import pytest
from redis import Redis
from sqlalchemy import func, select, text

from app.api.deps import KeyCache
from app.core.config import Settings
from app.jobs import writer as job_writer
from app.physics import preset_data
from app.services.problems import ServiceUnavailable
from app.storage import repo
from app.storage.db import Checkpointer, WriterLock, session_scope
from app.storage.migrate import upgrade
from app.storage.models import Job, Task

from .live import free_port


def redis_client(url: str) -> Redis:
    return Redis.from_url(url, socket_connect_timeout=2)


@pytest.fixture
def settings(tmp_path) -> Settings:
    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    # A Redis nobody listens on: write_jobs must find it unreachable and withdraw what it stored.
    return Settings(database_url=url, redis_url=f"redis://127.0.0.1:{free_port()}/0", redis_timeout_s=0.5)


def _team(settings: Settings) -> str:
    with session_scope(settings.database_url) as session:
        key = repo.create_api_key(session, "alpha")
    with session_scope(settings.database_url, write=False) as session:
        return repo.team_for_key(session, key).id


def _new_job(team_id: str, tasks: int = 1) -> repo.NewJob:
    return repo.NewJob(
        team_id=team_id,
        kind="sweep",
        request={"n": tasks},
        model_version="test",
        chunks=[(i, i + 1) for i in range(tasks)],
        preset="cane-creek-double-barrel",
    )


def _counts(settings: Settings) -> tuple[int, int]:
    with session_scope(settings.database_url, write=False) as session:
        count = select(func.count())
        return session.scalar(count.select_from(Job)), session.scalar(count.select_from(Task))


def test_jobs_and_tasks_are_inserted_together(settings):
    team = _team(settings)
    jobs = [_new_job(team, tasks=n) for n in (1, 3, 2)]
    with session_scope(settings.database_url) as session:
        repo.insert_jobs(session, jobs)
    with session_scope(settings.database_url, write=False) as session:
        stored = repo.get_job(session, team, jobs[1].id)
        tasks = repo.tasks_of(session, jobs[1].id)
    assert stored.status == "queued" and stored.task_count == 3 and stored.request == {"n": 3}
    assert [(t.index, t.start, t.stop, t.status) for t in tasks] == [
        (0, 0, 1, "queued"),
        (1, 1, 2, "queued"),
        (2, 2, 3, "queued"),
    ]
    assert stored.created_at == jobs[1].created_at
    assert _counts(settings) == (3, 6)


def test_a_batch_redis_cannot_take_is_withdrawn_whole(settings):
    team = _team(settings)
    with pytest.raises(ServiceUnavailable, match="cannot be reached"):
        job_writer.write_jobs(settings, [_new_job(team, 2), _new_job(team, 1)])
    assert _counts(settings) == (0, 0)


def test_submits_waiting_while_the_writer_writes_go_in_one_batch(settings, monkeypatch):
    """The first submit is written alone; the 19 that arrive while it is written go together."""
    batches: list[int] = []
    first_started, release = threading.Event(), threading.Event()

    def recording_write(_settings, jobs):
        batches.append(len(jobs))
        if len(batches) == 1:
            first_started.set()
            release.wait(10)

    monkeypatch.setattr(job_writer, "write_jobs", recording_write)
    writer = job_writer.JobWriter(settings)

    async def scenario():
        first = asyncio.ensure_future(writer.accept(_new_job("t")))
        await asyncio.get_running_loop().run_in_executor(None, first_started.wait, 10)
        rest = [asyncio.ensure_future(writer.accept(_new_job("t"))) for _ in range(19)]
        await asyncio.sleep(0.05)  # all 19 are in the writer's inbox before it is free again
        release.set()
        return await asyncio.gather(first, *rest)

    try:
        accepted = asyncio.run(scenario())
    finally:
        writer.stop()
    assert batches == [1, 19]
    assert len({job.id for job in accepted}) == 20


def test_every_submit_of_a_failed_batch_gets_the_error_and_the_writer_goes_on(settings, monkeypatch):
    calls = []

    def failing_then_working(_settings, jobs):
        calls.append(len(jobs))
        if len(calls) == 1:
            raise ServiceUnavailable("the job queue (Redis) cannot be reached: test")

    monkeypatch.setattr(job_writer, "write_jobs", failing_then_working)
    writer = job_writer.JobWriter(settings, max_batch=4)

    async def scenario():
        return await asyncio.gather(*(writer.accept(_new_job("t")) for _ in range(4)), return_exceptions=True)

    try:
        first = asyncio.run(scenario())
        second = asyncio.run(writer.accept(_new_job("t")))
    finally:
        writer.stop()
    assert all(isinstance(outcome, ServiceUnavailable) for outcome in first)
    assert second.status == "queued" and calls == [4, 1]


def test_writer_lock_excludes_other_threads_and_is_reentrant(tmp_path):
    lock = WriterLock(str(tmp_path / "db.writelock"))
    order: list[str] = []
    inside = threading.Event()

    def other():
        inside.wait(5)
        with lock.held():
            order.append("other")

    thread = threading.Thread(target=other)
    thread.start()
    with lock.held(), lock.held():  # the same thread again: no deadlock
        inside.set()
        time.sleep(0.2)  # the other thread is blocked on the flock meanwhile
        order.append("owner")
    thread.join(5)
    assert order == ["owner", "other"]


def test_checkpointer_moves_the_wal_into_the_database(tmp_path):
    url = f"sqlite:///{tmp_path / 'wal.db'}"
    with session_scope(url) as session:
        session.execute(text("CREATE TABLE t (v TEXT)"))
    for _ in range(40):
        with session_scope(url) as session:
            session.execute(text("INSERT INTO t VALUES (:v)"), {"v": "x" * 8000})
    before = os.path.getsize(tmp_path / "wal.db")
    busy, frames, done = Checkpointer(url).checkpoint()
    assert busy == 0 and frames > 40 and done == frames  # nothing was checkpointed automatically
    assert os.path.getsize(tmp_path / "wal.db") > before + 40 * 8000


def test_key_cache_keeps_found_keys_for_its_ttl():
    cache = KeyCache()
    cache.put("hash-a", "team-a")
    assert cache.get("hash-a", ttl_s=60) == "team-a"
    assert cache.get("hash-a", ttl_s=0) is None  # expired
    assert cache.get("hash-b", ttl_s=60) is None


def test_preset_data_is_a_fresh_copy_each_time():
    first = preset_data("cane-creek-double-barrel")
    first["piston_diameter_m"] = -1.0
    first["provenance"].clear()
    second = preset_data("cane-creek-double-barrel")
    assert second["piston_diameter_m"] == 0.025 and second["provenance"]


def test_a_published_job_event_wakes_the_long_polls_of_that_job_only():
    from app.jobs.events import JobEvents, channel, publish_job_event

    from .live import REDIS_URL

    settings = Settings(redis_url=REDIS_URL, queue_name=f"events-{os.getpid()}")

    async def scenario():
        events = JobEvents(settings)
        events.start()
        try:
            connection = redis_client(REDIS_URL)
            for _ in range(100):  # until the listener has subscribed
                if connection.pubsub_numsub(channel(settings))[0][1]:
                    break
                await asyncio.sleep(0.02)
            woken = asyncio.ensure_future(events.wait("job-a", 10.0))
            other = asyncio.ensure_future(events.wait("job-b", 0.5))
            await asyncio.sleep(0.05)
            publish_job_event(settings, "job-a")
            return await woken, await other
        finally:
            await events.stop()

    assert asyncio.run(scenario()) == (True, False)


def test_concurrent_misses_of_one_key_share_one_lookup():
    lookups: list[str] = []

    async def scenario():
        cache = KeyCache()
        release = asyncio.Event()

        async def lookup():
            lookups.append("db")
            await release.wait()
            return "team-a"

        waiters = [asyncio.ensure_future(cache.team_of("hash-a", 60, lookup)) for _ in range(50)]
        await asyncio.sleep(0.01)
        waiters[0].cancel()  # one caller going away does not cancel the lookup the others wait for
        release.set()
        results = await asyncio.gather(*waiters[1:])
        again = await cache.team_of("hash-a", 60, lookup)  # cached now
        return results, again

    results, again = asyncio.run(scenario())
    assert results == ["team-a"] * 49 and again == "team-a" and lookups == ["db"]


def test_an_unknown_key_is_not_cached_and_a_failed_lookup_reaches_every_waiter():
    async def scenario():
        cache = KeyCache()
        calls = []

        async def unknown():
            calls.append("unknown")
            return None

        async def broken():
            await asyncio.sleep(0.01)
            raise RuntimeError("database unreachable")

        first = await cache.team_of("hash-x", 60, unknown)
        second = await cache.team_of("hash-x", 60, unknown)  # looked up again: a new key works at once
        failed = await asyncio.gather(*(cache.team_of("hash-y", 60, broken) for _ in range(3)), return_exceptions=True)
        return first, second, calls, failed

    first, second, calls, failed = asyncio.run(scenario())
    assert first is None and second is None and calls == ["unknown", "unknown"]
    assert [type(e) for e in failed] == [RuntimeError] * 3


def test_a_key_past_half_its_ttl_is_served_and_checked_again_in_the_background(monkeypatch):
    from app.api import deps

    clock = [1000.0]
    monkeypatch.setattr(deps.time, "monotonic", lambda: clock[0])
    answers = ["team-a", None]  # the second check finds the key revoked
    lookups: list[str | None] = []

    async def lookup():
        lookups.append(answers[len(lookups)])
        return lookups[-1]

    async def scenario():
        cache = KeyCache()
        cache.put("hash-a", "team-a")
        clock[0] += 4  # under half the TTL: served, not checked
        assert await cache.team_of("hash-a", 10, lookup) == "team-a" and lookups == []
        clock[0] += 2  # past half: still served at once, checked in the background, renewed
        assert await cache.team_of("hash-a", 10, lookup) == "team-a"
        await asyncio.sleep(0)
        assert lookups == ["team-a"] and cache.get("hash-a", 10) == "team-a"
        clock[0] += 9  # renewed 9 s ago: valid (the old entry would have expired), due again
        cache.refresh_if_due("hash-a", 10, lookup)
        await asyncio.sleep(0)
        assert lookups == ["team-a", None]
        return cache.get("hash-a", 10)

    assert asyncio.run(scenario()) is None  # the revoked key stopped at its check, within the TTL
