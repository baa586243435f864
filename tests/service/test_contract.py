"""One contract for the API and the workers: an error has one problem body (`app.problems`),
whether the API answers it or a worker leaves it on a failed job; and one registry of job kinds.
In-process: the FastAPI app over httpx's ASGI transport, and `worker.jobs.run_task` called in
this process on a SQLite file (the test Redis only carries best-effort job events)."""

from __future__ import annotations

import uuid

import httpx
import pytest

from app.config import Settings
from app.dyno.characterise import CharacterisationError
from app.dyno.model import DynoFormatError
from app.main import create_app
from app.physics import ConvergenceError, DamperInputError
from app.schemas.jobs import SimulationCreate
from app.sheets import SheetError
from app.storage import repo
from app.storage.db import session_scope
from app.storage.migrate import upgrade
from app.storage.models import Job
from app.submissions import prepare_simulation
from app.vehicle import VehicleIntegrationError

from .live import REDIS_URL, redis_reachable

SIMULATION = {"damper": {"preset": "cane-creek-double-barrel"},
              "motion": {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "steps_per_cycle": 64}}

ERRORS = {
    "dyno-format": DynoFormatError("no time column found", line=3, column=2),
    "characterisation": CharacterisationError("the log holds no complete cycle"),
    "sheet": SheetError("unknown damper 'rear'", row=4, column="B", header="damper"),
    "damper-input": DamperInputError("valves.compression.orifice_diameter_m", float("nan"), "must be > 0"),
    "convergence": ConvergenceError(configuration=0, step=12, time_s=0.01, residual_m3_s=1e-9,
                                    tolerance_m3_s=1e-12, iterations=5),
    "vehicle-integration": VehicleIntegrationError(time_s=0.5, segment=1, steps=100, method="Radau", rtol=1e-6,
                                                   atol=1e-9, reason="the step size fell below its minimum"),
}


@pytest.fixture
def settings(tmp_path) -> Settings:
    if not redis_reachable(REDIS_URL):
        pytest.fail(f"no Redis at {REDIS_URL}")
    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    return Settings(database_url=url, redis_url=REDIS_URL, queue_name=f"test-contract-{uuid.uuid4().hex}",
                    redis_timeout_s=0.5)


@pytest.fixture
def team(settings) -> str:
    with session_scope(settings.database_url) as session:
        key = repo.create_api_key(session, "alpha")
    with session_scope(settings.database_url, write=False) as session:
        return repo.team_for_key(session, key).id


def _api_answer(settings: Settings, exc: Exception) -> httpx.Response:
    """What the API answers when a request meets the error."""
    import anyio

    app = create_app(settings, run_reaper=False)

    async def raising():
        raise exc

    app.add_api_route("/v1/raise", raising, methods=["GET"])

    async def call() -> httpx.Response:
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://test") as client:
            return await client.get("/v1/raise")

    try:
        return anyio.run(call)
    finally:
        app.state.job_writer.stop()


def _stored_simulation(settings: Settings, team: str) -> repo.NewJob:
    job = prepare_simulation(settings, team, SimulationCreate.model_validate(SIMULATION))
    with session_scope(settings.database_url) as session:
        repo.insert_jobs(session, [job])
    return job


def _worker_error(settings: Settings, team: str, monkeypatch, exc: Exception) -> dict:
    """The error a job keeps when its task meets the error on a worker."""
    from worker import jobs as worker_jobs

    def raising(*args, **kwargs):
        raise exc

    monkeypatch.setattr(worker_jobs, "get_settings", lambda: settings)
    monkeypatch.setattr(worker_jobs.kinds, "compute", raising)
    job = _stored_simulation(settings, team)
    assert worker_jobs.run_task(job.task_ids[0]) == "failed"
    with session_scope(settings.database_url, write=False) as session:
        stored = session.get(Job, job.id)
        assert stored.status == "failed"
        return stored.error


@pytest.mark.parametrize("name", sorted(ERRORS))
def test_a_job_failing_on_a_worker_carries_the_problem_the_api_answers(settings, team, monkeypatch, name):
    """Guards against the API's and the worker's problem tables drifting apart (they had: "cannot
    be read" against "cannot be used", two type URIs, and the worker dropped line, column,
    constraint and value)."""
    exc = ERRORS[name]
    answer = _api_answer(settings, exc)
    assert answer.headers["content-type"] == "application/problem+json"
    api_body = answer.json()
    worker_body = _worker_error(settings, team, monkeypatch, exc)
    assert api_body.pop("instance") == "/v1/raise"
    assert worker_body.pop("instance").startswith("/v1/jobs/")
    assert worker_body == api_body
    assert answer.status_code == api_body["status"] == 422
    assert api_body["detail"] == str(exc)


def test_the_locating_fields_of_each_error_reach_the_body():
    """What the worker used to drop: line and column of a dyno file, constraint and value of a
    damper input (a NaN as its text, which JSON can carry)."""
    from app.problems import problem_body

    dyno = problem_body(ERRORS["dyno-format"])
    assert (dyno["line"], dyno["column"], dyno["title"]) == (3, 2, "The dyno file cannot be read")
    damper = problem_body(ERRORS["damper-input"])
    assert (damper["field"], damper["constraint"], damper["value"]) == (
        "valves.compression.orifice_diameter_m", "must be > 0", "nan")
    sheet = problem_body(ERRORS["sheet"])
    assert (sheet["row"], sheet["column"], sheet["header"]) == (4, "B", "damper")


def test_a_sweep_chunk_names_the_configuration_of_the_whole_sweep():
    """A chunk's solve counts configurations from 0; the job's error must count from the sweep's."""
    from worker.jobs import failure_problem

    body = failure_problem(ConvergenceError(configuration=7, step=1, time_s=0.0, residual_m3_s=1.0,
                                            tolerance_m3_s=0.1, iterations=3), "job", first_configuration=2000)
    assert body["configuration"] == 2007 and body["instance"] == "/v1/jobs/job"


def test_the_problem_table_imports_no_web_framework():
    """app.problems is shared with the workers and the storage layer: no FastAPI or Starlette."""
    import subprocess
    import sys

    code = "import sys, app.problems; print(sorted({m.split('.')[0] for m in sys.modules} & {'fastapi', 'starlette'}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
