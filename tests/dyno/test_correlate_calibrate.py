"""Correlation metrics and calibration on logs synthesised from the model itself."""

from __future__ import annotations

import numpy as np
import pytest

from app.dyno.calibrate import CalibrationCase, calibrate
from app.dyno.correlate import correlate, error_metrics
from app.physics import AdjusterSettings, Effects, MotionArrays, SineMotion, load_preset, preset_data, simulate
from app.physics.paths import set_paths


def test_error_metrics_by_hand():
    """errors 1, -1, 2, 0: SSW = 6 (eq 5.7, squared), s_w^2 = 6/3 = 2 (eq 5.8), RMSE = sqrt(6/4),
    MAE = 1, max 2, bias 0.5; measured 1, 2, 3, 4 has spread 5, so R^2 = 1 - 6/5 = -0.2."""
    m = error_metrics(np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.0, 3.0, 1.0, 4.0]))
    assert (m.n, m.ssw_n2, m.s_w2_n2, m.mae_n, m.max_error_n, m.bias_n) == (4, 6.0, 2.0, 1.0, 2.0, 0.5)
    assert m.rmse_n == pytest.approx(np.sqrt(1.5)) and m.r2 == pytest.approx(-0.2)


def test_correlating_the_model_with_itself_gives_zero_error():
    damper = load_preset("cane-creek-double-barrel")
    motion = SineMotion(amplitude_m=0.013, frequency_hz=1.6, steps_per_cycle=500).sample()
    arrays = MotionArrays(motion.t_s, motion.x_m, motion.v_m_s, motion.a_m_s2, False, 1.0)
    measured = simulate(damper, AdjusterSettings(), arrays).force_net_n
    c = correlate(damper, AdjusterSettings(), arrays, measured)
    assert c.overall.rmse_n < 1e-9 and c.overall.r2 == pytest.approx(1.0)
    assert set(c.by_knee_band) >= {"compression.knee", "rebound.above_knee", "compression"}
    assert set(c.by_band) >= {"compression", "compression.0-0.025_m_s", "rebound.0.1-0.2_m_s"}
    assert c.by_band["compression"].n + c.by_band["rebound"].n >= arrays.steps - 2
    assert all(m.rmse_n < 1e-9 for m in c.by_band.values() if m)
    shifted = correlate(damper, AdjusterSettings(), arrays, measured + 10.0)
    assert shifted.overall.bias_n == pytest.approx(10.0) and shifted.overall.rmse_n == pytest.approx(10.0)


def _log(data: dict, settings: AdjusterSettings, frequency_hz: float, rng) -> CalibrationCase:
    sine = SineMotion(amplitude_m=0.013, frequency_hz=frequency_hz, cycles=10, steps_per_cycle=150).sample()
    motion = MotionArrays(sine.t_s, sine.x_m, sine.v_m_s, sine.a_m_s2, False, 1.0)
    from app.physics import parse_damper

    force = simulate(parse_damper(data), settings, motion, Effects(inertia=False)).force_net_n
    return CalibrationCase(motion, force + rng.normal(0.0, 2.0, force.size), settings, f"{frequency_hz} Hz")


def test_calibration_recovers_known_parameters_from_noisy_logs():
    rng = np.random.default_rng(3)
    base = preset_data("cane-creek-double-barrel")
    truth = {
        "valves.compression.bleed_discharge_coefficient": 0.61,
        "valves.rebound.bleed_discharge_coefficient": 0.73,
        "valves.compression.orifice_discharge_coefficient": 0.62,
        "friction_compression_n": 45.0,
    }
    true_data = set_paths(base, truth)
    cases = [
        _log(true_data, AdjusterSettings(), 1.6, rng),
        _log(true_data, AdjusterSettings(ls_compression_clicks=6, ls_rebound_clicks=18), 0.8, rng),
        _log(true_data, AdjusterSettings(hs_compression_turns=4, hs_rebound_turns=1), 3.2, rng),
    ]
    bounds = {
        "valves.compression.bleed_discharge_coefficient": (0.4, 0.95),
        "valves.rebound.bleed_discharge_coefficient": (0.4, 0.95),
        "valves.compression.orifice_discharge_coefficient": (0.4, 0.95),
        "friction_compression_n": (0.0, 100.0),
    }
    result = calibrate(base, cases, bounds, Effects(inertia=False))
    fitted = {p.path: p for p in result.parameters}
    for path, value in truth.items():
        assert fitted[path].fitted == pytest.approx(value, rel=0.02), path
        assert fitted[path].standard_error is not None and fitted[path].standard_error < 0.02 * value
    assert all(a.rmse_n < b.rmse_n for a, b in zip(result.after, result.before, strict=True))
    assert all(a.rmse_n < 2.5 for a in result.after)  # down to the 2 N noise
    assert result.fitted_damper["friction_compression_n"] == pytest.approx(45.0, rel=0.02)


class Stop(Exception):
    """What a cancelling monitor raises."""


def _two_parameter_fit():
    rng = np.random.default_rng(5)
    base = preset_data("cane-creek-double-barrel")
    true_data = set_paths(base, {"valves.compression.bleed_discharge_coefficient": 0.66})
    cases = [_log(true_data, AdjusterSettings(), 1.6, rng), _log(true_data, AdjusterSettings(), 3.2, rng)]
    bounds = {"valves.compression.bleed_discharge_coefficient": (0.4, 0.95), "friction_compression_n": (0.0, 100.0)}
    return base, cases, bounds


def test_calibration_reports_each_evaluation_and_is_unchanged_by_it():
    """fraction = evaluations / (max_evaluations x (parameters + 1)), growing, then 1.0."""
    base, cases, bounds = _two_parameter_fit()
    plain = calibrate(base, cases, bounds, Effects(inertia=False), max_evaluations=50)
    calls: list[float] = []
    watched = calibrate(base, cases, bounds, Effects(inertia=False), max_evaluations=50, monitor=calls.append)
    assert watched.to_dict() == plain.to_dict()
    assert calls[-1] == 1.0
    steps = calls[:-1]
    assert steps == [pytest.approx(n / (50 * 3)) for n in range(1, len(steps) + 1)]
    assert len(steps) >= plain.evaluations  # the Jacobian's evaluations count too


def test_what_the_calibration_monitor_raises_propagates():
    base, cases, bounds = _two_parameter_fit()
    stop = Stop("cancelled")
    calls: list[float] = []

    def cancel_at_fourth(fraction: float) -> None:
        calls.append(fraction)
        if len(calls) == 4:
            raise stop

    with pytest.raises(Stop) as raised:
        calibrate(base, cases, bounds, Effects(inertia=False), monitor=cancel_at_fourth)
    assert raised.value is stop
    assert len(calls) == 4


def test_a_monitored_correlation_reports_its_solve_and_gives_the_same_result():
    """Guards against a correlation job whose progress jumped from 0.1 to 1 and whose cancel
    waited for the whole solve: correlate hands its monitor to the solve of the measured motion."""
    damper = load_preset("cane-creek-double-barrel")
    motion = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=40, steps_per_cycle=5000).sample()
    arrays = MotionArrays(motion.t_s, motion.x_m, motion.v_m_s, motion.a_m_s2, False, 40.0)
    measured = simulate(damper, AdjusterSettings(), arrays).force_net_n + 3.0
    plain = correlate(damper, AdjusterSettings(), arrays, measured)
    calls: list[float] = []
    watched = correlate(damper, AdjusterSettings(), arrays, measured, monitor=calls.append)
    assert watched.overall == plain.overall and watched.by_band == plain.by_band
    assert len(calls) >= 2 and calls[-1] == 1.0 and calls == sorted(calls) and 0.0 < calls[0] < 1.0
    stop = Stop("cancelled")

    def cancel(fraction: float) -> None:
        raise stop

    with pytest.raises(Stop) as raised:
        correlate(damper, AdjusterSettings(), arrays, measured, monitor=cancel)
    assert raised.value is stop


def test_calibration_with_the_temperature_law_recovers_the_viscosity_at_the_reference():
    """Logs of a hot damper (60 C) fitted with effects.temperature at 60 C give back its viscosity at
    the reference (22 C); fitted without the law, the same logs give the hot oil's, less than half."""
    rng = np.random.default_rng(5)
    base = preset_data("cane-creek-double-barrel")
    true_data = set_paths(base, {"fluid.dynamic_viscosity_pa_s": 0.15})
    hot = Effects(inertia=False, temperature=True, temperature_k=333.15)
    from app.physics import parse_damper

    cases = []
    for frequency_hz, settings in ((0.8, AdjusterSettings()), (3.2, AdjusterSettings(ls_compression_clicks=6))):
        sine = SineMotion(amplitude_m=0.013, frequency_hz=frequency_hz, cycles=4, steps_per_cycle=150).sample()
        motion = MotionArrays(sine.t_s, sine.x_m, sine.v_m_s, sine.a_m_s2, False, 1.0)
        force = simulate(parse_damper(true_data), settings, motion, hot).force_net_n
        cases.append(CalibrationCase(motion, force + rng.normal(0.0, 2.0, force.size), settings, f"{frequency_hz} Hz"))
    bounds = {"fluid.dynamic_viscosity_pa_s": (0.01, 0.5)}
    with_law = calibrate(base, cases, bounds, hot).parameters[0]
    assert with_law.fitted == pytest.approx(0.15, rel=0.02)
    without_law = calibrate(base, cases, bounds, Effects(inertia=False)).parameters[0]
    assert without_law.fitted < 0.5 * 0.15
