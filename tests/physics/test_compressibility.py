"""Oil compressibility with entrained gas and chamber compliance (issue 13 item 1; docs/physics.md 12.8).

The law is written here from its source, not read from the kernel: per unit oil volume the
compressed volume is g(P) = P / B_l - X_0 (P_0 / P)^(1/n) on absolute pressure (oil plus gas
bubbles, Merritt 1967 as reviewed by Gholizadeh, Burton and Schoenau 2011), the chamber's being
V_r(x) g(P) + C_w P. The monotube's rebound chamber carries it; its compression chamber stays at the
gas law.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from app.physics import (
    AdjusterSettings,
    ConvergenceError,
    DamperInputError,
    Effects,
    MotionArrays,
    SineMotion,
    budget,
    kernel,
    load_preset,
    parse_damper,
    preset_data,
    simulate,
)
from app.physics.packing import (
    C_CHECK,
    CHECK_BASE,
    CHECK_SIZE,
    COMPLIANT,
    GAS_INERTIA,
    LEAK_C,
    LEAK_P,
    P_CRACK,
    PASS_INERTANCE,
    ROW_SIZE,
    VAPOUR,
    pack,
)
from app.physics.parameters import ATMOSPHERIC_PRESSURE_PA as P0
from app.physics.parameters import parse_effects
from app.physics.paths import apply_damper_overrides, set_paths
from app.physics.results import OTHER_CIRCUIT_COLUMN
from app.physics.solver import solve_rows
from app.physics.sweep import parse_sweep_spec, run_sweep

MONOTUBE = "cane-creek-double-barrel-monotube"
TWIN_TUBE = "cane-creek-double-barrel"
COMPRESSIBLE = Effects(compressibility=True)


def sine(frequency_hz: float = 3.2, cycles: int = 2, steps_per_cycle: int = 1000) -> SineMotion:
    return SineMotion(amplitude_m=0.013, frequency_hz=frequency_hz, cycles=cycles, steps_per_cycle=steps_per_cycle)


def monotube(charge_bar: float | None = None, **fluid: float):
    data = preset_data(MONOTUBE)
    if charge_bar is not None:
        data["gas"]["charge_pressure_pa_gauge"] = charge_bar * 1e5
    data["fluid"].update(fluid)
    return parse_damper(data)


def compressed_volume_m3(damper, p_gauge_pa: np.ndarray, volume_m3: np.ndarray) -> np.ndarray:
    """V g(P) + C_w P [m^3], up to a constant: the law of docs/physics.md 12.8, above the vapour pressure."""
    fluid = damper.fluid
    p_abs = p_gauge_pa + P0
    per_volume = p_abs / fluid.bulk_modulus_pa - fluid.entrained_gas_fraction * (P0 / p_abs) ** (
        1.0 / fluid.entrained_gas_polytropic_exponent
    )
    return volume_m3 * per_volume + damper.chamber_compliance_m3_pa * p_gauge_pa


def last_cycle(result, steps_per_cycle: int) -> slice:
    return slice(result.t_s.size - steps_per_cycle, result.t_s.size)


# ---------------------------------------------------------------- switches and inputs


def test_off_by_default_and_packed_only_when_on():
    assert Effects().compressibility is False and Effects().cavitation == "flag"
    damper = load_preset(MONOTUBE)
    off = pack(damper, AdjusterSettings(), Effects())
    on = pack(damper, AdjusterSettings(), COMPRESSIBLE)
    assert off.shape == on.shape == (ROW_SIZE,)
    assert off[COMPLIANT] == 0.0 and on[COMPLIANT] == 1.0 and on[VAPOUR] == 0.0


@pytest.mark.parametrize(
    ("path", "value"),
    [
        ("rebound_chamber_length_m", 0.02),  # the Cane Creek's half stroke is 28.5 mm
        ("compression_chamber_length_m", 0.0285),
        ("fluid.bulk_modulus_pa", 0.0),
        ("fluid.entrained_gas_fraction", -0.01),
        ("chamber_compliance_m3_pa", -1e-15),
    ],
)
def test_bad_geometry_and_fluid_are_refused_naming_the_field(path, value):
    data = preset_data(MONOTUBE)
    head, _, leaf = path.rpartition(".")
    (data[head] if head else data)[leaf] = value
    with pytest.raises(DamperInputError) as caught:
        parse_damper(data)
    assert caught.value.field == path


def test_unknown_cavitation_mode_is_refused_with_its_path():
    with pytest.raises(DamperInputError) as caught:
        parse_effects({"cavitation": "bubbles"})
    assert caught.value.field == "effects.cavitation"


def test_chamber_volumes_follow_the_rod():
    """V_r = A_r (L_r + x) and, behind the floating piston, V_c = A_c L_c - A_r x (the preset's 43 mm)."""
    damper = load_preset(MONOTUBE)
    result = simulate(damper, motion=sine(cycles=1))
    a_c, a_r = damper.compression_area_m2, damper.rebound_area_m2
    np.testing.assert_allclose(result.volume_rebound_m3, a_r * (0.043 + result.x_m), rtol=1e-14)
    np.testing.assert_allclose(result.volume_compression_m3, a_c * 0.043 - a_r * result.x_m, rtol=1e-14)
    assert np.all(result.bulk_modulus_pa == 0.0) and np.all(result.vapour_volume_m3 == 0.0)


def test_unstated_chamber_lengths_default_to_three_quarters_of_the_stroke():
    data = preset_data(MONOTUBE)
    del data["compression_chamber_length_m"], data["rebound_chamber_length_m"]
    damper = parse_damper(data)
    assert damper.chamber_lengths_m == (0.75 * damper.stroke_m, 0.75 * damper.stroke_m)


# ---------------------------------------------------------------- the law


def test_bulk_modulus_output_is_the_mixture_law_at_the_chamber_pressure():
    damper = load_preset(MONOTUBE)
    result = simulate(damper, motion=sine(), effects=COMPRESSIBLE)
    fluid = damper.fluid
    p_abs = result.p_rebound_pa + P0
    gas = fluid.entrained_gas_fraction * P0 / p_abs  # isothermal bubbles (n = 1 in the preset)
    expected = (1.0 + gas) / (1.0 / fluid.bulk_modulus_pa + gas / p_abs)
    np.testing.assert_allclose(result.bulk_modulus_pa, expected, rtol=1e-12)
    # 0.1 % of gas at 1 atm takes the 1.5 GPa oil to about 1 GPa at the 5.6 bar absolute it sits at.
    assert 0.9e9 < float(np.median(result.bulk_modulus_pa)) < 1.2e9


def test_compliance_is_the_derivative_of_the_compressed_volume():
    row = pack(load_preset(MONOTUBE), AdjusterSettings(), COMPRESSIBLE)
    for p_gauge in (-0.9e5, 0.0, 4.6e5, 30e5):
        h = 1.0
        up, _ = kernel.compressed_volume(row, 2e-5, p_gauge + h)
        down, _ = kernel.compressed_volume(row, 2e-5, p_gauge - h)
        _, compliance = kernel.compressed_volume(row, 2e-5, p_gauge)
        assert compliance == pytest.approx((up - down) / (2 * h), rel=1e-6)


def test_infinite_bulk_modulus_tends_to_the_incompressible_model():
    """A limit, not bit-identity: with no gas and no wall compliance the force difference falls like 1 / B."""
    base = simulate(load_preset(MONOTUBE), motion=sine())
    differences = []
    for modulus in (1e10, 1e11, 1e12, 1e13):
        damper = monotube(bulk_modulus_pa=modulus, entrained_gas_fraction=0.0).model_copy(
            update={"chamber_compliance_m3_pa": 0.0}
        )
        result = simulate(damper, motion=sine(), effects=COMPRESSIBLE)
        differences.append(float(np.max(np.abs(result.force_n - base.force_n))))
    assert all(later < 0.2 * earlier for earlier, later in itertools.pairwise(differences))
    assert differences[-1] < 0.5


# ---------------------------------------------------------------- continuity and energy


def test_every_step_balances_the_rebound_chamber_volume():
    """Backward Euler on the rebound chamber: Vc(P_k) - Vc(P_k-1) = dt (A_r v - Q_circuit - Q_leak), the
    compressed volume written from the law here (both at the step's geometry)."""
    damper = load_preset(MONOTUBE)
    result = simulate(damper, motion=sine(steps_per_cycle=2000), effects=COMPRESSIBLE)
    dt = result.t_s[1] - result.t_s[0]
    p, volume = result.p_rebound_pa, result.volume_rebound_m3
    compressed = compressed_volume_m3(damper, p[1:], volume[1:]) - compressed_volume_m3(damper, p[:-1], volume[1:])
    flow = result.q_valve_m3_s + result.q_bleed_m3_s + result.q_leak_m3_s
    inflow = dt * (damper.rebound_area_m2 * result.v_m_s[1:] - flow[1:])
    scale = dt * damper.rebound_area_m2 * float(np.max(np.abs(result.v_m_s)))
    assert np.max(np.abs(compressed + inflow)) < 1e-8 * scale  # the volume the oil gave up, - its loss
    assert np.max(np.abs(compressed)) > 1e-3 * scale  # and the compliance term is not negligible


def test_work_over_a_cycle_is_friction_and_dissipation_and_the_compression_exchange_is_small():
    """Power in: F v = P_c A_rod v + (P_c - P_r)(Q_circuit + Q_leak - dVc/dt) + F_f v + m a v (eq 4.3
    with the rebound chamber's continuity, Vc the volume the oil lost to compression). The identity
    holds step by step, so it checks the solved pressures against the law written here. Over the
    steady second cycle the gas and inertia terms return; the compression term does not vanish
    exactly (the chamber's volume changes with the rod by +-30 %, so the flow in and out carries
    compression energy), but stays a small exchange beside the orifices' dissipation."""
    n = 2000
    damper = load_preset(MONOTUBE)
    result = simulate(damper, motion=sine(steps_per_cycle=n), effects=COMPRESSIBLE)
    cycle = last_cycle(result, n)
    dt = result.t_s[1] - result.t_s[0]
    v = result.v_m_s
    drop = result.p_compression_pa - result.p_rebound_pa
    p, volume = result.p_rebound_pa, result.volume_rebound_m3
    lost = compressed_volume_m3(damper, p[1:], volume[1:]) - compressed_volume_m3(damper, p[:-1], volume[1:])
    d_compressed = np.r_[0.0, lost]
    flow = result.q_valve_m3_s + result.q_bleed_m3_s + result.q_leak_m3_s
    work = np.sum(result.force_n[cycle] * v[cycle]) * dt
    friction = np.sum(np.where(v > 0, 38.0, np.where(v < 0, -30.0, 0.0))[cycle] * v[cycle]) * dt
    dissipated = np.sum(drop[cycle] * flow[cycle]) * dt
    gas = np.sum(result.p_compression_pa[cycle] * damper.rod_area_m2 * v[cycle]) * dt
    inertia = np.sum(damper.rod_piston_mass_kg * result.a_m_s2[cycle] * v[cycle]) * dt
    exchanged = np.sum(drop[cycle] * d_compressed[cycle])
    assert work == pytest.approx(friction + dissipated + gas + inertia - exchanged, rel=1e-9)
    assert abs(gas) < 1e-6 * work and abs(inertia) < 1e-6 * work
    assert 0.0 < dissipated < work
    assert 1e-5 * work < abs(exchanged) < 1e-2 * work


# ---------------------------------------------------------------- hysteresis and pressure lag


def excess(charge_bar: float | None, frequency_hz: float) -> tuple[float, float, float]:
    """(loop area with compressibility [W], the same minus the incompressible loop [W], pressure lag [s])."""
    damper = monotube(charge_bar)
    stiff = simulate(damper, motion=sine(frequency_hz)).summary
    soft = simulate(damper, motion=sine(frequency_hz), effects=COMPRESSIBLE).summary
    return (
        soft["hysteresis_loop_area_w"],
        soft["hysteresis_loop_area_w"] - stiff["hysteresis_loop_area_w"],
        soft["pressure_lag_s"],
    )


def test_hysteresis_and_pressure_lag_grow_with_frequency():
    """Thesis 6.1.2: pressure lag 'would increase as the test frequency and damper velocity are
    increased'. Measured: the loop area the compressibility adds to force_net against velocity and
    the delay of the pressure difference's sign change after each reversal."""
    runs = [excess(None, f) for f in (0.8, 1.6, 3.2)]
    added, lags = [r[1] for r in runs], [r[2] for r in runs]
    assert added[0] > 0.0 and lags[0] > 0.0
    assert added == sorted(added) and added[-1] > 5 * added[0]
    assert lags == sorted(lags) and lags[-1] > 5 * lags[0]


def test_the_incompressible_model_has_no_pressure_lag():
    result = simulate(load_preset(MONOTUBE), motion=sine())
    step = result.t_s[1] - result.t_s[0]
    assert abs(result.summary["pressure_lag_s"]) < 1e-3 * step


def test_loop_area_grows_with_gas_charge_while_the_oil_stiffens():
    """Thesis 6.3 (figure 6.28): a higher charge gives a larger loop through the gas spring's swing
    with rod insertion. This model also predicts that the part compressibility adds shrinks with the
    charge: at higher absolute pressure the entrained bubbles are smaller, the oil stiffer."""
    runs = [excess(bar, 3.2) for bar in (5.0, 10.0, 20.0)]
    totals, added = [r[0] for r in runs], [r[1] for r in runs]
    assert totals == sorted(totals)
    assert added == sorted(added, reverse=True) and added[-1] > 0.0


# ---------------------------------------------------------------- the same paths as every effect


def test_a_sweep_takes_the_effect_and_the_new_fields_by_dotted_path():
    """The sweep's batched solve of each configuration equals simulate of it alone (compliant rows
    are marched as one block, in order)."""
    damper_data = load_preset(MONOTUBE).model_dump(mode="json")
    spec = parse_sweep_spec(
        {
            "vary": {
                "effects.compressibility": [False, True],
                "fluid.bulk_modulus_pa": [0.4e9, 1.5e9],
                "chamber_compliance_m3_pa": [0.0, 3e-14],
            }
        }
    )
    motion = sine(cycles=1)
    result = run_sweep(damper_data, AdjusterSettings(), Effects(), motion, spec)
    assert len(result.summaries) == 8
    for overrides, summary in zip(result.configurations, result.summaries, strict=True):
        damper = apply_damper_overrides(damper_data, {k: v for k, v in overrides.items() if "effects" not in k})
        alone = simulate(
            damper, motion=motion, effects=Effects(compressibility=overrides["effects.compressibility"])
        ).summary
        assert summary["peak_compression_force_n"] == alone["peak_compression_force_n"]
        assert summary["energy_per_cycle_j"] == alone["energy_per_cycle_j"]
    energies = [s["energy_per_cycle_j"] for s in result.summaries]
    assert len(set(energies[:4])) == 1  # incompressible: the oil's fields change nothing
    assert len(set(energies[4:])) == 4  # compressible: each does


def test_calibration_recovers_the_bulk_modulus_of_a_synthesised_log():
    """Round trip (issue 13, tests and figures): a 3.2 Hz log made with B_l = 0.6 GPa, fitted from the
    preset's 1.5 GPa through the dotted path fluid.bulk_modulus_pa."""
    from app.dyno.calibrate import CalibrationCase, calibrate

    start = load_preset(MONOTUBE).model_dump(mode="json")
    truth = parse_damper(set_paths(start, {"fluid.bulk_modulus_pa": 0.6e9}))
    sampled = sine(cycles=2, steps_per_cycle=800).sample()
    motion = MotionArrays(sampled.t_s, sampled.x_m, sampled.v_m_s, sampled.a_m_s2, False, 2.0)
    logged_n = simulate(truth, AdjusterSettings(), motion, COMPRESSIBLE).force_net_n
    case = CalibrationCase(motion, logged_n, AdjusterSettings(), "3.2 Hz")
    fit = calibrate(start, [case], {"fluid.bulk_modulus_pa": (0.2e9, 5e9)}, COMPRESSIBLE, fit_offsets=False)
    fitted = fit.parameters[0]
    assert fitted.initial == 1.5e9
    assert fitted.fitted == pytest.approx(0.6e9, rel=1e-3)
    assert fit.after[0].rmse_n < 1e-3 * fit.before[0].rmse_n


def test_a_monitored_solve_in_windows_gives_the_same_bits():
    """The pressure and vapour states carry from one monitor window to the next (kernel.ST_P_SOLVED,
    ST_VAPOUR): 400 compliant rows over 1000 steps are marched in windows of 256 steps."""
    damper = monotube(5.0)
    rows = np.stack(
        [
            pack(damper, AdjusterSettings(hs_compression_turns=t), Effects(compressibility=True, cavitation="vapour"))
            for t in np.linspace(0.0, 4.0, 400)
        ]
    )
    motion = sine(cycles=1).sample()
    calls: list[float] = []
    whole = solve_rows(rows, motion)
    windowed = solve_rows(rows, motion, monitor=calls.append)
    assert len(calls) > 3
    np.testing.assert_array_equal(windowed.stored_steps(), whole.stored_steps())
    np.testing.assert_array_equal(windowed.summary, whole.summary)
    assert np.max(whole.summary[:, kernel.S_MAX_VAPOUR]) > 0.0


# ---------------------------------------------------------------- the twin tube: two chamber states

TWIN_STIFF = Effects(inertia=False)
TWIN_COMPRESSIBLE = Effects(inertia=False, compressibility=True)


def test_twin_tube_tends_to_the_incompressible_model_as_the_bulk_modulus_grows():
    twin = load_preset(TWIN_TUBE)
    base = simulate(twin, motion=sine(), effects=TWIN_STIFF)
    differences = []
    for modulus in (1e10, 1e11, 1e12, 1e13):
        fluid = twin.fluid.model_copy(update={"bulk_modulus_pa": modulus, "entrained_gas_fraction": 0.0})
        damper = twin.model_copy(update={"fluid": fluid, "chamber_compliance_m3_pa": 0.0})
        result = simulate(damper, motion=sine(), effects=TWIN_COMPRESSIBLE)
        differences.append(float(np.max(np.abs(result.force_n - base.force_n))))
    assert all(later < 0.2 * earlier for earlier, later in itertools.pairwise(differences))
    assert differences[-1] < 0.5


def twin_balances(damper, result):
    """Per step k >= 1, each chamber's backward-Euler balance error [m^3] where its circuit is the
    active one and it sits above the reservoir (the other chamber's circuit flow is not an output)."""
    row = pack(damper, AdjusterSettings(), TWIN_COMPRESSIBLE)
    reservoir = result.p_gas_pa + row[GAS_INERTIA] * result.a_m_s2
    dt = result.t_s[1] - result.t_s[0]
    circuit = result.q_valve_m3_s + result.q_bleed_m3_s  # signed: + compression circuit
    v, leak = result.v_m_s, result.q_leak_m3_s
    errors = []
    for key, volume_key, displaced, sign in (
        ("p_compression_pa", "volume_compression_m3", damper.compression_area_m2 * v - leak, 1.0),
        ("p_rebound_pa", "volume_rebound_m3", -damper.rebound_area_m2 * v + leak, -1.0),
    ):
        p, volume = result.arrays[key], result.arrays[volume_key]
        lost = compressed_volume_m3(damper, p[1:], volume[1:]) - compressed_volume_m3(damper, p[:-1], volume[1:])
        outflow = sign * circuit[1:]
        active = (outflow > 0.0) & (p[1:] > reservoir[1:] + 1.0)
        errors.append((lost - dt * (displaced[1:] - outflow))[active])
        assert active.sum() > 100
    return errors


@pytest.mark.parametrize("gap_m", [0.04e-3, 0.10e-3])
def test_twin_tube_chambers_balance_and_never_fall_below_the_reservoir(gap_m):
    """The block Gauss-Seidel of the two chamber solves converges (also with the wide 0.10 mm gap of
    thesis 6.4.4, a strong leak coupling), each chamber's balance holds where it drains through its
    circuit, and the check valves keep both at or above the reservoir."""
    damper = load_preset(TWIN_TUBE).model_copy(update={"piston_leakage_gap_m": gap_m})
    result = simulate(damper, motion=sine(steps_per_cycle=2000), effects=TWIN_COMPRESSIBLE)
    scale = (result.t_s[1] - result.t_s[0]) * damper.compression_area_m2 * float(np.max(np.abs(result.v_m_s)))
    for error in twin_balances(damper, result):
        assert np.max(np.abs(error)) < 1e-8 * scale
    row = pack(damper, AdjusterSettings(), TWIN_COMPRESSIBLE)
    reservoir = result.p_gas_pa + row[GAS_INERTIA] * result.a_m_s2
    assert np.all(result.p_compression_pa >= reservoir) and np.all(result.p_rebound_pa >= reservoir)


def test_twin_tube_hysteresis_and_pressure_lag_grow_with_frequency():
    added, lags = [], []
    twin = load_preset(TWIN_TUBE)
    for frequency_hz in (0.8, 1.6, 3.2):
        stiff = simulate(twin, motion=sine(frequency_hz), effects=TWIN_STIFF).summary
        soft = simulate(twin, motion=sine(frequency_hz), effects=TWIN_COMPRESSIBLE).summary
        added.append(soft["hysteresis_loop_area_w"] - stiff["hysteresis_loop_area_w"])
        lags.append(soft["pressure_lag_s"])
    assert added[0] > 0.0 and added == sorted(added) and added[-1] > 5 * added[0]
    assert lags[0] > 0.0 and lags == sorted(lags)


def near_reversals(v_m_s: np.ndarray, half_width: int = 2) -> np.ndarray:
    """Steps within ``half_width`` of a change of the velocity's sign."""
    changes = np.flatnonzero(np.sign(v_m_s[1:]) != np.sign(v_m_s[:-1])) + 1
    near = np.zeros(v_m_s.size, dtype=bool)
    for k in changes:
        near[max(k - half_width, 0) : k + half_width + 1] = True
    return near


def stiff_oil(damper):
    """``damper`` with gas-free oil of the given modulus and rigid walls, as a function of B [Pa]."""

    def at(modulus_pa: float):
        fluid = damper.fluid.model_copy(update={"bulk_modulus_pa": modulus_pa, "entrained_gas_fraction": 0.0})
        return damper.model_copy(update={"fluid": fluid, "chamber_compliance_m3_pa": 0.0})

    return at


def test_twin_tube_with_passage_inertia_tends_to_the_incompressible_model_but_at_reversals():
    """With the passage's fluid inertia (the preset's default) the limit holds tenfold a decade away
    from the reversals. At a reversal each chamber's path starts its own column from rest where the
    thesis's one passage reverses its column (docs/physics.md 12.8): there the difference settles
    within the incompressible model's own inertia term at that step, and no further."""
    twin = load_preset(TWIN_TUBE)
    with_inertia = simulate(twin, motion=sine(), effects=Effects())
    without = simulate(twin, motion=sine(), effects=TWIN_STIFF)
    near = near_reversals(with_inertia.v_m_s)
    inertia_term = np.abs(with_inertia.force_n - without.force_n)
    away, at_reversals = [], []
    for modulus in (1e10, 1e11, 1e12, 1e13):
        result = simulate(stiff_oil(twin)(modulus), motion=sine(), effects=COMPRESSIBLE)
        difference = np.abs(result.force_n - with_inertia.force_n)
        away.append(float(np.max(difference[~near])))
        at_reversals.append(float(np.max(difference[near] - inertia_term[near])))
    assert all(later < 0.2 * earlier for earlier, later in itertools.pairwise(away))
    assert away[-1] < 0.01
    assert max(at_reversals[1:]) < 1e-9
    assert np.max(inertia_term[near]) < 0.25  # thesis 6.2 puts the inertia within 0.21 N


def test_twin_tube_path_columns_carry_their_own_previous_flow():
    """The passage's inertial drop on a draining path is I (Q_k - Q_k-1) / dt with Q its own
    circuit's flow, from rest on the first step its circuit carries flow after a reversal."""
    twin = load_preset(TWIN_TUBE)
    result = simulate(twin, motion=sine(), effects=COMPRESSIBLE)
    row = pack(twin, AdjusterSettings(), COMPRESSIBLE)
    dt = result.t_s[1] - result.t_s[0]
    flow = result.q_valve_m3_s + result.q_bleed_m3_s  # signed by the active circuit, + = compression
    # The passage drop is along the active path's own flow (+ from its chamber to the reservoir).
    inertial = result.passage_pressure_drop_pa - budget.passage_viscous_drop_pa(row, np.abs(flow))
    alone = result.arrays[OTHER_CIRCUIT_COLUMN] == 0.0
    steady = np.zeros_like(alone)
    steady[1:] = alone[1:] & alone[:-1] & (np.sign(flow[1:]) == np.sign(flow[:-1])) & (flow[1:] != 0.0)
    steady[:2] = False
    expected = row[PASS_INERTANCE] * (np.abs(flow[1:]) - np.abs(flow[:-1])) / dt
    scale = row[PASS_INERTANCE] * float(np.max(np.abs(np.diff(flow)))) / dt
    assert steady.sum() > 1500
    np.testing.assert_allclose(inertial[1:][steady[1:]], expected[steady[1:]], atol=1e-6 * scale)
    starts = np.flatnonzero((np.sign(flow[1:]) != np.sign(flow[:-1])) & (flow[:-1] != 0.0)) + 1
    starts = starts[result.arrays[OTHER_CIRCUIT_COLUMN][starts - 1] == 0.0]
    assert starts.size >= 2
    np.testing.assert_allclose(
        inertial[starts], row[PASS_INERTANCE] * np.abs(flow[starts]) / dt, rtol=1e-9, atol=1e-9 * scale
    )


def cracking(check_pa: float = 0.3e5, area_m2: float = 5e-5):
    data = preset_data(TWIN_TUBE)
    for direction in ("compression", "rebound"):
        data["valves"][direction]["refill_check_valve"] = {
            "cracking_pressure_pa": check_pa,
            "flow_area_m2": area_m2,
            "discharge_coefficient": 0.7,
        }
    return parse_damper(data)


def test_cracking_check_valves_tend_to_the_incompressible_model_but_for_the_leak_it_leaves_out():
    """The incompressible model's check drop takes the refill as (A - LEAK_C) |v|, leaving out the
    pressure-driven leak into the refilling chamber (docs/physics.md 14.5); the compliant march
    balances the chamber whole. In the limit the difference is that leak's share of the check
    drop, A (Q_approx^2 - Q^2) / C^2, computed here from the incompressible outputs."""
    twin = cracking()
    incompressible = simulate(twin, motion=sine(), effects=Effects())
    row = pack(twin, AdjusterSettings(), Effects())
    v = incompressible.v_m_s
    compression = v > 0.0
    growth = np.where(compression, twin.rebound_area_m2, twin.compression_area_m2)
    constant = np.where(compression, row[CHECK_BASE + C_CHECK], row[CHECK_BASE + CHECK_SIZE + C_CHECK])
    approx = (growth - row[LEAK_C]) * np.abs(v)
    leak = row[LEAK_P] * np.abs(incompressible.p_compression_pa - incompressible.p_rebound_pa)
    raised = (approx**2 - (approx - leak) ** 2) / constant**2  # the refilling chamber sits higher [Pa]
    predicted = np.where(compression, -raised * twin.rebound_area_m2, raised * twin.compression_area_m2)
    near = near_reversals(v, 3)
    misses = []
    for modulus in (1e10, 1e11, 1e13):
        result = simulate(stiff_oil(twin)(modulus), motion=sine(), effects=COMPRESSIBLE)
        misses.append(float(np.max(np.abs(result.force_n - incompressible.force_n - predicted)[~near])))
    assert misses == sorted(misses, reverse=True)
    assert np.max(np.abs(predicted)) > 0.2
    assert misses[-1] < 0.1 * np.max(np.abs(predicted))


@pytest.mark.parametrize("effects", [TWIN_COMPRESSIBLE, COMPRESSIBLE], ids=["viscous passage", "with inertia"])
def test_chambers_refill_through_cracking_check_valves_by_their_law(effects):
    """Below P_res - P_crack a chamber refills by Q_in = C sqrt(P_res - P_crack - P); its balance,
    with that inflow, holds on every such step, and no chamber sits below the reservoir without it."""
    twin = cracking()
    result = simulate(twin, motion=sine(steps_per_cycle=2000), effects=effects)
    row = pack(twin, AdjusterSettings(), effects)
    reservoir = result.p_gas_pa + row[GAS_INERTIA] * result.a_m_s2
    dt = result.t_s[1] - result.t_s[0]
    v, leak = result.v_m_s, result.q_leak_m3_s
    scale = dt * twin.compression_area_m2 * float(np.max(np.abs(v)))
    for key, volume_key, displaced, check in (
        ("p_compression_pa", "volume_compression_m3", twin.compression_area_m2 * v - leak, CHECK_BASE + CHECK_SIZE),
        ("p_rebound_pa", "volume_rebound_m3", -twin.rebound_area_m2 * v + leak, CHECK_BASE),
    ):
        p, volume = result.arrays[key], result.arrays[volume_key]
        opens = reservoir - row[check + P_CRACK]
        assert np.all(p >= opens - (np.max(np.abs(displaced)) / row[check + C_CHECK]) ** 2 * 1.01)
        refilling = np.flatnonzero(p[1:] < opens[1:] - 1.0) + 1
        assert refilling.size > 200
        inflow = row[check + C_CHECK] * np.sqrt(opens[refilling] - p[refilling])
        lost = compressed_volume_m3(twin, p[refilling], volume[refilling]) - compressed_volume_m3(
            twin, p[refilling - 1], volume[refilling]
        )
        np.testing.assert_allclose(lost, dt * (displaced[refilling] + inflow), atol=1e-8 * scale)


def test_a_step_with_no_coupled_state_is_named_with_its_cause():
    """A twin tube whose compression valve's drop falls as it opens (the flow force of eq 4.21
    beyond its spring) has no coupled chamber state at its first step with compressibility: the
    solver says so instead of taking a collapsed bracket with a leak mismatch a million times its
    tolerance (docs/physics.md 12.8). The incompressible model, whose flow is prescribed, solves it."""
    case = json.loads((Path(__file__).parents[1] / "data" / "physics" / "no_coupled_state.json").read_text())
    damper = parse_damper(case["damper"])
    settings = AdjusterSettings(**case["settings"])
    motion = SineMotion(**case["motion"])
    effects = Effects(**case["effects"])
    with pytest.raises(ConvergenceError) as caught:
        simulate(damper, settings, motion, effects)
    assert caught.value.step == 0
    assert "no coupled state" in caught.value.reason and caught.value.reason in str(caught.value)
    assert caught.value.residual_m3_s > 1e5 * caught.value.tolerance_m3_s
    stiff = simulate(damper, settings, motion, effects.model_copy(update={"compressibility": False}))
    assert np.all(np.isfinite(stiff.force_n))


def test_vapour_in_a_twin_tube_with_a_cracking_check_valve_is_refused_naming_the_effect():
    """The refilling chamber may fall below the vapour pressure behind a cracking check valve and
    the twin tube's marches open no vapour volume: 'vapour' is refused there, 'flag' runs."""
    with pytest.raises(DamperInputError) as caught:
        simulate(cracking(), motion=sine(), effects=Effects(compressibility=True, cavitation="vapour"))
    assert caught.value.field == "effects.cavitation"
    assert "valves.compression.refill_check_valve" in caught.value.constraint
    flagged = simulate(cracking(), motion=sine(), effects=Effects(compressibility=True, cavitation="flag"))
    assert np.all(np.isfinite(flagged.force_n))
