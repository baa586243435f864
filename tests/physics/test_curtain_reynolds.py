"""A valve curtain whose law depends on the flow (issue 13 item 3; docs/physics.md 12.3.1).

At a small lift y the curtain is a gap of height y over the seat land (length L, diameter D_v), a
laminar plane-Poiseuille flow Q = pi D_v y^3 s / (12 mu L); at a large lift it is the thesis's
orifice Q = C_v y sqrt(s) (eq 4.17). The law is the two in series,

    s = K_V / y^3 Q_v + Q_v |Q_v| / (C_v y)^2,   K_V = 12 mu L / (pi D_v)   [Pa s]

The expected values below are written from those formulas, not read from the solver.
"""

from __future__ import annotations

import copy
import itertools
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
    BASE_CURTAIN,
    CURTAIN_BASE,
    ROW_SIZE,
    curtain_laminar_coefficient_pa_s,
    pack,
    seat_conductance_m3_s_pa,
)
from app.physics.parameters import parse_effects
from app.physics.solver import solve_rows
from app.physics.temperature import at_run_temperature
from tests.physics.test_friction_smooth import BASELINE_CASES, BASELINE_SHA256, outputs_digest

TWIN_TUBE = "cane-creek-double-barrel"
MONOTUBE = "cane-creek-double-barrel-monotube"
BASE_VALVE = "twin-tube-base-valve-example"
CURTAIN = Effects(curtain_discharge="reynolds")
BOTH = Effects(curtain_discharge="reynolds", discharge="reynolds")
DIRECTIONS = ("compression", "rebound")
CIRCUITS = (kernel.CIRCUIT_BASE, kernel.CIRCUIT_BASE + kernel.CIRCUIT_SIZE)


def damper_with(name: str = TWIN_TUBE, **circuit_update: Any):
    """The preset with the same circuit fields set in both directions."""
    data = copy.deepcopy(preset_data(name))
    for direction in DIRECTIONS:
        data["valves"][direction].update(circuit_update)
    return parse_damper(data)


def curtain_row(topology: str, effects: Effects = CURTAIN, name: str = TWIN_TUBE) -> np.ndarray:
    return pack(damper_with(name, topology=topology), AdjusterSettings(), effects)


def law_drop(q: float, y: float, c_v: float, k_v: float) -> float:
    """The curtain law's drop [Pa] at flow q [m^3/s] and lift y [m], as documented."""
    return k_v / y**3 * q + q * abs(q) / (c_v * y) ** 2


# ---------------------------------------------------------------- off: the thesis model, bit for bit


def test_constant_curtain_reproduces_the_thesis_bits():
    assert Effects().curtain_discharge == "constant"
    assert outputs_digest(BASELINE_CASES) == BASELINE_SHA256


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_the_seat_land_changes_nothing_while_the_curtain_is_constant(name):
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1)
    base = simulate(load_preset(name), AdjusterSettings(), motion, Effects())
    odd = simulate(damper_with(name, seat_land_length_m=0.02), AdjusterSettings(), motion, Effects())
    for key in base.arrays:
        assert np.array_equal(odd.arrays[key], base.arrays[key]), key


def test_packing_appends_k_v_after_every_other_column():
    damper = load_preset(TWIN_TUBE)
    off, on = pack(damper, AdjusterSettings(), Effects()), pack(damper, AdjusterSettings(), CURTAIN)
    assert off.shape == on.shape == (ROW_SIZE,)
    assert CURTAIN_BASE == kernel.BASE_SPREAD + kernel.SPREAD_SIZE and ROW_SIZE == BASE_CURTAIN + 1
    assert np.all(off[CURTAIN_BASE:] == 0.0)
    np.testing.assert_array_equal(on[:CURTAIN_BASE], off[:CURTAIN_BASE])  # no existing column moves
    mu = damper.fluid.dynamic_viscosity_pa_s
    for i, direction in enumerate(DIRECTIONS):
        circuit = getattr(damper.valves, direction)
        expected = 12.0 * mu * circuit.seat_land_length_m / (math.pi * circuit.curtain_diameter_m)
        assert on[CURTAIN_BASE + i] == pytest.approx(expected, rel=1e-15)
    assert on[BASE_CURTAIN] == 0.0  # no base valve


def test_the_base_valve_packs_its_own_k_v_and_the_kernel_reads_it_in_the_piston_s_place():
    damper = load_preset(BASE_VALVE)
    row = pack(damper, AdjusterSettings(), CURTAIN)
    base = damper.valves.base
    assert base is not None
    mu = damper.fluid.dynamic_viscosity_pa_s
    assert row[BASE_CURTAIN] == pytest.approx(
        12.0 * mu * base.seat_land_length_m / (math.pi * base.curtain_diameter_m), rel=1e-15
    )
    assert kernel.curtain_coefficient(kernel.base_valve_row(row), kernel.CIRCUIT_BASE) == row[BASE_CURTAIN]


def test_k_v_takes_the_viscosity_of_the_run_temperature():
    damper = load_preset(TWIN_TUBE)
    hot = Effects(curtain_discharge="reynolds", temperature=True, temperature_k=353.15)
    mu_hot = at_run_temperature(damper, hot).fluid.dynamic_viscosity_pa_s
    ratio = mu_hot / damper.fluid.dynamic_viscosity_pa_s
    assert ratio < 0.5
    row_hot, row_ref = pack(damper, AdjusterSettings(), hot), pack(damper, AdjusterSettings(), CURTAIN)
    for i in range(2):
        assert row_hot[CURTAIN_BASE + i] == pytest.approx(ratio * row_ref[CURTAIN_BASE + i], rel=1e-13)


def test_at_a_lift_the_curtain_s_laminar_term_is_the_seat_leak_law_at_that_gap():
    """As y -> 0 the law meets the seat leak of docs/physics.md 12.4 at gap y: y^3 / K_V = G(h = y)."""
    circuit = load_preset(TWIN_TUBE).valves.compression
    for y in (1e-6, 3e-5, 1e-4):
        g = seat_conductance_m3_s_pa(circuit.model_copy(update={"seat_leakage_gap_m": y}), 0.05)
        assert y**3 / curtain_laminar_coefficient_pa_s(circuit, 0.05) == pytest.approx(g, rel=1e-14)


# ---------------------------------------------------------------- the law itself


@pytest.mark.parametrize("y", [1e-8, 1e-6, 2e-5, 1e-4, 3e-4, 2e-3])
@pytest.mark.parametrize("s", [1e-3, 10.0, 2e5, 5e7])
def test_the_curtain_flow_satisfies_its_law(y, s):
    row = pack(load_preset(TWIN_TUBE), AdjusterSettings(), CURTAIN)
    c_v, k_v = row[kernel.CIRCUIT_BASE + kernel.C_V], row[CURTAIN_BASE]
    q, _, _ = kernel.curtain_flow(s, y, c_v, k_v)
    assert q > 0.0
    assert law_drop(q, y, c_v, k_v) == pytest.approx(s, rel=1e-12)


def test_small_lift_is_the_poiseuille_gap_and_large_flow_is_eq_4_17():
    damper = load_preset(TWIN_TUBE)
    circuit = damper.valves.compression
    row = pack(damper, AdjusterSettings(), CURTAIN)
    c_v, k_v = row[kernel.CIRCUIT_BASE + kernel.C_V], row[CURTAIN_BASE]
    mu = damper.fluid.dynamic_viscosity_pa_s
    s, y = 1e5, 1e-7
    q, _, _ = kernel.curtain_flow(s, y, c_v, k_v)
    poiseuille = math.pi * circuit.curtain_diameter_m * y**3 * s / (12.0 * mu * circuit.seat_land_length_m)
    assert q == pytest.approx(poiseuille, rel=1e-4)
    # A tiny K_V (mu -> 0) is the turbulent curtain of eq 4.17.
    y = 2e-4
    q, _, _ = kernel.curtain_flow(s, y, c_v, 1e-12 * k_v)
    assert q == pytest.approx(c_v * y * math.sqrt(s), rel=1e-9)


@pytest.mark.parametrize("dp", [1e-2, 30.0, 2e5, 3e7])
@pytest.mark.parametrize("r", [1e3, 1e9, 1e14])
def test_the_two_term_law_s_sensitivities_to_r_and_c_match_differences(dp, r):
    """dQ/dR = -Q / S and dQ/dC = 2 Q^2 / (S C^3), S = sqrt(R^2 + 4 |dP| / C^2): the curtain's dQ/dy
    is built from them."""
    c = 2e-7
    q, _ = kernel.orifice_flow(dp, c, r)
    big_s = math.sqrt(r * r + 4.0 * dp / c**2)
    h_r, h_c = 1e-6 * r, 1e-6 * c
    fd_r = (kernel.orifice_flow(dp, c, r + h_r)[0] - kernel.orifice_flow(dp, c, r - h_r)[0]) / (2 * h_r)
    fd_c = (kernel.orifice_flow(dp, c + h_c, r)[0] - kernel.orifice_flow(dp, c - h_c, r)[0]) / (2 * h_c)
    # Against the flow's own scale: where the laminar term dominates, Q hardly depends on C at all.
    assert -q / big_s == pytest.approx(fd_r, rel=1e-6)
    assert 2.0 * q * q / (big_s * c**3) == pytest.approx(fd_c, rel=1e-6, abs=1e-8 * q / c)


@pytest.mark.parametrize("y", [1e-6, 2e-5, 1e-4, 1e-3])
@pytest.mark.parametrize("s", [10.0, 2e5, 5e7])
def test_the_curtain_flow_s_derivatives_match_central_differences(y, s):
    row = pack(load_preset(TWIN_TUBE), AdjusterSettings(), CURTAIN)
    c_v, k_v = row[kernel.CIRCUIT_BASE + kernel.C_V], row[CURTAIN_BASE]
    _, dq_ds, dq_dy = kernel.curtain_flow(s, y, c_v, k_v)
    h_s, h_y = 1e-6 * s, 1e-6 * y
    fd_s = (kernel.curtain_flow(s + h_s, y, c_v, k_v)[0] - kernel.curtain_flow(s - h_s, y, c_v, k_v)[0]) / (2 * h_s)
    fd_y = (kernel.curtain_flow(s, y + h_y, c_v, k_v)[0] - kernel.curtain_flow(s, y - h_y, c_v, k_v)[0]) / (2 * h_y)
    assert dq_ds == pytest.approx(fd_s, rel=1e-7)
    assert dq_dy == pytest.approx(fd_y, rel=1e-7)


def test_the_curtain_at_zero_lift_passes_nothing_and_has_finite_slopes():
    row = pack(load_preset(TWIN_TUBE), AdjusterSettings(), CURTAIN)
    assert kernel.curtain_flow(1e5, 0.0, row[kernel.CIRCUIT_BASE + kernel.C_V], row[CURTAIN_BASE]) == (0.0, 0.0, 0.0)


def test_orifice_flow_with_no_laminar_term_is_the_constant_law():
    """The curtain law with the constant bleed and orifice passes R = 0 to orifice_flow: the value is the
    thesis's C sqrt(dP) to the bit (the slope is the same expression in another order), and 0 at dP = 0."""
    c = 2e-7
    for dp in (0.0, 1e-6, 10.0, 2e5, 3e7):
        q, dq = kernel.orifice_flow(dp, c, 0.0)
        assert q == c * math.sqrt(dp)
        if dp > 0.0:
            assert dq == pytest.approx(c / (2.0 * math.sqrt(dp)), rel=1e-15)
    assert kernel.orifice_flow(-4.0, c, 0.0)[0] == -2.0 * c


# ---------------------------------------------------------------- the circuit stays exact and smooth


@pytest.mark.parametrize("effects", [CURTAIN, BOTH], ids=["curtain", "curtain+discharge"])
@pytest.mark.parametrize("topology", ["series", "parallel"])
@pytest.mark.parametrize("b", CIRCUITS)
def test_regimes_meet_with_equal_flows_and_drops_at_the_crack_and_the_stop(effects, topology, b):
    """The regime choice relies on both branches agreeing at the crack and at the stop (kernel docstring);
    the series stop solves its shared drop by Newton, so agreement there is to its few ulp."""
    row = curtain_row(topology, effects)
    q_crack = kernel.crack_flow(row, b)
    closed = kernel.circuit_state(row, b, kernel.CLOSED, q_crack)
    opened = kernel.circuit_state(row, b, kernel.OPEN, 0.0)
    for k in (0, 2, 4, 5, 6):  # Q_ext, drop, s, Q_v, Q_b
        assert closed[k] == pytest.approx(opened[k], rel=1e-12)
    y_max = row[b + kernel.Y_MAX]
    at_stop = kernel.circuit_state(row, b, kernel.OPEN, y_max)
    th_stop = at_stop[0] if topology == "series" else at_stop[5]
    stop = kernel.circuit_state(row, b, kernel.ON_STOP, th_stop)
    for k in (0, 2, 4, 5, 6):
        assert stop[k] == pytest.approx(at_stop[k], rel=1e-12)
    # The curtain's laminar term is on: the turbulent curtain passes more at that drop.
    assert at_stop[5] < row[b + kernel.C_V] * y_max * math.sqrt(at_stop[4])


@pytest.mark.parametrize("effects", [CURTAIN, BOTH], ids=["curtain", "curtain+discharge"])
@pytest.mark.parametrize("topology", ["series", "parallel"])
@pytest.mark.parametrize("regime", [kernel.OPEN, kernel.ON_STOP])
def test_analytic_derivatives_match_central_differences(effects, topology, regime):
    row = curtain_row(topology, effects)
    b = kernel.CIRCUIT_BASE
    y_max = row[b + kernel.Y_MAX]
    q_stop = kernel.circuit_state(row, b, kernel.OPEN, y_max)
    points = {
        kernel.OPEN: [1e-3 * y_max, 0.1 * y_max, 0.7 * y_max],
        kernel.ON_STOP: [(q_stop[0] if topology == "series" else q_stop[5]) * f for f in (1.01, 3.0, 30.0)],
    }[regime]
    for th in points:
        h = 1e-6 * abs(th)
        hi, lo = kernel.circuit_state(row, b, regime, th + h), kernel.circuit_state(row, b, regime, th - h)
        mid = kernel.circuit_state(row, b, regime, th)
        assert mid[1] == pytest.approx((hi[0] - lo[0]) / (2 * h), rel=1e-6)
        assert mid[3] == pytest.approx((hi[2] - lo[2]) / (2 * h), rel=1e-6)


@pytest.mark.parametrize("effects", [CURTAIN, BOTH], ids=["curtain", "curtain+discharge"])
def test_the_series_stop_solves_its_shared_drop(effects):
    """On the stop in series the curtain and the bleed share s and carry th between them: the drop the
    Newton returns satisfies both laws, and the shares add up to th."""
    row = curtain_row("series", effects)
    b = kernel.CIRCUIT_BASE
    y_max, c_v, c_b = row[b + kernel.Y_MAX], row[b + kernel.C_V], row[b + kernel.C_B]
    k_v = row[CURTAIN_BASE]
    r_b, _ = kernel.laminar_resistances(row, b)
    q_stop = kernel.circuit_state(row, b, kernel.OPEN, y_max)[0]
    for th in (q_stop, 2.0 * q_stop, 100.0 * q_stop):
        _, _, _, _, s, q_v, q_b, _ = kernel.circuit_state(row, b, kernel.ON_STOP, th)
        assert q_v + q_b == th
        assert law_drop(q_v, y_max, c_v, k_v) == pytest.approx(s, rel=1e-12)
        assert r_b * q_b + q_b * q_b / c_b**2 == pytest.approx(s, rel=1e-12)


@pytest.mark.parametrize("y_max", [1e-5, 1e-3, 1e-2])
@pytest.mark.parametrize("k_v", [1e-4, 0.1, 10.0])
@pytest.mark.parametrize("c_b", [1e-9, 1e-7, 1e-5])
@pytest.mark.parametrize("r_b", [0.0, 1e8, 1e13])
def test_the_series_stop_s_newton_holds_across_decades(y_max, k_v, c_b, r_b):
    """From a curtain far more laminar than the bleed to the reverse, and flows over eight decades."""
    c_v = 1e-2
    for th in (1e-9, 1e-6, 1e-3, 1e-1):
        s, ds, q_v = kernel.stop_drop_series(th, c_v * y_max, c_v, y_max, k_v, c_b, r_b)
        q_b, g_b = kernel.orifice_flow(s, c_b, r_b)
        q_v_law, g_v, _ = kernel.curtain_flow(s, y_max, c_v, k_v)
        assert q_v == q_v_law
        assert q_v + q_b == pytest.approx(th, rel=1e-12)
        assert ds == pytest.approx(1.0 / (g_v + g_b), rel=1e-15)


# ---------------------------------------------------------------- limits and trends of a run


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_a_vanishing_laminar_curtain_tends_to_the_constant_law_tenfold_per_decade(name):
    """K_V -> 0 (mu -> 0 in the curtain alone: the packed K_V scaled) is the thesis's curtain. Where the
    valve is well open the force's departure from it is first order in K_V, tenfold per decade. Just
    past the crack the curtain is laminar at any K_V (the laminar drop's share of the turbulent one,
    K_V C_v / (y^2 sqrt(s)), grows without bound as y -> 0): over a lift of order sqrt(K_V) the law
    differs at order one, so the largest departure over a cycle falls like sqrt(K_V), sqrt(10) a decade."""
    damper = load_preset(name)
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1).sample()
    base = pack(damper, AdjusterSettings(), Effects())
    on = pack(damper, AdjusterSettings(), CURTAIN)
    scales = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7)
    rows = [base]
    for scale in scales:
        row = on.copy()
        row[CURTAIN_BASE : CURTAIN_BASE + 2] *= scale
        rows.append(row)
    steps = solve_rows(np.stack(rows), motion).steps
    forces, lift = steps[:, :, kernel.O_FORCE], steps[0, :, kernel.O_LIFT]
    peak = np.max(np.abs(forces[0]))
    well_open = lift > 0.3 * np.max(lift)
    assert np.count_nonzero(well_open) > 100
    open_departures = [np.max(np.abs(f - forces[0])[well_open]) / peak for f in forces[2:]]
    # Down to 1e-6: below it the sqrt(K_V) lift is finer than the steps resolve, and the fall is faster.
    cycle_departures = [np.max(np.abs(f - forces[0])) / peak for f in forces[1:-1]]
    assert open_departures[-1] < 1e-7 and cycle_departures[-1] < 1e-4
    for coarse, fine in itertools.pairwise(open_departures):
        assert 9.0 < coarse / fine < 11.0
    for coarse, fine in itertools.pairwise(cycle_departures):
        assert 2.5 < coarse / fine < 4.0


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_the_laminar_curtain_stiffens_the_open_valve_at_1_6_hz(name):
    """Closed, the curtain carries nothing, so the knee and every closed step are the thesis's; open,
    the laminar gap passes less at a drop, so the valve lifts further and the force is higher. (The twin
    tube without its passage's inertia, which would carry the open steps' flow into the closed ones.)"""
    damper = load_preset(name)
    motion = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=2000)
    base = simulate(damper, AdjusterSettings(), motion, Effects(inertia=False))
    law = simulate(damper, AdjusterSettings(), motion, Effects(inertia=False, curtain_discharge="reynolds"))
    for direction in DIRECTIONS:
        key = f"knee_velocity_{direction}_m_s"
        assert law.summary[key] == base.summary[key]
    both_closed = (base.arrays["valve_open"] == 0) & (law.arrays["valve_open"] == 0)
    assert np.count_nonzero(both_closed) > 100
    np.testing.assert_array_equal(law.force_n[both_closed], base.force_n[both_closed])
    opened = (base.arrays["valve_open"] == 1) & (law.arrays["valve_open"] == 1)
    assert np.all(law.arrays["lift_m"][opened] > base.arrays["lift_m"][opened])
    assert np.all(np.abs(law.force_n[opened]) > np.abs(base.force_n[opened]))


def effective_curtain_cd(topology: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(Re, C_d) of the compression curtain over the open regime's lifts, and its nominal C_Dv.

    C_d = Q_v / (alpha pi D_v y sqrt(2 s / rho)) on the curtain area of eq 4.16; Re = rho V D_h / mu on
    the gap, V = Q_v / (pi D_v y), D_h = 2 y, so Re = 2 rho Q_v / (pi D_v mu)."""
    damper = damper_with(topology=topology)
    circuit = damper.valves.compression
    row = pack(damper, AdjusterSettings(), CURTAIN)
    rho, mu = damper.fluid.density_kg_m3, damper.fluid.dynamic_viscosity_pa_s
    d_v, alpha = circuit.curtain_diameter_m, circuit.flow_correction_alpha
    b = kernel.CIRCUIT_BASE
    res, cds = [], []
    for y in np.geomspace(1e-3, 1.0, 13) * row[b + kernel.Y_MAX]:
        _, _, _, _, s, q_v, _, _ = kernel.circuit_state(row, b, kernel.OPEN, y)
        cds.append(q_v / (alpha * math.pi * d_v * y * math.sqrt(2.0 * s / rho)))
        res.append(2.0 * rho * q_v / (math.pi * d_v * mu))
    return np.array(res), np.array(cds), circuit.valve_discharge_coefficient


@pytest.mark.parametrize("topology", ["series", "parallel"])
def test_the_curtain_s_discharge_coefficient_rises_with_its_reynolds_number(topology):
    """The thesis: the discharge coefficients depend on the flow (6.1.2). The curtain's C_d rises with
    Re, towards C_Dv, as the law's closed form says at every lift."""
    re, cd, cd_v = effective_curtain_cd(topology)
    assert np.all(np.diff(re) > 0.0) and np.all(np.diff(cd) > 0.0)
    assert np.all(cd < cd_v)
    assert cd[0] < 0.1 * cd_v  # laminar at the smallest lift
    # With Q_v = r C_v y sqrt(s), r = C_d / C_Dv, the law divided by s is 1 = a r + r^2, a = K_V C_v /
    # (y^2 sqrt(s)): r = 2 / (a + sqrt(a^2 + 4)), from the formula alone.
    row = pack(damper_with(topology=topology), AdjusterSettings(), CURTAIN)
    b = kernel.CIRCUIT_BASE
    c_v, k_v = row[b + kernel.C_V], row[CURTAIN_BASE]
    for y in np.geomspace(1e-3, 1.0, 5) * row[b + kernel.Y_MAX]:
        _, _, _, _, s, q_v, _, _ = kernel.circuit_state(row, b, kernel.OPEN, y)
        a = k_v * c_v / (y * y * math.sqrt(s))
        assert q_v / (c_v * y * math.sqrt(s)) == pytest.approx(2.0 / (a + math.sqrt(a * a + 4.0)), rel=1e-12)


# ---------------------------------------------------------------- input


def test_unknown_curtain_law_is_refused_naming_the_field():
    with pytest.raises(DamperInputError) as refusal:
        parse_effects({"curtain_discharge": "blasius"})
    assert refusal.value.field == "effects.curtain_discharge"


def test_the_curtain_law_with_the_seat_leak_is_refused_naming_the_switch():
    with pytest.raises(DamperInputError) as refusal:
        parse_effects({"curtain_discharge": "reynolds", "seat_leakage": True})
    assert refusal.value.field == "effects.seat_leakage"
    assert "curtain_discharge" in str(refusal.value)


@pytest.mark.parametrize("value", [0.0, 5e-5, 0.03])
def test_a_bad_seat_land_is_refused_naming_the_field(value):
    data = copy.deepcopy(preset_data(TWIN_TUBE))
    data["valves"]["rebound"]["seat_land_length_m"] = value
    with pytest.raises(DamperInputError) as refusal:
        parse_damper(data)
    assert refusal.value.field == "valves.rebound.seat_land_length_m"


def test_cli_takes_the_switch_as_a_flag_and_by_dotted_path(capsys):
    motion = ["--frequency-hz", "1.6", "--amplitude-mm", "13", "--steps-per-cycle", "200"]
    outputs = []
    for argv in (["--curtain-discharge", "reynolds"], ["--set", "effects.curtain_discharge=reynolds"], []):
        assert main(["solve", "--preset", TWIN_TUBE, *motion, *argv]) == 0
        outputs.append(json.loads(capsys.readouterr().out))
    assert outputs[0]["force_n"] == outputs[1]["force_n"] != outputs[2]["force_n"]
    sine = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=1, steps_per_cycle=200)
    assert outputs[0]["force_n"] == simulate(load_preset(TWIN_TUBE), motion=sine, effects=CURTAIN).force_n.tolist()


def test_cli_refuses_the_flag_with_the_seat_leak_naming_the_field(capsys):
    motion = ["--frequency-hz", "1.6", "--amplitude-mm", "13", "--steps-per-cycle", "200"]
    assert main(["solve", "--preset", TWIN_TUBE, *motion, "--seat-leakage", "--curtain-discharge", "reynolds"]) != 0
    assert "effects.seat_leakage" in capsys.readouterr().err


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE, BASE_VALVE, "shim-stack-race-monotube"])
@pytest.mark.parametrize("effects", [CURTAIN, BOTH], ids=["curtain", "curtain+discharge"])
def test_every_layout_converges_over_slow_and_hard_sines(name, effects):
    damper = load_preset(name)
    for motion in (
        SineMotion(amplitude_m=0.013, frequency_hz=0.5, cycles=1, steps_per_cycle=400),
        SineMotion(amplitude_m=0.02, frequency_hz=30.0, cycles=2, steps_per_cycle=300),
    ):
        result = simulate(damper, AdjusterSettings(), motion, effects)  # a failed step raises
        assert np.all(np.isfinite(result.force_n))
