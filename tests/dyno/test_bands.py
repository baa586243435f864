"""Velocity bands of a correlation taken from the measured log (issue 12, item 9): the same log cut
alike whatever damper is correlated, edges in m/s, error figures in N and % worked out by hand."""

from __future__ import annotations

import numpy as np
import pytest

from app.dyno.bands import band_edges, band_key, log_bands
from app.dyno.correlate import correlate
from app.physics import AdjusterSettings, MotionArrays, SineMotion, load_preset, parse_damper, preset_data, simulate
from app.physics.paths import set_paths

PRESET = "cane-creek-double-barrel"


def _sine_log(frequency_hz: float, amplitude_m: float, steps_per_cycle: int) -> MotionArrays:
    s = SineMotion(amplitude_m=amplitude_m, frequency_hz=frequency_hz, cycles=2, steps_per_cycle=steps_per_cycle)
    sample = s.sample()
    return MotionArrays(sample.t_s, sample.x_m, sample.v_m_s, sample.a_m_s2, False, 2.0)


def test_edges_are_the_standard_bands_cut_after_the_one_holding_the_peak_speed():
    assert band_edges(0.024) == [0.0, 0.025]
    assert band_edges(0.025) == [0.0, 0.025, 0.05]  # a sample on an edge belongs to the band above it
    assert band_edges(0.75) == [0.0, 0.025, 0.05, 0.1, 0.2, 0.4, 0.8]
    assert band_edges(3.0)[-1] == 3.2
    assert band_edges(0.0) == [] and band_edges(float("nan")) == []


def test_two_dampers_on_one_log_get_the_same_bands_and_sample_counts():
    """Guards against bands set by the model: the former bands were fractions of each damper's
    knee velocity, so two dampers on one log were cut differently. The preset and the preset with
    a compression valve spring twice as stiff (another knee) give other errors on the same log but
    the same edges and the same n in every band."""
    motion = _sine_log(1.6, 0.013, 300)
    first = load_preset(PRESET)
    stiffer = parse_damper(set_paths(preset_data(PRESET), {"valves.compression.spring_stiffness_n_m": 40000.0}))
    measured = simulate(first, AdjusterSettings(), motion).force_net_n + 3.0
    a = correlate(first, AdjusterSettings(), motion, measured)
    b = correlate(stiffer, AdjusterSettings(), motion, measured)
    assert a.knee_velocity_compression_m_s != pytest.approx(b.knee_velocity_compression_m_s)
    assert a.band_edges_m_s == b.band_edges_m_s
    assert a.band_edges_m_s["compression"] == [0.0, 0.025, 0.05, 0.1, 0.2]  # peak 2 pi 1.6 Hz 13 mm = 0.131 m/s
    assert set(a.by_band) == set(b.by_band)
    assert {k: m.n for k, m in a.by_band.items() if m} == {k: m.n for k, m in b.by_band.items() if m}
    assert b.by_band["compression.0.1-0.2_m_s"].rmse_n > a.by_band["compression.0.1-0.2_m_s"].rmse_n
    assert a.by_band["compression.0.1-0.2_m_s"].rmse_n == pytest.approx(3.0)
    assert set(a.by_knee_band) >= {"compression.knee", "rebound.above_knee", "compression"}


def test_band_figures_by_hand_with_samples_on_the_edges_and_at_rest():
    """Compression samples at 0.01, 0.025 (on an edge: the band above), 0.04 and 0.06 m/s, one at
    rest (no band), rebound at -0.03 and -0.045 m/s. Measured 100, 200, 300, 400, 0, -150, -250 N;
    model 90, 210, 290, 400, 0, -140, -230 N."""
    v = np.array([0.01, 0.025, 0.04, 0.06, 0.0, -0.03, -0.045])
    measured = np.array([100.0, 200.0, 300.0, 400.0, 0.0, -150.0, -250.0])
    model = np.array([90.0, 210.0, 290.0, 400.0, 0.0, -140.0, -230.0])
    bands = log_bands(v, measured, model)
    assert bands.edges_m_s == {"compression": [0.0, 0.025, 0.05, 0.1], "rebound": [0.0, 0.025, 0.05]}
    assert bands.by_band["compression.0-0.025_m_s"] is None  # one sample: no figures
    middle = bands.by_band[band_key("compression", 0.025, 0.05)]
    # errors -10 and +10 N on measured 200 and 300 N (mean |F| 250 N); the direction's peak is 400 N
    assert (middle.n, middle.rmse_n, middle.bias_n, middle.max_error_n) == (2, 10.0, 0.0, 10.0)
    assert middle.rmse_pct == pytest.approx(4.0) and middle.rmse_pct_of_peak == pytest.approx(2.5)
    rebound = bands.by_band["rebound.0.025-0.05_m_s"]
    # errors -10 and -20 N: the model is too soft in rebound (its force less negative)
    assert rebound.bias_n == pytest.approx(-15.0) and rebound.max_error_n == 20.0
    assert rebound.rmse_n == pytest.approx(np.sqrt((100 + 400) / 2))
    assert rebound.bias_pct == pytest.approx(-15.0 / 200 * 100)
    assert rebound.max_error_pct_of_peak == pytest.approx(20.0 / 250 * 100)
    assert bands.by_band["compression"].n == 4 and bands.by_band["rebound"].n == 2


def test_the_bands_follow_the_measured_direction_both_ways():
    """A log read the other way round (every velocity and force negated) swaps the directions'
    bands, figures and all: the bands come from the signed measured speed only."""
    motion = _sine_log(3.0, 0.02, 200)
    v = motion.v_m_s * np.where(motion.v_m_s > 0, 1.0, 0.5)  # rebound slower than compression
    measured = 800.0 * v + np.random.default_rng(1).normal(0.0, 5.0, v.size)
    model = 760.0 * v
    ahead, mirrored = log_bands(v, measured, model), log_bands(-v, -measured, -model)
    assert ahead.edges_m_s["compression"] == mirrored.edges_m_s["rebound"]
    assert ahead.edges_m_s["compression"] != ahead.edges_m_s["rebound"]
    for lower, upper in zip(ahead.edges_m_s["compression"][:-1], ahead.edges_m_s["compression"][1:], strict=True):
        one = ahead.by_band[band_key("compression", lower, upper)]
        other = mirrored.by_band[band_key("rebound", lower, upper)]
        assert one.n == other.n and one.rmse_n == pytest.approx(other.rmse_n)
        assert one.bias_n == pytest.approx(-other.bias_n)


def test_a_coarse_quantised_log_still_fills_its_bands():
    """100 Hz of a 3 Hz, 20 mm sine with the position read to 0.1 mm and the force to 1 N: the
    bands hold the samples of every speed band up to the peak (0.377 m/s), counted from the log."""
    t = np.arange(0.0, 2.0, 0.01)
    w = 2 * np.pi * 3.0
    v = np.round(0.02 * w * np.cos(w * t), 4)
    measured = np.round(1500.0 * v)
    bands = log_bands(v, measured, 1500.0 * v)
    assert bands.edges_m_s["compression"] == [0.0, 0.025, 0.05, 0.1, 0.2, 0.4]
    speed = np.abs(v[v > 0])
    for lower, upper in zip(bands.edges_m_s["compression"][:-1], bands.edges_m_s["compression"][1:], strict=True):
        expected = int(np.count_nonzero((speed >= lower) & (speed < upper)))
        found = bands.by_band[band_key("compression", lower, upper)]
        assert (found.n if found else expected if expected < 2 else -1) == expected
        if found:
            assert found.max_error_n <= 0.5 + 1e-9  # the force's rounding, no more
