"""Test series through the service (issue 12, item 5): three uploaded logs of the model as rigs
write them (a sine run with position and force positive in compression, one with both written the
other way from a far datum, a slider-crank run in absolute millimetres), made into a series, read,
correlated with the model at the logs' setting and at another, the report fetched; and the
requests a series refuses, each naming the run."""

from __future__ import annotations

import io
import math
import re
from pathlib import Path

import numpy as np
import pytest

from app.dyno.series import MAX_RUNS
from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset, preset_data
from app.physics.diagrams import peak_velocity_diagram

from ..dyno import cycle_samples, direction_samples
from .test_api import wait
from .test_dyno_api import slider_crank_log, upload

PRESET = "cane-creek-double-barrel"
DATA = Path(__file__).resolve().parents[1] / "data" / "dyno"
NET_TOLERANCE_N = 8.0
"""A run's net point against the model [N]: the log's static-force estimate splits the preset's
unequal friction evenly (about 4 N), plus the noise of four to ten cycles of the written log."""
OTHER = {"hs_compression_turns": 1.0, "hs_rebound_turns": 1.0}  # a turn from the logs' 2 turns


def _random_log() -> bytes:
    """A random-road log of the model: no steady cycles, so no run."""
    t, x, v, a = cycle_samples.random_motion("random_road", 500.0, duration_s=8.0)
    force = cycle_samples.model_force(t, x, v, a)
    out = io.StringIO()
    out.write("Time [s],Position [mm],Force [N]\n")
    np.savetxt(out, np.column_stack([t, x * 1e3, force]), delimiter=",", fmt="%.5f")
    return out.getvalue().encode()


def _uploaded(client, tag: str) -> list[str]:
    files = [
        (f"sine_1hz_{tag}.csv", direction_samples.sample(1.0, seed=31).text.encode()),
        (
            f"sine_2p5hz_inverted_{tag}.csv",
            direction_samples.sample(2.5, "extension", "extension", seed=32).text.encode(),
        ),
        (f"crank_3hz_{tag}.csv", slider_crank_log(preset_data(PRESET), AdjusterSettings(), 3.0, seed=33)),
    ]
    ids = []
    for name, content in files:
        created = upload(client, name, content)
        assert created.status_code == 201, created.text
        ids.append(created.json()["id"])
    return ids


def _model_net_n(speed_m_s: float, amplitude_m: float) -> tuple[float, float]:
    pvp = peak_velocity_diagram(
        load_preset(PRESET),
        AdjusterSettings(),
        PeakVelocitySeries(
            amplitudes_m=[amplitude_m], frequencies_hz=[speed_m_s / (2 * math.pi * amplitude_m)], cycles=2
        ),
    )
    return float(pvp.compression_force_n[0]), float(pvp.rebound_force_n[0])


def test_a_series_of_three_files_is_made_read_correlated_and_reported(stack):
    with stack.client("series-a") as client:
        ids = _uploaded(client, "a")
        made = client.post(
            "/v1/test-series",
            json={
                "name": "CCDB mid clicks",
                "runs": [{"dyno_file_id": i} for i in ids[:2]] + [{"dyno_file_id": ids[2], "segment": 0}],
            },
        )
        assert made.status_code == 201, made.text
        series = made.json()
        assert made.headers["location"] == f"/v1/test-series/{series['id']}"
        read = client.get(f"/v1/test-series/{series['id']}").json()
        listed = client.get("/v1/test-series").json()["items"]
        same = client.post(
            f"/v1/test-series/{series['id']}/correlations",
            json={"damper": {"preset": PRESET}, "effects": {"inertia": False}},
        )
        other = client.post(
            f"/v1/test-series/{series['id']}/correlations",
            json={"damper": {"preset": PRESET}, "effects": {"inertia": False}, "settings": OTHER},
        )
        assert same.status_code == 202, same.text
        assert same.json()["kind"] == "series_correlation"
        done = [wait(client, job.json()["id"], 90) for job in (same, other)]
        assert [d["status"] for d in done] == ["succeeded", "succeeded"], done
        assert done[0]["links"]["result"] == f"/v1/correlations/{done[0]['id']}"
        close = client.get(f"/v1/correlations/{done[0]['id']}").json()
        far = client.get(f"/v1/correlations/{done[1]['id']}").json()
        report = client.get(f"/v1/correlations/{done[0]['id']}/report")
        png = client.get(f"/v1/correlations/{done[0]['id']}/figures/series_pvp.png")
        svg = client.get(f"/v1/correlations/{done[0]['id']}/figures/series_pvp.svg")
        no_cvp = client.get(f"/v1/correlations/{done[0]['id']}/figures/cvp.png")
        with_correlations = client.get(f"/v1/test-series/{series['id']}").json()
        by_series = client.get("/v1/correlations", params={"test_series_id": series["id"]}).json()["items"]
        assert client.delete(f"/v1/test-series/{series['id']}").status_code == 204
        gone = client.get(f"/v1/test-series/{series['id']}")
        kept = client.get(f"/v1/correlations/{done[0]['id']}")
    runs = series["runs"]
    assert [r["run"] for r in runs] == [
        "sine_1hz_a.csv#segment 0",
        "sine_2p5hz_inverted_a.csv#segment 0",
        "crank_3hz_a.csv#segment 0",
    ]
    assert read == series | {"correlations": []}
    assert [s["id"] for s in listed] == [series["id"]] and listed[0]["run_count"] == 3
    assert [r["frequency_hz"] for r in runs] == pytest.approx([1.0, 2.5, 3.0], rel=2e-3)
    assert [r["amplitude_m"] for r in runs] == pytest.approx([0.013] * 3, rel=5e-3)
    for r in runs:  # the inverted file reads as the others: compression positive
        model_c, _ = _model_net_n(r["compression_peak_speed_m_s"], r["amplitude_m"])
        _, model_r = _model_net_n(r["rebound_peak_speed_m_s"], r["amplitude_m"])
        assert r["compression_force_net_n"] == pytest.approx(model_c, abs=NET_TOLERANCE_N), r
        assert r["rebound_force_net_n"] == pytest.approx(model_r, abs=NET_TOLERANCE_N), r
        assert r["static_force_from"] == "file"
    assert close["kind"] == "points" and close["overall"]["n"] == 6
    assert close["overall"]["rmse_n"] < NET_TOLERANCE_N
    assert far["overall"]["rmse_n"] > 3 * close["overall"]["rmse_n"]
    assert close["provenance"]["test_series_id"] == series["id"]
    assert [r["dyno_file_id"] for r in close["provenance"]["runs"]] == ids
    assert {p["run"] for p in close["points"]["compression"]} == {r["run"] for r in runs}
    assert report.status_code == 200 and report.headers["content-type"].startswith("text/html")
    assert len(re.findall(r"<img src=\"data:image/png;base64,", report.text)) == 1
    assert report.text.count('<tr class="point">') == 6 and "crank_3hz_a.csv#segment 0" in report.text
    assert png.content.startswith(b"\x89PNG") and b"<svg" in svg.content
    assert no_cvp.status_code == 404
    assert with_correlations["correlations"] == [d["id"] for d in done]
    # the team's list of correlations holds the series' too, found again by the series' id
    assert [(c["id"], c["kind"], c["dyno_file_id"], c["test_series_id"]) for c in by_series] == [
        (d["id"], "series_correlation", None, series["id"]) for d in done
    ]
    assert by_series[0]["rmse_n"] == pytest.approx(close["overall"]["rmse_n"])
    assert gone.status_code == 404 and kept.status_code == 200


def test_a_series_that_cannot_be_made_answers_naming_the_run(stack):
    with stack.client("series-b") as client:
        ids = _uploaded(client, "b")
        table = upload(client, "pvp_table.csv", (DATA / "peak_velocity_si.csv").read_bytes()).json()["id"]
        random = upload(client, "random_road.csv", _random_log())
        assert random.status_code == 201, random.text
        assert random.json()["characterisation"]["kind"] == "random"

        def make(runs):
            return client.post("/v1/test-series", json={"name": "bad", "runs": runs})

        unknown = make([{"dyno_file_id": ids[0]}, {"dyno_file_id": "nope"}])
        as_table = make([{"dyno_file_id": ids[0]}, {"dyno_file_id": table}])
        as_random = make([{"dyno_file_id": ids[0]}, {"dyno_file_id": random.json()["id"]}])
        twice = make([{"dyno_file_id": ids[0]}, {"dyno_file_id": ids[1]}, {"dyno_file_id": ids[0], "segment": 0}])
        one = make([{"dyno_file_id": ids[0]}])
        beyond = make([{"dyno_file_id": ids[0]}, {"dyno_file_id": ids[1], "segment": 3}])
        too_many = make([{"dyno_file_id": ids[0], "segment": k} for k in range(MAX_RUNS + 1)])
        no_series = client.post("/v1/test-series/nope/correlations", json={"damper": {"preset": PRESET}})
        listed = client.get("/v1/test-series").json()["items"]
    assert unknown.status_code == 404 and unknown.json()["field"] == "runs[1].dyno_file_id"
    for response, field, words in (
        (as_table, "runs[1]", "peak-velocity table"),
        (as_random, "runs[1]", "random"),
        (twice, "runs[2]", "runs[0] again"),
        (one, "runs", "at least 2 runs"),
        (beyond, "runs[1].segment", "segments 0 to 0"),
    ):
        body = response.json()
        assert response.status_code == 422, body
        assert body["type"].endswith("/invalid-test-series") and body["field"] == field, body
        assert words in body["detail"], body
    assert too_many.status_code == 422 and too_many.json()["errors"][0]["loc"] == ["body", "runs"]
    assert no_series.status_code == 404
    assert listed == []


def test_a_series_correlation_beyond_max_steps_per_solve_is_refused_before_it_is_queued():
    """The model solves one two-cycle sine test of 400 steps a cycle per distinct (speed, amplitude)
    of the points: three runs, each with its own compression and rebound speed, are six tests."""
    from app.core.config import Settings
    from app.dyno.series import points_from_dict
    from app.services.problems import LimitExceeded
    from app.services.series import _check_steps

    row = {"amplitude_m": 0.013, "static_force_n": 150.0, "compression_force_net_n": 300.0}
    rows = [
        {
            **row,
            "run": f"r{k}",
            "compression_peak_speed_m_s": v,
            "rebound_peak_speed_m_s": v + 0.001,
            "rebound_force_net_n": -200.0,
        }
        for k, v in enumerate((0.1, 0.2, 0.3))
    ]
    points = points_from_dict({"static_force_n": 150.0, "runs": rows}, "s")
    _check_steps(Settings(max_steps_per_solve=6 * 800), points)
    with pytest.raises(LimitExceeded) as raised:
        _check_steps(Settings(max_steps_per_solve=6 * 800 - 1), points)
    assert raised.value.extra == {"limit": "MAX_STEPS_PER_SOLVE", "value": 4800}
