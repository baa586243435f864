"""A sweep run's per-step arrays, solved again by the API: the worker's bits, only by the model
version that made the sweep, and without a lock that queues one request behind another.

The worker solves on WORKER_SOLVER_THREADS=2 threads in chunks of two configurations; the API
solves one configuration alone on its own thread. Before the solver's split of the work stopped
following the thread count and the batch, their quasi-static results differed."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import pytest
from sqlalchemy import update

from app.core.version import MODEL_VERSION
from app.storage.db import session_scope
from app.storage.models import Job

from .live import redis_reachable, running_stack

PRESET = "cane-creek-double-barrel"
# 9,000 steps: three time blocks of a quasi-static row (app.physics.solver.TIME_BLOCK_STEPS = 4096).
MOTION = {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 9000}
VARY = {"effects.inertia": [False, True], "settings.hs_compression_turns": [0, 3]}


@pytest.fixture(scope="module")
def sweep_stack():
    if not redis_reachable():
        pytest.fail("no Redis for the service tests: start one (see README) or set TEST_REDIS_URL")
    with running_stack(1, WORKER_SOLVER_THREADS="2", SWEEP_CHUNK_CONFIGURATIONS="2") as stack:
        yield stack


@pytest.fixture(scope="module")
def finished_sweep(sweep_stack):
    with sweep_stack.client() as client:
        created = client.post("/v1/sweeps", json={"damper": {"preset": PRESET}, "motion": MOTION, "vary": VARY})
        assert created.status_code == 202, created.text
        job_id = created.json()["id"]
        job = client.get(f"/v1/jobs/{job_id}", params={"wait": 60}).json()
        assert job["status"] == "succeeded", job
        assert job["tasks"] == 2  # 4 configurations in chunks of 2
        rows = client.get(f"/v1/sweeps/{job_id}/result").json()["rows"]
    assert len(rows) == 4
    return job_id, rows


def _stored_summary(row: dict) -> dict:
    """The summary the worker stored, without the index, the varied paths and its own solve time."""
    return {k: v for k, v in row.items() if k not in {"index", "solve_time_s", *VARY}}


def test_the_re_solved_run_equals_the_worker_summary_bit_for_bit(sweep_stack, finished_sweep):
    """Guards against the API's re-solve differing from what the worker computed (quasi-static
    rows were split in time by the thread count and the batch size, each part started cold)."""
    job_id, rows = finished_sweep
    with sweep_stack.client() as client:
        for row in rows:
            response = client.get(f"/v1/sweeps/{job_id}/runs/{row['index']}/result")
            assert response.status_code == 200, response.text
            run = response.json()
            stored = _stored_summary(row)
            assert stored, row
            assert {k: run["summary"][k] for k in stored} == stored, row["index"]
            assert len(run["arrays"]["force_n"]) == 9000


def test_concurrent_re_solves_all_answer_with_the_same_bits(sweep_stack, finished_sweep):
    """Guards against the process-wide lock (or a threading layer that aborts on concurrent solves):
    eight requests at once, each solved on its own thread, all answer the worker's numbers."""
    job_id, rows = finished_sweep

    def fetch(index: int) -> tuple[int, dict]:
        with sweep_stack.client() as client:
            response = client.get(f"/v1/sweeps/{job_id}/runs/{index}/result")
            return response.status_code, response.json()

    with ThreadPoolExecutor(8) as pool:
        answers = list(pool.map(fetch, [i % 4 for i in range(8)]))
    for i, (status, body) in enumerate(answers):
        assert status == 200, body
        stored = _stored_summary(rows[i % 4])
        assert {k: body["summary"][k] for k in stored} == stored
    assert answers[0][1]["arrays"] == answers[4][1]["arrays"]


def test_a_sweep_made_by_another_model_version_is_not_re_solved(sweep_stack):
    """Guards against re-solving with today's model the run of a sweep another model made: the
    arrays would not be that run's. The answer is a 409 naming both versions."""
    with sweep_stack.client() as client:
        created = client.post(
            "/v1/sweeps",
            json={
                "damper": {"preset": PRESET},
                "vary": {"settings.hs_compression_turns": [1]},
                "motion": {**MOTION, "steps_per_cycle": 200},
            },
        )
        assert created.status_code == 202, created.text
        job_id = created.json()["id"]
        assert client.get(f"/v1/jobs/{job_id}", params={"wait": 60}).json()["status"] == "succeeded"
        with session_scope(sweep_stack.env["DATABASE_URL"]) as session:
            session.execute(update(Job).where(Job.id == job_id).values(model_version="thesis-2007.0"))
        response = client.get(f"/v1/sweeps/{job_id}/runs/0/result")
        summary_rows = client.get(f"/v1/sweeps/{job_id}/result")
    assert response.status_code == 409, response.text
    assert response.headers["content-type"] == "application/problem+json"
    problem = response.json()
    assert problem["status"] == 409
    assert problem["job_model_version"] == "thesis-2007.0" and problem["model_version"] == MODEL_VERSION
    assert "'thesis-2007.0'" in problem["detail"] and repr(MODEL_VERSION) in problem["detail"]
    assert summary_rows.status_code == 200  # the stored summaries stay readable
