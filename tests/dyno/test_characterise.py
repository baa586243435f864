"""Characterisation of dyno logs (issue 4, item 2) on synthetic logs with known answers.

Every log is built here from analytic motion and force, so each expected number has its source
in the test: x = A sin(2 pi f t) (eq 5.1) or the slider-crank x = r cos wt + sqrt(l^2 - r^2 sin^2 wt)
- l; a linear damper F = c v + F_s + F_f sign(v) (+ k x), whose energy per cycle is eq 5.4 plus the
friction work; a lagging force F = c v(t - tau), whose CVP loop area is pi c V^2 sin(w tau) / 2 per
direction. Tolerances are stated per test; timings live in bench/dyno_characterise.py.
"""

from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pytest
from pydantic import ValidationError

from app.dyno.characterise import CharacterisationError, CharacteriseOptions, characterise
from app.dyno.model import DynoLog

A_M = 0.013  # thesis amplitude [m]
C_N_S_M = 1500.0  # linear damping coefficient [N s/m]
STATIC_N = 23.4  # thesis static force [N] (section 6.1.1)


def log_of(t, x, force, **channels) -> DynoLog:
    return DynoLog(kind="time_series", t_s=np.asarray(t), x_m=np.asarray(x), force_n=np.asarray(force), **channels)


def sine(frequency_hz: float, cycles: float, rate_hz: float, amplitude_m: float = A_M):
    """x = A sin(2 pi f t) and its analytic v and a."""
    t = np.arange(round(cycles * rate_hz / frequency_hz)) / rate_hz
    w = 2 * math.pi * frequency_hz
    return t, amplitude_m * np.sin(w * t), w * amplitude_m * np.cos(w * t), -(w**2) * amplitude_m * np.sin(w * t)


def multi_test_log(tests, rate_hz: float, ramp_up: int = 2, ramp_down: int = 1, pause_s: float = 1.0):
    """Several sine tests (frequency [Hz], amplitude [m], steady cycles) one after the other, each
    after a pause at midstroke, with its amplitude ramped linearly from 0 over ``ramp_up`` cycles
    and back to 0 over ``ramp_down``; each test starts at phase 0, so cycles start at whole periods.
    Returns t, x, v (analytic, ramps included) and the time of each test's first steady cycle."""
    xs, vs, steady_starts, t0 = [], [], [], 0.0
    for f, amplitude, steady in tests:
        pause = round(pause_s * rate_hz)
        n = round((ramp_up + steady + ramp_down) * rate_hz / f)
        tau = np.arange(n) / rate_hz
        cycles = f * tau
        envelope = np.clip(np.minimum(cycles / ramp_up, (ramp_up + steady + ramp_down - cycles) / ramp_down), 0, 1)
        d_env = np.where(cycles < ramp_up, f / ramp_up, np.where(cycles > ramp_up + steady, -f / ramp_down, 0.0))
        w = 2 * math.pi * f
        xs += [np.zeros(pause), amplitude * envelope * np.sin(w * tau)]
        vs += [np.zeros(pause), amplitude * (envelope * w * np.cos(w * tau) + d_env * np.sin(w * tau))]
        steady_starts.append(t0 + pause / rate_hz + ramp_up / f)
        t0 += (pause + n) / rate_hz
    x, v = np.concatenate(xs), np.concatenate(vs)
    return np.arange(x.size) / rate_hz, x, v, steady_starts


def linear_damper(v, x=None, friction_c=0.0, friction_r=0.0, stiffness=0.0, static=STATIC_N):
    friction = np.where(v > 0, friction_c, np.where(v < 0, -friction_r, 0.0))
    return C_N_S_M * v + static + friction + (stiffness * x if x is not None else 0.0)


# --- cycles: frequency, stroke, peak velocity -----------------------------------------------------


def test_sine_frequency_stroke_and_peak_velocity_with_noise():
    """1.6 Hz, 13 mm at 2 kHz with 5 um and 2 N of noise: frequency and stroke within 0.5 %,
    peak velocities within 1 % (brief), of every cycle."""
    rng = np.random.default_rng(0)
    t, x, v, _ = sine(1.6, 12, 2000.0)
    log = log_of(t, x + rng.normal(0, 5e-6, t.size), linear_damper(v) + rng.normal(0, 2.0, t.size))
    result = characterise(log)
    assert len(result.segments) == 1
    segment = result.segments[0]
    assert segment.cycle_count >= 10  # the crossing at t = 0 is not armed; 11 crossings follow
    cycles = segment.cycles
    v_peak = 2 * math.pi * 1.6 * A_M
    assert np.all(np.abs(cycles.frequency_hz / 1.6 - 1) < 0.005)
    assert np.all(np.abs(cycles.stroke_m / (2 * A_M) - 1) < 0.005)
    assert np.all(np.abs(cycles.peak_compression_velocity_m_s / v_peak - 1) < 0.01)
    assert np.all(np.abs(cycles.peak_rebound_velocity_m_s / -v_peak - 1) < 0.01)
    # The means are far better than the brief asks: pin that so a regression shows.
    assert segment.frequency_hz == pytest.approx(1.6, rel=1e-4)
    assert segment.stroke_m == pytest.approx(2 * A_M, rel=1e-3)
    assert segment.peak_compression_velocity_m_s == pytest.approx(v_peak, rel=2e-3)
    assert segment.centre_m == pytest.approx(0.0, abs=5e-6)
    # Force at peak velocity: c V + F_s for the linear damper (2 N noise averaged by the fit).
    assert segment.force_at_peak_compression_velocity_n == pytest.approx(C_N_S_M * v_peak + STATIC_N, abs=1.0)
    assert segment.force_at_peak_rebound_velocity_n == pytest.approx(-C_N_S_M * v_peak + STATIC_N, abs=1.0)
    assert np.all(np.diff(cycles.start_s) > 0) and np.all(np.diff(cycles.start_index) > 0)


@pytest.mark.parametrize("rod_ratio", [3.0, 5.0])
def test_slider_crank_cycles(rod_ratio):
    """Slider-crank motion (not a sine): one cycle per crank turn at the crank frequency, stroke 2 r,
    peak velocities within 1 % of the analytic maximum |dx/dt| (2 kHz, 5 um noise)."""
    f, r, rate = 1.6, A_M, 2000.0
    rod = rod_ratio * r
    t = np.arange(int(12 * rate / f)) / rate
    theta = 2 * math.pi * f * t + 1.0
    x = r * np.cos(theta) + np.sqrt(rod**2 - (r * np.sin(theta)) ** 2) - rod
    fine = np.linspace(0, 2 * math.pi, 200_001)
    dxdtheta = -r * np.sin(fine) - r**2 * np.sin(fine) * np.cos(fine) / np.sqrt(rod**2 - (r * np.sin(fine)) ** 2)
    v_max = 2 * math.pi * f * float(np.max(np.abs(dxdtheta)))
    v = np.gradient(x, t)
    rng = np.random.default_rng(1)
    result = characterise(log_of(t, x + rng.normal(0, 5e-6, t.size), linear_damper(v)))
    assert len(result.segments) == 1
    segment = result.segments[0]
    assert segment.cycle_count >= 10
    assert np.all(np.abs(segment.cycles.frequency_hz / f - 1) < 0.005)
    assert np.all(np.abs(segment.cycles.stroke_m / (2 * r) - 1) < 0.005)
    assert segment.peak_compression_velocity_m_s == pytest.approx(v_max, rel=0.01)
    assert segment.peak_rebound_velocity_m_s == pytest.approx(-v_max, rel=0.01)
    # The motion's midrange is midstroke, its mean is not (-r^2 / 4l): centre is the midrange.
    assert segment.centre_m == pytest.approx(0.0, abs=1e-5)


# --- velocity and acceleration by Savitzky-Golay --------------------------------------------------


def test_savgol_velocity_and_acceleration_against_analytic():
    """Noise-free sine at 2 kHz: the default window (1/20 of the period, order 3) is within 1e-5 of
    the peak velocity and 0.5 % of the peak acceleration everywhere in the steady cycles; with
    5 um of noise the velocity's RMS error is below 0.5 % of the peak velocity."""
    f, rate = 1.6, 2000.0
    t, x, v, a = sine(f, 8, rate)
    v_peak, a_peak = 2 * math.pi * f * A_M, (2 * math.pi * f) ** 2 * A_M
    segment = characterise(log_of(t, x, linear_damper(v))).segments[0]
    assert segment.velocity.source == "savitzky_golay"
    assert segment.velocity.window_from == "fraction_of_period"
    assert segment.velocity.savgol_window_samples == 63  # 1250 / 20 = 62.5 -> 63 (odd)
    assert segment.velocity.savgol_window_s == pytest.approx(63 / rate)
    assert segment.velocity.savgol_polyorder == 3
    i = np.searchsorted(t, segment.series.t_s)
    assert np.max(np.abs(segment.series.v_m_s - v[i])) < 1e-5 * v_peak
    assert np.max(np.abs(segment.series.a_m_s2 - a[i])) < 5e-3 * a_peak

    rng = np.random.default_rng(2)
    noisy = characterise(log_of(t, x + rng.normal(0, 5e-6, t.size), linear_damper(v))).segments[0]
    i = np.searchsorted(t, noisy.series.t_s)
    assert np.sqrt(np.mean((noisy.series.v_m_s - v[i]) ** 2)) < 5e-3 * v_peak


def test_savgol_window_set_in_samples_or_seconds():
    t, x, v, _ = sine(1.6, 6, 2000.0)
    log = log_of(t, x, linear_damper(v))
    by_samples = characterise(log, CharacteriseOptions(savgol_window_samples=40)).segments[0].velocity
    assert (by_samples.savgol_window_samples, by_samples.window_from) == (41, "savgol_window_samples")
    by_seconds = characterise(log, CharacteriseOptions(savgol_window_s=0.01)).segments[0].velocity
    assert (by_seconds.savgol_window_samples, by_seconds.window_from) == (21, "savgol_window_s")
    with pytest.raises(ValidationError, match="not both"):
        CharacteriseOptions(savgol_window_samples=41, savgol_window_s=0.01)


def test_logged_velocity_is_used_when_present():
    t, x, v, _ = sine(1.6, 6, 2000.0)
    result = characterise(log_of(t, x, linear_damper(v), v_m_s=0.5 * v))  # deliberately not dx/dt
    assert result.velocity_source == "log"
    segment = result.segments[0]
    assert segment.velocity.source == "log"
    assert segment.peak_compression_velocity_m_s == pytest.approx(0.5 * 2 * math.pi * 1.6 * A_M, rel=1e-4)


# --- segments and transients ----------------------------------------------------------------------


def test_three_speed_log_is_split_into_three_segments():
    """0.8, 1.6 and 3.2 Hz (thesis tests, 13 mm) with pauses and amplitude ramps, 1 kHz, noisy:
    three segments at the right frequencies (0.5 %) holding exactly the steady cycles, and the
    pauses and ramps reported as start-up, transitions and stop."""
    plan = [(0.8, A_M, 6), (1.6, A_M, 10), (3.2, A_M, 16)]
    rate = 1000.0
    t, x, v, steady_starts = multi_test_log(plan, rate)
    rng = np.random.default_rng(3)
    result = characterise(log_of(t, x + rng.normal(0, 5e-6, t.size), linear_damper(v) + rng.normal(0, 2, t.size)))
    assert [round(s.frequency_hz, 3) for s in result.segments] == [0.8, 1.6, 3.2]
    for segment, (f, amplitude, steady), start in zip(result.segments, plan, steady_starts, strict=True):
        assert segment.frequency_hz == pytest.approx(f, rel=0.005)
        assert segment.stroke_m == pytest.approx(2 * amplitude, rel=0.005)
        assert segment.cycle_count == steady
        assert segment.start_s == pytest.approx(start, abs=2 / rate)
        assert segment.end_s == pytest.approx(start + steady / f, abs=2 / rate)
    assert [r.reason for r in result.trimmed] == ["start-up", "transition", "transition", "stop"]
    # The trimmed ranges and the segments tile the log.
    edges = sorted(
        [(r.start_index, r.end_index) for r in result.trimmed] + [(s.start_index, s.end_index) for s in result.segments]
    )
    assert edges[0][0] == 0 and edges[-1][1] == t.size
    assert all(a[1] == b[0] for a, b in itertools.pairwise(edges))
    # The 0.8 -> 1.6 Hz transition holds the ramp-down cycle's remnant, a pause and ramp-up cycles.
    assert result.trimmed[1].cycles >= 1


def test_ramp_up_and_ramp_down_cycles_are_trimmed():
    """Amplitude ramps over 3 cycles each side of 10 steady cycles: exactly those 10 remain, and
    the start-up and stop ranges end / begin at the steady cycles' boundaries."""
    f, rate = 1.6, 2000.0
    t, x, v, starts = multi_test_log([(f, A_M, 10)], rate, ramp_up=3, ramp_down=3, pause_s=0.5)
    result = characterise(log_of(t, x, linear_damper(v)))
    (segment,) = result.segments
    assert segment.cycle_count == 10
    assert segment.start_s == pytest.approx(starts[0], abs=1 / rate)
    startup, stop = result.trimmed
    assert (startup.reason, stop.reason) == ("start-up", "stop")
    assert startup.start_index == 0 and startup.end_index == segment.start_index
    assert stop.start_index == segment.end_index and stop.end_index == t.size
    assert startup.cycles == 2 and stop.cycles == 2  # the ramp cycles with both crossings armed
    assert t[startup.end_index] == pytest.approx(starts[0], abs=1 / rate)


def test_frequency_ramp_of_a_crank_dyno_is_trimmed():
    """A crank dyno spins up: constant stroke, frequency rising from 0.5 f to f over 3 cycles."""
    f, rate, steady = 1.6, 2000.0, 10
    t_ramp = 3 / (0.75 * f)  # 3 cycles at the mean ramp frequency
    t = np.arange(int((t_ramp + steady / f) * rate)) / rate
    freq = np.where(t < t_ramp, f * (0.5 + 0.5 * t / t_ramp), f)
    phase = 2 * math.pi * np.cumsum(freq) / rate
    x = A_M * np.sin(phase)
    result = characterise(log_of(t, x, linear_damper(np.gradient(x, t))))
    (segment,) = result.segments
    assert segment.frequency_hz == pytest.approx(f, rel=1e-3)
    assert steady - 2 <= segment.cycle_count <= steady
    assert segment.start_s >= t_ramp - 1 / rate
    assert result.trimmed[0].reason == "start-up"


# --- static force, friction, energy, hysteresis ---------------------------------------------------


def test_static_force_friction_and_gas_stiffness_of_a_linear_damper():
    """F = c v + F_s + F_f sign(v) + k x + 2 N noise at 0.8 Hz, 12 cycles at 4 kHz: static force and
    both frictions within 0.5 N (about 4 standard deviations of the estimate at this noise), gas
    stiffness within 10 %, low-speed slopes within 10 %, with equal frictions (the default method's
    premise)."""
    rng = np.random.default_rng(4)
    t, x, v, _ = sine(0.8, 12, 4000.0)
    force = linear_damper(v, x, friction_c=35.0, friction_r=35.0, stiffness=400.0) + rng.normal(0, 2.0, t.size)
    result = characterise(log_of(t, x + rng.normal(0, 5e-6, t.size), force))
    sf = result.static_friction
    assert result.static_friction_segment == 0 and sf.method == "symmetric_friction"
    assert sf.static_force_n == pytest.approx(STATIC_N, abs=0.5)
    assert sf.friction_compression_n == pytest.approx(35.0, abs=0.5)
    assert sf.friction_rebound_n == pytest.approx(35.0, abs=0.5)
    assert sf.gas_stiffness_n_m == pytest.approx(400.0, rel=0.1)
    assert sf.low_speed_fit.slope_compression_n_s_m == pytest.approx(C_N_S_M, rel=0.1)
    assert sf.low_speed_fit.slope_rebound_n_s_m == pytest.approx(C_N_S_M, rel=0.1)
    assert sf.low_speed_fit.intercept_compression_n == pytest.approx(STATIC_N + 35.0, abs=0.5)


def test_unequal_frictions_need_the_static_force_from_elsewhere():
    """Thesis frictions 38 N / 30 N (section 6.1.1). From the moving test alone the default method
    returns their mean as each friction and puts half the difference into the static force (a
    documented limit); with the static force given, or read at rest at midstroke, both come back
    within 0.5 N."""
    rng = np.random.default_rng(5)
    rate = 4000.0
    t, x, v, _ = sine(0.8, 12, rate)
    rest = np.zeros(int(2.0 * rate))
    t = np.arange(rest.size + t.size) / rate
    x, v = np.concatenate([rest, x]), np.concatenate([rest, v])
    force = linear_damper(v, friction_c=38.0, friction_r=30.0) + rng.normal(0, 2.0, t.size)
    log = log_of(t, x + rng.normal(0, 5e-6, t.size), force)

    symmetric = characterise(log).static_friction
    assert symmetric.static_force_n == pytest.approx(STATIC_N + 4.0, abs=0.5)
    assert symmetric.friction_compression_n == pytest.approx(34.0, abs=0.5)
    assert symmetric.friction_rebound_n == pytest.approx(34.0, abs=0.5)

    for options in (
        CharacteriseOptions(static_force_method="given", static_force_n=STATIC_N),
        CharacteriseOptions(static_force_method="rest"),
    ):
        result = characterise(log, options)
        sf = result.static_friction
        assert sf.method == options.static_force_method
        assert sf.static_force_n == pytest.approx(STATIC_N, abs=0.5)
        assert sf.friction_compression_n == pytest.approx(38.0, abs=0.5)
        assert sf.friction_rebound_n == pytest.approx(30.0, abs=0.5)
        assert result.peak_velocity_diagram.static_force_n == sf.static_force_n


def test_rest_method_without_a_rest_falls_back_with_a_warning():
    t, x, v, _ = sine(0.8, 6, 2000.0)
    result = characterise(log_of(t, x, linear_damper(v)), CharacteriseOptions(static_force_method="rest"))
    assert result.static_friction.method == "symmetric_friction"
    assert any("no rest" in w for w in result.warnings)
    with pytest.raises(ValidationError, match="static_force_n"):
        CharacteriseOptions(static_force_method="given")


@pytest.mark.parametrize("friction_n", [0.0, 35.0])
def test_energy_per_cycle_matches_eq_5_4(friction_n):
    """E = 2 pi^2 A^2 c f (eq 5.4; = pi c w A^2) for the linear damper, plus stroke * (F_fc + F_fr)
    for Coulomb friction; the static force does no work. Within 1 % per cycle (brief); mean power
    E f (eq 5.5)."""
    f = 1.6
    t, x, v, _ = sine(f, 8, 1000.0)
    rng = np.random.default_rng(6)
    force = linear_damper(v, friction_c=friction_n, friction_r=friction_n) + rng.normal(0, 2.0, t.size)
    segment = characterise(log_of(t, x + rng.normal(0, 5e-6, t.size), force)).segments[0]
    expected = 2 * math.pi**2 * A_M**2 * C_N_S_M * f + 2 * A_M * 2 * friction_n
    assert np.all(np.abs(segment.cycles.energy_j / expected - 1) < 0.01)
    assert segment.energy_per_cycle_j == pytest.approx(expected, rel=2e-3)
    assert segment.mean_power_w == pytest.approx(expected * f, rel=2e-3)


def test_hysteresis_area_of_a_lagging_force_and_of_a_velocity_function():
    """F = c v(t - tau) + F_s with w tau = 0.1 rad: each direction's CVP loop encloses
    pi c V^2 sin(w tau) / 2 (within 2 %), positive; F = c v + F_s + F_f sign(v) (a function of
    velocity alone) encloses none (below 0.5 % of that)."""
    f, rate = 1.6, 2000.0
    w = 2 * math.pi * f
    tau = 0.1 / w
    t, x, v, _ = sine(f, 8, rate)
    v_peak = w * A_M
    expected = math.pi * C_N_S_M * v_peak**2 * math.sin(w * tau) / 2
    lagging = C_N_S_M * w * A_M * np.cos(w * (t - tau)) + STATIC_N
    segment = characterise(log_of(t, x, lagging)).segments[0]
    assert segment.hysteresis_area_compression_n_m_s == pytest.approx(expected, rel=0.02)
    assert segment.hysteresis_area_rebound_n_m_s == pytest.approx(expected, rel=0.02)
    assert np.all(segment.cycles.hysteresis_area_compression_n_m_s > 0)

    no_lag = characterise(log_of(t, x, linear_damper(v, friction_c=35.0, friction_r=35.0))).segments[0]
    assert abs(no_lag.hysteresis_area_compression_n_m_s) < 5e-3 * expected
    assert abs(no_lag.hysteresis_area_rebound_n_m_s) < 5e-3 * expected


# --- peak-velocity diagram, temperature, serialisation --------------------------------------------


def test_peak_velocity_diagram_one_point_per_segment():
    plan = [(0.8, A_M, 5), (1.6, A_M, 8), (3.2, A_M, 12)]
    t, x, v, _ = multi_test_log(plan, 1000.0)
    result = characterise(log_of(t, x, linear_damper(v, friction_c=35.0, friction_r=35.0)))
    pvp = result.peak_velocity_diagram
    assert list(pvp.segment_index) == [0, 1, 2]
    velocity = np.array([2 * math.pi * f * a for f, a, _ in plan])
    assert pvp.compression_velocity_m_s == pytest.approx(velocity, rel=0.005)
    assert pvp.rebound_velocity_m_s == pytest.approx(-velocity, rel=0.005)
    assert pvp.compression_force_n == pytest.approx(C_N_S_M * velocity + STATIC_N + 35.0, rel=0.005)
    assert pvp.rebound_force_n == pytest.approx(-C_N_S_M * velocity + STATIC_N - 35.0, rel=0.005)
    assert pvp.compression_force_net_n == pytest.approx(pvp.compression_force_n - pvp.static_force_n)
    assert pvp.static_force_n == pytest.approx(STATIC_N, abs=0.3)


def test_temperature_drift_over_the_log_and_per_segment():
    """T = 295 K + 0.02 K/s t + 0.05 K noise: slope within 2 %, start and end within 0.05 K."""
    plan = [(0.8, A_M, 5), (1.6, A_M, 8)]
    t, x, v, _ = multi_test_log(plan, 1000.0)
    rng = np.random.default_rng(7)
    temperature = 295.0 + 0.02 * t
    result = characterise(log_of(t, x, linear_damper(v), temperature_k=temperature + rng.normal(0, 0.05, t.size)))
    drift = result.temperature
    assert drift.slope_k_s == pytest.approx(0.02, rel=0.02)
    assert drift.start_k == pytest.approx(295.0, abs=0.05)
    assert drift.end_k == pytest.approx(temperature[-1], abs=0.05)
    assert drift.change_k == pytest.approx(drift.end_k - drift.start_k)
    assert drift.duration_s == pytest.approx(t[-1])
    for segment in result.segments:
        assert segment.temperature.slope_k_s == pytest.approx(0.02, rel=0.05)
        assert segment.temperature.mean_k == pytest.approx(
            295.0 + 0.02 * 0.5 * (segment.start_s + segment.end_s), abs=0.02
        )
    assert characterise(log_of(t, x, linear_damper(v))).temperature is None


def test_to_dict_is_plain_json_with_decimated_diagrams():
    t, x, v, _ = multi_test_log([(0.8, A_M, 4), (1.6, A_M, 6)], 2000.0)
    result = characterise(log_of(t, x, linear_damper(v), temperature_k=np.full(t.size, 300.0)))
    data = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert len(data["segments"]) == 2
    for segment, source in zip(data["segments"], result.segments, strict=True):
        cvp, work = segment["continuous_velocity_diagram"], segment["work_diagram"]
        assert len(cvp["velocity_m_s"]) == len(cvp["force_n"]) == len(work["displacement_m"]) <= 4000
        assert segment["diagram_stride"] == -(-source.series.t_s.size // 4000)
        assert len(segment["cycles"]["energy_j"]) == source.cycle_count
        assert "series" not in segment
    small = result.to_dict(max_diagram_points=100)
    assert all(len(s["work_diagram"]["force_n"]) <= 100 for s in small["segments"])
    everything = result.to_dict(max_diagram_points=None)
    assert len(everything["segments"][0]["work_diagram"]["force_n"]) == result.segments[0].series.t_s.size
    assert data["options"]["savgol_polyorder"] == 3
    assert data["time_base"]["method"] == "uniform"
    assert data["static_friction"]["low_speed_fit"]["band_compression_m_s"][1] > 0


# --- time base and bad input ----------------------------------------------------------------------


def test_jittered_and_irregular_time_stamps():
    """0.5 % jitter keeps the samples and uses the median step; 30 % irregular steps are resampled
    onto a uniform grid. Either way the frequency stays within 0.5 % and indices refer to the log."""
    rng = np.random.default_rng(8)
    f, rate = 1.6, 2000.0
    n = int(10 * rate / f)
    for spread, method in ((0.005, "median_dt"), (0.3, "resampled")):
        t = np.cumsum(np.full(n, 1 / rate) * (1 + rng.uniform(-spread, spread, n)))
        x = A_M * np.sin(2 * math.pi * f * t)
        result = characterise(log_of(t, x, linear_damper(2 * math.pi * f * A_M * np.cos(2 * math.pi * f * t))))
        assert result.time_base.method == method
        assert any(method.split("_")[0] in w for w in result.warnings)
        segment = result.segments[0]
        assert segment.frequency_hz == pytest.approx(f, rel=0.005)
        assert segment.stroke_m == pytest.approx(2 * A_M, rel=0.005)
        assert 0 <= segment.start_index < segment.end_index <= n
        assert t[segment.start_index] == pytest.approx(segment.start_s, abs=2 / rate)


def test_bad_logs_are_refused_with_a_reason():
    with pytest.raises(CharacterisationError, match="peak-velocity diagram"):
        characterise(
            DynoLog(
                kind="peak_velocity",
                pv_velocity_m_s=np.array([0.1]),
                pv_compression_force_n=np.array([100.0]),
                pv_rebound_force_n=np.array([-100.0]),
            )
        )
    t, x, v, _ = sine(1.6, 0.9, 2000.0)
    with pytest.raises(CharacterisationError, match="shorter than one complete cycle"):
        characterise(log_of(t, x, linear_damper(v)))
    t, x, v, _ = sine(1.6, 4, 2000.0)
    t_bad = t.copy()
    t_bad[100] = t_bad[99]
    with pytest.raises(CharacterisationError, match=r"t_s\[100\]"):
        characterise(log_of(t_bad, x, linear_damper(v)))
    x_bad = x.copy()
    x_bad[7] = np.nan
    with pytest.raises(CharacterisationError, match="x_m has 1 non-finite values, the first at sample 7"):
        characterise(log_of(t, x_bad, linear_damper(v)))
    with pytest.raises(CharacterisationError, match="no cyclic motion"):
        characterise(log_of(t, np.zeros(t.size), np.zeros(t.size)))


def test_absolute_position_and_a_speed_change_without_pause():
    """Position logged 80 mm from midstroke (not centred) and 0.8 Hz switching straight to 1.6 Hz at
    a midstroke crossing: two segments at the right frequencies, centre at the offset, strokes
    unchanged; the log-level static force comes from the slower one."""
    rate, offset = 2000.0, 0.080
    t = np.arange(int((6 / 0.8 + 8 / 1.6) * rate)) / rate
    freq = np.where(t < 6 / 0.8, 0.8, 1.6)
    phase = 2 * math.pi * np.cumsum(freq) / rate
    x = A_M * np.sin(phase)
    v = np.gradient(x, t)
    result = characterise(log_of(t, x + offset, linear_damper(v, friction_c=35.0, friction_r=35.0)))
    assert [round(s.frequency_hz, 3) for s in result.segments] == [0.8, 1.6]
    for segment in result.segments:
        assert segment.centre_m == pytest.approx(offset, abs=1e-5)
        assert segment.stroke_m == pytest.approx(2 * A_M, rel=1e-3)
    assert result.static_friction_segment == 0
    assert result.static_friction.static_force_n == pytest.approx(STATIC_N, abs=0.3)


def test_stamps_printed_to_the_microsecond_are_a_uniform_grid_without_a_warning():
    """A 256 Hz log stamped to six decimals has steps of 3906 and 3907 us: the printing, not the
    rig. It is uniform and warns of nothing; a stamp off by 3 us (three printed digits) still is
    jitter."""
    from app.dyno.signals import time_base

    stamps = np.round(np.arange(2000) / 256.0, 6)
    assert time_base(stamps).method == "uniform"
    late = stamps.copy()
    late[700] += 3e-6
    assert time_base(late).method == "median_dt"
    assert time_base(np.round(np.arange(2000) / 300.0, 4)).method == "uniform"
