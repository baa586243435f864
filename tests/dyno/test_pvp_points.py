"""Measured PVP points against the model's exact ones (app.dyno.pvp_points)."""

from __future__ import annotations

import numpy as np
import pytest

from app.dyno.pvp_points import MAX_POINTS, MeasuredPoints, correlate_points
from app.physics import AdjusterSettings, DamperInputError, PeakVelocitySeries, load_preset
from app.physics.diagrams import peak_velocity_diagram

DAMPER = load_preset("cane-creek-double-barrel")


def _model(settings: AdjusterSettings, v: np.ndarray, amplitude_m: float):
    return peak_velocity_diagram(
        DAMPER,
        settings,
        PeakVelocitySeries(
            amplitudes_m=[amplitude_m] * v.size, frequencies_hz=list(v / (2 * np.pi * amplitude_m)), cycles=2
        ),
    )


def test_points_of_another_setting_show_its_difference_and_the_static_force_is_taken_off():
    v = np.array([0.03, 0.1, 0.3, 0.6])
    soft = AdjusterSettings(ls_compression_clicks=20, ls_rebound_clicks=20)
    made = _model(soft, v, 0.02)
    points = MeasuredPoints(
        "soft",
        v,
        made.compression_force_n + 150.0,
        v,
        made.rebound_force_n + 150.0,
        static_force_n=150.0,
        compression_amplitude_m=np.full(4, 0.02),
        rebound_amplitude_m=np.full(4, 0.02),
    )
    same = correlate_points(DAMPER, soft, points)
    assert same.summary["overall"]["n"] == 8
    assert same.summary["overall"]["rmse_n"] == pytest.approx(0.0, abs=1e-9)
    other = correlate_points(DAMPER, AdjusterSettings(), points)
    stiff = _model(AdjusterSettings(), v, 0.02)
    expected = made.compression_force_n - stiff.compression_force_n
    got = [p["error_n"] for p in other.points["compression"]]
    assert got == pytest.approx(expected.tolist(), rel=1e-9)
    assert other.summary["compression"]["rmse_n"] > 5.0


def test_a_per_direction_table_with_different_speeds_reads_each_direction_at_its_own_speed():
    vc, vr = np.array([0.05, 0.25]), np.array([0.1, 0.4, 0.8])
    made_c, made_r = _model(AdjusterSettings(), vc, 0.0125), _model(AdjusterSettings(), vr, 0.0125)
    points = MeasuredPoints("t", vc, made_c.compression_force_n, vr, made_r.rebound_force_n)
    c = correlate_points(DAMPER, AdjusterSettings(), points)
    assert [p["velocity_m_s"] for p in c.points["rebound"]] == vr.tolist()
    assert c.summary["rebound"]["max_error_n"] == pytest.approx(0.0, abs=1e-9)
    assert all(p["model_force_n"] < 0 for p in c.points["rebound"])


@pytest.mark.parametrize(
    ("points", "field"),
    [
        (MeasuredPoints("x", np.array([]), np.array([]), np.array([]), np.array([])), "points"),
        (
            MeasuredPoints("x", np.array([0.1, -0.2]), np.array([1.0, 2.0]), np.array([]), np.array([])),
            "points.compression_velocity_m_s",
        ),
        (
            MeasuredPoints("x", np.full(MAX_POINTS + 1, 0.1), np.zeros(MAX_POINTS + 1), np.array([]), np.array([])),
            "points",
        ),
    ],
)
def test_bad_points_are_refused_naming_the_field(points, field):
    with pytest.raises(DamperInputError) as raised:
        correlate_points(DAMPER, AdjusterSettings(), points)
    assert raised.value.field == field


def test_an_amplitude_beyond_the_travel_is_refused():
    points = MeasuredPoints("x", np.array([0.1]), np.array([100.0]), np.array([]), np.array([]))
    with pytest.raises(DamperInputError) as raised:
        correlate_points(DAMPER, AdjusterSettings(), points, amplitude_m=DAMPER.stroke_m)
    assert raised.value.field == "motion.amplitude_m"
