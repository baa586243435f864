"""Characteristic exports of stored peak-velocity simulations on the live stack (uvicorn, Redis,
worker processes): the .dpr read back by the tests' TeimOrbit reader and the CSV by the csv
module, both compared with the job's JSON result and with the physics solved here."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, PeakVelocitySeries, load_preset
from app.physics.diagrams import peak_velocity_diagram

from ..exports.teimorbit import parse, si_factors
from .test_api import MOTION, PRESET, submit, wait

SERIES = {
    "kind": "peak_velocity_series",
    "amplitudes_m": [0.013, 0.013, 0.02, 0.013],
    "frequencies_hz": [4.0, 0.5, 1.0, 2.0],
    "steps_per_cycle": 200,
}
SETTINGS = {"ls_compression_clicks": 8, "hs_compression_turns": 1, "ls_rebound_clicks": 16, "hs_rebound_turns": 3}


@pytest.fixture(scope="module")
def finished(stack):
    """(job id, JSON result) of one peak-velocity simulation of team alpha."""
    with stack.client() as client:
        job_id = submit(
            client, "/v1/simulations", {"damper": {"preset": PRESET}, "settings": SETTINGS, "motion": SERIES}
        )
        assert wait(client, job_id)["status"] == "succeeded"
        result = client.get(f"/v1/simulations/{job_id}/result")
        assert result.status_code == 200, result.text
        return job_id, result.json()


def test_the_worker_stores_the_physics_peak_velocity_diagram(finished):
    _, result = finished
    series = PeakVelocitySeries(**{k: v for k, v in SERIES.items() if k != "kind"})
    local = peak_velocity_diagram(load_preset(PRESET), AdjusterSettings(**SETTINGS), series, Effects())
    for name in ("peak_velocity_m_s", "compression_force_n", "rebound_force_n", "amplitude_m", "frequency_hz"):
        np.testing.assert_allclose(result["arrays"][name], getattr(local, name), rtol=1e-12, err_msg=name)
    assert result["summary"]["tests"] == 4
    assert result["summary"]["peak_rebound_force_n"] == pytest.approx(min(local.rebound_force_n), rel=1e-12)


@pytest.mark.parametrize(
    "query", [{}, {"length_unit": "meter", "force_unit": "knewton", "positive_velocity": "compression"}]
)
def test_dpr_reads_back_as_the_json_result(stack, finished, query):
    job_id, result = finished
    with stack.client() as client:
        response = client.get(f"/v1/simulations/{job_id}/characteristic.dpr", params=query)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/plain")
    assert f'filename="{job_id}.dpr"' in response.headers["content-disposition"]
    parsed = parse(response.text)
    per_velocity, per_force = si_factors(parsed.block("UNITS"))
    arrays = {name: np.asarray(values) for name, values in result["arrays"].items()}
    order = np.argsort(arrays["peak_velocity_m_s"])
    v, compression, rebound = (
        arrays[name][order] for name in ("peak_velocity_m_s", "compression_force_n", "rebound_force_n")
    )
    table = parsed.block("CURVE").table()
    file_v = np.array(table.column("vel")) * per_velocity
    file_f = np.array(table.column("force")) * per_force
    # 8 significant digits are printed: each value within half a unit of the 8th.
    expected_v, expected_f = np.concatenate([-v[::-1], [0.0], v]), np.concatenate([rebound[::-1], [0.0], compression])
    positive = query.get("positive_velocity", "extension")  # Adams/Car's reading by default
    assert parsed.block("MODEL").parameters["POSITIVE_VELOCITY"] == positive
    if positive == "extension":  # rebound positive: both axes turned over, still increasing
        expected_v, expected_f = -expected_v[::-1], -expected_f[::-1]
    np.testing.assert_allclose(file_v, expected_v, rtol=5e-8, atol=0)
    np.testing.assert_allclose(file_f, expected_f, rtol=5e-8, atol=0)
    assert np.all(np.diff(file_v) > 0) and np.all(np.sign(file_f) == np.sign(file_v))
    model = parsed.block("MODEL").parameters
    assert model["DAMPER_SOURCE"] == f"preset {PRESET}" and model["JOB"] == job_id
    assert model["MODEL_VERSION"] == result["provenance"]["model_version"]
    settings_row = [1.0, *(float(SETTINGS[name]) for name in AdjusterSettings.model_fields)]
    assert parsed.block("SETTINGS").table().rows == [settings_row]


def test_csv_reads_back_to_the_json_floats(stack, finished):
    job_id, result = finished
    with stack.client() as client:
        response = client.get(f"/v1/simulations/{job_id}/characteristic.csv")
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/csv")
    lines = response.text.splitlines()
    assert f"# job={job_id}" in lines
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    compression = sorted(
        (float(r["velocity_m_s"]), float(r["force_n"])) for r in rows if r["direction"] == "compression"
    )
    arrays = result["arrays"]
    assert compression == sorted(zip(arrays["peak_velocity_m_s"], arrays["compression_force_n"], strict=True))
    rebound = sorted((-float(r["velocity_m_s"]), float(r["force_n"])) for r in rows if r["direction"] == "rebound")
    assert rebound == sorted(zip(arrays["peak_velocity_m_s"], arrays["rebound_force_n"], strict=True))


def test_another_team_gets_404(stack, finished):
    job_id, _ = finished
    with stack.client("bravo") as bravo:
        for suffix in ("dpr", "csv"):
            response = bravo.get(f"/v1/simulations/{job_id}/characteristic.{suffix}")
            assert response.status_code == 404 and response.headers["content-type"] == "application/problem+json"


def test_unknown_ids_and_sweeps_get_404(stack):
    with stack.client() as client:
        assert client.get("/v1/simulations/nope/characteristic.dpr").status_code == 404
        sweep = submit(
            client,
            "/v1/sweeps",
            {"damper": {"preset": PRESET}, "motion": MOTION, "vary": {"settings.ls_compression_clicks": [0, 12]}},
        )
        assert client.get(f"/v1/simulations/{sweep}/characteristic.dpr").status_code == 404


def test_a_job_that_has_not_succeeded_gets_409(stack):
    """A solve that cannot converge (5 iterations to 1e-16) ends failed: no characteristic, and the
    answer says the job's state."""
    demanding = {"max_iterations": 5, "residual_tolerance": 1e-16, "step_tolerance": 1e-16}
    with stack.client() as client:
        job_id = submit(
            client, "/v1/simulations", {"damper": {"preset": PRESET}, "motion": SERIES, "solver": demanding}
        )
        assert wait(client, job_id)["status"] == "failed"
        response = client.get(f"/v1/simulations/{job_id}/characteristic.dpr")
    assert response.status_code == 409
    assert response.json()["job_status"] == "failed" and "succeeded" in response.json()["detail"]


def test_a_simulation_of_another_motion_gets_422_naming_it(stack):
    with stack.client() as client:
        job_id = submit(client, "/v1/simulations", {"damper": {"preset": PRESET}, "motion": MOTION})
        response = client.get(f"/v1/simulations/{job_id}/characteristic.csv")  # whatever its state
    assert response.status_code == 422
    problem = response.json()
    assert problem["type"].endswith("/not-exportable")
    assert problem["field"] == "motion.kind" and problem["value"] == "sine"
    assert "peak_velocity_series" in problem["detail"]


def test_a_peak_velocity_series_is_checked_at_submit(stack):
    """Each test of a series is bounded as a sine is: too fast names the frequencies, too far the stroke."""
    with stack.client() as client:
        fast = client.post(
            "/v1/simulations",
            json={"damper": {"preset": PRESET}, "motion": {**SERIES, "frequencies_hz": [1.0, 1.0, 1.0, 1e6]}},
        )
        far = client.post(
            "/v1/simulations",
            json={"damper": {"preset": PRESET}, "motion": {**SERIES, "amplitudes_m": [0.013, 0.013, 0.5, 0.013]}},
        )
        steps = client.post(
            "/v1/simulations",
            json={
                "damper": {"preset": PRESET},
                "motion": {**SERIES, "amplitudes_m": [0.01] * 300, "frequencies_hz": [1.0] * 300},
            },
        )
    assert fast.status_code == 422 and fast.json()["field"] == "motion.frequencies_hz"
    assert far.status_code == 422 and "stroke" in far.json()["detail"]
    assert steps.status_code == 422 and steps.json()["limit"] == "MAX_STEPS_PER_SOLVE"
    assert math.isclose(2 * math.pi * 1e6 * 0.013, fast.json()["value"], rel_tol=1e-12)
