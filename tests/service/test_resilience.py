"""Failure handling on a real stack: a worker SIGKILLed in the middle of a job, Redis stopped and
restarted. The database is the source of truth, so nothing stored is lost or half-written."""

from __future__ import annotations

import shutil
import time

import httpx
import pytest

from .live import RedisServer, make_stack, wait_for

PRESET = "cane-creek-double-barrel"
# One task of 15,625 configurations x 2000 steps with inertia: seconds of work on a worker.
LONG_SWEEP = {
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 2000},
    "vary": {
        "settings.ls_compression_clicks": list(range(25)),
        "settings.hs_compression_turns": [0, 1, 2, 3, 4],
        "settings.ls_rebound_clicks": list(range(25)),
        "settings.hs_rebound_turns": [0, 1, 2, 3, 4],
    },
}
SHORT = {
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 100},
}


def _running(client: httpx.Client, job_id: str) -> bool:
    return client.get(f"/v1/jobs/{job_id}").json()["status"] == "running"


def test_worker_killed_mid_job_is_retried_and_completes(lone_stack):
    with lone_stack.client() as client:
        job_id = client.post("/v1/sweeps", json=LONG_SWEEP).json()["id"]
        wait_for(lambda: _running(client, job_id), 60, "the sweep to start")
        lone_stack.kill_worker(lone_stack.workers[0])
        assert client.get(f"/v1/jobs/{job_id}").json()["status"] == "running"  # nothing claimed it finished
        assert client.get(f"/v1/sweeps/{job_id}/result").status_code == 409
        lone_stack.start_worker()
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 60}).json()
        assert job["status"] == "succeeded", job
        assert job["attempts"] == 2
        rows = client.get(f"/v1/sweeps/{job_id}/result").json()["rows"]
    assert [row["index"] for row in rows] == list(range(15_625))


# 8 simulations of 200,000 steps: a bundle of two is a second or more of a worker's time.
BUNDLED = {
    "damper": {"preset": PRESET},
    "motion": {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 200_000},
}


def _stack_settings(stack):
    from app.core.config import Settings

    return Settings(**{name: stack.env[name.upper()] for name in Settings.model_fields if name.upper() in stack.env})


def _submit_bundled(stack, count: int) -> list[str]:
    """Submit `count` simulations in one batch, as the API's writer does with concurrent submits:
    they are queued in bundles (app.jobs.queue.plan_bundles); returns the job ids."""
    from app.jobs import writer as job_writer
    from app.schemas.jobs import SimulationCreate
    from app.services.submissions import prepare_simulation
    from app.storage import repo
    from app.storage.db import session_scope

    settings = _stack_settings(stack)
    with session_scope(settings.database_url, write=False) as session:
        team = repo.team_for_key(session, stack.key("alpha")).id
    jobs = [prepare_simulation(settings, team, SimulationCreate.model_validate(BUNDLED)) for _ in range(count)]
    job_writer.write_jobs(settings, jobs)
    return [job.id for job in jobs]


@pytest.mark.parametrize("lone_stack", [{"MAX_STEPS_PER_SOLVE": "200000"}], indirect=True)
def test_worker_killed_mid_bundle_loses_none_of_its_tasks(lone_stack):
    from app.storage.db import session_scope
    from app.storage.models import SimulationOutput, Task

    job_ids = _submit_bundled(lone_stack, 8)  # bundles of two
    settings = _stack_settings(lone_stack)
    with session_scope(settings.database_url, write=False) as session:
        carriers = [session.get(Task, f"{job_id}_0").queue_job for job_id in job_ids]
    assert carriers[0] == carriers[1] != carriers[2], carriers  # the first two share one RQ job
    with lone_stack.client() as client:
        wait_for(lambda: _running(client, job_ids[0]), 60, "the first simulation to start")
        lone_stack.kill_worker(lone_stack.workers[0])
        assert client.get(f"/v1/jobs/{job_ids[1]}").json()["status"] == "queued"  # taken, never started
        lone_stack.start_worker()
        jobs = [client.get(f"/v1/jobs/{job_id}", params={"wait": 120}).json() for job_id in job_ids]
        assert [job["status"] for job in jobs] == ["succeeded"] * 8, jobs
        assert jobs[0]["attempts"] == 2 and jobs[1]["attempts"] == 1  # the waiting one used no attempt
    with session_scope(settings.database_url, write=False) as session:
        outputs = [session.get(SimulationOutput, job_id) for job_id in job_ids]
    assert [output.steps for output in outputs] == [200_000] * 8  # each result whole, written once


@pytest.mark.parametrize("lone_stack", [{"TASK_MAX_ATTEMPTS": "1"}], indirect=True)
def test_worker_killed_with_no_attempt_left_fails_with_a_reason(lone_stack):
    with lone_stack.client() as client:
        job_id = client.post("/v1/sweeps", json=LONG_SWEEP).json()["id"]
        wait_for(lambda: _running(client, job_id), 60, "the sweep to start")
        lone_stack.kill_worker(lone_stack.workers[0])
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 30}).json()
        assert job["status"] == "failed"
        assert job["error"]["type"].endswith("/worker-lost")
        assert "stopped answering" in job["error"]["detail"]
        result = client.get(f"/v1/sweeps/{job_id}/result")
    assert result.status_code == 409 and result.json()["job_status"] == "failed"


# About 1.9 million forced integrator steps in Python: tens of seconds of one worker's time.
LONG_QUARTER_CAR = {
    "car": {
        "sprung_mass_kg": 60.0,
        "unsprung_mass_kg": 12.0,
        "spring_stiffness_n_m": 20_000.0,
        "tyre_stiffness_n_m": 120_000.0,
    },
    "damper": {"kind": "linear", "coefficient_n_s_m": 1500.0},
    "excitation": {"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 2.0},
    "duration_s": 38.0,
    "options": {"max_step_s": 2e-5},
}


def test_canceling_a_running_job_stops_its_computation(lone_stack):
    """The only worker is busy with a long quarter-car run; once it is canceled, the worker drops
    it at its next heartbeat and takes the next job, long before the run would have ended."""
    with lone_stack.client() as client:
        long_id = client.post("/v1/vehicle-simulations", json=LONG_QUARTER_CAR).json()["id"]
        wait_for(lambda: _running(client, long_id), 60, "the quarter-car run to start")
        assert client.delete(f"/v1/jobs/{long_id}").json()["status"] == "canceled"
        short = client.post("/v1/simulations", json=SHORT).json()
        after = client.get(f"/v1/jobs/{short['id']}", params={"wait": 15}).json()
        long_job = client.get(f"/v1/jobs/{long_id}").json()
        result = client.get(f"/v1/vehicle-simulations/{long_id}/result")
    assert after["status"] == "succeeded", after
    assert long_job["status"] == "canceled" and result.status_code == 409
    log = (lone_stack.tmp / "worker0.log").read_text()
    assert f"task {long_id}_0 was canceled or reaped while it ran; stopped" in log


def test_a_run_forcing_too_many_integrator_steps_is_refused_at_submission(stack):
    body = {**LONG_QUARTER_CAR, "options": {"max_step_s": 1e-6}}
    with stack.client() as client:
        answer = client.post("/v1/vehicle-simulations", json=body)
    assert answer.status_code == 422
    assert answer.json()["field"] == "options.max_step_s" and "at most 2000000" in answer.json()["detail"]


@pytest.fixture
def redis_stack(tmp_path):
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed")
    server = RedisServer(tmp_path)
    server.start()
    stack, cleanup = make_stack(tmp_path, redis_url=server.url)
    try:
        stack.start_api()
        stack.start_worker()
        stack.wait_ready(1)
        yield stack, server
    finally:
        stack.stop()
        server.stop()
        cleanup()


def test_redis_stopped_submit_answers_503_and_stored_results_stay(redis_stack):
    stack, server = redis_stack
    with stack.client() as client:
        done = client.post("/v1/simulations", json=SHORT).json()["id"]
        assert client.get(f"/v1/jobs/{done}", params={"wait": 30}).json()["status"] == "succeeded"
        server.stop()
        started = time.monotonic()
        refused = client.post("/v1/simulations", json=SHORT)
        elapsed = time.monotonic() - started
        assert refused.status_code == 503, refused.text
        assert refused.headers["content-type"] == "application/problem+json"
        assert "Redis" in refused.json()["detail"]
        assert elapsed < 10  # an answer, never a hang
        ready = client.get("/v1/ready")
        assert ready.status_code == 503 and ready.json()["checks"]["redis"].startswith("unavailable")
        assert client.get(f"/v1/simulations/{done}/result").status_code == 200  # the database still serves it

        server.start()  # a restarted Redis is empty
        assert client.get(f"/v1/simulations/{done}/result").status_code == 200
        again = client.post("/v1/simulations", json=SHORT)
        assert again.status_code == 202
        assert client.get(f"/v1/jobs/{again.json()['id']}", params={"wait": 60}).json()["status"] == "succeeded"


def test_jobs_queued_when_redis_restarts_are_dispatched_again(redis_stack):
    stack, server = redis_stack
    with stack.client() as client:
        stack.kill_worker(stack.workers[0])  # nobody takes the job off the queue
        job_id = client.post("/v1/simulations", json=SHORT).json()["id"]
        server.stop()
        server.start()  # the queued job is gone from Redis, but not from the database
        stack.start_worker()
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 60}).json()
    assert job["status"] == "succeeded"


@pytest.mark.parametrize("lone_stack", [{"JOB_TIMEOUT_S": "1"}], indirect=True)
def test_a_task_past_its_timeout_fails_with_a_reason(lone_stack):
    with lone_stack.client() as client:
        job_id = client.post("/v1/sweeps", json=LONG_SWEEP).json()["id"]
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 60}).json()
        quick = client.post("/v1/simulations", json=SHORT).json()["id"]
        after = client.get(f"/v1/jobs/{quick}", params={"wait": 30}).json()
    assert job["status"] == "failed"
    assert job["error"]["type"].endswith("/timeout") and "JOB_TIMEOUT_S = 1" in job["error"]["detail"]
    assert after["status"] == "succeeded"  # the worker lives on
