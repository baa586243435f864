"""Hand-calculated anchors: each expected number is worked out in the docstring from the thesis."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, MotionArrays, SineMotion, kernel, parse_damper, preset_data, simulate
from app.physics.packing import C_B, CIRCUIT_BASE, gas_pressure_pa_gauge, pack, static_force_n


def test_static_force_at_4_6_bar_with_8_mm_rod(twin_tube):
    """F_s = P_g A_rod (eq 4.2) = 4.6e5 Pa * pi (0.008 m)^2 / 4 = 23.12 N (thesis 6.1.1: 23.1 N)."""
    assert static_force_n(twin_tube, 0.0) == pytest.approx(23.1221, abs=1e-3)


def test_bleed_orifice_flow_by_hand(twin_tube):
    """Q = C_d A sqrt(2 dP / rho) (eq 4.13): C_d 0.66, A = 1e-6 m^2, rho 870, dP 5 bar
    -> 0.66e-6 * sqrt(1e6 / 870) = 2.23761e-5 m^3/s. The closed-valve branch of the solver
    inverts it: bleed flow 2.23761e-5 must give a 5 bar bleed drop."""
    data = preset_data("cane-creek-double-barrel")
    data["valves"]["compression"]["low_speed_adjuster"] = {"kind": "table", "areas_m2": [1e-6]}
    damper = parse_damper(data)
    row = pack(damper, AdjusterSettings(ls_compression_clicks=0), Effects())
    assert row[CIRCUIT_BASE + C_B] * math.sqrt(5e5) == pytest.approx(2.23761e-5, rel=1e-5)
    _, _, _, _, s, q_v, q_b, y = kernel.circuit_state(row, CIRCUIT_BASE, kernel.CLOSED, 2.23761e-5)
    assert s == pytest.approx(5e5, rel=1e-5)
    assert (q_v, y, q_b) == (0.0, 0.0, 2.23761e-5)


def test_gas_pressure_swing_over_the_stroke(twin_tube):
    """Isothermal gas (eq 4.31 on absolute pressure): P(x) = P0 V0 / (V0 - A_rod x) with
    P0 = 4.6e5 + 101325 Pa, V0 = 9.29e-6 m^3, A_rod = 5.0265e-5 m^2. At x = +-13 mm:
    P(+13) = 5.61325e5 * 9.29e-6 / (9.29e-6 - 6.53451e-7) = 6.03795e5 Pa abs,
    P(-13) = 5.214709 / 9.943451e-6 = 5.24437e5 Pa abs, swing 0.79358 bar; thesis 6.3 reports about 0.85 bar at a 5 bar charge."""
    swing = gas_pressure_pa_gauge(twin_tube, 0.013) - gas_pressure_pa_gauge(twin_tube, -0.013)
    assert swing == pytest.approx(0.79358e5, rel=1e-4)
    at_5_bar = parse_damper(
        {
            **preset_data("cane-creek-double-barrel"),
            "gas": {**preset_data("cane-creek-double-barrel")["gas"], "charge_pressure_pa_gauge": 5e5},
        }
    )
    swing_5 = gas_pressure_pa_gauge(at_5_bar, 0.013) - gas_pressure_pa_gauge(at_5_bar, -0.013)
    assert swing_5 == pytest.approx(0.85e5, rel=0.02)


def test_damper_at_rest_gives_the_gas_force(twin_tube):
    """v = 0, a = 0: no flow, every chamber at gas pressure, F = P_g(x) A_rod (eq 4.1)."""
    x = np.array([-0.02, 0.0, 0.02])
    motion = MotionArrays(
        t_s=np.array([0.0, 0.1, 0.2]), x_m=x, v_m_s=np.zeros(3), a_m_s2=np.zeros(3), periodic=False, cycles=1.0
    )
    result = simulate(twin_tube, AdjusterSettings(), motion, Effects(viscous=True, inertia=False))
    expected = gas_pressure_pa_gauge(twin_tube, x) * twin_tube.rod_area_m2
    np.testing.assert_allclose(result.force_n, expected, rtol=1e-12)
    np.testing.assert_array_equal(result.q_valve_m3_s, 0.0)
    np.testing.assert_allclose(result.p_compression_pa, result.p_rebound_pa, rtol=1e-12)


def test_friction_and_static_force_bracket_the_slowest_test(twin_tube):
    """Section 6.1.1: at 0.016 Hz and 13 mm (0.0013 m/s) the force is friction plus a little
    damping: force_net is just above +38 N in compression and just below -30 N in rebound."""
    slow = SineMotion(amplitude_m=0.013, frequency_hz=0.016, steps_per_cycle=400)
    result = simulate(twin_tube, AdjusterSettings(), slow, Effects(inertia=False))
    at_peak_compression, at_peak_rebound = result.force_net_n[0], result.force_net_n[200]
    assert 38.0 < at_peak_compression < 42.0
    assert -34.0 < at_peak_rebound < -30.0
