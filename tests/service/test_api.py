"""Real HTTP against the running stack (uvicorn, Redis, two worker processes), on SQLite and on
PostgreSQL where reachable."""

from __future__ import annotations

import csv
import io
from concurrent.futures import ThreadPoolExecutor

import httpx
import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, SineMotion, load_preset, preset_data, simulate

from .live import wait_for

PRESET = "cane-creek-double-barrel"
MOTION = {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 200}


def submit(client: httpx.Client, path: str, body: dict) -> str:
    response = client.post(path, json=body)
    assert response.status_code == 202, response.text
    job = response.json()
    assert response.headers["location"] == f"/v1/jobs/{job['id']}"
    assert job["status"] in ("queued", "running", "succeeded")
    return job["id"]


def wait(client: httpx.Client, job_id: str, seconds: float = 30) -> dict:
    response = client.get(f"/v1/jobs/{job_id}", params={"wait": seconds})
    assert response.status_code == 200, response.text
    return response.json()


def test_health_needs_no_key_and_ready_sees_the_workers(stack):
    assert httpx.get(stack.base_url + "/v1/health").json() == {"status": "ok"}
    with stack.client() as client:
        ready = client.get("/v1/ready").json()
    assert ready["status"] == "ready" and ready["workers"] >= 2


@pytest.mark.parametrize("header", [None, "Bearer nope", "Basic abc"])
def test_every_other_endpoint_needs_a_valid_key(stack, header):
    headers = {"Authorization": header} if header else {}
    for path in ("/v1/presets", "/v1/dampers", "/v1/jobs/x", "/v1/ready"):
        response = httpx.get(stack.base_url + path, headers=headers)
        assert response.status_code == 401, path
        assert response.headers["content-type"] == "application/problem+json"
        assert response.json()["status"] == 401


def test_a_revoked_key_stops_working_once_the_cache_forgets_it(stack):
    key = stack.key("revokers")
    headers = {"Authorization": f"Bearer {key}"}
    with httpx.Client(base_url=stack.base_url, headers=headers, timeout=30) as client:
        assert client.get("/v1/presets").status_code == 200
        out = stack.run("keys", "revoke", key[:12])
        assert f"revoked 1 key(s) starting with {key[:12]!r}" in out
        wait_for(lambda: client.get("/v1/presets").status_code == 401, 10, "the revoked key to be refused")
    listing = stack.run("keys", "list")
    assert any(line.startswith(key[:12]) and "revokers" in line and "revoked" in line for line in listing.splitlines())


def test_concurrent_submits_are_each_stored_queued_and_solved(stack):
    """Submits that arrive together are written in shared transactions; each is still its own job."""
    body = {"damper": {"preset": PRESET}, "motion": MOTION}
    with stack.client() as client, ThreadPoolExecutor(max_workers=24) as pool:
        answers = list(pool.map(lambda _: client.post("/v1/simulations", json=body), range(48)))
        assert [a.status_code for a in answers] == [202] * 48
        ids = {a.json()["id"] for a in answers}
        finished = [wait(client, job_id, 60)["status"] for job_id in ids]
    assert len(ids) == 48 and finished == ["succeeded"] * 48


@pytest.mark.parametrize(
    "motion",
    [
        {"kind": "sine", "amplitude_m": 0.05, "frequency_hz": 1.0, "steps_per_cycle": 100},
        {"kind": "history", "t_s": [0.0, 0.01, 0.02, 0.03], "x_m": [0.0, 0.01, -0.05, 0.0]},
    ],
)
def test_a_motion_beyond_half_the_stroke_is_refused_naming_the_field(stack, motion):
    with stack.client() as client:
        answer = client.post("/v1/simulations", json={"damper": {"preset": PRESET}, "motion": motion})
        sweep = client.post(
            "/v1/sweeps",
            json={"damper": {"preset": PRESET}, "motion": motion, "vary": {"settings.ls_compression_clicks": [0, 1]}},
        )
    assert answer.status_code == 422 and answer.json()["field"] == "motion.amplitude_m", answer.text
    assert "half the stroke" in answer.json()["detail"]
    assert sweep.status_code == 422


def test_nul_characters_in_ids_and_names_never_cause_a_server_error(stack):
    """PostgreSQL takes no NUL in text (the fuzzer found a 500 with one in a query id): such a
    request answers 422 there and stores nothing; SQLite compares and stores it like any text."""
    with stack.client() as client:
        answers = [
            client.get("/v1/correlations", params={"dyno_file_id": "ab\x00cd"}),
            client.get("/v1/jobs/ab%00cd"),
            client.post("/v1/simulations", json={"damper": {"id": "ab\u0000cd"}, "motion": MOTION}),
            client.post("/v1/dampers", json={"name": "front\u0000left", "parameters": preset_data(PRESET)}),
        ]
    for answer in answers:
        assert answer.status_code < 500, answer.text
        if answer.status_code == 422:
            assert answer.json()["type"].endswith("/unstorable-value") or answer.json()["type"].endswith(
                "/validation-error"
            ), answer.text
    if stack.env["DATABASE_URL"].startswith("postgresql"):
        assert [a.status_code for a in answers] == [422, 422, 422, 422]
        assert "NUL" in answers[0].json()["detail"]


def test_presets(stack):
    with stack.client() as client:
        names = [p["name"] for p in client.get("/v1/presets").json()]
        assert names == [
            "cane-creek-double-barrel",
            "cane-creek-double-barrel-monotube",
            "shim-stack-race-monotube",
            "twin-tube-base-valve-example",
        ]
        assert client.get(f"/v1/presets/{PRESET}").json() == load_preset(PRESET).model_dump(mode="json")
        missing = client.get("/v1/presets/nope")
    assert missing.status_code == 404 and "cane-creek-double-barrel" in missing.json()["detail"]


def test_simulation_of_a_preset_matches_the_physics_core(stack):
    with stack.client() as client:
        job_id = submit(
            client,
            "/v1/simulations",
            {"damper": {"preset": PRESET}, "motion": MOTION, "settings": {"hs_compression_turns": 3}},
        )
        job = wait(client, job_id)
        assert job["status"] == "succeeded" and job["progress"] == 1.0
        assert job["damper"] == {"id": None, "version": None, "preset": PRESET}
        result = client.get(job["links"]["result"]).json()
        as_csv = client.get(job["links"]["result"], headers={"Accept": "text/csv"})
        by_query = client.get(job["links"]["result"], params={"format": "csv"})
    local = simulate(load_preset(PRESET), AdjusterSettings(hs_compression_turns=3), SineMotion(**MOTION))
    np.testing.assert_allclose(result["arrays"]["force_n"], local.force_n, rtol=1e-12)
    assert result["summary"]["peak_compression_force_n"] == pytest.approx(local.summary["peak_compression_force_n"])
    assert result["provenance"]["inputs"]["settings"]["hs_compression_turns"] == 3
    assert as_csv.headers["content-type"].startswith("text/csv") and as_csv.text == by_query.text
    rows = [line for line in as_csv.text.splitlines() if not line.startswith("#")]
    table = list(csv.DictReader(io.StringIO("\n".join(rows))))
    assert len(table) == 200 and float(table[0]["force_n"]) == pytest.approx(local.force_n[0])


def test_damper_versions_and_results_name_the_version(stack):
    data = preset_data(PRESET)
    with stack.client() as client:
        created = client.post("/v1/dampers", json={"name": "front left", "parameters": data})
        assert created.status_code == 201, created.text
        damper = created.json()
        assert created.headers["location"] == f"/v1/dampers/{damper['id']}" and damper["version"] == 1
        stiffer = {
            **data,
            "valves": {
                **data["valves"],
                "compression": {**data["valves"]["compression"], "spring_stiffness_n_m": 40_000.0},
            },
        }
        updated = client.put(f"/v1/dampers/{damper['id']}", json={"parameters": stiffer}).json()
        assert updated["version"] == 2 and updated["latest_version"] == 2
        v1 = client.get(f"/v1/dampers/{damper['id']}", params={"version": 1}).json()
        assert v1["parameters"]["valves"]["compression"]["spring_stiffness_n_m"] == 20_000.0
        listed = client.get("/v1/dampers").json()["items"]
        assert damper["id"] in [d["id"] for d in listed]
        first = submit(client, "/v1/simulations", {"damper": {"id": damper["id"], "version": 1}, "motion": MOTION})
        latest = submit(client, "/v1/simulations", {"damper": {"id": damper["id"]}, "motion": MOTION})
        job1, job2 = wait(client, first), wait(client, latest)
        assert job1["damper"] == {"id": damper["id"], "version": 1, "preset": None}
        assert job2["damper"]["version"] == 2
        f1 = client.get(job1["links"]["result"]).json()["summary"]["peak_compression_force_n"]
        f2 = client.get(job2["links"]["result"]).json()["summary"]["peak_compression_force_n"]
        assert f2 > f1
        assert client.delete(f"/v1/dampers/{damper['id']}").status_code == 204
        assert client.get(f"/v1/dampers/{damper['id']}").status_code == 404
        assert client.get(job1["links"]["result"]).status_code == 200  # results outlive the damper


def test_a_saved_damper_says_where_each_value_comes_from(stack):
    data = preset_data(PRESET)
    measured = {**data, "provenance": {**data["provenance"], "piston_diameter_m": "measured: calipers, 25.01 mm"}}
    with stack.client() as client:
        saved = client.post("/v1/dampers", json={"name": "measured", "parameters": measured})
        assert saved.status_code == 201, saved.text
        kinds = saved.json()["provenance_by_kind"]
        assert kinds["measured"] == ["piston_diameter_m"] and "gas.length_m" in kinds["unrecorded"]
        assert "rod_diameter_m" in kinds["thesis"]
        untyped = {**data, "provenance": {**data["provenance"], "stroke_m": "from the forum"}}
        refused = client.post("/v1/dampers", json={"name": "untyped", "parameters": untyped})
        assert refused.status_code == 422
        assert refused.json()["field"] == "parameters.provenance.stroke_m"
        damper_id = saved.json()["id"]
        assert client.put(f"/v1/dampers/{damper_id}", json={"parameters": untyped}).status_code == 422
        assert client.get(f"/v1/dampers/{damper_id}").json()["latest_version"] == 1  # nothing half-written


def test_teams_see_only_their_own(stack):
    with stack.client("alpha") as alpha, stack.client("bravo") as bravo:
        damper = alpha.post("/v1/dampers", json={"name": "mine", "parameters": preset_data(PRESET)}).json()
        job_id = submit(alpha, "/v1/simulations", {"damper": {"preset": PRESET}, "motion": MOTION})
        wait(alpha, job_id)
        for path in (f"/v1/dampers/{damper['id']}", f"/v1/jobs/{job_id}", f"/v1/simulations/{job_id}/result"):
            assert bravo.get(path).status_code == 404, path
        assert bravo.delete(f"/v1/jobs/{job_id}").status_code == 404
        assert bravo.put(f"/v1/dampers/{damper['id']}", json={"name": "theirs"}).status_code == 404
        assert damper["id"] not in [d["id"] for d in bravo.get("/v1/dampers").json()["items"]]
        using = bravo.post("/v1/simulations", json={"damper": {"id": damper["id"]}, "motion": MOTION})
        assert using.status_code == 404


def test_sweep_fans_out_in_chunks_and_each_run_can_be_fetched(stack):
    vary = {"settings.hs_compression_turns": [0, 1, 2, 3, 4], "settings.ls_compression_clicks": [0, 12]}
    with stack.client() as client:
        job_id = submit(client, "/v1/sweeps", {"damper": {"preset": PRESET}, "motion": MOTION, "vary": vary})
        job = wait(client, job_id)
        assert job["status"] == "succeeded" and job["tasks"] == 3  # 10 configurations in chunks of 4
        table = client.get(f"/v1/sweeps/{job_id}/result").json()
        rows = table["rows"]
        assert [r["index"] for r in rows] == list(range(10))
        run = client.get(f"/v1/sweeps/{job_id}/runs/7/result").json()
        as_csv = client.get(f"/v1/sweeps/{job_id}/result", params={"format": "csv"}).text
    assert rows[7]["settings.hs_compression_turns"] == 3 and rows[7]["settings.ls_compression_clicks"] == 12
    local = simulate(
        load_preset(PRESET), AdjusterSettings(hs_compression_turns=3, ls_compression_clicks=12), SineMotion(**MOTION)
    )
    assert rows[7]["peak_compression_force_n"] == pytest.approx(local.summary["peak_compression_force_n"], rel=1e-12)
    np.testing.assert_allclose(run["arrays"]["force_n"], local.force_n, rtol=1e-12)
    assert as_csv.splitlines()[0].startswith("index,settings.hs_compression_turns,settings.ls_compression_clicks")
    assert len(as_csv.splitlines()) == 11


def test_cancel_a_queued_or_running_job(stack):
    big = {
        "settings.ls_compression_clicks": list(range(25)),
        "settings.ls_rebound_clicks": list(range(25)),
        "settings.hs_rebound_turns": [0, 1, 2, 3, 4],
    }
    with stack.client() as client:
        job_id = submit(client, "/v1/sweeps", {"damper": {"preset": PRESET}, "motion": MOTION, "vary": big})
        canceled = client.delete(f"/v1/jobs/{job_id}")
        assert canceled.status_code == 200 and canceled.json()["status"] == "canceled"
        again = client.delete(f"/v1/jobs/{job_id}")
        assert again.status_code == 409 and again.json()["job_status"] == "canceled"
        final = wait(client, job_id, 2)
        result = client.get(f"/v1/sweeps/{job_id}/result")
    assert final["status"] == "canceled" and final["finished_at"] is not None
    assert result.status_code == 409


def test_invalid_input_names_the_field(stack):
    with stack.client() as client:
        bad_motion = client.post(
            "/v1/simulations", json={"damper": {"preset": PRESET}, "motion": {**MOTION, "frequency_hz": -1}}
        )
        too_far = client.post(
            "/v1/simulations", json={"damper": {"preset": PRESET}, "motion": {**MOTION, "amplitude_m": 0.04}}
        )
        bad_click = client.post(
            "/v1/simulations",
            json={"damper": {"preset": PRESET}, "motion": MOTION, "settings": {"ls_rebound_clicks": 30}},
        )
        bad_path = client.post(
            "/v1/sweeps",
            json={
                "damper": {"preset": PRESET},
                "motion": MOTION,
                "vary": {"valves.compression.spring_stifness_n_m": [1.0]},
            },
        )
        two_refs = client.post("/v1/simulations", json={"damper": {"preset": PRESET, "id": "x"}, "motion": MOTION})
    assert bad_motion.status_code == 422
    assert bad_motion.json()["errors"][0]["loc"][:3] == ["body", "motion", "sine"]
    assert too_far.status_code == 422 and too_far.json()["field"] == "motion.amplitude_m"
    assert bad_click.status_code == 422 and bad_click.json()["field"] == "settings.ls_rebound_clicks"
    assert bad_path.status_code == 422 and "spring_stiffness_n_m" in bad_path.json()["detail"]
    assert two_refs.status_code == 422 and two_refs.headers["content-type"] == "application/problem+json"


def test_limits_answer_413_or_422_naming_the_limit(stack):
    with stack.client() as client:
        steps = client.post(
            "/v1/simulations", json={"damper": {"preset": PRESET}, "motion": {**MOTION, "steps_per_cycle": 60_000}}
        )
        configurations = client.post(
            "/v1/sweeps",
            json={
                "damper": {"preset": PRESET},
                "motion": MOTION,
                "vary": {
                    "settings.hs_compression_turns": list(np.linspace(0, 4, 300)),
                    "settings.hs_rebound_turns": list(np.linspace(0, 4, 300)),
                },
            },
        )
        body = client.post(
            "/v1/simulations", content=b"{" + b" " * 2_100_000 + b"}", headers={"content-type": "application/json"}
        )
    assert steps.status_code == 422 and steps.json()["limit"] == "MAX_STEPS_PER_SOLVE"
    assert configurations.status_code == 422 and configurations.json()["limit"] == "MAX_SWEEP_CONFIGURATIONS"
    assert body.status_code == 413 and body.json()["limit"] == "MAX_BODY_BYTES"


def test_result_of_an_unfinished_or_unknown_job(stack):
    with stack.client() as client:
        assert client.get("/v1/simulations/nope/result").status_code == 404
        job_id = submit(
            client,
            "/v1/sweeps",
            {
                "damper": {"preset": PRESET},
                "motion": MOTION,
                "vary": {"settings.ls_compression_clicks": list(range(25))},
            },
        )
        wait(client, job_id)
        assert client.get(f"/v1/simulations/{job_id}/result").status_code == 404  # a sweep, not a simulation


def test_sweep_with_an_empty_value_list_is_refused(stack):
    """Guards the fuzzer's find: an empty list of values in `vary` answered 500 instead of 422."""
    with stack.client() as client:
        response = client.post(
            "/v1/sweeps",
            json={"damper": {"preset": PRESET}, "motion": MOTION, "vary": {"settings.hs_compression_turns": []}},
        )
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"][:2] == ["body", "vary"]


def test_a_solve_that_does_not_converge_fails_its_job_with_step_and_residual(stack):
    """A tolerance below floating-point reach with 5 iterations cannot be met: the job must end
    failed, naming the time step, the residual and the tolerance, and keep no result."""
    demanding = {"max_iterations": 5, "residual_tolerance": 1e-16, "step_tolerance": 1e-16}
    with stack.client() as client:
        job_id = submit(
            client, "/v1/simulations", {"damper": {"preset": PRESET}, "motion": MOTION, "solver": demanding}
        )
        job = wait(client, job_id)
        result = client.get(f"/v1/simulations/{job_id}/result")
    assert job["status"] == "failed"
    error = job["error"]
    assert error["type"].endswith("/not-converged") and error["status"] == 422
    assert error["step"] >= 0 and error["time_s"] >= 0.0 and error["iterations"] == 5
    assert abs(error["residual_m3_s"]) > error["tolerance_m3_s"] > 0
    assert f"step {error['step']}" in error["detail"]
    assert result.status_code == 409


def test_cancels_racing_the_workers_never_fail(stack):
    """Guards a PostgreSQL deadlock CI found: a cancel locked the job then its tasks while a worker
    finishing a task locked the task then the job. Both now take the job's lock first."""
    vary = {"settings.ls_compression_clicks": list(range(25)), "settings.hs_compression_turns": [0, 1, 2, 3, 4]}
    with stack.client() as client:
        for _ in range(6):
            job_id = submit(client, "/v1/sweeps", {"damper": {"preset": PRESET}, "motion": MOTION, "vary": vary})
            client.get(f"/v1/jobs/{job_id}", params={"wait": 0.05})
            response = client.delete(f"/v1/jobs/{job_id}")
            assert response.status_code in (200, 409), response.text
            assert wait(client, job_id, 30)["status"] in ("canceled", "succeeded")


def test_smooth_friction_runs_through_the_api_and_an_unknown_law_names_the_field(stack):
    """effects.friction reaches the worker's solve; the damper's law fields take overrides."""
    body = {
        "damper": {"preset": PRESET},
        "motion": MOTION,
        "effects": {"friction": "smooth"},
        "overrides": {"friction_velocity_m_s": 0.01},
    }
    with stack.client() as client:
        job_id = submit(client, "/v1/simulations", body)
        assert wait(client, job_id)["status"] == "succeeded"
        result = client.get(f"/v1/simulations/{job_id}/result").json()
        bad = client.post("/v1/simulations", json={**body, "effects": {"friction": "lugre"}})
    damper = load_preset(PRESET).model_copy(update={"friction_velocity_m_s": 0.01})
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=200)
    expected = simulate(damper, motion=motion, effects=Effects(friction="smooth"))
    np.testing.assert_allclose(result["arrays"]["force_n"], expected.force_n, rtol=1e-12)
    coulomb = simulate(damper, motion=motion)
    assert not np.allclose(result["arrays"]["force_n"], coulomb.force_n, rtol=0.0, atol=1.0)
    assert bad.status_code == 422 and bad.headers["content-type"] == "application/problem+json"
    assert bad.json()["errors"][0]["loc"][-2:] == ["effects", "friction"], bad.text


def test_compressibility_and_vapour_run_through_the_api_with_the_new_fields(stack):
    """effects.compressibility and effects.cavitation reach the worker's solve, the fluid's bulk
    modulus takes an override by its dotted path, and the new per-step arrays come back; a twin
    tube with compressibility and passage inertia runs too, and vapour with a cracking refill check
    valve is refused naming the effect (docs/physics.md 12.8-12.9)."""
    monotube = "cane-creek-double-barrel-monotube"
    body = {
        "damper": {"preset": monotube},
        "motion": MOTION,
        "effects": {"compressibility": True, "cavitation": "vapour"},
        "overrides": {"fluid.bulk_modulus_pa": 0.8e9},
    }
    with stack.client() as client:
        job_id = submit(client, "/v1/simulations", body)
        assert wait(client, job_id)["status"] == "succeeded"
        result = client.get(f"/v1/simulations/{job_id}/result").json()
        twin_body = {**body, "damper": {"preset": PRESET}, "effects": {"compressibility": True}, "overrides": {}}
        twin_id = submit(client, "/v1/simulations", twin_body)
        assert wait(client, twin_id)["status"] == "succeeded"
        twin_result = client.get(f"/v1/simulations/{twin_id}/result").json()
        check = {"cracking_pressure_pa": 0.3e5, "flow_area_m2": 5e-5, "discharge_coefficient": 0.7}
        refused = client.post(
            "/v1/simulations",
            json={**body, "damper": {"preset": PRESET}, "overrides": {"valves.rebound.refill_check_valve": check}},
        )
    fluid = load_preset(monotube).fluid.model_copy(update={"bulk_modulus_pa": 0.8e9})
    damper = load_preset(monotube).model_copy(update={"fluid": fluid})
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=200)
    expected = simulate(damper, motion=motion, effects=Effects(compressibility=True, cavitation="vapour"))
    for key in ("force_n", "bulk_modulus_pa", "vapour_volume_m3", "volume_rebound_m3"):
        np.testing.assert_allclose(result["arrays"][key], expected.arrays[key], rtol=1e-12, err_msg=key)
    assert result["summary"]["pressure_lag_s"] == pytest.approx(expected.summary["pressure_lag_s"], rel=1e-12)
    twin = simulate(load_preset(PRESET), motion=motion, effects=Effects(compressibility=True))
    for key in ("force_n", "q_other_circuit_m3_s", "p_rebound_pa"):
        np.testing.assert_allclose(twin_result["arrays"][key], twin.arrays[key], rtol=1e-12, err_msg=key)
    assert refused.status_code == 422 and refused.json()["field"] == "effects.cavitation", refused.text


def test_a_temperature_series_runs_through_the_api_and_bad_ones_answer_422(stack):
    """A series of one temperature a step reaches the worker's solve and comes back as the run's
    temperature_k; a series of the wrong length, an entry out of range, or one beyond the window
    budget answers 422 at submit, naming the field (an inline damper takes the packing check)."""
    ramp = np.linspace(283.15, 333.15, 200).tolist()
    body = {"damper": {"preset": PRESET}, "motion": MOTION, "effects": {"temperature": True, "temperature_k": ramp}}
    inline = {**body, "damper": {"parameters": preset_data(PRESET)}}
    noisy = (313.15 + np.random.default_rng(3).normal(0.0, 2.0, 5000)).tolist()
    too_noisy = {
        **inline,
        "motion": {**MOTION, "steps_per_cycle": 5000},
        "effects": {"temperature": True, "temperature_k": noisy},
    }
    with stack.client() as client:
        job_id = submit(client, "/v1/simulations", inline)
        assert wait(client, job_id)["status"] == "succeeded"
        result = client.get(f"/v1/simulations/{job_id}/result").json()
        short = client.post(
            "/v1/simulations", json={**body, "effects": {"temperature": True, "temperature_k": ramp[1:]}}
        )
        cold = client.post(
            "/v1/simulations", json={**body, "effects": {"temperature": True, "temperature_k": [*ramp[:-1], 60.0]}}
        )
        budget = client.post("/v1/simulations", json=too_noisy)
    expected = simulate(
        load_preset(PRESET), motion=SineMotion(**MOTION), effects=Effects(temperature=True, temperature_k=ramp)
    )
    np.testing.assert_allclose(result["arrays"]["force_n"], expected.force_n, rtol=1e-12)
    np.testing.assert_allclose(result["arrays"]["temperature_k"], expected.temperature_k, rtol=1e-12)
    assert short.status_code == 422 and "per time step" in short.text, short.text
    assert cold.status_code == 422 and "entry 199" in cold.text, cold.text
    assert budget.status_code == 422 and "MAX_TEMPERATURE_WINDOWS" in budget.text, budget.text
