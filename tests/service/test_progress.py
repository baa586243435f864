"""Progress that moves, and a cancel that waits for a pause in the work: a running job reports
the fraction done as its worker's heartbeat last wrote it, with the time elapsed and an estimate
of the time left; each task's start and end are logged; a withdrawn task stops at its monitor,
never inside a ``finally``. A live stack (API + one worker) for the first, the worker's own
`run_task` in this process for the second."""

from __future__ import annotations

import dataclasses
import threading
import time

import pytest

from app.core.config import Settings
from app.jobs.kinds import KINDS
from app.schemas.jobs import SimulationCreate
from app.services.submissions import prepare_simulation
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Job

from .live import migrated_settings, wait_for

PRESET = "cane-creek-double-barrel"
SWEEP = {  # one task (SWEEP_CHUNK_CONFIGURATIONS below) of 3,125 configurations x 4,000 steps: seconds
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 4000},
    "vary": {
        "settings.ls_compression_clicks": list(range(25)),
        "settings.hs_compression_turns": [0, 1, 2, 3, 4],
        "settings.ls_rebound_clicks": list(range(25)),
    },
}


def test_a_running_sweep_shows_progress_elapsed_time_and_time_left(lone_stack):
    """Guards against progress that jumps from 0 to 1: a job's one long task reports the fraction
    of its configurations' steps done while it runs."""
    seen: list[dict] = []
    with lone_stack.client() as client:
        job_id = client.post("/v1/sweeps", json=SWEEP).json()["id"]

        def ended() -> bool:
            view = client.get(f"/v1/jobs/{job_id}").json()
            seen.append(view)
            return view["status"] in ("succeeded", "failed", "canceled")

        wait_for(ended, 180, "the sweep to end")
    final = seen[-1]
    assert final["status"] == "succeeded", final
    assert final["progress"] == 1.0 and final["eta_s"] == 0.0 and final["elapsed_s"] > 0.0
    running = [v for v in seen if v["status"] == "running"]
    between = [v for v in running if 0.0 < v["progress"] < 1.0]
    assert between, [(v["status"], v["progress"]) for v in seen]
    for view in between:
        assert view["elapsed_s"] > 0.0 and view["eta_s"] > 0.0
        assert view["eta_s"] == pytest.approx(view["elapsed_s"] * (1 - view["progress"]) / view["progress"])
    progress = [v["progress"] for v in running]
    assert progress == sorted(progress)  # it only moves forward
    assert all(v["elapsed_s"] is None and v["eta_s"] is None for v in seen if v["status"] == "queued")
    log = (lone_stack.tmp / "worker0.log").read_text()
    assert f"task start: job {job_id} task {job_id}_0 kind sweep" in log
    assert f"task end: job {job_id} task {job_id}_0 kind sweep outcome succeeded duration " in log


@pytest.fixture
def settings(tmp_path) -> Settings:
    return migrated_settings(tmp_path, "progress", redis_timeout_s=0.5, task_heartbeat_interval_s=0.05)


def test_a_canceled_task_stops_at_its_monitor_and_never_inside_a_finally(settings, monkeypatch):
    """Guards against the asynchronous exception the heartbeat used to raise in the task's thread
    (PyThreadState_SetAsyncExc), which could land anywhere, inside a commit, a lock or a
    ``finally``: the task must stop where its monitor is called, and only there."""
    from worker import jobs as worker_jobs

    finally_blocks = {"entered": 0, "completed": 0}
    stopped_at_monitor = threading.Event()

    def chunked(run, inputs):  # chunks of work with a finally between them, as the physics has
        for i in range(100_000):
            try:
                time.sleep(0.002)
            finally:
                finally_blocks["entered"] += 1
                time.sleep(0.002)
                finally_blocks["completed"] += 1
            try:
                run.report(i / 100_000)
            except worker_jobs.TaskWithdrawn:
                stopped_at_monitor.set()
                raise
        raise AssertionError("the task was never withdrawn")

    monkeypatch.setattr(worker_jobs, "get_settings", lambda: settings)
    monkeypatch.setitem(KINDS, "simulation", dataclasses.replace(KINDS["simulation"], compute=chunked))
    with session_scope(settings.database_url) as session:
        team = repo.team_for_key(session, repo.create_api_key(session, "alpha")).id
    body = SimulationCreate.model_validate(
        {
            "damper": {"preset": PRESET},
            "motion": {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "steps_per_cycle": 64},
        }
    )
    job = prepare_simulation(settings, team, body)
    with session_scope(settings.database_url) as session:
        repo.insert_jobs(session, [job])

    def cancel_once_running() -> None:
        def running() -> bool:
            with session_scope(settings.database_url, write=False) as session:
                return session.get(Job, job.id).status == "running"

        wait_for(running, 30, "the task to start")
        time.sleep(0.3)
        with session_scope(settings.database_url) as session:
            assert repo.cancel_job(session, session.get(Job, job.id))

    canceller = threading.Thread(target=cancel_once_running)
    canceller.start()
    outcome = worker_jobs.run_task(job.task_ids[0])
    canceller.join()
    assert outcome == "discarded"
    assert stopped_at_monitor.is_set()
    assert finally_blocks["entered"] == finally_blocks["completed"] > 0
    with session_scope(settings.database_url, write=False) as session:
        assert session.get(Job, job.id).status == "canceled"
