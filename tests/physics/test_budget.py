"""The pressure-drop budget and flow split (issue 14 item 5; docs/physics.md 15).

Two kinds of check. The sums: along every path from chamber to chamber the element drops add up
to the piston's drop, to round-off, for each architecture, topology and stroke. The laws: each
element's drop, read from the nodes of the outputs, is the drop its own law gives at the flow the
budget says goes through it (orifice and bleed eq 4.12 or the two-term law of 12.3, the curtain of
eq 4.17, leakage eq 4.27, the passage laws of 4.37-4.47), which fails if a node is misplaced.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from app.physics import (
    AdjusterSettings,
    DisplacementHistory,
    Effects,
    PeakVelocitySeries,
    SineMotion,
    parse_damper,
    preset_data,
    simulate,
)
from app.physics.budget import (
    DROPS,
    PISTON_DROP,
    STACKED,
    STEP_BUDGET_COLUMNS,
    peak_budget,
    run_budget,
    step_budget,
)
from app.physics.diagrams import peak_velocity_diagram, peak_velocity_diagram_with_budget
from app.physics.packing import (
    C_B,
    C_O,
    C_V,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    DISCHARGE_BASE,
    DISCHARGE_SIZE,
    GAS_INERTIA,
    LEAK_C,
    LEAK_P,
    PASS_INERTANCE,
    R_BLEED,
    R_ORIFICE,
    SEAT_BASE,
)

TWIN_TUBE = "cane-creek-double-barrel"
MONOTUBE = "cane-creek-double-barrel-monotube"
REFERENCE = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=2, steps_per_cycle=800)  # thesis 6
SLOW = SineMotion(amplitude_m=0.013, frequency_hz=0.3, cycles=1, steps_per_cycle=400)  # 0.025 m/s < knee
FAST = SineMotion(amplitude_m=0.013, frequency_hz=12.0, cycles=2, steps_per_cycle=800)  # 0.98 m/s
EPS = np.finfo(float).eps
THROUGH_ROD = "through-rod"  # the monotube preset with architecture through_rod (docs/physics.md 16)
CASES = [
    (name, topology, effects)
    for name in (TWIN_TUBE, MONOTUBE)
    for topology in ("series", "parallel")
    for effects in ("default", "seat_leakage", "reynolds")
] + [(THROUGH_ROD, topology, "default") for topology in ("series", "parallel")]
CASES += [(TWIN_TUBE, topology, "check_valve") for topology in ("series", "parallel")]
# A chamber pressure as a state (docs/physics.md 12.8): the active circuit is the flow's, not the velocity's.
# The monotube only: a twin tube's budget still spans the valving to the other chamber, which after a
# reversal sits above the reservoir the valving empties into (documented in 12.8).
CASES += [(MONOTUBE, topology, "compressibility") for topology in ("series", "parallel")]
# A refill check valve with a cracking pressure (docs/physics.md 14.5), on both circuits of a twin tube.
CHECK = {"cracking_pressure_pa": 0.3e5, "flow_area_m2": 5e-5, "discharge_coefficient": 0.7}


def damper(name: str, topology: str, **circuit_update: Any):
    data = copy.deepcopy(preset_data(MONOTUBE if name == THROUGH_ROD else name))
    if name == THROUGH_ROD:
        data["architecture"] = "through_rod"
    for direction in ("compression", "rebound"):
        data["valves"][direction]["topology"] = topology
        data["valves"][direction].update(circuit_update)
    return parse_damper(data)


def effects_of(label: str) -> Effects:
    return {
        "default": Effects(),
        "seat_leakage": Effects(seat_leakage=True),
        "reynolds": Effects(discharge="reynolds"),
        "check_valve": Effects(),
        "compressibility": Effects(compressibility=True, inertia=False),
    }[label]


def solved(name: str, topology: str, label: str = "default", motion: SineMotion = REFERENCE):
    update = {"refill_check_valve": CHECK} if label == "check_valve" else {}
    result = simulate(damper(name, topology, **update), AdjusterSettings(), motion, effects_of(label))
    return result, step_budget(result.arrays, result.coefficients)


def pressure_scale(result) -> np.ndarray:
    """Largest |pressure| of each step's nodes [Pa]: round-off in the node pressures scales with it."""
    nodes = [result.p_compression_pa, result.p_rebound_pa, result.p_valve_pa, result.p_passage_pa]
    return np.max(np.abs(np.stack(nodes)), axis=0)


def circuit_row(row: np.ndarray, direction: np.ndarray, index: int) -> np.ndarray:
    """A coefficient of the active circuit at each step."""
    return np.where(direction > 0, row[CIRCUIT_BASE + index], row[CIRCUIT_BASE + CIRCUIT_SIZE + index])


def laminar(row: np.ndarray, direction: np.ndarray, index: int) -> np.ndarray:
    return np.where(direction > 0, row[DISCHARGE_BASE + index], row[DISCHARGE_BASE + DISCHARGE_SIZE + index])


@pytest.mark.parametrize(("name", "topology", "label"), CASES)
def test_drops_along_every_path_sum_to_the_piston_drop_to_round_off(name, topology, label):
    result, budget = solved(name, topology, label)
    assert set(np.unique(budget.direction)) == {-1.0, 1.0}  # both strokes are in the run
    tolerance = 4.0 * EPS * pressure_scale(result)
    for path, closure in budget.path_closures_pa().items():
        assert np.all(np.abs(closure) <= tolerance), (path, float(np.max(np.abs(closure) / pressure_scale(result))))
    stacked = sum(budget.fraction(e) for e in STACKED)
    moving = budget.piston_drop_pa > 1.0  # [Pa]
    np.testing.assert_allclose(stacked[moving], 1.0, rtol=0, atol=1e-9)


@pytest.mark.parametrize(("name", "topology", "label"), CASES)
def test_each_drop_is_its_element_s_law_at_its_flow(name, topology, label):
    """Orifice and bleed: dP = R Q + Q |Q| / C^2 (eq 4.12; R = 0 unless the Reynolds law);
    curtain: Q_v = C_V y sqrt(dP) (eq 4.17); leakage: Q = LEAK_P dP + LEAK_C |v| (eq 4.27)."""
    result, budget = solved(name, topology, label)
    row, d = result.coefficients, budget.direction
    drops, flows = budget.drops_pa, budget.flows_m3_s
    scale = pressure_scale(result)

    def close(law, drop, what):
        np.testing.assert_allclose(drop, law, rtol=1e-9, atol=64 * EPS * float(np.max(scale)), err_msg=what)

    q_o, q_b = d * flows["orifice"], d * flows["bleed"]  # in the stroke's direction
    c_o, c_b = circuit_row(row, d, C_O), circuit_row(row, d, C_B)
    close(laminar(row, d, R_ORIFICE) * q_o + q_o * np.abs(q_o) / c_o**2, drops["orifice"], "orifice")
    close(laminar(row, d, R_BLEED) * q_b + q_b * np.abs(q_b) / c_b**2, drops["bleed"], "bleed")
    lift = result.lift_m
    open_ = lift > 0
    curtain = (d * flows["valve"])[open_] / (circuit_row(row, d, C_V)[open_] * lift[open_])
    close(curtain**2, drops["valve_gap"][open_], "valve gap")
    leak = row[LEAK_P] * drops["leakage"] + row[LEAK_C] * np.abs(result.v_m_s)
    np.testing.assert_allclose(d * flows["leakage"], leak, rtol=1e-12, atol=1e-12 * float(np.max(leak)))
    seat = np.where(d > 0, row[SEAT_BASE], row[SEAT_BASE + 1])
    np.testing.assert_allclose(d * flows["seat_leak"], seat * drops["valve_gap"], rtol=1e-12, atol=0)
    if label == "check_valve":  # P_crack + (Q / C)^2, never below the cracking pressure
        moving = result.v_m_s != 0.0
        assert np.all(drops["check_valve"][moving] >= CHECK["cracking_pressure_pa"])
        assert np.max(drops["check_valve"]) > CHECK["cracking_pressure_pa"] * 1.05  # the flow term shows
    else:
        assert np.all(drops["check_valve"] == 0.0)  # ideal refill check valves (thesis 2.2)


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_a_closed_valve_passes_nothing_and_the_bleed_carries_the_flow(name):
    result, budget = solved(name, "series", motion=SLOW)
    assert not np.any(result.valve_open)
    flows = budget.flows_m3_s
    assert np.all(flows["valve"] == 0.0)
    np.testing.assert_allclose(flows["bleed"] + flows["leakage"], result.q_total_m3_s, rtol=1e-9, atol=1e-15)
    points = peak_budget(budget, result.arrays, result.motion)
    for direction in ("compression", "rebound"):
        (point,) = points[direction]
        assert point["sets_force"] == "bleed"
        assert point["valve_flow_fraction"] == 0.0
        # The bleed carries all the flow the piston leakage does not (eq 4.7 with Q_v = 0).
        assert point["bleed_flow_fraction"] + point["leakage_flow_fraction"] == pytest.approx(1.0, abs=1e-9)
        assert point["bleed_flow_fraction"] > 2 * point["leakage_flow_fraction"]


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_at_high_speed_the_valve_takes_most_of_the_flow(name):
    result, budget = solved(name, "series", motion=FAST)
    points = peak_budget(budget, result.arrays, result.motion)
    for direction in ("compression", "rebound"):
        (point,) = points[direction]
        assert abs(point["velocity_m_s"]) > 0.9
        assert point["valve_open"]
        assert point["valve_flow_fraction"] > 0.8
        assert point["valve_flow_fraction"] > 5 * point["bleed_flow_fraction"]
        split = sum(point[f"{e}_flow_fraction"] for e in ("valve", "bleed", "seat_leak", "leakage"))
        assert split == pytest.approx(1.0, abs=1e-9)  # the solve's volume balance


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_series_and_parallel_differ_in_the_nodes_the_bleed_spans(name):
    _, series = solved(name, "series")
    _, parallel = solved(name, "parallel")
    s, p = series.drops_pa, parallel.drops_pa
    np.testing.assert_array_equal(s["bleed"], s["valve_gap"])  # series: both from P_v
    assert np.max(np.abs(s["orifice"])) > 1e4  # so the two topologies' bleed drops differ by a real amount
    np.testing.assert_allclose(p["bleed"], p["orifice"] + p["valve_gap"], rtol=1e-12, atol=1e-6)  # parallel: P_in
    sf, pf = series.flows_m3_s, parallel.flows_m3_s
    np.testing.assert_allclose(sf["orifice"], sf["valve"] + sf["bleed"] + sf["seat_leak"], rtol=1e-12)
    np.testing.assert_allclose(pf["orifice"], pf["valve"] + pf["seat_leak"], rtol=1e-12)
    _, closed = solved(name, "parallel", motion=SLOW)
    assert np.all(closed.drops_pa["orifice"] == 0.0)  # no valve flow, no orifice drop (eq 4.14)


@pytest.mark.parametrize("topology", ["series", "parallel"])
def test_twin_tube_passage_drop_is_the_solve_s_and_spans_its_nodes(topology):
    result, budget = solved(TWIN_TUBE, topology)
    d = budget.drops_pa
    np.testing.assert_array_equal(d["passage_viscous"] + d["passage_inertia"], result.passage_pressure_drop_pa)
    assert np.max(np.abs(result.passage_pressure_drop_pa)) > 1e4  # the preset's passage matters
    comp, reb = budget.direction > 0, budget.direction < 0
    tolerance = 4.0 * EPS * pressure_scale(result)
    # Compression: downstream of the valving, P_t -> P_r; rebound: upstream, P_r -> P_t.
    nodes = np.where(comp, result.p_passage_pa - result.p_rebound_pa, result.p_rebound_pa - result.p_passage_pa)
    assert np.all(np.abs(nodes - result.passage_pressure_drop_pa) <= tolerance)
    assert comp.any() and reb.any()
    flows = budget.flows_m3_s
    np.testing.assert_array_equal(flows["passage"], flows["valve"] + flows["bleed"] + flows["seat_leak"])


def test_a_monotube_has_no_passage_drop_and_no_passage_flow():
    _, budget = solved(MONOTUBE, "series")
    assert np.all(budget.drops_pa["passage_viscous"] == 0.0)
    assert np.all(budget.drops_pa["passage_inertia"] == 0.0)
    assert np.all(budget.flows_m3_s["passage"] == 0.0)


def test_passage_inertia_is_the_backward_difference_of_the_passage_flow():
    """(rho L / A) (Q_k - Q_(k-1)) / dt, eqs 4.37-4.38, from the budget's passage flow; the first
    step starts from steady flow."""
    result, budget = solved(TWIN_TUBE, "series")
    q = budget.flows_m3_s["passage"]
    dt = np.diff(result.t_s)
    d = budget.direction[1:]
    expected = result.coefficients[PASS_INERTANCE] * d * np.diff(q) / dt
    inertia = budget.drops_pa["passage_inertia"]
    assert np.max(np.abs(inertia)) > 100.0  # [Pa]
    np.testing.assert_allclose(inertia[1:], expected, rtol=1e-6, atol=1e-6 * np.max(np.abs(inertia)))
    assert abs(inertia[0]) <= 1e-6 * np.max(np.abs(inertia))


@pytest.mark.parametrize(("viscous", "inertia"), [(True, False), (False, True)])
def test_with_one_passage_effect_off_the_other_is_the_whole_drop_exactly(viscous, inertia):
    result = simulate(
        damper(TWIN_TUBE, "series"), AdjusterSettings(), REFERENCE, Effects(viscous=viscous, inertia=inertia)
    )
    budget = step_budget(result.arrays, result.coefficients)
    off = "passage_inertia" if viscous else "passage_viscous"
    on = "passage_viscous" if viscous else "passage_inertia"
    assert np.all(budget.drops_pa[off] == 0.0)
    np.testing.assert_array_equal(budget.drops_pa[on], result.passage_pressure_drop_pa)


def test_peak_budget_reads_the_last_cycle_at_peak_speed():
    result, budget = solved(TWIN_TUBE, "series")
    points = peak_budget(budget, result.arrays, result.motion)
    (comp,) = points["compression"]
    (reb,) = points["rebound"]
    assert comp["step"] >= REFERENCE.steps_per_cycle and reb["step"] >= REFERENCE.steps_per_cycle
    assert comp["velocity_m_s"] == pytest.approx(REFERENCE.peak_velocity_m_s, rel=1e-12)
    assert reb["velocity_m_s"] == pytest.approx(-REFERENCE.peak_velocity_m_s, rel=1e-12)
    assert comp["force_net_n"] == result.force_net_n[comp["step"]]
    for point in (comp, reb):
        assert point[PISTON_DROP] > 0.0  # the drop in the stroke's direction
        total = sum(point[f"{e}_drop_fraction"] for e in STACKED)
        assert total == pytest.approx(1.0, abs=1e-12)
        assert point["sets_force"] == "valve_gap"  # at 0.26 m/s the open valves set the force
        assert set(DROPS) <= {k.removesuffix("_pressure_drop_pa") for k in point if k.endswith("_pa")}


def test_run_budget_columns_are_the_declared_ones_in_order():
    result = simulate(damper(TWIN_TUBE, "series"), AdjusterSettings(), REFERENCE)
    arrays, points = run_budget(result)
    assert tuple(arrays) == STEP_BUDGET_COLUMNS
    assert all(a.shape == result.t_s.shape for a in arrays.values())
    assert set(points) == {"compression", "rebound"}
    assert not set(STEP_BUDGET_COLUMNS) & set(result.arrays)  # appended, none replaces an output


def test_pvp_budget_is_the_diagram_s_solve_and_matches_a_single_run():
    series = PeakVelocitySeries(
        amplitudes_m=[0.013] * 3, frequencies_hz=[0.3, 3.2, 12.0], cycles=2, steps_per_cycle=800
    )
    preset = damper(TWIN_TUBE, "series")
    plain = peak_velocity_diagram(preset, AdjusterSettings(), series)
    diagram, points = peak_velocity_diagram_with_budget(preset, AdjusterSettings(), series)
    for key, values in plain.arrays().items():
        np.testing.assert_array_equal(diagram.arrays()[key], values, err_msg=key)
    assert [len(points["compression"]), len(points["rebound"])] == [3, 3]
    np.testing.assert_array_equal([p["force_net_n"] for p in points["compression"]], diagram.compression_force_n)
    np.testing.assert_array_equal([p["force_net_n"] for p in points["rebound"]], diagram.rebound_force_n)
    # Which element sets the force at each speed: the bleed while the valve is shut, then the valve
    # gap; the orifice's share grows with speed (its drop goes as Q^2, while the open valve's gap
    # drop s = (k y + F_p) / (A_v + BETA y^2) grows only with the lift) and at 0.98 m/s it takes
    # the most (45 % in compression on the preset, docs/physics.md 15).
    for direction in ("compression", "rebound"):
        assert [p["sets_force"] for p in points[direction]] == ["bleed", "valve_gap", "orifice"]
        shares = [p["orifice_drop_fraction"] for p in points[direction]]
        assert shares == sorted(shares) and len(set(shares)) == 3
    # The same point as the budget of the one sine run at that test.
    result = simulate(
        preset, AdjusterSettings(), SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=2, steps_per_cycle=800)
    )
    single = peak_budget(step_budget(result.arrays, result.coefficients), result.arrays, result.motion)
    for direction in ("compression", "rebound"):
        mine, theirs = points[direction][1], single[direction][0]
        assert set(mine) - set(theirs) == {"amplitude_m", "frequency_hz"}
        assert (mine["amplitude_m"], mine["frequency_hz"]) == (0.013, 3.2)
        for key, value in theirs.items():
            if isinstance(value, float):
                assert mine[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
            else:
                assert mine[key] == value, key


def test_at_rest_the_budget_keeps_the_circuit_the_kernel_kept():
    """At v = 0 the kernel keeps the circuit its previous passage flow ran in (kernel.march); with
    fluid inertia that flow is not 0, so the nodes are the ones of that circuit. A twin tube's
    chamber at gas pressure tells which one the kernel took: P_r in compression, P_c in rebound."""
    t = np.linspace(0.0, 0.16, 321)
    ramp = lambda s: 0.5 - 0.5 * np.cos(np.pi * np.clip(s, 0.0, 1.0))  # noqa: E731
    # In over 40 ms, hold, out past the middle over 40 ms, hold: velocity exactly 0 on the holds.
    x = 0.005 * ramp(t / 0.04) - 0.01 * ramp((t - 0.08) / 0.04)
    history = DisplacementHistory(t_s=t.tolist(), x_m=x.tolist())
    result = simulate(damper(TWIN_TUBE, "series"), AdjusterSettings(), history)
    budget = step_budget(result.arrays, result.coefficients)
    rest = (result.v_m_s == 0.0) & (result.a_m_s2 == 0.0)
    after_compression = rest & (t < 0.08)
    after_rebound = rest & (t > 0.12)
    assert after_compression.sum() > 10 and after_rebound.sum() > 10
    assert np.max(np.abs(budget.flows_m3_s["passage"][rest])) > 0.0  # inertia keeps a flow going
    known_r = result.p_rebound_pa == result.p_gas_pa
    known_c = result.p_compression_pa == result.p_gas_pa
    told = rest & (known_r != known_c)  # a step with no drop at all (both at gas pressure) tells nothing
    assert (told & after_compression).any() and (told & after_rebound).any()
    np.testing.assert_array_equal(budget.direction[told] > 0, known_r[told])
    tolerance = 4.0 * EPS * pressure_scale(result)
    for closure in budget.path_closures_pa().values():
        assert np.all(np.abs(closure) <= tolerance)


@pytest.mark.parametrize("name", [TWIN_TUBE, MONOTUBE])
def test_the_constant_law_states_its_own_discharge_coefficients(name):
    result = simulate(damper(name, "series"), AdjusterSettings(), REFERENCE)
    arrays, _ = run_budget(result)
    direction = np.sign(result.v_m_s)
    for element in ("bleed", "orifice"):
        cd = arrays[f"{element}_discharge_coefficient"]
        nominal = np.where(
            direction > 0,
            getattr(result.damper.valves.compression, f"{element}_discharge_coefficient"),
            getattr(result.damper.valves.rebound, f"{element}_discharge_coefficient"),
        )
        # The drop is a difference of node pressures: where it is within 1e8 ulp of them (the
        # reversals' near-zero flows), their round-off, not the law, sets the ratio's last digits.
        drop = np.abs(step_budget(result.arrays, result.coefficients).drops_pa[element])
        trusted = np.isfinite(cd) & (drop > 1e8 * EPS * pressure_scale(result))
        assert trusted.sum() > 0.9 * cd.size, element
        np.testing.assert_allclose(cd[trusted], nominal[trusted], rtol=1e-7, err_msg=element)


def test_the_reynolds_law_lowers_the_coefficient_at_low_flow_as_merritt_s_laminar_limit():
    """C_d,eff = (1 / C_d^2 + 1 / (delta^2 Re))^-1/2 (docs/physics.md 12.3): below the constant C_d
    everywhere, lowest where the bleed's flow is smallest, towards the constant one at high flow."""
    result = simulate(damper(TWIN_TUBE, "series"), AdjusterSettings(), REFERENCE, Effects(discharge="reynolds"))
    arrays, _ = run_budget(result)
    cd = arrays["bleed_discharge_coefficient"]
    compression = (result.v_m_s > 0) & np.isfinite(cd)
    nominal = result.damper.valves.compression.bleed_discharge_coefficient
    assert np.all(cd[compression] < nominal)
    q = np.abs(result.q_bleed_m3_s[compression])
    slow, fast = q < np.quantile(q, 0.1), q > np.quantile(q, 0.9)
    assert cd[compression][slow].max() < cd[compression][fast].min()


@pytest.mark.parametrize("topology", ["series", "parallel"])
def test_a_compressible_twin_tube_s_budget_closes_where_one_chamber_drains(topology):
    """With both chamber pressures as states (docs/physics.md 12.8) a reversal can leave both
    chambers draining at once, each through its own circuit; the outputs carry one, so those steps
    have no budget (NaN) and every other step closes to round-off."""
    effects = Effects(inertia=False, compressibility=True)
    result = simulate(damper(TWIN_TUBE, topology), AdjusterSettings(), REFERENCE, effects)
    budget = step_budget(result.arrays, result.coefficients)
    scale = pressure_scale(result)
    empty = np.isnan(budget.drops_pa["orifice"])
    assert 0 < empty.sum() < 0.01 * empty.size  # a few steps just after the reversals
    reservoir = result.arrays["p_gas_pa"] + result.coefficients[GAS_INERTIA] * result.a_m_s2
    assert np.all(np.minimum(result.p_compression_pa, result.p_rebound_pa)[empty] > reservoir[empty])
    for path, closure in budget.path_closures_pa().items():
        assert np.all(np.abs(closure[~empty]) <= 4.0 * EPS * scale[~empty]), path
    assert np.all(np.isfinite(budget.drops_pa["leakage"]))  # the piston's drop is always known


def test_a_compressible_twin_tube_with_inertia_and_cracking_check_valves_closes_its_budget():
    """With the passage's inertia and cracking refill check valves (docs/physics.md 12.8, 14.5) the
    refilling chamber sits below the reservoir by its check valve's drop, which the budget takes
    from the pressures; steps on which both circuits carry flow (the other circuit's output is not
    zero: a chamber draining, or a passage column coasting out) have none, and every other step
    closes to round-off; so does every step with no flowing path, both chambers shut between their
    check valves and the reservoir around a reversal."""
    check = {"cracking_pressure_pa": 0.3e5, "flow_area_m2": 5e-5, "discharge_coefficient": 0.7}
    twin = damper(TWIN_TUBE, "series", refill_check_valve=check)
    result = simulate(twin, AdjusterSettings(), REFERENCE, Effects(compressibility=True))
    budget = step_budget(result.arrays, result.coefficients)
    scale = pressure_scale(result)
    empty = np.isnan(budget.drops_pa["orifice"])
    reservoir = result.arrays["p_gas_pa"] + result.coefficients[GAS_INERTIA] * result.a_m_s2
    flow = result.q_valve_m3_s + result.q_bleed_m3_s
    up = np.where(flow > 0.0, result.p_compression_pa, result.p_rebound_pa)
    no_path = (flow == 0.0) & (np.abs(up - reservoir) > 1.0)
    np.testing.assert_array_equal(empty[~no_path], result.arrays["q_other_circuit_m3_s"][~no_path] != 0.0)
    assert np.all(empty[no_path]) and 0 < no_path.sum() < 0.05 * empty.size
    for path, closure in budget.path_closures_pa().items():
        assert np.all(np.abs(closure[~empty]) <= 4.0 * EPS * scale[~empty]), path
    drop = budget.drops_pa["check_valve"][~empty]
    assert np.all(drop >= -4.0 * EPS * scale[~empty])
    assert np.mean(drop >= check["cracking_pressure_pa"]) > 0.5  # refilling through the opened valve
