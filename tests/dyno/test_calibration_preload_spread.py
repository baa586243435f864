"""Round trip of the preload spread (docs/physics.md 12.11): logs of the twin tube preset written by
the model with effects.preload_spread on, at known spreads w, with 2 N of noise and a static offset
per log, are fitted from the preset's w = 0.2 and must land within 3 sigma of the truth (the logs
are the model's own, so the noise is the only error), with sigma small in itself so that an
inflated sigma cannot pass. As tests/dyno/test_calibration_effects.py does for the seat leak."""

from __future__ import annotations

import numpy as np
import pytest

from app.dyno.calibrate import CalibrationCase, calibrate
from app.physics import AdjusterSettings, Effects, MotionArrays, SineMotion, parse_damper, preset_data, simulate
from app.physics.paths import set_paths

TWIN_TUBE = "cane-creek-double-barrel"
EFFECTS = Effects(preload_spread=True)
NOISE_N = 2.0
TRUTH = {"valves.compression.preload_spread": 0.35, "valves.rebound.preload_spread": 0.1}
BOUNDS = {"valves.compression.preload_spread": (0.0, 1.0), "valves.rebound.preload_spread": (0.0, 1.0)}


def _log(data: dict, frequency_hz: float, offset_n: float, rng: np.random.Generator) -> CalibrationCase:
    sine = SineMotion(amplitude_m=0.013, frequency_hz=frequency_hz, cycles=2, steps_per_cycle=400).sample()
    motion = MotionArrays(sine.t_s, sine.x_m, sine.v_m_s, sine.a_m_s2, False, 1.0)
    force = simulate(parse_damper(data), AdjusterSettings(), motion, EFFECTS).force_net_n
    return CalibrationCase(
        motion, force + offset_n + rng.normal(0.0, NOISE_N, force.size), AdjusterSettings(), f"{frequency_hz} Hz"
    )


@pytest.fixture(scope="module")
def fitted():
    rng = np.random.default_rng(11)
    start = preset_data(TWIN_TUBE)
    truth = set_paths(start, TRUTH)
    cases = [_log(truth, 1.6, 3.0, rng), _log(truth, 3.2, -1.0, rng)]
    return calibrate(start, cases, BOUNDS, EFFECTS)


def test_the_spreads_are_recovered_within_three_sigma(fitted):
    assert fitted.success
    for p in fitted.parameters:
        assert p.initial != TRUTH[p.path]  # the fit had somewhere to go
        assert p.standard_error is not None and p.standard_error < 0.05 * TRUTH[p.path], p.path
        assert abs(p.fitted - TRUTH[p.path]) < 3.0 * p.standard_error, (p.path, p.fitted, p.standard_error)


def test_the_fit_leaves_only_the_noise(fitted):
    for before, after in zip(fitted.before, fitted.after, strict=True):
        assert after.rmse_n < 1.2 * NOISE_N < before.rmse_n
