"""Quarter-car runs through the service: section 2.1's linear damper and section 6.5's model damper."""

from __future__ import annotations

import pytest

from .test_api import wait

CAR = {
    "sprung_mass_kg": 60.0,
    "unsprung_mass_kg": 12.0,
    "spring_stiffness_n_m": 20_000.0,
    "tyre_stiffness_n_m": 120_000.0,
}


@pytest.mark.parametrize(("coefficient", "ratio"), [(660.0, 0.3), (1530.0, 0.7), (2630.0, 1.2)])
def test_section_2_1_linear_dampers(stack, coefficient, ratio):
    body = {
        "car": CAR,
        "damper": {"kind": "linear", "coefficient_n_s_m": coefficient},
        "excitation": {"kind": "step_force", "force_n": -200.0},
        "duration_s": 1.5,
    }
    with stack.client("vehicle") as client:
        job = client.post("/v1/vehicle-simulations", json=body)
        assert job.status_code == 202, job.text
        done = wait(client, job.json()["id"], 60)
        assert done["status"] == "succeeded", done
        result = client.get(done["links"]["result"]).json()
        figure = client.get(f"/v1/vehicle-simulations/{done['id']}/figures/displacement.png")
    metrics = result["metrics"]
    assert metrics["damping_ratio"] == pytest.approx(ratio, rel=0.01)
    # steady state of a 200 N load: 200 / k + 200 / K_t down
    assert metrics["final_z_sprung_m"] == pytest.approx(-(200 / 20_000 + 200 / 120_000), rel=1e-3)
    assert len(result["series"]["t_s"]) == len(result["series"]["z_sprung_m"]) > 100
    assert figure.status_code == 200 and figure.content.startswith(b"\x89PNG")


def test_section_6_5_model_damper(stack):
    body = {
        "car": CAR,
        "damper": {
            "kind": "model",
            "damper": {"preset": "cane-creek-double-barrel"},
            "settings": {"ls_compression_clicks": 24, "ls_rebound_clicks": 24},
        },
        "excitation": {"kind": "step_force", "force_n": -300.0},
        "duration_s": 1.0,
    }
    with stack.client("vehicle") as client:
        done = wait(client, client.post("/v1/vehicle-simulations", json=body).json()["id"], 60)
        assert done["status"] == "succeeded", done
        result = client.get(done["links"]["result"]).json()
        as_csv = client.get(done["links"]["result"], params={"format": "csv"})
    assert done["damper"]["preset"] == "cane-creek-double-barrel"
    table = result["damper"]
    assert table["compression_forces_n"][0] > 0 > table["rebound_forces_n"][0]
    assert result["metrics"]["final_z_sprung_m"] == pytest.approx(-(300 / 20_000 + 300 / 120_000), rel=2e-2)
    assert as_csv.status_code == 200 and "z_sprung_m" in as_csv.text


def test_a_bad_characteristic_is_refused_at_submission(stack):
    """Guards two fuzzer finds: a table of unequal lengths crashed (500) and one with negative
    compression forces was accepted, then failed on the worker."""
    base = {"car": CAR, "excitation": {"kind": "step_force", "force_n": -200.0}, "duration_s": 0.5}
    with stack.client("vehicle") as client:
        uneven = client.post(
            "/v1/vehicle-simulations",
            json={
                **base,
                "damper": {
                    "kind": "points",
                    "velocities_m_s": [0.1, 0.2],
                    "compression_forces_n": [100.0],
                    "rebound_forces_n": [-80.0, -120.0],
                },
            },
        )
        wrong_sign = client.post(
            "/v1/vehicle-simulations",
            json={
                **base,
                "damper": {
                    "kind": "points",
                    "velocities_m_s": [0.1, 0.2],
                    "compression_forces_n": [-100.0, 150.0],
                    "rebound_forces_n": [-80.0, -120.0],
                },
            },
        )
    assert uneven.status_code == 422 and "one value per speed" in uneven.text
    assert wrong_sign.status_code == 422


def test_a_car_out_of_any_physical_range_is_refused_at_submission(stack):
    """Found by the fuzzer: each number valid alone, the matrices overflow; the answer was a 500
    (a NaN in the problem body), then a 422 naming the car; now each number's own bound refuses it."""
    body = {
        "duration_s": 26.6,
        "excitation": {"kind": "unsprung_step_force", "force_n": -2.9e16},
        "damper": {"coefficient_n_s_m": 3.8e307, "kind": "linear"},
        "car": {
            "sprung_mass_kg": 1.8e-268,
            "motion_ratio": 3.59,
            "unsprung_mass_kg": 4.9e307,
            "spring_stiffness_n_m": 9.97e307,
            "tyre_stiffness_n_m": 1.69e308,
        },
    }
    with stack.client("vehicle") as client:
        answer = client.post("/v1/vehicle-simulations", json=body)
    assert answer.status_code == 422, answer.text
    refused = {tuple(e["loc"]) for e in answer.json()["errors"]}
    assert ("body", "car", "sprung_mass_kg") in refused and ("body", "car", "tyre_stiffness_n_m") in refused
    assert ("body", "excitation", "unsprung_step_force", "force_n") in refused


def test_a_step_force_of_1e300_n_is_refused_at_submission(stack):
    """Guards a worker held for its whole JOB_TIMEOUT_S (LSODA stepped at t = 0 forever): the force's
    bound refuses it before anything is queued, naming the field and the bound."""
    body = {
        "car": CAR,
        "damper": {"kind": "linear", "coefficient_n_s_m": 1530.0},
        "excitation": {"kind": "step_force", "force_n": 1e300},
        "duration_s": 1.0,
    }
    with stack.client("vehicle") as client:
        answer = client.post("/v1/vehicle-simulations", json=body)
    assert answer.status_code == 422, answer.text
    problem = answer.json()
    assert problem["errors"][0]["loc"] == ["body", "excitation", "step_force", "force_n"]
    assert "less than or equal to 100000" in problem["detail"]


def test_a_run_estimated_past_the_worker_time_limit_is_refused_naming_limit_and_input(stack):
    """A long sine road on Radau would hold a worker for ~13 minutes: refused with the limit, the
    input that sets the pace and the estimate."""
    body = {
        "car": CAR,
        "damper": {"kind": "linear", "coefficient_n_s_m": 1530.0},
        "excitation": {"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 50.0},
        "duration_s": 120.0,
        "options": {"method": "Radau"},
    }
    with stack.client("vehicle") as client:
        answer = client.post("/v1/vehicle-simulations", json=body)
    assert answer.status_code == 422, answer.text
    problem = answer.json()
    assert problem["limit"] == "MAX_VEHICLE_RUN_ESTIMATE_S" and problem["field"] == "excitation.frequency_hz"
    assert problem["value"] > 300


NAN_BODIES = [
    (
        "POST",
        "/v1/simulations",
        '{"damper": {"preset": "cane-creek-double-barrel"}, "motion": {"kind": "sine", '
        '"amplitude_m": 0.013, "frequency_hz": 3.2}, "overrides": {"valves.compression.spring_stiffness_n_m": NaN}}',
        ["body", "overrides", "valves.compression.spring_stiffness_n_m"],
    ),
    (
        "POST",
        "/v1/sweeps",
        '{"damper": {"preset": "cane-creek-double-barrel"}, "motion": {"kind": "sine", '
        '"amplitude_m": 0.013, "frequency_hz": 3.2}, "vary": {"settings.ls_compression_clicks": [0, Infinity]}}',
        ["body", "vary", "settings.ls_compression_clicks", 1],
    ),
    (
        "POST",
        "/v1/correlations",
        '{"dyno_file_id": "f", "damper": {"preset": "cane-creek-double-barrel"}, '
        '"settings": {"hs_compression_turns": -Infinity}}',
        ["body", "settings", "hs_compression_turns"],
    ),
    (
        "POST",
        "/v1/calibrations",
        '{"damper": {"preset": "cane-creek-double-barrel"}, "cases": [{"dyno_file_id": "f"}], '
        '"parameters": {"valves.compression.bleed_discharge_coefficient": {"lower": NaN, "upper": 0.9}}}',
        ["body", "parameters", "valves.compression.bleed_discharge_coefficient", "lower"],
    ),
    (
        "POST",
        "/v1/designs",
        '{"damper": {"preset": "cane-creek-double-barrel"}, '
        '"target": {"compression": [{"velocity_m_s": 0.05, "force_n": NaN}]}}',
        ["body", "target", "compression", 0, "force_n"],
    ),
    (
        "POST",
        "/v1/vehicle-simulations",
        '{"car": {"sprung_mass_kg": 60, "unsprung_mass_kg": 12, '
        '"spring_stiffness_n_m": 20000, "tyre_stiffness_n_m": 1e999}, "damper": {"kind": "linear", '
        '"coefficient_n_s_m": 1530}, "excitation": {"kind": "step_force", "force_n": -300}, "duration_s": 1}',
        ["body", "car", "tyre_stiffness_n_m"],
    ),
    ("POST", "/v1/dampers", '{"name": "x", "parameters": {"stroke_m": NaN}}', ["body", "parameters", "stroke_m"]),
    ("PUT", "/v1/dampers/nonexistent", '{"parameters": {"stroke_m": Infinity}}', ["body", "parameters", "stroke_m"]),
]


@pytest.mark.parametrize(("method", "path", "text", "loc"), NAN_BODIES, ids=[f"{m} {p}" for m, p, _, _ in NAN_BODIES])
def test_nan_or_infinity_in_any_kind_is_refused_naming_the_field(stack, method, path, text, loc):
    """Guards NaN and Infinity (and 1e999, infinite once parsed) reaching a worker: the route's JSON
    parser reads the tokens, and dict or list values were not checked at all."""
    with stack.client("vehicle") as client:
        answer = client.request(method, path, content=text, headers={"content-type": "application/json"})
    assert answer.status_code == 422, answer.text
    problem = answer.json()
    assert problem["errors"][0]["loc"] == loc and problem["errors"][0]["type"] == "finite_number", problem
    assert problem["detail"].startswith(".".join(map(str, loc)))
