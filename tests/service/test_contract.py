"""One contract for the API and the workers: an error has one problem body (`app.services.problems`),
whether the API answers it or a worker leaves it on a failed job; and one registry of job kinds.
In-process: the FastAPI app over httpx's ASGI transport, and `worker.jobs.run_task` called in
this process on a SQLite file (the test Redis only carries best-effort job events)."""

from __future__ import annotations

import base64
import dataclasses
import json

import httpx
import pytest

from app.core.config import Settings
from app.core.read_limits import ReadLimitExceeded
from app.dyno.characterise import CharacterisationError
from app.dyno.model import DynoFormatError
from app.jobs.kinds import KINDS, TaskRun, _characterised
from app.main import create_app
from app.physics import ConvergenceError, DamperInputError
from app.schemas.jobs import SimulationCreate
from app.services.problems import problem_body
from app.services.submissions import prepare_simulation
from app.sheets import SheetError
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Job
from app.vehicle import VehicleIntegrationError

from .live import migrated_settings

SIMULATION = {
    "damper": {"preset": "cane-creek-double-barrel"},
    "motion": {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "steps_per_cycle": 64},
}

ERRORS = {
    "dyno-format": DynoFormatError("no time column found", line=3, column=2),
    "characterisation": CharacterisationError("the log holds no complete cycle"),
    "sheet": SheetError("unknown damper 'rear'", row=4, column="B", header="damper"),
    "damper-input": DamperInputError("valves.compression.orifice_diameter_m", float("nan"), "must be > 0"),
    "convergence": ConvergenceError(
        configuration=0, step=12, time_s=0.01, residual_m3_s=1e-9, tolerance_m3_s=1e-12, iterations=5
    ),
    "read-limit": ReadLimitExceeded(
        "3000001 lines; at most MAX_DYNO_ROWS = 2000000", limit="MAX_DYNO_ROWS", kind="count", line=2000001
    ),
    "vehicle-integration": VehicleIntegrationError(
        time_s=0.5,
        segment=1,
        steps=100,
        method="Radau",
        rtol=1e-6,
        atol=1e-9,
        reason="the step size fell below its minimum",
    ),
}


@pytest.fixture
def settings(tmp_path) -> Settings:
    return migrated_settings(tmp_path, "contract", redis_timeout_s=0.5)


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
    monkeypatch.setitem(KINDS, "simulation", dataclasses.replace(KINDS["simulation"], compute=raising))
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
    from app.services.problems import problem_body

    dyno = problem_body(ERRORS["dyno-format"])
    assert (dyno["line"], dyno["column"], dyno["title"]) == (3, 2, "The dyno file cannot be read")
    damper = problem_body(ERRORS["damper-input"])
    assert (damper["field"], damper["constraint"], damper["value"]) == (
        "valves.compression.orifice_diameter_m",
        "must be > 0",
        "nan",
    )
    sheet = problem_body(ERRORS["sheet"])
    assert (sheet["row"], sheet["column"], sheet["header"]) == (4, "B", "damper")


def test_a_sweep_chunk_names_the_configuration_of_the_whole_sweep():
    """A chunk's solve counts configurations from 0; the job's error must count from the sweep's."""
    from worker.jobs import failure_problem

    body = failure_problem(
        ConvergenceError(configuration=7, step=1, time_s=0.0, residual_m3_s=1.0, tolerance_m3_s=0.1, iterations=3),
        "job",
        first_configuration=2000,
    )
    assert body["configuration"] == 2007 and body["instance"] == "/v1/jobs/job"


def test_the_problem_table_imports_no_web_framework():
    """app.services.problems is shared with the workers and the storage layer: no FastAPI or Starlette."""
    import subprocess
    import sys

    code = "import sys, app.services.problems; print(sorted({m.split('.')[0] for m in sys.modules} & {'fastapi', 'starlette'}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def _run_stored(settings: Settings, monkeypatch, job: repo.NewJob) -> Job:
    from worker import jobs as worker_jobs

    monkeypatch.setattr(worker_jobs, "get_settings", lambda: settings)
    with session_scope(settings.database_url) as session:
        repo.insert_jobs(session, [job])
    outcome = worker_jobs.run_task(job.task_ids[0])
    with session_scope(settings.database_url, write=False) as session:
        stored = session.get(Job, job.id)
        session.expunge(stored)
    return outcome, stored


def test_a_job_of_an_unknown_kind_fails_readably_and_is_never_run(settings, team, monkeypatch):
    """Guards against a job of a kind the worker does not know being run and saved as a
    calibration (the old worker fell through to it for any kind it did not name)."""
    from app.storage.models import CalibrationOutput

    job = repo.NewJob(team_id=team, kind="mystery", request={"damper": {}}, model_version="test", chunks=[(0, 1)])
    outcome, stored = _run_stored(settings, monkeypatch, job)
    assert outcome == "failed" and stored.status == "failed"
    assert stored.error["type"].endswith("/unknown-job-kind") and stored.error["kind"] == "mystery"
    assert stored.error["detail"].startswith("unknown job kind 'mystery'")
    with session_scope(settings.database_url, write=False) as session:
        assert session.get(CalibrationOutput, job.id) is None


def test_stored_inputs_that_do_not_fit_their_kind_fail_naming_the_field(settings, team, monkeypatch):
    job = prepare_simulation(settings, team, SimulationCreate.model_validate(SIMULATION))
    job.request["settings"]["ls_compression_clicks"] = "soft"
    outcome, stored = _run_stored(settings, monkeypatch, job)
    assert outcome == "failed" and stored.error["type"].endswith("/stored-inputs-invalid")
    assert stored.error["field"] == "settings.ls_compression_clicks"


def _stored_inputs_of_every_kind(settings: Settings, team: str) -> dict[str, list[repo.NewJob]]:
    """What each submit really stores, built by the submit code itself: each kind's `prepare` in the
    registry, which the routes call."""
    from app.physics import AdjusterSettings, preset_data
    from app.schemas.design import DesignCreate
    from app.schemas.dyno import CalibrationCreate, CorrelationCreate
    from app.schemas.jobs import SweepCreate
    from app.schemas.series import SeriesCorrelationCreate
    from app.schemas.vehicle import VehicleSimulationCreate

    from .test_dyno_api import slider_crank_log

    preset = "cane-creek-double-barrel"
    log = slider_crank_log(preset_data(preset), AdjusterSettings(), 1.6, cycles=3)
    with session_scope(settings.database_url) as session:  # what an upload stores, without its parse
        dyno_file = repo.create_dyno_file(
            session,
            team,
            "run.csv",
            log,
            {"position_unit": "mm"},
            {"kind": "time_series", "characterisation": {"segments": []}},
        )
    pvp_row = {  # a series as app.dyno.series stores it (two runs of the file)
        "dyno_file_id": dyno_file.id,
        "segment": 0,
        "frequency_hz": 1.6,
        "stroke_m": 0.026,
        "amplitude_m": 0.013,
        "cycle_count": 3,
        "static_force_n": 150.0,
        "static_force_from": "file",
        "compression_peak_speed_m_s": 0.13,
        "compression_force_net_n": 300.0,
        "rebound_peak_speed_m_s": 0.13,
        "rebound_force_net_n": -250.0,
        "flags": [],
    }
    with session_scope(settings.database_url) as session:
        series = repo.create_test_series(
            session,
            team,
            "mid",
            [{"dyno_file_id": dyno_file.id, "filename": "run.csv", "content_sha256": "0" * 64, "segment": 0}],
            {
                "kind": "test_series_pvp",
                "static_force_n": 150.0,
                "runs": [{**pvp_row, "run": "run.csv#segment 0"}, {**pvp_row, "run": "run.csv#segment 1"}],
                "warnings": [],
            },
        )
    car = {
        "sprung_mass_kg": 60.0,
        "unsprung_mass_kg": 12.0,
        "spring_stiffness_n_m": 20_000.0,
        "tyre_stiffness_n_m": 120_000.0,
    }
    vehicle = {"car": car, "excitation": {"kind": "step_force", "force_n": -300.0}, "duration_s": 0.5}
    sheet = (
        b"setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns\n"
        b"FL,cane-creek-double-barrel,12,2,12,2\n"
    )
    displacement = {"kind": "history", "t_s": [0.0, 0.01, 0.02, 0.03], "x_m": [0.0, 0.001, 0.0, -0.001]}
    return {
        "simulation": [
            KINDS["simulation"].prepare(settings, team, SimulationCreate.model_validate(SIMULATION)),
            KINDS["simulation"].prepare(
                settings,
                team,
                SimulationCreate.model_validate(
                    {**SIMULATION, "overrides": {"valves.compression.spring_stiffness_n_m": 30000}}
                ),
            ),
            KINDS["simulation"].prepare(
                settings, team, SimulationCreate.model_validate({**SIMULATION, "motion": displacement})
            ),
        ],
        "sweep": [
            KINDS["sweep"].prepare(
                settings,
                team,
                SweepCreate.model_validate(
                    {
                        "damper": {"preset": preset},
                        "motion": SIMULATION["motion"],
                        "vary": {"settings.hs_compression_turns": [0, 1], "settings.ls_compression_clicks": [0, 6]},
                    }
                ),
            )
        ],
        "correlation": [
            KINDS["correlation"].prepare(
                settings,
                team,
                CorrelationCreate.model_validate({"dyno_file_id": dyno_file.id, "damper": {"preset": preset}}),
            )
        ],
        "series_correlation": [
            KINDS["series_correlation"].prepare(
                settings, team, series.id, SeriesCorrelationCreate.model_validate({"damper": {"preset": preset}})
            )
        ],
        "calibration": [
            KINDS["calibration"].prepare(
                settings,
                team,
                CalibrationCreate.model_validate(
                    {
                        "damper": {"preset": preset},
                        "cases": [{"dyno_file_id": dyno_file.id, "settings": {}}],
                        "parameters": {"valves.compression.bleed_discharge_coefficient": {"lower": 0.4, "upper": 0.95}},
                    }
                ),
            )
        ],
        "design": [
            KINDS["design"].prepare(
                settings,
                team,
                DesignCreate.model_validate(
                    {
                        "damper": {"preset": preset},
                        "target": {"compression": [{"velocity_m_s": 0.05, "force_n": 180}], "rebound": []},
                        "adjusters": {"turn_step": 1},
                        "valving": {"valves.compression.pressure_area_m2": {"lower": 5e-5, "upper": 3e-4}},
                    }
                ),
            )
        ],
        # built as app.services.sheets stores it (its reader, being moved out of the API process, is not
        # called here): the sheet's bytes and the dampers it names, pinned
        "setup_sheet": [
            repo.NewJob(
                team_id=team,
                kind="setup_sheet",
                model_version="test",
                chunks=[(0, 1)],
                request={
                    "filename": "car.csv",
                    "content_b64": base64.b64encode(sheet).decode(),
                    "dampers": {preset: {"preset": preset, "parameters": preset_data(preset)}},
                    "setups": 1,
                },
            )
        ],
        "vehicle": [
            KINDS["vehicle"].prepare(
                settings, team, VehicleSimulationCreate.model_validate({**vehicle, "damper": damper})
            )
            for damper in (
                {"kind": "linear", "coefficient_n_s_m": 1500.0},
                {
                    "kind": "points",
                    "velocities_m_s": [0.1, 0.5],
                    "compression_forces_n": [100.0, 300.0],
                    "rebound_forces_n": [-150.0, -400.0],
                },
                {"kind": "model", "damper": {"preset": preset}},
            )
        ],
    }


def test_every_stored_kind_round_trips_its_typed_model(settings, team):
    """The registry names every kind a submit stores, and each kind's model reads back exactly
    what was stored: nothing refused, nothing lost or added."""
    import orjson

    stored = _stored_inputs_of_every_kind(settings, team)
    assert set(stored) == set(KINDS)
    for name, jobs in stored.items():
        for job in jobs:
            assert job.kind == name
            request = orjson.loads(orjson.dumps(job.request))  # as the JSON column gives it back
            loaded = KINDS[name].load(request).model_dump(mode="json", exclude_unset=True)
            # as text, so that an integer read back as a float (3 -> 3.0) counts as a change
            assert json.dumps(loaded, sort_keys=True) == json.dumps(request, sort_keys=True), name


def test_a_worker_reads_a_stored_file_again_with_the_settings_bounds(settings, team):
    """Guards against a worker re-reading a stored dyno file with the readers' built-in bounds
    instead of the settings the upload was read with: raised limits made a job refuse a file the
    API had taken (as an internal error: the readers' error was not in the problem table)."""
    from app.physics import AdjusterSettings, preset_data

    from .test_dyno_api import PRESET, slider_crank_log

    content = slider_crank_log(preset_data(PRESET), AdjusterSettings(), 2.0, cycles=4, rate_hz=200.0)
    lines = content.count(b"\n")
    with session_scope(settings.database_url) as session:
        file_id = repo.create_dyno_file(session, team, "log.csv", content, {}, {"kind": "time_series"}).id
    roomy = TaskRun(settings.model_copy(update={"max_dyno_rows": lines}), "job", team, 0, 1)
    filename, characterisation = _characterised(roomy, file_id)
    assert filename == "log.csv" and characterisation.segments
    tight = TaskRun(settings.model_copy(update={"max_dyno_rows": lines // 2}), "job", team, 0, 1)
    with pytest.raises(ReadLimitExceeded) as refused:
        _characterised(tight, file_id)
    assert refused.value.limit == "MAX_DYNO_ROWS"
    body = problem_body(refused.value)
    assert (body["status"], body["limit"]) == (422, "MAX_DYNO_ROWS")
