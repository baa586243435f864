"""What each kind of job computes from its stored inputs, and how its results are saved.

``compute(settings, kind, request, start, stop, team_id)`` calls the physics (or the dyno, design,
sheet and vehicle libraries built on it); ``save(session, kind, ...)`` writes the outcome into the
transaction that marks the task done (see :mod:`worker.jobs`)."""

from __future__ import annotations

import base64
import dataclasses
import math

import numpy as np

from app import sheets, vehicle
from app.config import Settings
from app.design import search as design_search
from app.design.target import Target
from app.dyno import pipeline
from app.dyno.calibrate import CalibrationCase, calibrate
from app.dyno.correlate import correlate
from app.dyno.model import DynoFormatError
from app.physics import PeakVelocitySeries, parse_damper, simulate
from app.physics.diagrams import peak_velocity_diagram
from app.physics.motion import DisplacementHistory, SineMotion
from app.physics.packing import pack
from app.physics.parameters import AdjusterSettings, Effects, SolverOptions
from app.physics.paths import apply_overrides
from app.physics.results import knee_velocity_m_s
from app.physics.sweep import SweepSpec, run_sweep
from app.physics.tables import json_ready
from app.schemas.vehicle import VehicleSimulationCreate
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Job


def compute(settings: Settings, kind: str, request: dict, start: int, stop: int, team_id: str):
    if kind == "simulation":
        return repo.packed_output(*_simulation(request))
    if kind == "sweep":
        return _sweep_chunk(request, start, stop)
    if kind == "correlation":
        return _correlation(settings, request, team_id)
    if kind == "design":
        return _design(request, start, stop)
    if kind == "setup_sheet":
        return _setup_sheet(request)
    if kind == "vehicle":
        return repo.packed_output(*_vehicle(request))
    return _calibration(settings, request, team_id)


def save(session, kind: str, job_id: str, team_id: str, request: dict, start: int, outcome) -> None:
    """Write a task's results into the transaction that marks it done."""
    if kind == "simulation":
        repo.save_simulation_output(session, job_id, *outcome)
    elif kind == "sweep":
        repo.save_sweep_runs(session, job_id, start, *outcome)
    elif kind == "correlation":
        repo.save_correlation_output(session, job_id, request["dyno_file_id"], request["content_sha256"], outcome)
    elif kind == "design":
        repo.save_design_candidates(session, job_id, outcome)
    elif kind == "setup_sheet":
        repo.save_sheet_output(session, job_id, *outcome)
    elif kind == "vehicle":
        repo.save_simulation_output(session, job_id, *outcome)
    else:
        damper_id, version = _save_fitted_damper(session, team_id, job_id, request, outcome)
        repo.save_calibration_output(session, job_id, outcome["result"], damper_id, version)


def _file_bytes(settings: Settings, team_id: str, file_id: str):
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_dyno_file(session, team_id, file_id)
        if row is None:
            raise DynoFormatError(f"dyno file {file_id} was deleted before the job ran")
        return row.content, row.filename, row.hints


def _correlation(settings: Settings, request: dict, team_id: str) -> dict:
    content, filename, hints = _file_bytes(settings, team_id, request["dyno_file_id"])
    _, characterisation = pipeline.read(content, filename, hints)
    run = pipeline.measured_run(characterisation, request["segment"])
    correlation = correlate(_damper(request), AdjusterSettings(**request["settings"]), run.motion,
                            run.measured_net_force_n, Effects(**request["effects"]), SolverOptions(**request["solver"]))
    result = correlation.to_dict()
    result["measured_static_force_n"] = run.static_force_n
    result["segments"] = run.segments
    return json_ready(result)


def _calibration(settings: Settings, request: dict, team_id: str) -> dict:
    cases = []
    for case in request["cases"]:
        content, filename, hints = _file_bytes(settings, team_id, case["dyno_file_id"])
        _, characterisation = pipeline.read(content, filename, hints)
        run = pipeline.measured_run(characterisation)
        cases.append(CalibrationCase(run.motion, run.measured_net_force_n, AdjusterSettings(**case["settings"]),
                                     filename))
    bounds = {path: tuple(b) for path, b in request["parameters"].items()}
    result = calibrate(request["damper"], cases, bounds, Effects(**request["effects"]), SolverOptions(**request["solver"]))
    return {"result": json_ready(result.to_dict()), "fitted_damper": result.fitted_damper}


def _vehicle(request: dict) -> tuple[dict, dict]:
    """A quarter-car run; a model damper becomes the look-up table of its peak-velocity diagram."""
    body = VehicleSimulationCreate.model_validate({**request, "damper": {
        k: v for k, v in request["damper"].items() if k != "parameters_used"}})
    spec = body.damper
    if spec.kind == "linear":
        damper = vehicle.LinearDamper(coefficient_n_s_m=spec.coefficient_n_s_m)
    elif spec.kind == "points":
        damper = vehicle.CharacteristicDamper.from_points(spec.velocities_m_s, spec.compression_forces_n,
                                                          spec.rebound_forces_n)
    else:
        physical = parse_damper(request["damper"]["parameters_used"])
        series = PeakVelocitySeries(amplitudes_m=[spec.amplitude_m] * len(spec.velocities_m_s),
                                    frequencies_hz=[v / (2 * math.pi * spec.amplitude_m) for v in spec.velocities_m_s],
                                    steps_per_cycle=400)
        pvp = peak_velocity_diagram(physical, spec.settings, series, spec.effects)
        row = pack(physical, spec.settings, spec.effects)
        damper = vehicle.CharacteristicDamper.from_peak_velocity_diagram(
            pvp, knee_velocity_compression_m_s=knee_velocity_m_s(row, "compression"),
            knee_velocity_rebound_m_s=knee_velocity_m_s(row, "rebound"))
    result = vehicle.simulate_quarter_car(body.car, damper, body.excitation, body.duration_s, body.options)
    summary = json_ready({"metrics": dataclasses.asdict(result.metrics), "integration": dataclasses.asdict(result.integration),
                      "damper": damper.model_dump(mode="json")})
    return result.series.columns(), summary


def _setup_sheet(request: dict) -> tuple[bytes, str, list]:
    """Fill the sheet in, on the dampers pinned at submission."""
    pinned = request["dampers"]

    def resolve(name: str) -> dict | None:
        return pinned[name]["parameters"] if name in pinned else None

    content = base64.b64decode(request["content_b64"])
    sheet = sheets.read_setup_sheet(content, request["filename"], resolve)
    result = sheets.evaluate(sheet, resolve)
    rows = [json_ready({"row": s.row, "setup": s.setup, **s.cells}) for s in result.setups]
    return sheets.write_result_xlsx(sheet, result), sheets.write_result_csv(sheet, result), rows


def _design(request: dict, start: int, stop: int) -> list[dict]:
    """A chunk of the adjuster grid (its best ``top`` combinations), or the valving fit."""
    target = Target.model_validate(request["target"])
    settings, effects = AdjusterSettings(**request["settings"]), Effects(**request["effects"])
    options, data = SolverOptions(**request["solver"]), request["damper"]
    if start < 0:
        bounds = {p: tuple(b) for p, b in request["valving"].items()}
        fit = design_search.optimise_valving(data, settings, effects, target, bounds, options)
        overrides = fit.values
        return [_candidate(data, settings, effects, target, -1, "valving", overrides, fit.rms_error_n, fit.forces_n,
                           standard_errors=fit.standard_errors, evaluations=fit.evaluations)]
    configurations = design_search.grid_slice(request["grid"], start, stop)
    scored = design_search.score_configurations(data, settings, effects, target, configurations, start, options)
    return [_candidate(data, settings, effects, target, s.index, "adjusters", s.overrides, s.rms_error_n, s.forces_n)
            for s in design_search.best(scored, request["top"])]


def _candidate(data, settings, effects, target, index, kind, overrides, rms, forces, **extra) -> dict:
    wanted = target.forces_n()
    return json_ready({
        "index": index, "kind": kind, "overrides": overrides, "rms_error_n": rms,
        "points": [{"velocity_m_s": float(v), "target_force_n": float(t), "model_force_n": float(f),
                    "error_n": float(f - t)} for v, t, f in zip(target.velocities_m_s(), wanted, forces)],
        "curve": design_search.curve(data, settings, effects, overrides), **extra,
    })


def _save_fitted_damper(session, team_id: str, job_id: str, request: dict, outcome: dict):
    """A saved damper gets the fitted parameters as a new version; otherwise a new damper."""
    if not request.get("save_as_new_version", True):
        return None, None
    job = session.get(Job, job_id)
    parameters = outcome["fitted_damper"]
    if job.damper_id is not None:
        damper = repo.get_damper(session, team_id, job.damper_id)
        if damper is not None:
            return damper.id, repo.add_damper_version(session, damper, parameters, None).version
    name = f"{parameters.get('name', 'damper')} (calibrated {job_id[:8]})"
    damper = repo.create_damper(session, team_id, name[:200], parameters)
    return damper.id, 1


def _simulation(request: dict) -> tuple[dict[str, np.ndarray], dict]:
    motion_data = request["motion"]
    motion = SineMotion(**motion_data) if motion_data["kind"] == "sine" else DisplacementHistory(**motion_data)
    result = simulate(
        _damper(request), AdjusterSettings(**request["settings"]), motion, Effects(**request["effects"]),
        SolverOptions(**request["solver"]),
    )
    return result.arrays, result.summary


def _damper(request: dict):
    return parse_damper(request["damper"])


def _sweep_chunk(request: dict, start: int, stop: int) -> tuple[list[dict], list[dict]]:
    damper, settings, effects = apply_overrides(
        request["damper"], AdjusterSettings(**request["settings"]), Effects(**request["effects"]), {}
    )
    result = run_sweep(
        request["damper"], settings, effects, SineMotion(**request["motion"]),
        SweepSpec(vary=request["vary"], mode=request["mode"]), SolverOptions(**request["solver"]),
        indices=slice(start, stop),
    )
    return result.configurations, [json_ready(summary) for summary in result.summaries]
