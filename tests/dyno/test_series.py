"""A test series' peak-velocity diagram (app.dyno.series, thesis section 2.3) on logs of the model.

Each run is a log a rig would write of the thesis damper (preset ``cane-creek-double-barrel``, its
gas force in the force): sine or slider-crank motion ramped up from rest, eight steady cycles,
ramped down; white noise on force (1.5 N) and position (5 um); position quantised to a 10 um
encoder step, force to 0.5 N; 1 kHz. The expected point of a run is the model's own sine test at
the run's commanded amplitude and at the commanded motion's peak speed, which the characterisation
never sees.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from app.dyno.characterise import Characterisation, characterise
from app.dyno.figures import render_series_figure
from app.dyno.pvp_points import correlate_points
from app.dyno.report import render_series_report
from app.dyno.series import MAX_RUNS, Run, SeriesError, points_from_dict, series_pvp
from app.physics import AdjusterSettings, PeakVelocitySeries
from app.physics.diagrams import peak_velocity_diagram
from app.physics.packing import static_force_n

from . import cycle_samples as cs

RATE_HZ = 1000.0
FORCE_NOISE_N = 1.5
POSITION_NOISE_M = 5e-6
TESTS = (  # (frequency [Hz], amplitude [m], slider-crank)
    (0.8, 0.010, False),
    (2.0, 0.010, False),
    (4.0, 0.010, True),
    (0.6, 0.020, False),
    (1.5, 0.020, True),
    (3.0, 0.020, False),
)
NET_TOLERANCE_N = 6.0
"""Net point against the model [N]: the log's static-force estimate splits the preset's unequal
friction (38 N compression, 30 N rebound at the fit's speed) evenly, a 4 N offset, plus noise."""
SHAPE_TOLERANCE = 0.01
"""The same point with the model's true static force taken off, relative [-]: what remains is the
peak-speed and force reading of the noisy, quantised log over eight cycles."""


def _log(frequency_hz: float, amplitude_m: float, crank: bool, seed: int):
    run = cs.Run(frequency_hz, amplitude_m, 8, crank=crank)
    t, x, v, a = cs.periodic_motion((run,), RATE_HZ)
    rng = np.random.default_rng(seed)
    force = cs.model_force(t, x, v, a) + rng.normal(0.0, FORCE_NOISE_N, t.size)
    log = cs.record(t, x + rng.normal(0.0, POSITION_NOISE_M, t.size), force, 1e-5, 0.5)
    return log, float(np.max(v)), float(-np.min(v))


@cache
def _characterised(k: int) -> tuple[Characterisation, float, float]:
    log, vc, vr = _log(*TESTS[k], seed=k)
    return characterise(log), vc, vr


def _runs(indices: range | None = None, stored: bool = True) -> list[Run]:
    runs = []
    for k in range(len(TESTS)) if indices is None else indices:
        ch = _characterised(k)[0]
        runs.append(Run(f"run{k}.csv#segment 0", ch.to_dict() if stored else ch, 0, file_id=f"file{k}"))
    return runs


def _model_net_n(settings: AdjusterSettings, speed_m_s: float, amplitude_m: float) -> tuple[float, float]:
    pvp = peak_velocity_diagram(
        cs.damper(),
        settings,
        PeakVelocitySeries(
            amplitudes_m=[amplitude_m], frequencies_hz=[speed_m_s / (2 * math.pi * amplitude_m)], cycles=2
        ),
    )
    return float(pvp.compression_force_n[0]), float(pvp.rebound_force_n[0])


def test_each_run_gives_the_models_force_at_its_peak_velocity():
    pvp = series_pvp(_runs(), "ccdb mid")
    true_static = static_force_n(cs.damper())
    for k, row in enumerate(pvp.table):
        _, vc, vr = _characterised(k)
        frequency_hz, amplitude_m, _ = TESTS[k]
        assert row["frequency_hz"] == pytest.approx(frequency_hz, rel=2e-3)
        assert row["amplitude_m"] == pytest.approx(amplitude_m, rel=5e-3)
        assert row["compression_peak_speed_m_s"] == pytest.approx(vc, rel=0.01)
        assert row["rebound_peak_speed_m_s"] == pytest.approx(vr, rel=0.01)
        model_c, _ = _model_net_n(AdjusterSettings(), vc, amplitude_m)
        _, model_r = _model_net_n(AdjusterSettings(), vr, amplitude_m)
        assert row["compression_force_net_n"] == pytest.approx(model_c, abs=NET_TOLERANCE_N)
        assert row["rebound_force_net_n"] == pytest.approx(model_r, abs=NET_TOLERANCE_N)
        offset = row["static_force_n"] - true_static  # the static-force estimate's error, the same both ways
        assert row["compression_force_net_n"] + offset == pytest.approx(model_c, rel=SHAPE_TOLERANCE)
        assert row["rebound_force_net_n"] + offset == pytest.approx(model_r, rel=SHAPE_TOLERANCE)
    # a PVP rises with speed in both directions (one line, no hysteresis)
    order = np.argsort(pvp.points.compression_velocity_m_s)
    assert np.all(np.diff(pvp.points.compression_force_n[order]) > 0)
    order = np.argsort(pvp.points.rebound_velocity_m_s)
    assert np.all(np.diff(pvp.points.rebound_force_n[order]) < 0)


def test_the_object_and_its_stored_dict_give_the_same_points_and_the_stored_table_gives_them_back():
    from_dicts = series_pvp(_runs(range(3)), "s")
    from_objects = series_pvp(_runs(range(3), stored=False), "s")
    assert from_dicts.table == from_objects.table
    again = points_from_dict(from_dicts.to_dict(), "s")
    for name in ("compression_velocity_m_s", "compression_force_n", "rebound_force_n", "rebound_amplitude_m"):
        assert getattr(again, name).tolist() == pytest.approx(getattr(from_dicts.points, name).tolist(), rel=1e-12)
    assert again.static_force_n == from_dicts.points.static_force_n


def test_a_correlation_at_the_logs_setting_is_close_and_at_another_setting_it_is_not():
    pvp = series_pvp(_runs(), "ccdb mid")
    same = correlate_points(cs.damper(), AdjusterSettings(), pvp.points)
    other = correlate_points(cs.damper(), AdjusterSettings(hs_compression_turns=1.0, hs_rebound_turns=1.0), pvp.points)
    assert same.summary["overall"]["n"] == 2 * len(TESTS)
    assert same.summary["overall"]["rmse_n"] < NET_TOLERANCE_N
    assert other.summary["overall"]["rmse_n"] > 3 * same.summary["overall"]["rmse_n"]
    assert [p["run"] for p in same.points["rebound"]] == [row["run"] for row in pvp.table]


def test_two_segments_of_one_multi_speed_file_are_two_runs():
    log = cs.periodic_log((cs.Run(1.0, 0.012, 8), cs.Run(3.0, 0.012, 8)), RATE_HZ, 1e-5)
    ch = characterise(log).to_dict()
    assert len(ch["segments"]) == 2
    pvp = series_pvp([Run("multi.csv#segment 0", ch, 0, "f"), Run("multi.csv#segment 1", ch, 1, "f")])
    assert [row["frequency_hz"] for row in pvp.table] == pytest.approx([1.0, 3.0], rel=2e-3)
    assert {row["static_force_n"] for row in pvp.table} == {ch["static_friction"]["static_force_n"]}


def _stored(static_n: float | None, speed_m_s: float = 0.2, kind: str = "periodic", segments: int = 1) -> dict:
    segment = {
        "frequency_hz": speed_m_s / (2 * math.pi * 0.013),
        "stroke_m": 0.026,
        "cycle_count": 8,
        "peak_compression_velocity_m_s": speed_m_s,
        "peak_rebound_velocity_m_s": -speed_m_s,
        "force_at_peak_compression_velocity_n": 500.0 + (static_n or 0.0),
        "force_at_peak_rebound_velocity_n": -400.0 + (static_n or 0.0),
    }
    return {
        "kind": kind,
        "static_friction": None if static_n is None else {"static_force_n": static_n},
        "segments": [segment] * segments,
    }


def test_a_file_without_a_static_force_takes_the_series_median_with_a_warning():
    runs = [
        Run("a", _stored(150.0, 0.1), 0, "a"),
        Run("b", _stored(None, 0.2), 0, "b"),
        Run("c", _stored(160.0, 0.4), 0, "c"),
    ]
    pvp = series_pvp(runs)
    assert [row["static_force_from"] for row in pvp.table] == ["file", "series_median", "file"]
    assert pvp.table[1]["static_force_n"] == 155.0
    assert pvp.table[1]["compression_force_net_n"] == 500.0 - 155.0  # its stored force had no static in it
    assert any(w.startswith("b: its file has no static force") for w in pvp.warnings)


def test_an_odd_static_force_is_warned_and_each_run_keeps_its_own():
    runs = [Run(n, _stored(s, v), 0, n) for n, s, v in (("a", 150.0, 0.1), ("b", 152.0, 0.2), ("c", 230.0, 0.4))]
    pvp = series_pvp(runs)
    assert [row["compression_force_net_n"] for row in pvp.table] == [500.0, 500.0, 500.0]
    odd = [w for w in pvp.warnings if "static force" in w]
    assert len(odd) == 1 and odd[0].startswith("c: static force 230.0 N")


def test_runs_at_nearly_the_same_speed_are_kept_and_flagged():
    runs = [
        Run("a", _stored(150.0, 0.200), 0, "a"),
        Run("b", _stored(150.0, 0.203), 0, "b"),
        Run("c", _stored(150.0, 0.4), 0, "c"),
    ]
    pvp = series_pvp(runs)
    assert pvp.points.count == 6
    assert pvp.table[0]["flags"] == ["near_speed_compression:runs[1]", "near_speed_rebound:runs[1]"]
    assert pvp.table[2]["flags"] == []
    assert sum("nearly the same" in w for w in pvp.warnings) == 2


@pytest.mark.parametrize(
    ("runs", "field", "words"),
    [
        ([Run("a", _stored(150.0), 0, "a")], "runs", "at least 2 runs"),
        ([Run(str(i), _stored(150.0), 0, str(i)) for i in range(MAX_RUNS + 1)], "runs", "at most"),
        (
            [Run("a", _stored(150.0), 0, "a"), Run("b", _stored(1.0), 0, "b"), Run("a", _stored(150.0), 0, "a")],
            "runs[2]",
            "runs[0] again",
        ),
        (
            [Run("a", _stored(150.0), 0, "a"), Run("r", _stored(150.0, kind="random", segments=0), 0, "r")],
            "runs[1]",
            "random",
        ),
        ([Run("a", _stored(150.0), 0, "a"), Run("b", _stored(150.0, segments=2), 2, "b")], "runs[1].segment", "0 to 1"),
        (
            [Run("a", _stored(None), 0, "a"), Run("b", _stored(None, 0.4), 0, "b")],
            "runs",
            "no run's file has a static force",
        ),
    ],
)
def test_a_series_that_cannot_be_built_is_refused_naming_the_run(runs, field, words):
    with pytest.raises(SeriesError) as raised:
        series_pvp(runs)
    assert raised.value.field == field
    assert words in str(raised.value)


def test_the_series_report_shows_every_point_escaped_with_its_figure():
    runs = _runs(range(3))
    runs[1] = Run("<script>x</script>.csv#segment 0", runs[1].characterisation, 0, "file1")
    pvp = series_pvp(runs, "mid")
    result = correlate_points(cs.damper(), AdjusterSettings(), pvp.points).to_dict() | {"series_warnings": ["w & w"]}
    html = render_series_report(result, {"correlation_id": "c1", "test_series_id": "s1"})
    assert html.count('<tr class="point">') == 6
    assert "<script>x" not in html and "&lt;script&gt;x&lt;/script&gt;.csv#segment 0" in html
    assert "w &amp; w" in html and html.count('<img src="data:image/png;base64,') == 1
    assert render_series_figure(result, "series_pvp", "png").startswith(b"\x89PNG")
    assert b"<svg" in render_series_figure(result, "series_pvp", "svg")
    with pytest.raises(ValueError, match="kind 'points'"):
        render_series_figure({"overall": {}}, "series_pvp", "png")
    with pytest.raises(ValueError, match="allowed: series_pvp"):
        render_series_figure(result, "cvp", "png")
