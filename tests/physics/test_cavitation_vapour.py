"""Cavitation with consequences (issue 13 item 2; docs/physics.md 12.9).

Thesis 6.3: a monotube at 5 bar makes its compression force by lowering the rebound chamber's
pressure, which the flag-only model takes below absolute zero. With ``effects.cavitation =
"vapour"`` the chamber holds the vapour pressure instead and a vapour volume opens; the flow must
refill it before pressure builds again.
"""

from __future__ import annotations

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, SineMotion, load_preset, parse_damper, preset_data, simulate
from app.physics.parameters import ATMOSPHERIC_PRESSURE_PA as P0

MONOTUBE = "cane-creek-double-barrel-monotube"
# The settings and motion of the chapter 6 cavitation check (tests/physics/test_chapter6.py).
CAVITATION_SETTINGS = AdjusterSettings(ls_compression_clicks=12, hs_compression_turns=4.0)
STEPS = 1000
MOTION = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=2, steps_per_cycle=STEPS)


def charged(bar: float):
    data = preset_data(MONOTUBE)
    data["gas"]["charge_pressure_pa_gauge"] = bar * 1e5
    return parse_damper(data)


@pytest.fixture(scope="module")
def runs():
    damper = charged(5.0)
    return {
        name: simulate(damper, CAVITATION_SETTINGS, MOTION, effects)
        for name, effects in {
            "flag": Effects(),
            "vapour": Effects(cavitation="vapour"),
            "both": Effects(cavitation="vapour", compressibility=True),
        }.items()
    }


def test_the_flag_model_goes_below_absolute_zero(runs):
    """The premise: without the vapour law the rebound chamber falls below any physical pressure."""
    assert np.min(runs["flag"].p_rebound_pa + P0) < 0.0
    assert runs["flag"].summary["max_vapour_volume_m3"] == 0.0


@pytest.mark.parametrize("name", ["vapour", "both"])
def test_no_absolute_pressure_below_the_vapour_pressure(runs, name):
    result = runs[name]
    p_vap_gauge = load_preset(MONOTUBE).fluid.vapour_pressure_pa_abs - P0
    for key in ("p_compression_pa", "p_rebound_pa", "p_valve_pa", "p_passage_pa"):
        assert np.min(result.arrays[key]) >= p_vap_gauge, key
    held = result.vapour_volume_m3 > 0.0
    assert held.any()
    np.testing.assert_array_equal(result.p_rebound_pa[held], p_vap_gauge)
    assert np.all(result.cavitation[held])


@pytest.mark.parametrize("name", ["vapour", "both"])
def test_force_is_lost_where_the_chamber_holds_vapour(runs, name):
    """F = P_c A_c - P_r A_r + ...: holding P_r at the vapour pressure, above the flag model's, lowers
    the compression force on those steps (by (P_vap - P_r,flag) A_r, the flag model's P_r being lower)."""
    flag, result = runs["flag"], runs[name]
    below = flag.p_rebound_pa + P0 < load_preset(MONOTUBE).fluid.vapour_pressure_pa_abs
    held = result.vapour_volume_m3 > 0.0
    both = below & held
    assert both.sum() > 0.5 * below.sum()
    assert np.all(result.force_n[both] < flag.force_n[both])
    assert result.summary["peak_compression_force_n"] < 0.9 * flag.summary["peak_compression_force_n"]


@pytest.mark.parametrize("name", ["vapour", "both"])
def test_the_vapour_volume_returns_to_zero_within_each_cycle(runs, name):
    result = runs[name]
    for cycle in range(2):
        volume = result.vapour_volume_m3[cycle * STEPS : (cycle + 1) * STEPS]
        assert volume.max() > 0.0 and volume.min() == 0.0
    # It opens in compression and is refilled: none is left over the rebound stroke's peak speed.
    peak_rebound = np.argmin(result.v_m_s)
    assert result.vapour_volume_m3[peak_rebound] == 0.0


def test_vapour_volume_grows_as_the_displaced_volume_the_circuit_cannot_pass():
    """Incompressible oil: while the chamber holds vapour, dV_vap = dt (A_r v - Q_circuit - Q_leak)."""
    damper = charged(5.0)
    result = simulate(damper, CAVITATION_SETTINGS, MOTION, Effects(cavitation="vapour"))
    dt = result.t_s[1] - result.t_s[0]
    volume = result.vapour_volume_m3
    flow = result.q_valve_m3_s + result.q_bleed_m3_s + result.q_leak_m3_s
    expected = dt * (damper.rebound_area_m2 * result.v_m_s - flow)
    held = np.flatnonzero(volume[1:] > 0.0) + 1
    scale = dt * damper.rebound_area_m2 * float(np.max(np.abs(result.v_m_s)))
    np.testing.assert_allclose(volume[held] - volume[held - 1], expected[held], atol=1e-9 * scale)


def test_at_10_bar_nothing_changes():
    """Thesis 6.3: 10 bar prevents the cavitation, so the vapour law never acts and the forces are the
    flag model's (to the solver's tolerance: the vapour path solves the same balance by another code path)."""
    damper = charged(10.0)
    flag = simulate(damper, CAVITATION_SETTINGS, MOTION, Effects())
    vapour = simulate(damper, CAVITATION_SETTINGS, MOTION, Effects(cavitation="vapour"))
    assert vapour.summary["max_vapour_volume_m3"] == 0.0 and vapour.summary["cavitation_steps"] == 0
    np.testing.assert_allclose(vapour.force_n, flag.force_n, rtol=1e-9, atol=1e-6)


def test_twin_tube_vapour_is_the_flag_model_bit_for_bit():
    """A twin tube's solved chamber is upstream of its circuit, above the gas pressure, so it never
    reaches the vapour pressure: 'vapour' leaves it on the thesis code path."""
    twin = load_preset("cane-creek-double-barrel")
    flag = simulate(twin, motion=MOTION)
    vapour = simulate(twin, motion=MOTION, effects=Effects(cavitation="vapour"))
    for key, values in flag.arrays.items():
        np.testing.assert_array_equal(vapour.arrays[key], values, err_msg=key)


def test_the_summary_warns_in_words_of_the_vapour_law(runs):
    notes = " ".join(runs["vapour"].summary["warnings"])
    assert "vapour pressure" in notes and "does not model" not in notes


def test_cli_takes_both_switches_as_flags_and_by_dotted_path(capsys):
    import json

    from app.physics.cli import main

    motion = ["--frequency-hz", "3.2", "--amplitude-mm", "13", "--steps-per-cycle", "200"]
    outputs = []
    for argv in (
        ["--compressibility", "--cavitation", "vapour"],
        ["--set", "effects.compressibility=true", "--set", "effects.cavitation=vapour"],
        [],
    ):
        assert main(["solve", "--preset", MONOTUBE, *motion, *argv]) == 0
        outputs.append(json.loads(capsys.readouterr().out))
    assert outputs[0]["force_n"] == outputs[1]["force_n"] != outputs[2]["force_n"]
    sine = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=200)
    expected = simulate(load_preset(MONOTUBE), motion=sine, effects=Effects(compressibility=True, cavitation="vapour"))
    assert outputs[0]["force_n"] == expected.force_n.tolist()
    assert outputs[0]["bulk_modulus_pa"] == expected.bulk_modulus_pa.tolist()
    assert main(["solve", "--preset", "cane-creek-double-barrel", *motion, "--compressibility"]) == 0
    twin = json.loads(capsys.readouterr().out)
    expected = simulate(load_preset("cane-creek-double-barrel"), motion=sine, effects=Effects(compressibility=True))
    assert twin["force_n"] == expected.force_n.tolist()
    assert twin["q_other_circuit_m3_s"] == expected.arrays["q_other_circuit_m3_s"].tolist()
