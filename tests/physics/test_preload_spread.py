"""A valve whose seat preload is spread over [F_p - D, F_p + D] (issue 13 item 4; docs/physics.md 12.11).

The parts of the valve crack one after another, each with the same stiffness per unit of the whole,
so the mean lift is y(s) = (s A_v - F_p + D)^2 / (4 D k) across the spread and (s A_v - F_p) / k
above it. The expectations are written from that picture: the kernel's lift is checked against an
average over the parts taken here, the thesis model comes back with the switch off or w = 0, and
the knee's slope change spreads over a range of velocity that grows with w.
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
from app.physics.packing import (
    A_FLOW,
    A_V,
    BASE_CIRCUIT,
    BASE_SPREAD,
    BETA,
    C_B,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    F_PRELOAD,
    K2,
    K_SPRING,
    LEAK_C,
    LEAK_P,
    ROW_SIZE,
    SHIM_BASE,
    SPREAD_BASE,
    SPREAD_D,
    SPREAD_K,
    SPREAD_SIZE,
    SPREAD_W,
    Y_CROSS,
    pack,
    preload_n,
)
from app.physics.results import knee_velocity_m_s
from tests.physics.test_friction_smooth import BASELINE_CASES, BASELINE_SHA256, outputs_digest

TWIN_TUBE = "cane-creek-double-barrel"
MONOTUBE = "cane-creek-double-barrel-monotube"
SHIMS = "shim-stack-race-monotube"
BASE_VALVE = "twin-tube-base-valve-example"
DIRECTIONS = ("compression", "rebound")
SPREAD = Effects(preload_spread=True)
CYCLE = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=600)
HARD = SineMotion(amplitude_m=0.02, frequency_hz=15.0, cycles=1, steps_per_cycle=400)


def damper_with(name: str = TWIN_TUBE, **circuit_update: Any):
    """The preset with the same circuit fields set in both directions (and its base valve's)."""
    data = copy.deepcopy(preset_data(name))
    for direction in (*DIRECTIONS, "base"):
        if data["valves"].get(direction) is not None:
            data["valves"][direction].update(circuit_update)
    return parse_damper(data)


def assert_same_bits(a, b) -> None:
    assert a.arrays.keys() == b.arrays.keys()
    for key, values in a.arrays.items():
        assert np.array_equal(b.arrays[key], values), key
    for key in ("energy_per_cycle_j", "knee_velocity_compression_m_s", "knee_velocity_rebound_m_s", "mean_iterations"):
        assert a.summary[key] == b.summary[key], key


# ---------------------------------------------------------------- off, or w = 0: the thesis model, bit for bit


def test_off_by_default_reproduces_the_code_before_the_spread_bit_for_bit():
    assert Effects().preload_spread is False
    assert outputs_digest(BASELINE_CASES) == BASELINE_SHA256


@pytest.mark.parametrize("name", [TWIN_TUBE, SHIMS, BASE_VALVE])
@pytest.mark.parametrize("motion", [CYCLE, HARD], ids=["3.2 Hz", "15 Hz"])
def test_off_or_on_with_no_spread_gives_the_thesis_model_s_bits(name, motion):
    settings = AdjusterSettings()
    thesis = simulate(load_preset(name), settings, motion, Effects())
    off_but_spread = simulate(damper_with(name, preload_spread=0.7), settings, motion, Effects())
    on_without = simulate(damper_with(name, preload_spread=0.0), settings, motion, SPREAD)
    assert_same_bits(thesis, off_but_spread)
    assert_same_bits(thesis, on_without)
    spread = simulate(damper_with(name, preload_spread=0.3), settings, motion, SPREAD)
    assert not np.array_equal(spread.force_n, thesis.force_n)  # the law is reached at all


def test_with_no_spread_and_valve_dynamics_the_dynamic_valve_s_bits_stand():
    dynamics = Effects(valve_dynamics=True)
    alone = simulate(load_preset(TWIN_TUBE), AdjusterSettings(), HARD, dynamics)
    both = simulate(
        damper_with(TWIN_TUBE, preload_spread=0.0),
        AdjusterSettings(),
        HARD,
        Effects(valve_dynamics=True, preload_spread=True),
    )
    assert_same_bits(alone, both)


def test_the_row_packs_the_first_crack_the_half_width_and_the_static_rate():
    settings = AdjusterSettings(hs_compression_turns=3.0, hs_rebound_turns=1.0)
    damper = damper_with(TWIN_TUBE, preload_spread=0.25)
    off, on = pack(damper, settings, Effects()), pack(damper, settings, SPREAD)
    assert off.shape == on.shape == (ROW_SIZE,)
    assert not off[SPREAD_BASE:].any()
    for i, direction in enumerate(DIRECTIONS):
        b, c = CIRCUIT_BASE + i * CIRCUIT_SIZE, SPREAD_BASE + i * SPREAD_SIZE
        f_p = preload_n(damper, settings, direction)
        assert off[b + F_PRELOAD] == f_p
        assert on[c + SPREAD_W] == 0.25
        assert on[c + SPREAD_D] == 0.25 * f_p
        assert on[c + SPREAD_K] == getattr(damper.valves, direction).spring_rate_n_m == on[b + K_SPRING]
        assert on[b + F_PRELOAD] == f_p - 0.25 * f_p
    changed = {CIRCUIT_BASE + F_PRELOAD, CIRCUIT_BASE + CIRCUIT_SIZE + F_PRELOAD, *range(SPREAD_BASE, ROW_SIZE)}
    rest = np.setdiff1d(np.arange(ROW_SIZE), sorted(changed))
    np.testing.assert_array_equal(on[rest], off[rest])


def test_the_base_valve_has_its_own_spread_which_its_scratch_row_carries():
    data = copy.deepcopy(preset_data(BASE_VALVE))
    data["valves"]["base"]["preload_spread"] = 0.4
    data["valves"]["base"]["high_speed_adjuster"] = {"kind": "fixed", "valve_preload_n": 30.0}
    damper = parse_damper(data)
    row = pack(damper, AdjusterSettings(), SPREAD)
    assert row[BASE_SPREAD + SPREAD_W] == 0.4
    half_width = row[BASE_SPREAD + SPREAD_D]
    assert half_width == pytest.approx(0.4 * (row[BASE_CIRCUIT + F_PRELOAD] + half_width), rel=1e-15)
    assert row[BASE_SPREAD + SPREAD_K] == row[BASE_CIRCUIT + K_SPRING]
    scratch = kernel.base_valve_row(row)
    np.testing.assert_array_equal(
        scratch[SPREAD_BASE : SPREAD_BASE + SPREAD_SIZE], row[BASE_SPREAD : BASE_SPREAD + SPREAD_SIZE]
    )
    lift = 0.5 * half_width / row[BASE_SPREAD + SPREAD_K]
    force, _ = kernel.spring_force(
        scratch, CIRCUIT_BASE, lift, scratch[CIRCUIT_BASE + K_SPRING], scratch[CIRCUIT_BASE + F_PRELOAD]
    )
    assert force == pytest.approx(
        row[BASE_CIRCUIT + F_PRELOAD] + 2.0 * math.sqrt(half_width * row[BASE_SPREAD + SPREAD_K] * lift), rel=1e-12
    )


# ---------------------------------------------------------------- the law


def spread_row(w: float, beta_zero: bool = True, name: str = TWIN_TUBE) -> np.ndarray:
    row = pack(damper_with(name, preload_spread=w), AdjusterSettings(), SPREAD)
    if beta_zero:
        for b in (CIRCUIT_BASE, CIRCUIT_BASE + CIRCUIT_SIZE):
            row[b + BETA] = 0.0
    return row


@pytest.mark.parametrize("w", [0.05, 0.3, 1.0])
@pytest.mark.parametrize("direction", DIRECTIONS)
def test_the_kernel_s_lift_is_the_mean_lift_of_the_parts_of_the_seat(w, direction):
    """For the drop s the kernel takes at lift y, the parts' own lifts max(0, (s A_v - F_i) / k),
    averaged over 20,001 preloads F_i evenly spaced over [F_p - D, F_p + D] (the midpoints of as many
    equal cells), give y back to the discretisation's error."""
    row = spread_row(w)
    i = DIRECTIONS.index(direction)
    b, c = CIRCUIT_BASE + i * CIRCUIT_SIZE, SPREAD_BASE + i * SPREAD_SIZE
    d, k, a_v = row[c + SPREAD_D], row[b + K_SPRING], row[b + A_V]
    f_p = row[b + F_PRELOAD] + d
    n = 20_001
    cells = (np.arange(n) + 0.5) / n
    preloads = f_p - d + 2.0 * d * cells
    y_full = d / k
    for y in y_full * np.array([0.01, 0.1, 0.37, 0.9, 1.0, 1.5, 4.0]):
        s = kernel.circuit_state(row, b, kernel.OPEN, y)[4]
        mean_lift = np.mean(np.maximum(0.0, (s * a_v - preloads) / k))
        assert mean_lift == pytest.approx(y, rel=1e-6), y / y_full


@pytest.mark.parametrize("w", [0.1, 0.6])
def test_with_the_flow_force_the_drop_is_the_spread_spring_force_over_the_flow_force_area(w):
    row = spread_row(w, beta_zero=False)
    b, c = CIRCUIT_BASE, SPREAD_BASE
    d, k, a_v, beta = row[c + SPREAD_D], row[b + K_SPRING], row[b + A_V], row[b + BETA]
    assert beta > 0.0
    f_p = row[b + F_PRELOAD] + d
    for y in (d / k) * np.array([1e-6, 0.2, 0.99, 1.01, 3.0]):
        force = f_p - d + 2.0 * math.sqrt(d * k * y) if y < d / k else f_p + k * y
        s = kernel.circuit_state(row, b, kernel.OPEN, y)[4]
        assert s == pytest.approx(force / (a_v + beta * y * y), rel=1e-12)


def test_the_spring_force_is_c1_at_the_last_crack_and_its_slope_stays_finite_at_the_first():
    row = spread_row(0.3)
    b, c = CIRCUIT_BASE, SPREAD_BASE
    d, k, f_first = row[c + SPREAD_D], row[c + SPREAD_K], row[b + F_PRELOAD]
    y_full = d / k
    below = kernel.spring_force(row, b, y_full * (1 - 1e-9), k, f_first)
    above = kernel.spring_force(row, b, y_full * (1 + 1e-9), k, f_first)
    assert below[0] == pytest.approx(above[0], rel=1e-9)
    assert below[1] == pytest.approx(above[1], rel=1e-4)  # both k: the slope 2 sqrt(D k / y) / 2 is k there
    assert above[1] == k
    for y in (0.0, 5e-324, 1e-200, 1e-12):
        force, slope = kernel.spring_force(row, b, y, k, f_first)
        assert math.isfinite(force) and math.isfinite(slope) and slope > 0.0
        state = kernel.circuit_state(row, b, kernel.OPEN, y)
        assert all(math.isfinite(value) for value in state), y
    assert kernel.spring_force(row, b, 0.0, k, f_first)[0] == f_first


@pytest.mark.parametrize("k2", [0.0, 3e4])
@pytest.mark.parametrize("moving", [-5.0, -20.0, -200.0])
def test_a_moving_valve_s_zero_force_lift_takes_the_spread(k2, moving):
    """Valve dynamics folds the valve's motion into K_SPRING and F_PRELOAD (docs/physics.md 12.10),
    which may make the preload negative; the spread's S(y) uses the static rate, so the zero of the
    whole spring force is where k_eff y + F_p,eff + S(y) (+ K2 past the crossover) is 0."""
    row = spread_row(0.3)
    b = CIRCUIT_BASE
    row[b + K_SPRING] = 2.5 * row[b + K_SPRING]  # k_eff = k_s + m / dt^2 + c / dt
    row[b + F_PRELOAD] = moving
    row[SHIM_BASE + K2] = k2
    row[SHIM_BASE + Y_CROSS] = 0.2 * row[SPREAD_BASE + SPREAD_D] / row[SPREAD_BASE + SPREAD_K]
    y_lo = kernel.zero_force_lift(row, b)
    k, f_p = row[b + K_SPRING], row[b + F_PRELOAD]
    at, _ = kernel.spring_force(row, b, y_lo, k, f_p)
    before, _ = kernel.spring_force(row, b, y_lo * (1 - 1e-9), k, f_p)
    assert at > 0.0 > before
    assert at <= 1e-9 * abs(moving)


# ---------------------------------------------------------------- the knee bends


def quasi_static_drop(row: np.ndarray, speeds: np.ndarray) -> np.ndarray:
    """Piston pressure difference [Pa] of the compression circuit at constant speeds [m/s] (no
    inertia), from the kernel's step: a twin tube's compression force is A_c times it plus the gas
    force, so its slope is dF/dv over A_c."""
    b = CIRCUIT_BASE
    out = np.empty(speeds.size)
    for i, speed in enumerate(speeds):
        regime, th, _, _, _, ok = kernel.solve_step(row, b, speed, 0.0, 1.0, False, -1, 0.0, 1e-13, 1e-12, 400)
        assert ok
        q, _, drop, _, _, _, _, _ = kernel.circuit_state(row, b, regime, th)
        dp, _ = kernel.passage_drop(row, q, 0.0, 1.0, False)
        out[i] = drop + dp
    return out


def last_crack_velocity_m_s(row: np.ndarray) -> float:
    """Speed [m/s] at which the last part of the compression valve's seat lifts (y = D / k_s)."""
    b, c = CIRCUIT_BASE, SPREAD_BASE
    y_full = row[c + SPREAD_D] / row[c + SPREAD_K] if row[c + SPREAD_D] > 0.0 else 0.0
    q, _, drop, _, _, _, _, _ = kernel.circuit_state(row, b, kernel.OPEN, y_full)
    dp, _ = kernel.passage_drop(row, q, 0.0, 1.0, False)
    return float((q + row[LEAK_P] * (drop + dp)) / (row[b + A_FLOW] - row[LEAK_C]))


GRID_M_S = 2e-5


def knee_width_m_s(row: np.ndarray) -> tuple[float, float, float]:
    """(width [m/s], slope before [Pa s/m], slope after [Pa s/m]): the velocity range over which the
    slope falls from 90 % to 10 % of the way from its value just before the first crack to its value
    just after the last, on a grid of GRID_M_S."""
    first, last = knee_velocity_m_s(row, "compression"), last_crack_velocity_m_s(row)
    speeds = np.arange(first - 0.01, last + 0.01, GRID_M_S)
    slope = np.gradient(quasi_static_drop(row, speeds), speeds)
    pre = slope[np.searchsorted(speeds, first) - 3]
    post = slope[np.searchsorted(speeds, last) + 3]
    start = np.searchsorted(speeds, first) - 3
    after = slope[start:]
    v_90 = speeds[start + int(np.argmax(after < post + 0.9 * (pre - post)))]
    v_10 = speeds[start + int(np.argmax(after < post + 0.1 * (pre - post)))]
    return float(v_10 - v_90), float(pre), float(post)


def test_the_slope_change_spreads_over_a_velocity_range_that_grows_with_the_spread():
    """Medium setting, compression, on constant-velocity points. Measured (docs/physics.md 12.11):
    the 90 %-10 % width is 0.02 mm/s at w = 0 (one grid step: as sharp as the grid resolves), 0.76
    mm/s at w = 0.1, 1.06 at 0.3 and 1.26 mm/s at 0.6."""
    widths = {}
    for w in (0.0, 0.1, 0.3, 0.6):
        width, pre, post = knee_width_m_s(spread_row(w, beta_zero=False))
        widths[w] = width
        assert pre > 2.0 * post  # still a knee: the valve's opening lowers the slope
    assert widths[0.0] <= 1.5 * GRID_M_S
    assert widths[0.0] < widths[0.1] < widths[0.3] < widths[0.6]
    assert widths[0.3] >= 10.0 * max(widths[0.0], GRID_M_S)


def test_the_summary_s_knee_is_the_first_crack():
    row = spread_row(0.3, beta_zero=False)
    thesis = spread_row(0.0, beta_zero=False)
    first = knee_velocity_m_s(row, "compression")
    assert first < knee_velocity_m_s(thesis, "compression") < last_crack_velocity_m_s(row)
    b = CIRCUIT_BASE
    q_crack = kernel.crack_flow(row, b)
    assert q_crack == pytest.approx(row[b + C_B] * math.sqrt(row[b + F_PRELOAD] / row[b + A_V]), rel=1e-14)


# ---------------------------------------------------------------- validation, CLI and convergence


@pytest.mark.parametrize("value", [-0.01, 1.01, float("nan")])
def test_a_spread_outside_0_to_1_is_refused_naming_the_field(value):
    with pytest.raises(DamperInputError) as error:
        damper_with(TWIN_TUBE, preload_spread=value)
    assert error.value.field == "valves.compression.preload_spread"
    data = copy.deepcopy(preset_data(BASE_VALVE))
    data["valves"]["base"]["preload_spread"] = value
    with pytest.raises(DamperInputError) as error:
        parse_damper(data)
    assert error.value.field == "valves.base.preload_spread"


def test_the_ends_of_the_range_are_taken():
    for w in (0.0, 1.0):
        result = simulate(damper_with(TWIN_TUBE, preload_spread=w), AdjusterSettings(), CYCLE, SPREAD)
        assert np.all(np.isfinite(result.force_n))


def test_cli_takes_the_switch_as_a_flag_and_by_dotted_path(capsys):
    motion = ["--frequency-hz", "1.6", "--amplitude-mm", "13", "--steps-per-cycle", "200"]
    outputs = []
    for argv in (
        ["--preload-spread"],
        ["--set", "effects.preload_spread=true"],
        ["--preload-spread", "--set", "valves.compression.preload_spread=0.5"],
        [],
    ):
        assert main(["solve", "--preset", TWIN_TUBE, *motion, *argv]) == 0
        outputs.append(json.loads(capsys.readouterr().out))
    assert outputs[0]["force_n"] == outputs[1]["force_n"]
    assert outputs[0]["force_n"] != outputs[2]["force_n"] != outputs[3]["force_n"]
    sine = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=200)
    assert outputs[0]["force_n"] == simulate(load_preset(TWIN_TUBE), motion=sine, effects=SPREAD).force_n.tolist()


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE, SHIMS, BASE_VALVE])
@pytest.mark.parametrize("w", [0.2, 1.0])
@pytest.mark.parametrize("dynamics", [False, True])
def test_every_step_converges_with_the_spread(name, w, dynamics):
    if dynamics and name == BASE_VALVE:
        pytest.skip("valve dynamics is refused for the base-valve layout (docs/physics.md 12.10)")
    effects = Effects(preload_spread=True, valve_dynamics=dynamics, seat_leakage=True)
    for settings in (AdjusterSettings(), AdjusterSettings(hs_compression_turns=0.0, ls_compression_clicks=0)):
        if name != TWIN_TUBE and settings != AdjusterSettings():
            continue
        for motion in (CYCLE, HARD, SineMotion(amplitude_m=0.01, frequency_hz=0.2, steps_per_cycle=300)):
            result = simulate(damper_with(name, preload_spread=w), settings, motion, effects)
            assert np.all(np.isfinite(result.force_n))
            assert result.summary["max_residual_relative"] < 1e-6
