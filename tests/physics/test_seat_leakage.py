"""Valve seat leakage (issue 13 item 4, first part; docs/physics.md 12.4).

A laminar leak Q_s = G s, G = pi D_v h^3 / (12 mu L) (plane-Poiseuille gap flow, Merritt 1967),
crosses each valve's seat beside the valve. The expectations are written from that law: the knee
flow is the crack flow plus G F_p / A_v, the leak carries flow the bleed would otherwise carry, and
with G -> 0 the thesis model comes back.
"""

from __future__ import annotations

import copy
import json
import math
from typing import Any

import numpy as np
import pytest

from app.physics import (
    AdjusterSettings,
    DamperInputError,
    Effects,
    SineMotion,
    kernel,
    load_preset,
    parse_damper,
    preset_data,
    simulate,
)
from app.physics.cli import main
from app.physics.packing import A_V, CIRCUIT_BASE, CIRCUIT_SIZE, F_PRELOAD, ROW_SIZE, SEAT_BASE, pack
from app.physics.parameters import SEAT_LEAKAGE_GAP_M
from app.physics.results import knee_velocity_m_s
from app.physics.sweep import SweepSpec, run_sweep
from tests.physics.test_friction_smooth import BASELINE_CASES, BASELINE_SHA256, outputs_digest

TWIN_TUBE = "cane-creek-double-barrel"
MONOTUBE = "cane-creek-double-barrel-monotube"
DIRECTIONS = ("compression", "rebound")
LEAK = Effects(seat_leakage=True)
KNEE_TEST = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=2000)  # thesis 6.1.2
FULL_SOFT = AdjusterSettings(ls_compression_clicks=24, ls_rebound_clicks=24)  # clicks out from full stiff


def damper_with(name: str = TWIN_TUBE, **circuit_update: Any):
    """The preset with the same circuit fields set in both directions."""
    data = copy.deepcopy(preset_data(name))
    for direction in DIRECTIONS:
        data["valves"][direction].update(circuit_update)
    return parse_damper(data)


def conductance(circuit, mu: float) -> float:
    """G = pi D_v h^3 / (12 mu L) [m^3/s per Pa], written from the law."""
    return math.pi * circuit.valve_diameter_m * circuit.seat_leakage_gap_m**3 / (12.0 * mu * circuit.seat_land_length_m)


def quasi_static_drop(row: np.ndarray, direction: str, speeds: np.ndarray) -> np.ndarray:
    """Piston pressure difference [Pa] at steady speeds [m/s] (no inertia), from the kernel's step."""
    b = CIRCUIT_BASE + (0 if direction == "compression" else CIRCUIT_SIZE)
    out = np.empty(speeds.size)
    for i, speed in enumerate(speeds):
        regime, th, _, _, _, ok = kernel.solve_step(row, b, speed, 0.0, 1.0, False, -1, 0.0, 1e-13, 1e-11, 200)
        assert ok
        q, _, drop, _, _, _, _, _ = kernel.circuit_state(row, b, regime, th)
        dp, _ = kernel.passage_drop(row, q, 0.0, 1.0, False)
        out[i] = drop + dp
    return out


def slope_fall_at_the_knee(row: np.ndarray, direction: str) -> tuple[float, float]:
    """(slope just below the knee / slope just above it [-], velocity of the steepest nose slope
    [m/s]) of the quasi-static pressure-velocity curve, slopes d(dP)/dv by central differences
    1e-4 m/s apart either side of the knee."""
    knee = knee_velocity_m_s(row, direction)
    h = 1e-4
    below = quasi_static_drop(row, direction, np.array([knee - 3 * h, knee - 2 * h]))
    above = quasi_static_drop(row, direction, np.array([knee + 2 * h, knee + 3 * h]))
    return float(((below[1] - below[0]) / h) / ((above[1] - above[0]) / h)), knee


def slope_span_m_s(row: np.ndarray, direction: str) -> float:
    """Velocity span [m/s] over which the local slope d(dP)/dv falls from 90 % to 10 % of its peak
    below the knee (grid 5e-5 m/s)."""
    speeds = np.linspace(1e-4, 0.3, 6000)
    slope = np.gradient(quasi_static_drop(row, direction, speeds), speeds)
    top = int(np.argmax(slope))
    after = slope[top:]
    return float(
        speeds[top + int(np.argmax(after < 0.1 * slope[top]))] - speeds[top + int(np.argmax(after < 0.9 * slope[top]))]
    )


# ---------------------------------------------------------------- off: the thesis model, bit for bit


def test_off_by_default_reproduces_the_code_before_the_seat_leak_bit_for_bit():
    assert Effects().seat_leakage is False
    assert outputs_digest(BASELINE_CASES) == BASELINE_SHA256


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_seat_parameters_change_nothing_while_the_switch_is_off(name):
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1)
    base = simulate(load_preset(name), AdjusterSettings(), motion, Effects())
    other = simulate(damper_with(name, seat_leakage_gap_m=3e-4, seat_land_length_m=2e-4), AdjusterSettings(), motion)
    for key, values in base.arrays.items():
        np.testing.assert_array_equal(other.arrays[key], values, err_msg=key)


def test_off_packs_zero_conductances_and_on_packs_the_law():
    damper = load_preset(TWIN_TUBE)
    off = pack(damper, AdjusterSettings(), Effects())
    on = pack(damper, AdjusterSettings(), LEAK)
    assert off.shape == on.shape == (ROW_SIZE,)
    assert off[[SEAT_BASE, SEAT_BASE + 1]].tolist() == [0.0, 0.0]
    mu = damper.fluid.dynamic_viscosity_pa_s
    for i, direction in enumerate(DIRECTIONS):
        assert on[SEAT_BASE + i] == pytest.approx(conductance(getattr(damper.valves, direction), mu), rel=1e-14)
    rest = np.setdiff1d(np.arange(ROW_SIZE), [SEAT_BASE, SEAT_BASE + 1])
    np.testing.assert_array_equal(off[rest], on[rest])


# ---------------------------------------------------------------- the law


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
@pytest.mark.parametrize("topology", ["series", "parallel"])
def test_a_vanishing_gap_recovers_the_thesis_model(name, topology):
    """h = 1e-7 m gives G ~ 1e-21 m^3/(s Pa): a leak 1e-10 of the flow at the knee."""
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1)
    base = simulate(damper_with(name, topology=topology), AdjusterSettings(), motion, Effects())
    tiny = simulate(damper_with(name, topology=topology, seat_leakage_gap_m=1e-7), AdjusterSettings(), motion, LEAK)
    np.testing.assert_allclose(tiny.force_n, base.force_n, rtol=1e-8, atol=1e-8)
    np.testing.assert_array_equal(tiny.arrays["valve_open"], base.arrays["valve_open"])


@pytest.mark.parametrize("topology", ["series", "parallel"])
def test_the_knee_flow_is_the_crack_flow_plus_the_seat_leak_at_the_crack_drop(topology):
    """Series: at the crack the bleed and the seat both see s = F_p / A_v, so the knee's circuit flow
    is C_b sqrt(s) + G s. Parallel: the leak also passes the orifice; the knee flow still grows by
    G s (to first order in the orifice drop of so small a flow)."""
    damper = damper_with(topology=topology)
    base, on = pack(damper, AdjusterSettings(), Effects()), pack(damper, AdjusterSettings(), LEAK)
    for i in range(len(DIRECTIONS)):
        b = CIRCUIT_BASE + i * CIRCUIT_SIZE
        s_crack = on[b + F_PRELOAD] / on[b + A_V]
        q_base = kernel.circuit_state(base, b, kernel.CLOSED, kernel.crack_flow(base, b))[0]
        q_on = kernel.circuit_state(on, b, kernel.CLOSED, kernel.crack_flow(on, b))[0]
        rel = 1e-12 if topology == "series" else 1e-2
        assert q_on - q_base == pytest.approx(on[SEAT_BASE + i] * s_crack, rel=rel)
        # The crack is where the closed and the open branches meet: equal flows at y = 0.
        q_open = kernel.circuit_state(on, b, kernel.OPEN, 0.0)[0]
        assert q_open == pytest.approx(q_on, rel=1e-13)


def test_the_slope_falls_less_at_the_knee_with_a_larger_gap():
    """Below the crack Q = C_b sqrt(s) + G s: the leak makes the nose more nearly linear, so the slope
    just below the knee is lower while the valve's slope above it is nearly the same. Measured at the
    medium setting: the slope falls 26x at the crack without the leak, 23x at half and 11x at the
    default gap."""
    falls = [
        slope_fall_at_the_knee(pack(damper_with(seat_leakage_gap_m=gap), AdjusterSettings(), LEAK), "compression")[0]
        for gap in (1e-7, 0.5 * SEAT_LEAKAGE_GAP_M, SEAT_LEAKAGE_GAP_M)
    ]
    assert falls[0] > 20.0
    assert falls[0] > falls[1] > falls[2]
    assert falls[2] < 12.0


def test_a_constant_gap_does_not_spread_the_slope_fall_over_a_velocity_range():
    """What the law does not do (docs/physics.md 12.4): with a constant gap the nose slope still rises
    up to the crack and falls there within one grid step, so the 90 %-10 % span stays at the grid
    spacing; a knee spread over a range needs a leak that grows with pressure or valve dynamics."""
    for gap in (1e-7, SEAT_LEAKAGE_GAP_M):
        row = pack(damper_with(seat_leakage_gap_m=gap), AdjusterSettings(), LEAK)
        assert abs(slope_span_m_s(row, "compression")) <= 2e-4


def test_the_default_gap_puts_the_full_soft_knee_at_the_thesis_s_0_09_m_s_at_1_6_hz():
    """A calibration, not a prediction: h = 0.155 mm over a 1 mm land was chosen to put the knee at
    full-soft low speed near the ~0.09 m/s of the thesis's bleed tests (section 6.1.2), from 0.058."""
    damper = load_preset(TWIN_TUBE)
    base = simulate(damper, FULL_SOFT, KNEE_TEST, Effects())
    on = simulate(damper, FULL_SOFT, KNEE_TEST, LEAK)
    assert base.summary["knee_velocity_compression_m_s"] == pytest.approx(0.0576, abs=5e-4)
    assert on.summary["knee_velocity_compression_m_s"] == pytest.approx(0.090, abs=1.5e-3)
    assert on.summary["knee_velocity_rebound_m_s"] == pytest.approx(0.090, abs=1.5e-3)
    # The run's valve first lifts at about that speed (the quasi-static knee; inertia moves it a little).
    v = on.arrays["v_m_s"]
    opened = (on.arrays["valve_open"] > 0) & (v > 0)
    assert v[opened].min() == pytest.approx(on.summary["knee_velocity_compression_m_s"], rel=0.05)
    # Still open on about half the steps at 1.6 Hz (0.13 m/s peak), where the thesis saw no opening:
    # measured 0.71 -> 0.51 in compression.
    assert 0.4 < on.summary["compression_valve_open_fraction"] < base.summary["compression_valve_open_fraction"] - 0.1


def test_at_0_8_hz_full_soft_the_valves_no_longer_open():
    """Thesis 6.1.2: at full-soft low speed "the high speed valves did not open at all"; the thesis
    model opens them on about 30 % of the steps of the 0.8 Hz test, the calibrated leak on none."""
    damper = load_preset(TWIN_TUBE)
    motion = SineMotion(amplitude_m=0.013, frequency_hz=0.8, cycles=1, steps_per_cycle=1000)
    base = simulate(damper, FULL_SOFT, motion, Effects())
    on = simulate(damper, FULL_SOFT, motion, LEAK)
    for direction in DIRECTIONS:
        assert base.summary[f"{direction}_valve_open_fraction"] > 0.25
        assert on.summary[f"{direction}_valve_open_fraction"] == 0.0


def test_the_seat_carries_g_times_the_valve_drop_beside_the_bleed_and_valve():
    """Volume balance: A_flow |v| = Q_v + Q_b + Q_s + Q_lp, so the seat flow is what the outputs leave
    over; it must be G s with s = P_v - P_t, the valve's drop (twin tube, compression)."""
    damper = load_preset(TWIN_TUBE)
    on = simulate(damper, AdjusterSettings(), KNEE_TEST, LEAK)
    a = on.arrays
    q_seat = a["q_total_m3_s"] - a["q_leak_m3_s"] - a["q_valve_m3_s"] - a["q_bleed_m3_s"]
    compressing = a["v_m_s"] > 0.01
    g = conductance(damper.valves.compression, damper.fluid.dynamic_viscosity_pa_s)
    expected = g * (a["p_valve_pa"] - a["p_passage_pa"])
    scale = np.abs(a["q_total_m3_s"][compressing])
    np.testing.assert_allclose(q_seat[compressing], expected[compressing], rtol=0, atol=float(scale.max()) * 1e-9)
    assert np.all(q_seat[compressing] > 0.0)


def test_knee_velocity_follows_the_row():
    row = pack(load_preset(TWIN_TUBE), FULL_SOFT, LEAK)
    assert knee_velocity_m_s(row, "compression") == pytest.approx(0.090, abs=1.5e-3)


# ---------------------------------------------------------------- bounds and convergence


@pytest.mark.parametrize(
    ("field", "value"), [("seat_leakage_gap_m", 0.0), ("seat_leakage_gap_m", 1e-3), ("seat_land_length_m", 1e-6)]
)
def test_out_of_bound_seat_geometry_is_refused_naming_the_field(field, value):
    with pytest.raises(DamperInputError) as refusal:
        damper_with(**{field: value})
    assert field in str(refusal.value.field)


def test_seat_leak_with_the_reynolds_law_is_refused_naming_the_switch():
    with pytest.raises(ValueError, match="seat_leakage"):
        Effects(discharge="reynolds", seat_leakage=True)


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
@pytest.mark.parametrize("topology", ["series", "parallel"])
@pytest.mark.parametrize("gap", [1e-6, SEAT_LEAKAGE_GAP_M, 5e-4])
@pytest.mark.parametrize(
    "settings",
    [
        AdjusterSettings(),
        AdjusterSettings(ls_compression_clicks=0, ls_rebound_clicks=0, hs_compression_turns=0.0, hs_rebound_turns=0.0),
        AdjusterSettings(
            ls_compression_clicks=24, ls_rebound_clicks=24, hs_compression_turns=4.0, hs_rebound_turns=4.0
        ),
    ],
)
def test_every_step_converges_over_slow_and_hard_sines(name, topology, gap, settings):
    damper = damper_with(name, topology=topology, seat_leakage_gap_m=gap)
    for motion in (
        SineMotion(amplitude_m=0.013, frequency_hz=0.5, cycles=1, steps_per_cycle=400),
        SineMotion(amplitude_m=0.02, frequency_hz=30.0, cycles=2, steps_per_cycle=300),
    ):
        result = simulate(damper, settings, motion, LEAK)  # a step that fails raises ConvergenceError
        assert np.all(np.isfinite(result.force_n))


# ---------------------------------------------------------------- the switch through the CLI and sweeps


def test_cli_takes_the_switch_as_a_flag_and_by_dotted_path(capsys):
    motion = ["--frequency-hz", "1.6", "--amplitude-mm", "13", "--steps-per-cycle", "200"]
    outputs = []
    for argv in (
        ["--seat-leakage"],
        ["--set", "effects.seat_leakage=true"],
        ["--seat-leakage", "--set", "valves.compression.seat_leakage_gap_m=5e-5"],
        [],
    ):
        assert main(["solve", "--preset", TWIN_TUBE, *motion, *argv]) == 0
        outputs.append(json.loads(capsys.readouterr().out))
    assert outputs[0]["force_n"] == outputs[1]["force_n"]
    assert outputs[0]["force_n"] != outputs[2]["force_n"] != outputs[3]["force_n"]
    sine = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=200)
    assert outputs[0]["force_n"] == simulate(load_preset(TWIN_TUBE), motion=sine, effects=LEAK).force_n.tolist()


def test_cli_refuses_the_flag_with_the_reynolds_law_naming_the_field(capsys):
    motion = ["--frequency-hz", "1.6", "--amplitude-mm", "13"]
    assert main(["solve", "--preset", TWIN_TUBE, *motion, "--seat-leakage", "--discharge", "reynolds"]) != 0
    assert "effects.seat_leakage" in capsys.readouterr().err


def test_sweep_varies_the_switch_and_a_circuit_s_gap_by_dotted_path():
    sine = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=500)
    result = run_sweep(
        preset_data(TWIN_TUBE),
        FULL_SOFT,
        Effects(),
        sine,
        SweepSpec(
            vary={"effects.seat_leakage": [False, True], "valves.compression.seat_leakage_gap_m": [1e-7, 1.55e-4]}
        ),
    )
    knees = [row["knee_velocity_compression_m_s"] for row in result.summaries]
    assert knees[0] == knees[1]  # the gap changes nothing while the switch is off
    assert knees[2] == pytest.approx(knees[0], rel=1e-9)
    assert knees[3] == pytest.approx(0.0909, abs=5e-4)
