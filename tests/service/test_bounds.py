"""What a request may make a worker do, bounded before it is queued (issue 10, item 3).

Unit tests of the request models and of the prepare_* functions, on a real SQLite database; the
same refusals over HTTP are in test_vehicle_api.py. Every refusal names the field or the limit.
"""

from __future__ import annotations

import json
import math

import pytest
from pydantic import ValidationError

from app.core.config import Settings
from app.physics import DamperInputError, preset_data
from app.schemas.common import first_non_finite
from app.schemas.dampers import DamperCreate
from app.schemas.design import DesignCreate
from app.schemas.dyno import CalibrationCreate, CorrelationCreate
from app.schemas.jobs import SimulationCreate, SweepCreate
from app.schemas.vehicle import LinearDamperIn, ModelDamperIn, PointsDamperIn, VehicleSimulationCreate
from app.services.design import prepare_design
from app.services.dyno import prepare_calibration, prepare_correlation
from app.services.problems import LimitExceeded
from app.services.vehicle import check_run_time
from app.storage import repo
from app.storage.db import session_scope
from app.storage.migrate import upgrade
from app.vehicle import (
    Iso8608Road,
    QuarterCar,
    RoadBump,
    RoadStep,
    SimulationOptions,
    SineRoad,
    StepForce,
    UnsprungStepForce,
    simulation,
)

NAN, INF = float("nan"), float("inf")
PRESET = {"preset": "cane-creek-double-barrel"}
SINE = {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 200}
CAR = {
    "sprung_mass_kg": 60.0,
    "unsprung_mass_kg": 12.0,
    "spring_stiffness_n_m": 20_000.0,
    "tyre_stiffness_n_m": 120_000.0,
}
VEHICLE = {
    "car": CAR,
    "damper": {"kind": "linear", "coefficient_n_s_m": 1530.0},
    "excitation": {"kind": "step_force", "force_n": -300.0},
    "duration_s": 1.0,
}
TARGET = {"compression": [{"velocity_m_s": 0.05, "force_n": 180.0}]}
BLEED = "valves.compression.bleed_discharge_coefficient"


def _damper_with_nan() -> dict:
    data = preset_data("cane-creek-double-barrel")
    data["stroke_m"] = NAN
    return data


# --- no NaN or infinity anywhere in any request body ---------------------------------------------

NON_FINITE = [
    (
        SimulationCreate,
        {"damper": PRESET, "motion": SINE, "overrides": {"valves.compression.spring_stiffness_n_m": NAN}},
        ("overrides", "valves.compression.spring_stiffness_n_m"),
    ),
    (SimulationCreate, {"damper": PRESET, "motion": {**SINE, "amplitude_m": INF}}, ("motion", "amplitude_m")),
    (
        SimulationCreate,
        {"damper": {"parameters": _damper_with_nan()}, "motion": SINE},
        ("damper", "parameters", "stroke_m"),
    ),
    (
        SweepCreate,
        {"damper": PRESET, "motion": SINE, "vary": {"settings.ls_compression_clicks": [0, 6, NAN]}},
        ("vary", "settings.ls_compression_clicks", 2),
    ),
    (
        CorrelationCreate,
        {"dyno_file_id": "f", "damper": PRESET, "settings": {"hs_compression_turns": -INF}},
        ("settings", "hs_compression_turns"),
    ),
    (
        CalibrationCreate,
        {"damper": PRESET, "cases": [{"dyno_file_id": "f"}], "parameters": {BLEED: {"lower": 0.4, "upper": INF}}},
        ("parameters", BLEED, "upper"),
    ),
    (
        DesignCreate,
        {"damper": PRESET, "target": {"compression": [{"velocity_m_s": 0.05, "force_n": NAN}]}},
        ("target", "compression", 0, "force_n"),
    ),
    (
        DesignCreate,
        {"damper": PRESET, "target": TARGET, "valving": {BLEED: {"lower": -INF, "upper": 0.9}}},
        ("valving", BLEED, "lower"),
    ),
    (VehicleSimulationCreate, {**VEHICLE, "car": {**CAR, "tyre_damping_n_s_m": NAN}}, ("car", "tyre_damping_n_s_m")),
    (
        VehicleSimulationCreate,
        {
            **VEHICLE,
            "damper": {
                "kind": "points",
                "velocities_m_s": [0.1, 0.2],
                "compression_forces_n": [100.0, INF],
                "rebound_forces_n": [-80.0, -120.0],
            },
        },
        ("damper", "compression_forces_n", 1),
    ),
    (DamperCreate, {"name": "nan stroke", "parameters": _damper_with_nan()}, ("parameters", "stroke_m")),
]


@pytest.mark.parametrize(
    ("model", "body", "path"), NON_FINITE, ids=[f"{m.__name__}:{'.'.join(map(str, p))}" for m, _, p in NON_FINITE]
)
def test_nan_and_infinity_are_refused_at_their_own_path(model, body, path):
    """Guards NaN and Infinity reaching a worker: Python's JSON parser reads them (and 1e999) as floats,
    and allow_inf_nan covers float fields only, not dict/list values or nested models of their own."""
    parsed = json.loads(json.dumps(body))  # what FastAPI hands the model: NaN / Infinity tokens read back
    with pytest.raises(ValidationError) as refused:
        model.model_validate(parsed)
    first = refused.value.errors()[0]
    assert first["type"] == "finite_number" and first["loc"] == path, refused.value.errors()


def test_a_number_too_large_for_a_float_is_refused_too():
    """1e999 in JSON text is float('inf') once parsed."""
    with pytest.raises(ValidationError) as refused:
        SimulationCreate.model_validate(
            json.loads(
                '{"damper": {"preset": "cane-creek-double-barrel"}, '
                '"motion": {"kind": "sine", "amplitude_m": 1e999, '
                '"frequency_hz": 3.2}}'
            )
        )
    assert refused.value.errors()[0]["loc"] == ("motion", "amplitude_m")


def test_the_finite_walk_finds_nothing_in_a_valid_body_and_survives_deep_nesting():
    """A 5,000-deep list (json.loads takes it) must be a 422 on the way, never a RecursionError."""
    assert first_non_finite({**VEHICLE, "options": {"rtol": 1e-8}}) is None
    deep: list = []
    inner = deep
    for _ in range(5_000):
        inner.append([])
        inner = inner[0]
    inner.append(NAN)
    path, value = first_non_finite({"vary": {"x": deep}})
    assert len(path) == 5_003 and math.isnan(value)


# --- quarter car: physical bounds of every number, and the ratios -----------------------------------

FIELD_BOUNDS = [
    (QuarterCar, CAR, "sprung_mass_kg", 0.5),
    (QuarterCar, CAR, "sprung_mass_kg", 2e4),
    (QuarterCar, CAR, "unsprung_mass_kg", 0.01),
    (QuarterCar, CAR, "spring_stiffness_n_m", 1.0),
    (QuarterCar, CAR, "spring_stiffness_n_m", 1e8),
    (QuarterCar, CAR, "tyre_stiffness_n_m", 10.0),
    (QuarterCar, CAR, "tyre_stiffness_n_m", 1e10),
    (QuarterCar, CAR, "tyre_damping_n_s_m", 1e6),
    (QuarterCar, CAR, "motion_ratio", 0.01),
    (StepForce, {}, "force_n", 1e300),
    (StepForce, {}, "force_n", -2e5),
    (StepForce, {"force_n": 1.0}, "at_s", 1e4),
    (UnsprungStepForce, {}, "force_n", 1e300),
    (RoadStep, {}, "height_m", 2.0),
    (RoadStep, {"height_m": 0.01}, "rise_time_s", 1e3),
    (RoadBump, {"height_m": 0.01, "speed_m_s": 10.0}, "length_m", 1e-3),
    (RoadBump, {"height_m": 0.01, "length_m": 0.5}, "speed_m_s", 1e3),
    (SineRoad, {"frequency_hz": 5.0}, "amplitude_m", 5.0),
    (SineRoad, {"amplitude_m": 0.01}, "frequency_hz", 1e4),
    (Iso8608Road, {"road_class": "C"}, "speed_m_s", 1e3),
    (Iso8608Road, {"road_class": "C", "speed_m_s": 20.0}, "waviness", 10.0),
    (Iso8608Road, {"road_class": "C", "speed_m_s": 20.0}, "max_spatial_frequency_cycles_m", 1e3),
    (Iso8608Road, {"road_class": "C", "speed_m_s": 20.0}, "min_spatial_frequency_cycles_m", 1e-9),
    (SimulationOptions, {}, "rtol", 1e-300),
    (SimulationOptions, {}, "atol", 1e-300),
    (SimulationOptions, {}, "max_step_s", 1e3),
    (SimulationOptions, {}, "metrics_start_s", 1e3),
    (LinearDamperIn, {}, "coefficient_n_s_m", 1e7),
    (ModelDamperIn, {"damper": PRESET}, "amplitude_m", 1e-9),
]


@pytest.mark.parametrize(
    ("model", "base", "field", "value"), FIELD_BOUNDS, ids=[f"{m.__name__}.{f}={v:g}" for m, _, f, v in FIELD_BOUNDS]
)
def test_each_vehicle_number_has_a_physical_bound(model, base, field, value):
    with pytest.raises(ValidationError) as refused:
        model.model_validate({**base, field: value})
    assert refused.value.errors()[0]["loc"] == (field,), refused.value.errors()


def test_a_points_damper_is_bounded_point_by_point():
    base = {"velocities_m_s": [0.1, 0.2], "compression_forces_n": [100.0, 150.0], "rebound_forces_n": [-80.0, -120.0]}
    for field, values in (
        ("velocities_m_s", [1e-9, 0.2]),
        ("compression_forces_n", [100.0, 1e9]),
        ("rebound_forces_n", [-1e9, -120.0]),
    ):
        with pytest.raises(ValidationError) as refused:
            PointsDamperIn.model_validate({**base, field: values})
        assert refused.value.errors()[0]["loc"][0] == field, refused.value.errors()


@pytest.mark.parametrize(
    ("values", "field", "ratio"),
    [
        (
            {"tyre_stiffness_n_m": 1e9, "spring_stiffness_n_m": 100.0},
            "tyre_stiffness_n_m",
            "tyre stiffness / wheel rate",
        ),
        ({"sprung_mass_kg": 5_000.0, "unsprung_mass_kg": 1.0}, "unsprung_mass_kg", "sprung / unsprung mass"),
        ({"sprung_mass_kg": 1.0, "unsprung_mass_kg": 50.0}, "unsprung_mass_kg", "unsprung / sprung mass"),
    ],
)
def test_a_car_stiffer_than_the_integrator_is_bounded_for_is_refused_at_the_field(values, field, ratio):
    """Each number within its bound, the system beyond any corner: the refusal sits at the field
    (so the 422 names it), and says which ratio and its bound."""
    with pytest.raises(ValidationError) as refused:
        QuarterCar.model_validate({**CAR, **values})
    error = refused.value.errors()[0]
    assert error["loc"] == (field,) and ratio in error["msg"] and "at most" in error["msg"]


def test_ramps_too_short_and_roads_rougher_than_any_are_refused():
    with pytest.raises(ValidationError, match="rise_time_s must be 0"):
        RoadStep(height_m=0.01, rise_time_s=1e-6)
    RoadStep(height_m=0.01, rise_time_s=0.0)  # the ideal step stays
    with pytest.raises(ValidationError, match=r"RMS height is 19.2 m; at most 2 m"):
        Iso8608Road(road_class="H", speed_m_s=20.0, waviness=3.5, min_spatial_frequency_cycles_m=0.001)
    Iso8608Road(road_class="H", speed_m_s=20.0)  # the worst ISO class over its standard band is a road


# --- quarter car: integrator steps and worker time estimated before queueing ------------------------


def _vehicle(**changes) -> VehicleSimulationCreate:
    return VehicleSimulationCreate.model_validate({**VEHICLE, **changes})


def test_a_run_estimated_past_max_vehicle_run_estimate_s_is_refused_naming_the_input():
    body = _vehicle(
        excitation={"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 50.0},
        duration_s=120.0,
        options={"method": "Radau"},
    )
    with pytest.raises(LimitExceeded) as refused:
        check_run_time(Settings(), body)
    assert refused.value.extra["limit"] == "MAX_VEHICLE_RUN_ESTIMATE_S"
    assert refused.value.extra["field"] == "excitation.frequency_hz"
    assert "or use LSODA" in refused.value.detail
    check_run_time(Settings(), _vehicle())  # section 6.5's step: far below
    with pytest.raises(LimitExceeded):  # the limit is the setting's
        check_run_time(Settings(max_vehicle_run_estimate_s=1e-3), _vehicle())


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        (
            {"excitation": {"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 1000.0}, "duration_s": 60.0},
            "excitation.frequency_hz",
        ),
        (
            {
                "damper": {
                    "kind": "points",
                    "velocities_m_s": [1e-4, 0.2],
                    "compression_forces_n": [1e4, 1e4],
                    "rebound_forces_n": [-1e4, -1e4],
                },
                "options": {"method": "RK45"},
                "duration_s": 120.0,
            },
            "options.method",
        ),
        ({"car": {**CAR, "tyre_stiffness_n_m": 1e9, "spring_stiffness_n_m": 2e4}, "duration_s": 60.0}, "car"),
    ],
)
def test_a_run_needing_more_than_max_integrator_steps_is_refused_naming_what_sets_the_pace(changes, field):
    """A sine too fast, a points damper too steep for an explicit method (stability), a wheel hop
    too fast for the duration: each names its own input."""
    with pytest.raises(DamperInputError) as refused:
        check_run_time(Settings(), _vehicle(**changes))
    assert refused.value.field == field
    assert f"at most MAX_INTEGRATOR_STEPS = {simulation.MAX_INTEGRATOR_STEPS}" in refused.value.constraint


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        (
            {"excitation": {"kind": "road_step", "height_m": 0.01, "rise_time_s": 1e-4}, "duration_s": 120.0},
            "excitation.rise_time_s",
        ),
        (
            {"excitation": {"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 1000.0}, "duration_s": 120.0},
            "excitation.frequency_hz",
        ),
        ({"options": {"output_step_s": 1e-5}, "duration_s": 100.0}, "options.output_step_s"),
    ],
)
def test_an_output_grid_past_its_limit_names_what_set_the_step(changes, field):
    """Guards a misleading refusal: a default output step (from a short ramp or a fast input) was
    reported as options.output_step_s, which the request never set."""
    with pytest.raises(DamperInputError) as refused:
        check_run_time(Settings(), _vehicle(**changes))
    assert refused.value.field == field
    assert f"at most {simulation.MAX_OUTPUT_SAMPLES}" in refused.value.constraint


# --- the other kinds: dyno samples, the design grid and target, on a real database ---------------------


@pytest.fixture
def settings(tmp_path):
    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    return Settings(database_url=url, max_job_dyno_samples=1_000)


def _team(settings: Settings) -> str:
    with session_scope(settings.database_url) as session:
        key = repo.create_api_key(session, "alpha")
    with session_scope(settings.database_url, write=False) as session:
        return repo.team_for_key(session, key).id


def _dyno_file(settings: Settings, team: str, samples: int) -> str:
    """A stored log's row as an upload leaves it (its summary says how many samples it holds)."""
    with session_scope(settings.database_url) as session:
        return repo.create_dyno_file(
            session,
            team,
            f"log-{samples}.csv",
            f"{samples} samples".encode(),
            {},
            {"kind": "time_series", "samples": samples},
        ).id


def test_a_calibration_over_max_job_dyno_samples_is_refused_before_queueing(settings):
    """One file named twenty times is twenty parses on the worker: the files' samples are summed."""
    team = _team(settings)
    small = _dyno_file(settings, team, 600)
    body = {"damper": PRESET, "parameters": {BLEED: {"lower": 0.4, "upper": 0.95}}}
    accepted = prepare_calibration(
        settings, team, CalibrationCreate.model_validate({**body, "cases": [{"dyno_file_id": small}]})
    )
    assert accepted.kind == "calibration" and len(accepted.request["cases"]) == 1
    with pytest.raises(LimitExceeded) as refused:
        prepare_calibration(
            settings,
            team,
            CalibrationCreate.model_validate({**body, "cases": [{"dyno_file_id": small}, {"dyno_file_id": small}]}),
        )
    assert refused.value.extra == {"limit": "MAX_JOB_DYNO_SAMPLES", "value": 1_200, "field": "cases"}


def test_a_correlation_over_max_job_dyno_samples_is_refused_before_queueing(settings):
    team = _team(settings)
    large = _dyno_file(settings, team, 1_001)
    with pytest.raises(LimitExceeded) as refused:
        prepare_correlation(settings, team, CorrelationCreate(dyno_file_id=large, damper=PRESET))
    assert refused.value.extra["limit"] == "MAX_JOB_DYNO_SAMPLES" and refused.value.extra["field"] == "dyno_file_id"


def test_a_design_grid_is_counted_before_it_is_built(settings):
    """Guards the API's memory: a turn_step of 1e-9 built a list of 4e9 turns per adjuster before the
    grid's size was compared with MAX_SWEEP_CONFIGURATIONS."""
    team = _team(settings)
    body = DesignCreate.model_validate({"damper": PRESET, "target": TARGET, "adjusters": {"turn_step": 1e-9}})
    with pytest.raises(LimitExceeded) as refused:
        prepare_design(settings, team, body)
    assert refused.value.extra["limit"] == "MAX_SWEEP_CONFIGURATIONS"
    assert refused.value.extra["field"] == "adjusters.turn_step" and refused.value.extra["value"] > 10**18
    job = prepare_design(settings, team, DesignCreate.model_validate({"damper": PRESET, "target": TARGET}))
    assert job.chunks  # the default grid (whole turns) still goes


@pytest.mark.parametrize(
    ("point", "field"),
    [({"force_n": 1e7}, "target.compression.0.force_n"), ({"weight": 1e7}, "target.compression.0.weight")],
)
def test_design_target_forces_and_weights_are_bounded(settings, point, field):
    """Finite but huge: their squared errors overflow in the fit."""
    team = _team(settings)
    target = {"compression": [{"velocity_m_s": 0.05, "force_n": 180.0, **point}]}
    with pytest.raises(DamperInputError) as refused:
        prepare_design(settings, team, DesignCreate.model_validate({"damper": PRESET, "target": target}))
    assert refused.value.field == field


# --- simulations and sweeps: a motion no damper makes -------------------------------------------------


@pytest.mark.parametrize(
    ("motion", "field", "what"),
    [
        ({**SINE, "frequency_hz": 1e300}, "motion.frequency_hz", "peak velocity"),
        ({**SINE, "amplitude_m": 1e-12, "frequency_hz": 1e12}, "motion.frequency_hz", "peak acceleration"),
        ({"kind": "history", "t_s": [0.0, 1e-300, 2e-300], "x_m": [0.0, 0.001, 0.0]}, "motion.t_s", "peak velocity"),
    ],
)
def test_a_motion_faster_than_any_damper_is_refused_before_queueing(motion, field, what):
    """Guards an internal error on the worker: a sine of 1e300 Hz was accepted and its squared
    angular frequency overflowed in the solve (OverflowError, a 500 of the job)."""
    from app.services.submissions import prepare_simulation, prepare_sweep

    with pytest.raises(DamperInputError, match=what) as refused:
        prepare_simulation(Settings(), "team", SimulationCreate.model_validate({"damper": PRESET, "motion": motion}))
    assert refused.value.field == field
    if motion["kind"] == "sine":
        with pytest.raises(DamperInputError, match=what):
            prepare_sweep(
                Settings(),
                "team",
                SweepCreate.model_validate(
                    {"damper": PRESET, "motion": motion, "vary": {"settings.ls_compression_clicks": [0, 12]}}
                ),
            )
    accepted = prepare_simulation(
        Settings(), "team", SimulationCreate.model_validate({"damper": PRESET, "motion": SINE})
    )
    assert accepted.kind == "simulation"


def test_a_fit_bound_beyond_its_parameter_is_refused_before_queueing(settings):
    """Guards a late failure: a calibration or valving bound beyond its parameter's own range (a
    discharge coefficient of 2) was queued, and the fit failed on the worker when it got there."""
    team = _team(settings)
    log = _dyno_file(settings, team, 600)
    with pytest.raises(DamperInputError) as calibration:
        prepare_calibration(
            settings,
            team,
            CalibrationCreate.model_validate(
                {
                    "damper": PRESET,
                    "cases": [{"dyno_file_id": log}],
                    "parameters": {BLEED: {"lower": 0.4, "upper": 2.0}},
                }
            ),
        )
    assert calibration.value.field == f"parameters.{BLEED}.upper"
    assert "less than or equal to 1" in calibration.value.constraint
    with pytest.raises(DamperInputError) as design:
        prepare_design(
            settings,
            team,
            DesignCreate.model_validate(
                {"damper": PRESET, "target": TARGET, "valving": {BLEED: {"lower": -1.0, "upper": 0.9}}}
            ),
        )
    assert design.value.field == f"valving.{BLEED}.lower"
