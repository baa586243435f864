"""A force-velocity table through the service: upload a two-setting table (the model's points of
the preset at two adjuster settings, tests/dyno/table_samples.py), correlate one named setting on
a real worker, read its result, report and list entry; the requests a table cannot answer are
refused 422 naming the field."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.schemas.results import TableCorrelationResultOut

from .test_api import wait
from .test_dyno_api import slider_crank_log, upload

PRESET = "cane-creek-double-barrel"
TABLES = Path(__file__).resolve().parents[1] / "data" / "dyno" / "tables"
MANIFEST = json.loads((TABLES / "manifest.json").read_text(encoding="utf-8"))
NAME = "settings_clicks_lbf.csv"


def _correlate(client, file_id: str, **fields):
    return client.post("/v1/correlations", json={"dyno_file_id": file_id, "damper": {"preset": PRESET}, **fields})


def test_a_two_setting_table_correlates_the_named_setting(stack):
    entry = MANIFEST["samples"][NAME]
    with stack.client("tables-a") as client:
        created = upload(client, NAME, (TABLES / NAME).read_bytes())
        assert created.status_code == 201, created.text
        body = created.json()
        assert body["kind"] == "peak_velocity" and body["detected"]["table"]["shape"] == "compression_rebound"
        labels = [s["label"] for s in body["detected"]["table"]["settings"]]
        assert labels == ["12 clicks", "4 clicks"]
        unnamed = _correlate(client, body["id"])
        assert unnamed.status_code == 422
        assert unnamed.json()["column"] == "table_setting" and "'12 clicks', '4 clicks'" in unnamed.json()["detail"]
        unknown = _correlate(client, body["id"], table_setting="8 clicks")
        assert unknown.status_code == 422 and "no setting '8 clicks'" in unknown.json()["detail"]
        segment = _correlate(client, body["id"], table_setting="4 clicks", segment=0)
        assert segment.status_code == 422 and segment.json()["column"] == "segment"
        too_far = _correlate(client, body["id"], table_setting="4 clicks", table_amplitude_m=0.05)
        assert too_far.status_code == 422 and too_far.json()["field"] == "table_amplitude_m"

        job = _correlate(
            client,
            body["id"],
            table_setting="4 clicks",
            settings=entry["settings"]["4 clicks"],
            table_amplitude_m=MANIFEST["amplitude_m"],
        )
        assert job.status_code == 202, job.text
        done = wait(client, job.json()["id"], 60)
        assert done["status"] == "succeeded", done
        result = client.get(f"/v1/correlations/{done['id']}").json()
        report = client.get(f"/v1/correlations/{done['id']}/report")
        figure = client.get(f"/v1/correlations/{done['id']}/figures/cvp.png")
        listed = client.get("/v1/correlations", params={"dyno_file_id": body["id"]}).json()["items"]
    assert result["kind"] == "table" and result["table_setting"] == "4 clicks"
    TableCorrelationResultOut.model_validate(result)  # the answer is what the OpenAPI document says
    assert result["overall"]["n"] == 16
    assert result["overall"]["max_error_n"] <= entry["force_resolution_n"] * (1 + 1e-9)
    assert len(result["points"]["compression"]) == 8 and result["points"]["rebound"][0]["model_force_n"] < 0
    assert "net of the static" in result["static_force_note"]
    assert report.status_code == 200 and "<img" not in report.text and "4 clicks" in report.text
    assert figure.status_code == 404 and "no time series" in figure.json()["detail"]
    assert listed[0]["rmse_n"] == pytest.approx(result["overall"]["rmse_n"])


def test_table_fields_on_a_time_series_are_refused_and_calibration_still_takes_none(stack):
    from app.physics import AdjusterSettings, preset_data

    with stack.client("tables-b") as client:
        series = upload(client, "ccdb.csv", slider_crank_log(preset_data(PRESET), AdjusterSettings(), 0.8, cycles=4))
        table = upload(client, "cr_si.csv", (TABLES / "cr_si.csv").read_bytes())
        assert series.status_code == 201 and table.status_code == 201, (series.text, table.text)
        wrong = _correlate(client, series.json()["id"], table_setting="cr_si")
        calibration = client.post(
            "/v1/calibrations",
            json={
                "damper": {"preset": PRESET},
                "cases": [{"dyno_file_id": table.json()["id"]}],
                "parameters": {"gas.charge_pressure_pa_gauge": {"lower": 3e5, "upper": 6e5}},
            },
        )
    assert wrong.status_code == 422 and wrong.json()["column"] == "table_setting"
    assert calibration.status_code == 422 and "no motion to simulate" in calibration.json()["detail"]
