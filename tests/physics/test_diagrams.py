"""Derived diagrams: PVP from a batch equals the single solves; CVP and work diagram shapes."""

from __future__ import annotations

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, PeakVelocitySeries, SineMotion, simulate
from app.physics.diagrams import continuous_velocity_diagram, peak_velocity_diagram, work_diagram


def test_peak_velocity_diagram_matches_single_solves(twin_tube):
    series = PeakVelocitySeries(
        amplitudes_m=[0.013, 0.013, 0.013, 0.026], frequencies_hz=[0.8, 1.6, 3.2, 3.2], steps_per_cycle=200
    )
    pvp = peak_velocity_diagram(twin_tube, AdjusterSettings(), series, Effects())
    np.testing.assert_allclose(pvp.peak_velocity_m_s, 2 * np.pi * pvp.frequency_hz * pvp.amplitude_m)
    assert np.all(np.diff(pvp.compression_force_n) > 0) and np.all(np.diff(pvp.rebound_force_n) < 0)
    for i, (a, f) in enumerate(zip(series.amplitudes_m, series.frequencies_hz, strict=True)):
        single = simulate(twin_tube, AdjusterSettings(), SineMotion(amplitude_m=a, frequency_hz=f, steps_per_cycle=200))
        assert pvp.compression_force_n[i] == pytest.approx(single.force_net_n[0], rel=1e-9)
        assert pvp.rebound_force_n[i] == pytest.approx(single.force_net_n[100], rel=1e-9)


def test_cvp_and_work_diagram_carry_the_net_force(twin_tube, dyno_test):
    result = simulate(twin_tube, AdjusterSettings(), dyno_test)
    cvp, work = continuous_velocity_diagram(result), work_diagram(result)
    np.testing.assert_array_equal(cvp["force_n"], result.force_n - result.static_force_n)
    np.testing.assert_array_equal(work["displacement_m"], result.x_m)
    # Compression forces positive, rebound negative (thesis sign convention, section 2.3).
    moving = np.abs(cvp["velocity_m_s"]) > 0.01
    assert np.all(np.sign(cvp["force_n"][moving]) == np.sign(cvp["velocity_m_s"][moving]))


def test_summary_warns_when_the_laminar_passage_law_is_out_of_range():
    """Eq 4.44 is laminar only (Re < 2300, thesis 4.4): a thin oil at 2 m/s leaves that range."""
    from app.physics import parse_damper, preset_data

    data = preset_data("cane-creek-double-barrel")
    data["fluid"]["dynamic_viscosity_pa_s"] = 0.004
    data["piston_leakage_gap_m"] = 0.01e-3
    fast = SineMotion(amplitude_m=0.025, frequency_hz=12.0, steps_per_cycle=200)
    thesis_law = simulate(parse_damper(data), AdjusterSettings(), fast)
    assert thesis_law.summary["max_passage_reynolds"] > 2300
    assert any("Reynolds" in note for note in thesis_law.summary["warnings"])
    data["passage"]["model"] = "annulus"
    annulus = simulate(parse_damper(data), AdjusterSettings(), fast)
    assert not any("Reynolds" in note for note in annulus.summary["warnings"])


def test_summary_warns_about_cavitation(monotube):
    stiff = AdjusterSettings(hs_compression_turns=4.0)
    result = simulate(
        monotube,
        stiff,
        SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=200),
        Effects(viscous=False, inertia=False),
    )
    assert result.summary["cavitation_steps"] > 0
    assert any("vapour pressure" in note for note in result.summary["warnings"])
