"""Target-curve design through the service: the full click grid fans out over the workers and
finds the setting whose own curve was the target; the chosen candidate becomes a damper version."""

from __future__ import annotations

import pytest

from app.physics import AdjusterSettings, load_preset, preset_data
from tests.design.test_design import target_of

from .test_api import wait

PRESET = "cane-creek-double-barrel"


def test_design_recovers_a_known_setting_and_saves_it(stack):
    known = AdjusterSettings(ls_compression_clicks=9, hs_compression_turns=1, ls_rebound_clicks=20, hs_rebound_turns=3)
    target = target_of(load_preset(PRESET), known)
    with stack.client("design") as client:
        damper = client.post("/v1/dampers", json={"name": "to design", "parameters": preset_data(PRESET)}).json()
        job = client.post(
            "/v1/designs",
            json={
                "damper": {"id": damper["id"]},
                "target": target.model_dump(),
                "effects": {"inertia": False},
                "top": 5,
            },
        )
        assert job.status_code == 202, job.text
        done = wait(client, job.json()["id"], 120)
        assert done["status"] == "succeeded", done
        assert done["tasks"] >= 2  # 15,625 combinations in chunks over the workers
        design = client.get(f"/v1/designs/{done['id']}").json()
        first = design["candidates"][0]
        saved = client.post(f"/v1/designs/{done['id']}/candidates/1/save")
    assert saved.status_code == 201 and saved.headers["location"] == f"/v1/dampers/{saved.json()['id']}"
    assert [c["rank"] for c in design["candidates"]] == [1, 2, 3, 4, 5]
    assert first["overrides"] == {
        "settings.ls_compression_clicks": 9,
        "settings.hs_compression_turns": 1.0,
        "settings.ls_rebound_clicks": 20,
        "settings.hs_rebound_turns": 3.0,
    }
    assert first["rms_error_n"] < 1e-6 and len(first["points"]) == 10
    assert all(abs(p["error_n"]) < 1e-6 for p in first["points"])
    assert len(first["curve"]["velocity_m_s"]) == len(first["curve"]["compression_force_n"])
    assert saved.status_code == 201 and saved.json()["version"] == 2
    assert "ls_compression_clicks=9" in saved.json()["parameters"]["provenance"][f"design.{done['id']}"]


def test_design_of_valving_within_bounds(stack):
    data = preset_data(PRESET)
    target = target_of(load_preset(PRESET), AdjusterSettings())
    bounds = {"valves.compression.pressure_area_m2": {"lower": 5e-5, "upper": 3e-4}}
    with stack.client("design") as client:
        job = client.post(
            "/v1/designs",
            json={
                "damper": {"parameters": data},
                "target": target.model_dump(),
                "adjusters": None,
                "valving": bounds,
                "effects": {"inertia": False},
            },
        )
        assert job.status_code == 202, job.text
        done = wait(client, job.json()["id"], 60)
        design = client.get(f"/v1/designs/{done['id']}").json()
        refused = client.post(f"/v1/designs/{done['id']}/candidates/1/save")
    best = design["candidates"][0]
    assert best["kind"] == "valving"
    assert best["overrides"]["valves.compression.pressure_area_m2"] == pytest.approx(
        data["valves"]["compression"]["pressure_area_m2"], rel=1e-4
    )
    assert refused.status_code == 409  # an inline damper has no versions to add to


def test_design_and_calibration_refuse_unknown_or_inverted_bounds(stack):
    target = target_of(load_preset(PRESET), AdjusterSettings())
    with stack.client("design") as client:
        unknown = client.post(
            "/v1/designs",
            json={
                "damper": {"preset": PRESET},
                "target": target.model_dump(),
                "valving": {"valves.compression.spring_stifness_n_m": {"lower": 1.0, "upper": 2.0}},
            },
        )
        inverted = client.post(
            "/v1/calibrations",
            json={
                "damper": {"preset": PRESET},
                "cases": [{"dyno_file_id": "nope"}],
                "parameters": {"friction_compression_n": {"lower": 50.0, "upper": 10.0}},
            },
        )
    assert unknown.status_code == 422 and unknown.json()["field"] == "valving.valves.compression.spring_stifness_n_m"
    assert inverted.status_code == 422 and inverted.json()["field"] == "parameters.friction_compression_n"
