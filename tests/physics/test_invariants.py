"""Invariants that must hold at every time step of every solve."""

from __future__ import annotations

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, MotionArrays, kernel, simulate, solve_rows, thesis_system
from app.physics.packing import (
    A_V,
    BETA,
    C_V,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    F_PRELOAD,
    K_SPRING,
    TWIN,
    Y_MAX,
    pack,
)

SETTINGS = [
    AdjusterSettings(),
    AdjusterSettings(ls_compression_clicks=0, hs_compression_turns=4.0, ls_rebound_clicks=24, hs_rebound_turns=0.0),
    AdjusterSettings(ls_compression_clicks=24, hs_compression_turns=0.0, ls_rebound_clicks=3, hs_rebound_turns=3.5),
]
EFFECTS = [Effects(viscous=True, inertia=True), Effects(viscous=False, inertia=False)]


def _cases(twin_tube, monotube):
    for damper in (twin_tube, monotube):
        for settings in SETTINGS:
            for effects in EFFECTS:
                yield damper, settings, effects


def _flow_scale(result):
    """The flow the piston displaces plus the passage flow carried over by inertia [m^3/s]."""
    previous = np.roll(result.q_valve_m3_s + result.q_bleed_m3_s, 1)
    previous[0] = 0.0
    return np.abs(result.q_total_m3_s) + np.abs(previous) + 1e-300


def test_volume_balance_to_1e_9_relative(twin_tube, monotube, dyno_test):
    """Eq 4.7: Q_v + Q_b + Q_lp equals the displaced flow A_flow |v| at every step."""
    for damper, settings, effects in _cases(twin_tube, monotube):
        r = simulate(damper, settings, dyno_test, effects)
        imbalance = r.q_valve_m3_s + r.q_bleed_m3_s + r.q_leak_m3_s - r.q_total_m3_s
        assert np.max(np.abs(imbalance) / _flow_scale(r)) < 1e-9


def test_thesis_system_is_satisfied_at_every_step(twin_tube, monotube, dyno_test):
    """The outputs, read back as the seven thesis unknowns, zero all seven thesis equations."""
    for damper, settings, effects in _cases(twin_tube, monotube):
        r = simulate(damper, settings, dyno_test, effects)
        row, arrays = r.coefficients, r.arrays
        scale_q = _flow_scale(r)
        dt = float(r.t_s[1] - r.t_s[0])
        for k in range(r.t_s.size):
            q_prev = arrays["q_valve_m3_s"][k - 1] + arrays["q_bleed_m3_s"][k - 1] if k else 0.0
            b = CIRCUIT_BASE if r.v_m_s[k] > 0 or (r.v_m_s[k] == 0 and q_prev >= 0) else CIRCUIT_BASE + CIRCUIT_SIZE
            y_max = row[b + Y_MAX]
            regime = kernel.ON_STOP if r.lift_m[k] >= y_max else kernel.OPEN if r.valve_open[k] else kernel.CLOSED
            step = thesis_system.step_inputs(row, r.v_m_s[k], r.x_m[k], r.a_m_s2[k], q_prev, dt, k > 0, regime)
            u = thesis_system.unknowns_from_outputs(arrays, k, step)
            f = thesis_system.residuals(u, step)
            flows = np.abs(f[[0, 1, 2, 3, 5]]) / scale_q[k]
            assert flows.max() < 1e-8, (k, f)
            assert abs(f[4]) < 1e-6  # valve force [N]
            assert abs(f[6]) < 1e-4  # passage pressure [Pa]


def test_valve_force_balance(twin_tube, monotube, dyno_test):
    """Eq 4.22 holds where the valve floats; a closed valve's pressure force stays below preload."""
    for damper, settings, effects in _cases(twin_tube, monotube):
        r = simulate(damper, settings, dyno_test, effects)
        row = r.coefficients
        comp = r.v_m_s > 0
        for mask, b in ((comp, CIRCUIT_BASE), (r.v_m_s < 0, CIRCUIT_BASE + CIRCUIT_SIZE)):
            twin = row[TWIN] > 0.5
            rebound_twin = twin and b != CIRCUIT_BASE
            p_out = (r.p_compression_pa if rebound_twin else r.p_passage_pa)[mask]
            valve_dp = r.p_valve_pa[mask] - p_out
            y, q_v = r.lift_m[mask], np.abs(r.q_valve_m3_s[mask])
            opening = valve_dp * row[b + A_V] + row[b + BETA] / row[b + C_V] ** 2 * q_v**2 - row[b + F_PRELOAD]
            floating = (y > 0) & (y < row[b + Y_MAX])
            np.testing.assert_allclose(row[b + K_SPRING] * y[floating], opening[floating], rtol=1e-9, atol=1e-9)
            assert np.all(valve_dp[y == 0] * row[b + A_V] <= row[b + F_PRELOAD] * (1 + 1e-12))


def test_pressures_ordered_along_the_flow_path(twin_tube, monotube, dyno_test):
    """Quasi-static: pressure falls along the flow, upstream chamber -> valve -> exit -> downstream.
    Twin tube compression: P_c >= P_v >= P_t >= P_r; rebound: P_r >= P_t >= P_v >= P_c.
    Monotube: P_c >= P_v >= P_r in compression, P_r >= P_v >= P_c in rebound."""
    quasi_static = Effects(viscous=True, inertia=False)
    tol = 1e-6
    for settings in SETTINGS:
        r = simulate(twin_tube, settings, dyno_test, quasi_static)
        c, reb = r.v_m_s > 0, r.v_m_s < 0
        pc, pr, pv, pt = r.p_compression_pa, r.p_rebound_pa, r.p_valve_pa, r.p_passage_pa
        assert np.all(pc[c] >= pv[c] - tol) and np.all(pv[c] >= pt[c] - tol) and np.all(pt[c] >= pr[c] - tol)
        assert np.all(pr[reb] >= pt[reb] - tol) and np.all(pt[reb] >= pv[reb] - tol)
        assert np.all(pv[reb] >= pc[reb] - tol)
        moving_c, moving_r = r.v_m_s > 1e-6, r.v_m_s < -1e-6
        assert np.all(pc[moving_c] > pr[moving_c]) and np.all(pr[moving_r] > pc[moving_r])
        m = simulate(monotube, settings, dyno_test, quasi_static)
        c, reb = m.v_m_s > 0, m.v_m_s < 0
        pc, pr, pv = m.p_compression_pa, m.p_rebound_pa, m.p_valve_pa
        assert np.all(pc[c] >= pv[c] - tol) and np.all(pv[c] >= pr[c] - tol)
        assert np.all(pr[reb] >= pv[reb] - tol) and np.all(pv[reb] >= pc[reb] - tol)


def _speeds_motion(speeds: np.ndarray) -> MotionArrays:
    n = speeds.size
    return MotionArrays(
        t_s=np.arange(n) * 1e-3, x_m=np.zeros(n), v_m_s=speeds, a_m_s2=np.zeros(n), periodic=False, cycles=1.0
    )


@pytest.mark.parametrize("direction", ["compression", "rebound"])
def test_force_continuous_across_the_knee(twin_tube, direction):
    """Either side of the crack velocity, 1e-7 of it apart, the force differs by < 1e-3 N, and the
    valve is closed below and open above: the closed/open switch is exact and continuous."""
    settings = AdjusterSettings()
    row = pack(twin_tube, settings, Effects(inertia=False))
    from app.physics.results import knee_velocity_m_s

    knee = knee_velocity_m_s(row, direction)
    sign = 1.0 if direction == "compression" else -1.0
    speeds = sign * knee * np.array([1 - 1e-7, 1 + 1e-7])
    solution = solve_rows(row, _speeds_motion(speeds))
    force = solution.steps[0, :, kernel.O_FORCE]
    lift = solution.steps[0, :, kernel.O_LIFT]
    assert lift[0] == 0.0 and lift[1] > 0.0
    assert abs(force[1] - force[0]) < 1e-3


def test_force_increases_monotonically_with_speed(twin_tube):
    """Quasi-static force rises with speed in each direction, through the knee and to the stop."""
    row = pack(twin_tube, AdjusterSettings(), Effects(inertia=False))
    speeds = np.linspace(1e-4, 1.0, 2000)
    for sign in (1.0, -1.0):
        force = solve_rows(row, _speeds_motion(sign * speeds)).steps[0, :, kernel.O_FORCE]
        assert np.all(sign * np.diff(force) > 0)


def test_energy_dissipated_per_cycle_is_positive(twin_tube, monotube, dyno_test):
    for damper, settings, effects in _cases(twin_tube, monotube):
        r = simulate(damper, settings, dyno_test, effects)
        assert r.summary["energy_per_cycle_j"] > 0.5
        loop = np.trapezoid(np.append(r.force_n, r.force_n[0]), np.append(r.x_m, r.x_m[0]))
        assert r.summary["energy_per_cycle_j"] == pytest.approx(loop, rel=1e-9)
