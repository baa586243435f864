"""Constant-velocity runs (issue 12, item 4): plateaus of a materials test machine's log from the
model (tests/dyno/ramp_samples.py) against the model's steady force at each speed, both sign
conventions, the static force from a rest or from pairs, and the rule that keeps periodic and
random logs out."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from app.dyno.characterise import characterise
from app.dyno.model import DynoLog
from app.dyno.pipeline import read
from app.physics import load_preset
from app.physics.packing import static_force_n

from . import cycle_samples as cs
from . import ramp_samples as rs

RATES_100HZ = (1.0, 5.0, 10.0, 50.0, 100.0)
RATES_1KHZ = (5.0, 10.0, 50.0, 100.0)
# The force of a plateau is a mean over >= 10 samples of 1 N noise (0.32 N sigma at the fewest)
# plus the gas-slope line's error at midstroke; 1 N is three sigmas of the shortest plateau.
FORCE_TOLERANCE_N = 1.0


def _cases():
    return [
        pytest.param(RATES_100HZ, 100.0, id="100Hz"),
        pytest.param(RATES_1KHZ, 1000.0, id="1kHz"),
    ]


@pytest.mark.parametrize(("rates", "rate_hz"), _cases())
def test_each_plateau_reads_the_models_steady_force(rates, rate_hz):
    sample = rs.ramp_sample(rates, rate_hz, rest_s=0.5)
    log, result = read(sample.text.encode(), "ramps.csv")
    assert log.metadata["Test"] == "Constant velocity"  # the preamble is read as metadata
    assert log.detected["units"]["force"]["unit"] == "kN"
    assert result is not None and result.kind == "constant_velocity"
    assert result.segments == () and result.constant_velocity is not None
    plateaus = result.constant_velocity.plateaus
    found = sorted((pl.direction, round(pl.speed_m_s * 1000.0)) for pl in plateaus)
    assert found == sorted((d, round(r)) for r in rates for d in ("compression", "rebound"))
    for pl in plateaus:
        commanded = round(pl.speed_m_s * 1000.0) / 1000.0
        assert pl.speed_m_s == pytest.approx(commanded, rel=0.005)
        sign = 1.0 if pl.direction == "compression" else -1.0
        expected = rs.steady_force_n(sign * commanded)
        assert abs(pl.force_at_midstroke_n - expected) < FORCE_TOLERANCE_N, (pl.direction, commanded)
        # the gas spring: the force rises as the rod goes in (the preset's ~150 N/m)
        assert 0.0 < pl.gas_slope_n_m < 400.0
        assert pl.stroke_m > 0.005 and pl.end_s > pl.start_s and pl.end_index > pl.start_index
    assert result.constant_velocity.gas_stiffness_n_m == pytest.approx(150.0, rel=0.15)


@pytest.mark.parametrize(("rates", "rate_hz"), _cases())
@pytest.mark.parametrize("position_increases", ["compression", "extension"])
@pytest.mark.parametrize("force_positive", ["compression", "extension"])
def test_sign_conventions_come_back_right(position_increases, force_positive, rates, rate_hz):
    """A position read from a far datum and a force positive in extension are detected
    (app.dyno.direction) and turned, so the plateaus are those of the plain file."""
    plain = rs.ramp_sample(rates, rate_hz)
    turned = rs.ramp_sample(rates, rate_hz, position_increases=position_increases, force_positive=force_positive)
    log, result = read(turned.text.encode(), "turned.csv")
    _, reference = read(plain.text.encode(), "plain.csv")
    direction = log.detected["direction"]
    assert direction["position_increases"]["value"] == position_increases
    assert direction["force_positive"]["value"] == force_positive
    assert direction["position_increases"]["source"] == direction["force_positive"]["source"] == "detected"
    assert result is not None and reference is not None and result.kind == "constant_velocity"
    got = [(pl.direction, pl.speed_m_s, pl.force_at_midstroke_n) for pl in result.constant_velocity.plateaus]
    want = [(pl.direction, pl.speed_m_s, pl.force_at_midstroke_n) for pl in reference.constant_velocity.plateaus]
    assert [g[0] for g in got] == [w[0] for w in want]
    for g, w in zip(got, want, strict=True):
        assert g[1] == pytest.approx(w[1], rel=1e-6) and g[2] == pytest.approx(w[2], abs=1e-6)


def test_static_force_from_a_rest_reading():
    _, result = read(rs.ramp_sample(RATES_100HZ, 100.0).text.encode(), "rest.csv")
    static = result.constant_velocity.static_force
    assert static is not None and static.method == "rest" and static.rest_samples > 100
    # the model reads the gas force at rest (no friction at v = 0), moved to midstroke
    assert static.static_force_n == pytest.approx(static_force_n(load_preset(rs.PRESET)), abs=1.0)
    assert result.peak_velocity_diagram.static_force_n == static.static_force_n


def test_static_force_from_equal_speed_pairs_splits_the_friction_evenly():
    """Without a rest, the two slowest pairs extrapolated to v -> 0: static + (38 - 30) / 2 N and
    34 N of friction each way, the symmetric-friction assumption's answer for the thesis damper."""
    damper = load_preset(rs.PRESET)
    _, result = read(rs.ramp_sample(RATES_100HZ, 100.0, rest_s=0.0).text.encode(), "pairs.csv")
    static = result.constant_velocity.static_force
    assert static is not None and static.method == "symmetric_friction" and static.rest_samples == 0
    half_difference = 0.5 * (damper.friction_compression_n - damper.friction_rebound_n)
    assert static.static_force_n == pytest.approx(static_force_n(damper) + half_difference, abs=1.5)
    mean_friction = 0.5 * (damper.friction_compression_n + damper.friction_rebound_n)
    assert static.friction_compression_n == pytest.approx(mean_friction, abs=2.0)
    assert static.friction_rebound_n == pytest.approx(static.friction_compression_n)
    assert static.pairs == ((0, 1), (2, 3))


def test_no_rest_and_no_pair_gives_no_static_force_and_says_so():
    sample = rs.ramp_sample((20.0,), 1000.0, rest_s=0.0)
    half = sample.motion.steps // 2  # the inward push only
    t = sample.motion.t_s[:half]
    x = np.round(sample.motion.x_m[:half] / rs.POSITION_QUANTUM_M) * rs.POSITION_QUANTUM_M
    log = DynoLog(kind="time_series", t_s=t, x_m=x, force_n=sample.force_n[:half].copy())
    result = characterise(log)
    assert result.kind == "constant_velocity" and len(result.constant_velocity.plateaus) == 1
    assert result.constant_velocity.static_force is None
    assert any("no static force" in w for w in result.warnings)


def test_peak_velocity_diagram_is_one_point_per_run():
    _, result = read(rs.ramp_sample(RATES_100HZ, 100.0).text.encode(), "pvp.csv")
    pvp = result.peak_velocity_diagram
    assert pvp.compression_velocity_m_s == pytest.approx(np.array(RATES_100HZ) / 1000.0, rel=0.005)
    assert pvp.rebound_velocity_m_s == pytest.approx(-np.array(RATES_100HZ) / 1000.0, rel=0.005)
    assert np.all(np.diff(pvp.compression_force_n) > 0) and np.all(np.diff(pvp.rebound_force_n) < 0)
    assert pvp.compression_force_net_n == pytest.approx(pvp.compression_force_n - pvp.static_force_n)
    assert all(math.isnan(f) for f in pvp.frequency_hz)
    body = json.loads(json.dumps(result.to_dict()))
    assert body["kind"] == "constant_velocity" and body["segments"] == [] and body["scatter"] is None
    assert body["peak_velocity_diagram"]["frequency_hz"] == [None] * len(RATES_100HZ)
    runs = body["constant_velocity"]
    assert len(runs["plateaus"]) == 10 and "series" not in runs["plateaus"][0]
    assert runs["runs"] == [[0, 1], [2, 3], [4, 5], [6, 7], [8, 9]]
    assert runs["static_force"]["method"] == "rest" and runs["detection"]["coverage"] > 0.8


@pytest.mark.parametrize(
    "log",
    [
        pytest.param(lambda: cs.periodic_log((cs.Run(2.0, 0.010, 9),), 100.0, 1e-4), id="sine-100Hz-coarse"),
        pytest.param(lambda: cs.periodic_log((cs.Run(2.0, 0.010, 9, crank=True),), 100.0, 1e-4), id="crank-100Hz"),
        pytest.param(lambda: cs.periodic_log((cs.Run(0.1, 0.020, 3),), 1000.0, 1e-5), id="sine-0.1Hz-1kHz"),
        pytest.param(lambda: cs.periodic_log((cs.Run(8.0, 0.003, 9, crank=True),), 100.0, 1e-4), id="crank-8Hz"),
        pytest.param(lambda: cs.random_log("white_noise", 1000.0, 1e-5), id="white-noise"),
        pytest.param(lambda: cs.random_log("random_road", 200.0, 1e-5), id="random-road"),
        pytest.param(lambda: cs.chirp_log(500.0, 1e-5), id="chirp"),
    ],
)
def test_periodic_and_random_logs_are_not_constant_velocity(log):
    """A sine is within 3 % of one speed for a short stretch of each half cycle only, random
    motion for less: their plateau coverage stays far below the 50 % of the rule."""
    result = characterise(log())
    assert result.kind != "constant_velocity" and result.constant_velocity is None


def test_a_clean_ramp_gives_its_own_numbers():
    """Hand-made anchor: 1 s of rest, a push at exactly 10 mm/s over 20 mm, 1 s of rest, at
    1 kHz, force 100 N + 150 N/m x + 2000 N s/m v with no noise: the plateau's speed is 10 mm/s,
    its gas slope 150 N/m, its force at midstroke (x = 0) 100 + 20 = 120 N, and the rest reading
    (100 - 1.5 N at the ends, moved back along 150 N/m) 100 N."""
    dt = 1e-3
    rest = np.full(1000, -0.01)
    push = -0.01 + 0.01 * np.arange(1, 2001) * dt
    x = np.concatenate([rest, push, np.full(1000, 0.01)])
    v = np.concatenate([np.zeros(1000), np.full(2000, 0.01), np.zeros(1000)])
    t = np.arange(x.size) * dt
    log = DynoLog(kind="time_series", t_s=t, x_m=x, force_n=100.0 + 150.0 * x + 2000.0 * v)
    result = characterise(log)
    assert result.kind == "constant_velocity"
    (plateau,) = result.constant_velocity.plateaus
    assert plateau.direction == "compression" and plateau.speed_m_s == pytest.approx(0.01, rel=1e-9)
    assert plateau.gas_slope_n_m == pytest.approx(150.0, rel=1e-6)
    assert plateau.force_at_midstroke_n == pytest.approx(120.0, abs=1e-6)
    assert 1000 < plateau.start_index < plateau.end_index < 3000 and plateau.stroke_m > 0.015
    static = result.constant_velocity.static_force
    assert static is not None and static.method == "rest"
    assert static.static_force_n == pytest.approx(100.0, abs=1e-6)
    assert static.friction_compression_n is None  # no rebound plateau to pair with


def test_a_resampled_ramp_log_maps_its_plateaus_back_to_the_rows():
    """Every 7th row dropped by the logger: the channels are resampled, and the plateaus' indices
    are rows of the log as given (their time stamps are the plateaus' start and end)."""
    sample = rs.ramp_sample((5.0, 50.0), 1000.0, rest_s=0.5)
    keep = np.arange(sample.motion.steps) % 7 != 3
    t = sample.motion.t_s[keep]
    x = np.round(sample.motion.x_m[keep] / rs.POSITION_QUANTUM_M) * rs.POSITION_QUANTUM_M
    log = DynoLog(kind="time_series", t_s=t, x_m=x, force_n=sample.force_n[keep].copy())
    result = characterise(log)
    assert result.time_base.method == "resampled" and result.kind == "constant_velocity"
    assert len(result.constant_velocity.plateaus) == 4
    for pl in result.constant_velocity.plateaus:
        assert abs(t[pl.start_index] - pl.start_s) <= 1.5e-3
        assert abs(t[pl.end_index - 1] - pl.end_s) <= 1.5e-3
        sign = 1.0 if pl.direction == "compression" else -1.0
        expected = rs.steady_force_n(sign * round(pl.speed_m_s * 1000.0) / 1000.0)
        assert abs(pl.force_at_midstroke_n - expected) < FORCE_TOLERANCE_N


def test_a_rest_reading_far_above_the_plateaus_warns_of_negative_friction():
    """The load cell's zero drifted by +60 N during the rests only (a rig re-zeroed between runs):
    the rest reading is above the slowest compression force, friction in compression comes out
    below zero, and the sanity check says so."""
    sample = rs.ramp_sample((1.0, 5.0, 10.0), 100.0, rest_s=1.0)
    resting = sample.motion.v_m_s == 0.0
    x = np.round(sample.motion.x_m / rs.POSITION_QUANTUM_M) * rs.POSITION_QUANTUM_M
    log = DynoLog(kind="time_series", t_s=sample.motion.t_s, x_m=x, force_n=sample.force_n + 60.0 * resting)
    result = characterise(log)
    static = result.constant_velocity.static_force
    assert static.method == "rest" and static.friction_compression_n < -5.0
    assert any("friction in compression" in w and "< 0" in w for w in result.warnings)


@pytest.mark.parametrize("name", sorted(rs.COMMITTED))
def test_the_committed_constant_velocity_samples_are_the_generators_and_read_as_such(name):
    """tests/data/dyno/ramps/ holds what the generator writes; each reads as five runs at their
    rates, the directions decided from the gas force whichever way the file writes them."""
    content = (rs.HERE / name).read_text()
    assert content == rs.committed_text(name), "run python -m tests.dyno.ramp_samples"
    log, result = read(content.encode(), name)
    spec = rs.COMMITTED[name]
    assert result is not None and result.kind == "constant_velocity" and result.constant_velocity is not None
    speeds = sorted({round(pl.speed_m_s * 1000.0) for pl in result.constant_velocity.plateaus})
    assert speeds == sorted(round(r) for r in spec["rates_mm_s"])
    for axis in ("position_increases", "force_positive"):
        decided = log.detected["direction"][axis]
        assert (decided["value"], decided["source"]) == (spec.get(axis, "compression"), "detected")
