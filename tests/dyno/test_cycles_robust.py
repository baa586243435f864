"""Steady cycles on coarse, quantised, low-rate position; non-periodic input never a cycle; the
physics sanity checks (issue 12, items 6 and 7).

The logs come from the model (tests/dyno/cycle_samples.py: ``app.physics.simulate`` with the
preset ``cane-creek-double-barrel``), recorded as rigs record them; the expected counts are the
commanded ones.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from app.dyno import cycles as cyc
from app.dyno import sanity
from app.dyno.characterise import CharacteriseOptions, characterise

from . import cycle_samples as cs

SINE_2HZ = (cs.Run(2.0, 0.010, 9),)
CRANK_2HZ = (cs.Run(2.0, 0.010, 9, crank=True),)


def _segments(result):
    return [(sg.cycle_count, round(sg.frequency_hz, 3)) for sg in result.segments]


@pytest.mark.parametrize("runs", [SINE_2HZ, CRANK_2HZ], ids=["sine", "crank"])
def test_100hz_with_a_tenth_of_a_millimetre_keeps_all_nine_steady_cycles(runs):
    """The issue's finding: 9 steady cycles of a 100 Hz log with 0.1 mm position resolution must
    all be found; the ramps are trimmed as start-up and stop."""
    result = characterise(cs.periodic_log(runs, 100.0, 1e-4))
    assert result.kind == "periodic"
    assert _segments(result) == [(9, 2.0)]
    assert [t.reason for t in result.trimmed] == ["start-up", "stop"]
    assert result.detection is not None
    assert result.detection.position_step_m == pytest.approx(1e-4, rel=1e-6)
    assert result.segments[0].stroke_m == pytest.approx(2 * 0.010, abs=1e-4)  # a crank's stroke is 2 r too


@pytest.mark.parametrize(
    ("rate_hz", "step_m", "run"),
    [
        (100.0, 1e-4, cs.Run(8.0, 0.003, 9, crank=True)),  # 12.5 samples a cycle, 60 steps a stroke
        (100.0, 2e-4, cs.Run(8.0, 0.006, 9, crank=True)),
        (200.0, 2e-4, cs.Run(3.0, 0.003, 9)),  # 15 steps a stroke
        (200.0, 2e-4, cs.Run(3.0, 0.003, 9, crank=True)),
    ],
)
def test_coarse_readings_that_once_split_a_steady_run(rate_hz, step_m, run):
    """Guards against tolerances the quantisation defeats: with a fixed 1 % on period and stroke
    these runs came out as 1 or 2 'steady' cycles; the tolerance now widens by what the reading blurs."""
    result = characterise(cs.periodic_log((run,), rate_hz, step_m))
    assert [sg.cycle_count for sg in result.segments] == [9]
    assert result.segments[0].frequency_hz == pytest.approx(run.frequency_hz, rel=2e-3)


@pytest.mark.parametrize("rate_hz", [200.0, 500.0, 1000.0])
@pytest.mark.parametrize("step_m", [1e-5, 5e-5, 1e-4, 2e-4])
@pytest.mark.parametrize("runs", [SINE_2HZ, CRANK_2HZ], ids=["sine", "crank"])
def test_rate_and_resolution_grid(rate_hz, step_m, runs):
    result = characterise(cs.periodic_log(runs, rate_hz, step_m))
    assert _segments(result) == [(9, 2.0)]
    assert result.warnings == ()


def test_amplitude_and_frequency_steps_give_one_segment_each():
    runs = (cs.Run(1.0, 0.010, 6), cs.Run(2.0, 0.010, 8), cs.Run(2.0, 0.020, 7, crank=True))
    result = characterise(cs.periodic_log(runs, 200.0, 1e-4))
    assert _segments(result) == [(6, 1.0), (8, 2.0), (7, 2.0)]
    strokes = [sg.stroke_m for sg in result.segments]
    assert strokes[:2] == pytest.approx([0.020, 0.020], abs=2e-4)
    assert strokes[2] == pytest.approx(0.040, abs=2e-4)
    assert [t.reason for t in result.trimmed] == ["start-up", "transition", "transition", "stop"]


@pytest.mark.parametrize("kind", ["white_noise", "random_road"])
@pytest.mark.parametrize(("rate_hz", "step_m"), [(100.0, 1e-4), (500.0, 2e-4), (1000.0, 1e-5)])
def test_random_excitation_is_random_never_a_cycle(kind, rate_hz, step_m):
    """Guards against 'white noise accepted as 1 cycle at 5 Hz': no segment, kind random, the
    scatter of every sample, and a note that says why."""
    log = cs.random_log(kind, rate_hz, step_m)
    result = characterise(log)
    assert result.kind == "random"
    assert result.segments == ()
    assert result.scatter is not None
    assert result.scatter.v_m_s.size == log.samples
    assert result.detection is not None and result.detection.autocorrelation_peak is not None
    assert result.detection.autocorrelation_peak < CharacteriseOptions().periodicity_threshold
    assert any("no steady cycles" in w and "random excitation" in w for w in result.warnings)
    body = result.to_dict()
    assert body["kind"] == "random" and body["segments"] == []
    assert len(body["scatter"]["velocity_m_s"]) == len(body["scatter"]["force_n"]) <= 4000
    json.dumps(body)


def test_random_scatter_velocity_follows_the_motion():
    """The scatter's velocity is dx/dt of the (quantised) position: close to the model's."""
    t, x, v, a = cs.random_motion("random_road", 500.0)
    log = cs.record(t, x, cs.model_force(t, x, v, a), 1e-5)
    result = characterise(log)
    assert result.scatter is not None
    inner = slice(100, -100)
    error = result.scatter.v_m_s[inner] - v[inner]
    assert float(np.sqrt(np.mean(error**2))) < 0.02 * float(np.std(v))


@pytest.mark.parametrize(("rate_hz", "step_m"), [(100.0, 1e-4), (1000.0, 1e-5)])
def test_a_chirp_has_no_steady_cycles(rate_hz, step_m):
    """A sweep's cycles each match their neighbours to ~1 % at its fast end, but the period drifts
    through every run: no segment."""
    result = characterise(cs.chirp_log(rate_hz, step_m))
    assert result.segments == ()
    assert result.kind == "random"


def test_quantisation_step_of_quantised_and_continuous_positions():
    _, x, _, _ = cs.periodic_motion(SINE_2HZ, 500.0)
    assert cyc.quantisation_step(np.round(x / 1e-4) * 1e-4) == pytest.approx(1e-4, rel=1e-6)
    noisy = x + np.random.default_rng(3).normal(0.0, 5e-6, x.size)
    assert cyc.quantisation_step(noisy) == 0.0


def test_relative_drift_and_self_similarity():
    assert cyc.relative_drift(np.array([1.0, 1.01, 0.99, 1.0])) < 0.01
    assert cyc.relative_drift(np.array([1.0, 0.99, 0.98, 0.97])) == pytest.approx(0.03 / 0.985, rel=1e-9)
    k = np.arange(2000, dtype=float)
    periodic = np.sin(2 * np.pi * k / 100.0)
    assert cyc.self_similarity(periodic, 0.0, 1999.0, 100.0) > 0.999
    noise = np.random.default_rng(0).normal(size=2000)
    assert abs(cyc.self_similarity(noise, 0.0, 1999.0, 100.0)) < 0.1


# --- sanity checks -------------------------------------------------------------------------------


def _clean(rate_hz: float = 200.0):
    t, x, v, a, force = cs.periodic_arrays(SINE_2HZ, rate_hz)
    return t, x, v, a, force


def test_a_clean_log_raises_no_warning():
    """Every check silent: quantised position, a correct velocity column, a stated rate that is the
    time stamps' rate."""
    t, x, v, _, force = _clean()
    log = cs.record(t, x, force, 1e-4, v=v, metadata={"Sample rate": "200 Hz"})
    result = characterise(log)
    assert [sg.cycle_count for sg in result.segments] == [9]
    assert result.warnings == ()
    assert result.segments[0].velocity.column_to_dx_dt == pytest.approx(1.0, abs=0.02)


def test_negative_friction_is_a_warning():
    """A static force given far above the gas force leaves the compression friction negative."""
    result = characterise(
        cs.periodic_log(SINE_2HZ, 200.0, 1e-4),
        CharacteriseOptions(static_force_method="given", static_force_n=120.0),
    )
    assert result.static_friction is not None and result.static_friction.friction_compression_n < 0
    assert any("friction in compression" in w and "< 0" in w for w in result.warnings)


def test_negative_energy_per_cycle_is_a_warning():
    """Position written the other way round (falls in compression) and taken as it is: the loop
    runs backwards."""
    t, x, _, _, force = _clean()
    result = characterise(cs.record(t, -x, force, 1e-4))
    assert result.segments[0].energy_per_cycle_j < 0
    assert any("energy per cycle" in w and "<= 0" in w for w in result.warnings)


def test_static_force_far_from_the_rest_reading_is_a_warning():
    """The load cell read 2x the gas force while the rod rested (a tare applied only while moving):
    the fit and the rest reading disagree by more than the tolerance."""
    t, x, _, _, force = _clean()
    moving = np.abs(x) > 0
    rest_offset_n = 30.0
    log = cs.record(t, x, np.where(moving, force, force + rest_offset_n), 1e-4)
    result = characterise(log)
    messages = [w for w in result.warnings if "force read at rest" in w]
    assert len(messages) == 1
    assert "start" in messages[0]
    clean = characterise(cs.record(t, x, force, 1e-4))
    assert not any("force read at rest" in w for w in clean.warnings)


@pytest.mark.parametrize(
    ("factor", "looks_like"), [(0.1, "a cm/s column read as mm/s"), (10.0, "a mm/s column read as cm/s")]
)
def test_velocity_column_off_by_a_unit_factor_is_a_warning(factor, looks_like):
    t, x, v, _, force = _clean()
    result = characterise(cs.record(t, x, force, 1e-4, v=factor * v))
    assert result.segments[0].velocity.column_to_dx_dt == pytest.approx(factor, rel=0.02)
    assert any(looks_like in w for w in result.warnings)


@pytest.mark.parametrize(
    ("metadata", "detected"),
    [({"Sample rate": "1 kHz"}, {}), ({"Scan Rate (Hz)": "1000"}, {}), ({}, {"sample_rate_column_hz": 1000.0})],
)
def test_stated_sampling_rate_against_the_time_base(metadata, detected):
    """A log resampled to 200 Hz whose file still names its own 1 kHz rate."""
    t, x, _, _, force = _clean()
    log = replace(cs.record(t, x, force, 1e-4, metadata=metadata), detected=detected)
    result = characterise(log)
    messages = [w for w in result.warnings if "states 1000 Hz" in w]
    assert len(messages) == 1 and "200 Hz" in messages[0]


def test_sanity_unit_rules():
    assert sanity.friction(None, 3.0, -2.0, 5.0) == []
    assert len(sanity.friction(0, -6.0, -7.0, 5.0)) == 2
    assert sanity.energy(0, 1e-3) == [] and sanity.energy(0, 0.0)
    assert sanity.static_against_rest(30.0, 23.0, "start", 15.0, 0.3, 100) == []
    assert "2 times it" in sanity.static_against_rest(46.2, 23.1, "start", 15.0, 0.3, 100)[0]
    assert sanity.velocity_column(0, 1.05, 0.1) == []
    assert "in/s column read as m/s" in sanity.velocity_column(0, 1 / 0.0254, 0.1)[0]
    assert sanity.stated_sample_rates({"Operator": "A. Smith", "fs": "2,5 kHz"}, {}) == [("metadata 'fs'", 2500.0)]
    assert sanity.sample_rate([("x", 1000.5)], 1000.0, 0.01) == []


def test_checks_on_a_log_with_gaps_that_is_resampled():
    """Samples dropped by the logger (every 7th): the channels are resampled, the cycles are still
    found and the rest check still reads the rest parts, now on the working grid. (At 200 Hz the
    low-speed fit has two distinct phases a direction and a resampled grid moves them: its static
    force is then off by 50 N and the check says so, rightly; 500 Hz gives it 54 samples.)"""
    t, x, _, _, force = _clean(500.0)
    keep = np.arange(t.size) % 7 != 3
    moving = np.abs(x) > 0
    tared = cs.record(t[keep], x[keep], np.where(moving, force, force + 30.0)[keep], 1e-5)
    result = characterise(tared)
    assert result.time_base.method == "resampled"
    assert [sg.cycle_count for sg in result.segments] == [9]
    assert sum("force read at rest" in w for w in result.warnings) == 1
    clean = characterise(cs.record(t[keep], x[keep], force[keep], 1e-5))
    assert [w.split(";")[0] for w in clean.warnings] == ["time steps vary by up to 100 % of the median 0.002 s"]
