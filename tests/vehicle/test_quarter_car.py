"""Quarter car (thesis sections 2.1 and 6.5): pinned thesis numbers, analytic solutions, invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import TypeAdapter, ValidationError

from app.physics.diagrams import PeakVelocityDiagram
from app.physics.errors import DamperInputError
from app.vehicle import (
    CLASS_PSD_AT_N0_M3,
    CharacteristicDamper,
    Excitation,
    Iso8608Road,
    LinearDamper,
    QuarterCar,
    RoadBump,
    RoadStep,
    SimulationOptions,
    SineRoad,
    StepForce,
    UnsprungStepForce,
    VehicleDamper,
    VehicleIntegrationError,
    linear_state_space,
    natural_frequencies,
    road_psd_m3,
    simulate_quarter_car,
    sprung_damping_ratio,
    step_response_figures,
    thesis_quarter_car,
)

CAR = thesis_quarter_car()  # 60 kg, 12 kg, 20,000 N/m, 120,000 N/m (sections 2.1, 6.5)


def expm_response(car: QuarterCar, coefficient: float, t: np.ndarray, u: np.ndarray, x0=None) -> np.ndarray:
    """Exact response of the linear system to inputs ``u`` held constant from t = 0: x_ss + e^{At}(x0 - x_ss)."""
    ss = linear_state_space(car, coefficient)
    x_ss = -np.linalg.solve(ss.a, ss.b @ u)
    x0 = np.zeros(4) if x0 is None else x0
    return np.array([x_ss + scipy.linalg.expm(ss.a * ti) @ (x0 - x_ss) for ti in t]).T


# --- section 2.1 anchors -------------------------------------------------------------------------


@pytest.mark.parametrize("coefficient, zeta", [(660.0, 0.3), (1530.0, 0.7), (2630.0, 1.2)])
def test_thesis_coefficients_give_the_stated_damping_ratios(coefficient, zeta):
    """Section 2.1: 660, 1530, 2630 N s/m on 60 kg and 20,000 N/m are zeta 0.3, 0.7, 1.2 (eqs 2.3-2.5)."""
    ratios = sprung_damping_ratio(CAR, LinearDamper(coefficient_n_s_m=coefficient))
    assert ratios.damping_ratio == pytest.approx(zeta, rel=0.01)
    assert ratios.compression == ratios.rebound == ratios.damping_ratio
    assert ratios.critical_coefficient_n_s_m == pytest.approx(2 * math.sqrt(20_000 * 60))


def test_natural_frequencies_solve_the_two_mass_characteristic_equation():
    """m_s m_us w^4 - (k m_us + (k + K_t) m_s) w^2 + k K_t = 0, solved by hand."""
    ms, mus, k, kt = 60.0, 12.0, 20_000.0, 120_000.0
    b = k * mus + (k + kt) * ms
    disc = math.sqrt(b * b - 4 * ms * mus * k * kt)
    w2 = sorted([(b - disc) / (2 * ms * mus), (b + disc) / (2 * ms * mus)])
    freq = natural_frequencies(CAR)
    assert freq.body_hz == pytest.approx(math.sqrt(w2[0]) / (2 * math.pi), rel=1e-12)
    assert freq.wheel_hop_hz == pytest.approx(math.sqrt(w2[1]) / (2 * math.pi), rel=1e-12)
    assert freq.body_hz == pytest.approx(2.6846, abs=1e-4) and freq.wheel_hop_hz == pytest.approx(17.2266, abs=1e-4)


@pytest.mark.parametrize("coefficient", [660.0, 1530.0, 2630.0])
def test_linear_step_response_matches_the_matrix_exponential(coefficient):
    """The 200 N step of section 2.1 on the 2-DOF system against x(t) = x_ss + e^{At}(0 - x_ss)."""
    result = simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=coefficient), StepForce(force_n=200.0), 1.5)
    s = result.series
    pick = slice(None, None, 25)
    exact = expm_response(CAR, coefficient, s.t_s[pick], np.array([200.0, 0.0, 0.0, 0.0]))
    scale = 200.0 / CAR.wheel_rate_n_m
    np.testing.assert_allclose(s.z_sprung_m[pick], exact[0], rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(s.z_unsprung_m[pick], exact[1], rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(s.v_sprung_m_s[pick], exact[2], rtol=0, atol=1e-5 * scale)
    ss = linear_state_space(CAR, coefficient)
    accel = ss.a @ exact + (ss.b @ np.array([200.0, 0.0, 0.0, 0.0]))[:, None]
    np.testing.assert_allclose(s.a_sprung_m_s2[pick], accel[2], rtol=0, atol=1e-4 * scale)
    # Tyre load, damper velocity and force follow their definitions.
    np.testing.assert_allclose(s.tyre_load_variation_n, -CAR.tyre_stiffness_n_m * s.z_unsprung_m)
    np.testing.assert_allclose(s.damper_velocity_m_s, s.v_unsprung_m_s - s.v_sprung_m_s)
    np.testing.assert_allclose(s.damper_force_n, coefficient * s.damper_velocity_m_s)
    assert result.integration.steps > 0 and result.integration.rhs_evaluations > result.integration.steps


def test_step_settles_at_the_static_deflection_of_spring_and_tyre():
    """A 200 N step on the sprung mass ends at 200/k_w + 200/K_t (sprung) and 200/K_t (unsprung)."""
    result = simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=1530.0), StepForce(force_n=200.0), 3.0)
    z_s, z_us = 200.0 / 20_000.0 + 200.0 / 120_000.0, 200.0 / 120_000.0
    assert result.metrics.final_z_sprung_m == pytest.approx(z_s, rel=1e-12)
    assert result.series.z_sprung_m[-1] == pytest.approx(z_s, rel=1e-6)
    assert result.series.z_unsprung_m[-1] == pytest.approx(z_us, rel=1e-6)
    assert result.series.tyre_load_variation_n[-1] == pytest.approx(-200.0, rel=1e-6)  # upward force unloads
    assert result.series.damper_force_n[-1] == pytest.approx(0.0, abs=1e-3)


def test_unsprung_force_step_settles_on_the_tyre_alone():
    result = simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=1530.0), UnsprungStepForce(force_n=150.0), 3.0)
    assert result.series.z_sprung_m[-1] == pytest.approx(150.0 / 120_000.0, rel=1e-6)
    assert result.series.z_unsprung_m[-1] == pytest.approx(150.0 / 120_000.0, rel=1e-6)
    assert result.metrics.final_z_sprung_m == pytest.approx(150.0 / 120_000.0, rel=1e-12)


def test_a_very_stiff_tyre_gives_the_single_mass_second_order_response():
    """K_t -> infinity: z_s(t) = F/k [1 - e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t)] (eqs 2.4-2.6)."""
    car = QuarterCar(sprung_mass_kg=60.0, unsprung_mass_kg=12.0, spring_stiffness_n_m=20_000.0, tyre_stiffness_n_m=1e8)
    result = simulate_quarter_car(
        car, LinearDamper(coefficient_n_s_m=660.0), StepForce(force_n=200.0), 1.0, SimulationOptions(output_step_s=1e-3)
    )
    t = result.series.t_s
    wn, zeta = math.sqrt(20_000.0 / 60.0), 660.0 / (2 * math.sqrt(20_000.0 * 60.0))
    wd = wn * math.sqrt(1 - zeta**2)
    exact = 0.01 * (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))
    np.testing.assert_allclose(result.series.z_sprung_m, exact, rtol=0, atol=5e-4 * 0.01)


def test_more_damping_settles_the_thesis_car_faster_with_less_overshoot():
    """Section 2.1, figure 2.4: zeta 0.7 settles faster and overshoots less than 0.3; 1.2 does not overshoot."""
    figures = {}
    for coefficient in (660.0, 1530.0, 2630.0):
        m = simulate_quarter_car(
            CAR, LinearDamper(coefficient_n_s_m=coefficient), StepForce(force_n=200.0), 2.0
        ).metrics
        figures[coefficient] = (m.overshoot_percent, m.settling_time_s)
    (os_03, ts_03), (os_07, ts_07), (os_12, _) = figures[660.0], figures[1530.0], figures[2630.0]
    assert ts_07 < ts_03 and os_07 < os_03
    assert os_12 == 0.0
    # Pinned on this run (2-DOF, tyre in series, so more than the single-mass 37 % and 4.6 %).
    assert os_03 == pytest.approx(46.01, abs=0.05) and os_07 == pytest.approx(9.00, abs=0.05)
    assert ts_03 == pytest.approx(0.630, abs=0.002) and ts_07 == pytest.approx(0.268, abs=0.002)


def test_settling_and_overshoot_of_a_hand_made_response():
    """z = 1 - e^{-t}: no overshoot, 5 % settling at ln 20; z = 1 - e^{-t} cos(5t): overshoot e^{-pi/5}."""
    t = np.linspace(0.0, 10.0, 100_001)
    overshoot, settling = step_response_figures(t, 1 - np.exp(-t), 1.0)
    assert overshoot == 0.0 and settling == pytest.approx(math.log(20.0), abs=1e-6)
    overshoot, _ = step_response_figures(t, 1 - np.exp(-t) * np.cos(5 * t), 1.0)
    # The first maximum of e^{-t} cos(5t)'s negative lobe, found by hand: d/dt = 0 at tan(5t) = -1/5.
    t_peak = (math.pi - math.atan(1 / 5)) / 5
    assert overshoot == pytest.approx(-100 * math.exp(-t_peak) * math.cos(5 * t_peak), rel=1e-6)
    assert step_response_figures(t, 0.5 * (1 - np.exp(-t)), 1.0)[1] is None  # never inside the band
    assert step_response_figures(t, np.zeros_like(t), 0.0) == (None, None)
    assert step_response_figures(t, np.zeros_like(t), 1.0, at_s=20.0) == (None, None)  # step after the run


def test_a_later_step_is_the_same_response_shifted():
    damper = LinearDamper(coefficient_n_s_m=1530.0)
    options = SimulationOptions(output_step_s=1e-3)
    now = simulate_quarter_car(CAR, damper, StepForce(force_n=200.0), 1.0, options)
    later = simulate_quarter_car(CAR, damper, StepForce(force_n=200.0, at_s=0.25), 1.25, options)
    assert later.integration.segments == 2
    np.testing.assert_allclose(later.series.z_sprung_m[250:], now.series.z_sprung_m, rtol=0, atol=1e-9)
    assert np.all(later.series.z_sprung_m[:250] == 0.0)
    assert later.metrics.settling_time_s == pytest.approx(now.metrics.settling_time_s, abs=1e-6)


# --- motion ratio ----------------------------------------------------------------------------------


def test_motion_ratio_acts_as_wheel_rate_k_mr2_and_damper_rate_c_mr2():
    """MR 0.6 with k and c is the same car at the wheel as MR 1 with 0.36 k and 0.36 c."""
    mr = 0.6
    geared = QuarterCar(
        sprung_mass_kg=60, unsprung_mass_kg=12, spring_stiffness_n_m=20_000, tyre_stiffness_n_m=120_000, motion_ratio=mr
    )
    at_wheel = QuarterCar(
        sprung_mass_kg=60, unsprung_mass_kg=12, spring_stiffness_n_m=20_000 * mr**2, tyre_stiffness_n_m=120_000
    )
    a = simulate_quarter_car(geared, LinearDamper(coefficient_n_s_m=2000.0), StepForce(force_n=200.0), 1.0)
    b = simulate_quarter_car(at_wheel, LinearDamper(coefficient_n_s_m=2000.0 * mr**2), StepForce(force_n=200.0), 1.0)
    np.testing.assert_allclose(a.series.z_sprung_m, b.series.z_sprung_m, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.series.damper_velocity_m_s, mr * b.series.damper_velocity_m_s, rtol=0, atol=1e-8)
    np.testing.assert_allclose(a.series.damper_force_n * mr, b.series.damper_force_n, rtol=0, atol=1e-5)
    assert a.metrics.damping_ratio == pytest.approx(b.metrics.damping_ratio, rel=1e-12)
    assert a.metrics.final_z_sprung_m == pytest.approx(200 / (20_000 * mr**2) + 200 / 120_000, rel=1e-12)


# --- characteristic damper -----------------------------------------------------------------------


def test_characteristic_interpolates_its_points_through_zero_and_is_asymmetric():
    v = [0.4, 0.05, 0.1]  # any order
    fc, fr = [600.0, 300.0, 400.0], [-900.0, -400.0, -600.0]
    damper = CharacteristicDamper.from_points(v, fc, fr)
    assert damper.velocities_m_s == [0.05, 0.1, 0.4]
    np.testing.assert_allclose(damper.force_n([0.05, 0.1, 0.4]), [300.0, 400.0, 600.0], rtol=1e-12)
    np.testing.assert_allclose(damper.force_n([-0.05, -0.1, -0.4]), [-400.0, -600.0, -900.0], rtol=1e-12)
    assert damper.force_n(0.0) == 0.0
    # Piecewise linear through (0, 0), linear extrapolation with the last slope.
    assert damper.force_n(0.025) == pytest.approx(150.0) and damper.force_n(-0.025) == pytest.approx(-200.0)
    assert damper.force_n(0.25) == pytest.approx(500.0)
    assert damper.force_n(0.6) == pytest.approx(600.0 + 200.0 / 0.3 * 0.2)
    assert damper.force_n(-0.6) == pytest.approx(-900.0 - 300.0 / 0.3 * 0.2)
    assert damper.force_n(-0.1) != -damper.force_n(0.1)
    assert damper.low_speed_coefficients_n_s_m() == pytest.approx((6000.0, 8000.0))
    speeds = np.linspace(-1.0, 1.0, 401)
    scalar = np.array([damper.force_and_slope(x)[0] for x in speeds])
    np.testing.assert_allclose(scalar, damper.force_n(speeds), rtol=1e-12, atol=1e-9)
    slopes = [damper.force_and_slope(x)[1] for x in (0.01, 0.07, 0.2, 0.9, -0.01, -0.07, -0.2, -0.9)]
    assert slopes == pytest.approx([6000.0, 2000.0, 2000.0 / 3, 2000.0 / 3, 8000.0, 4000.0, 1000.0, 1000.0])
    assert np.all(damper.force_n(speeds) * speeds >= 0.0)  # dissipative


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(1e-3, 5.0), st.floats(0.0, 5e3), st.floats(0.0, 5e3)),
        min_size=1,
        max_size=8,
        unique_by=lambda p: round(p[0], 6),
    )
)
def test_any_characteristic_is_continuous_dissipative_and_exact_at_its_points(points):
    v, fc, fr = (np.array(x) for x in zip(*points, strict=True))
    damper = CharacteristicDamper.from_points(v, fc, -fr)
    np.testing.assert_allclose(damper.force_n(v), fc, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(damper.force_n(-v), -fr, rtol=1e-9, atol=1e-9)
    knots, eps = np.concatenate([[0.0], np.sort(v)]), 1e-9
    steepest = max(
        np.max(np.abs(np.diff(np.concatenate([[0.0], f[np.argsort(v)]])) / np.diff(knots))) for f in (fc, fr)
    )
    for side in (1.0, -1.0):  # continuous at every knot, from both sides
        jump = damper.force_n(side * (knots + eps)) - damper.force_n(side * np.maximum(knots - eps, 0.0))
        assert np.all(np.abs(jump) <= 2.01 * eps * steepest + 1e-9)
    speeds = np.linspace(-6.0, 6.0, 241)
    assert np.all(damper.force_n(speeds) * speeds >= -1e-9)
    scalar = np.array([damper.force_and_slope(x)[0] for x in speeds])
    np.testing.assert_allclose(scalar, damper.force_n(speeds), rtol=1e-12, atol=1e-9)


def test_a_falling_last_segment_is_extrapolated_flat():
    """Guards against linear extrapolation of a falling last segment turning the force's sign (found by
    Hypothesis: rebound -1 N at 1 m/s, 0 N at 2 m/s became +4 N at -6 m/s, a damper that feeds energy in)."""
    damper = CharacteristicDamper.from_points([1.0, 2.0], [5.0, 3.0], [-1.0, 0.0])
    assert damper.force_n(6.0) == 3.0 and damper.force_and_slope(6.0) == (3.0, 0.0)
    assert damper.force_n(-6.0) == 0.0 and damper.force_and_slope(-6.0) == (0.0, 0.0)
    assert damper.force_n(1.5) == 4.0  # inside the table the points are followed as given


def test_characteristic_damper_rejects_bad_tables():
    with pytest.raises(ValidationError, match="strictly increasing"):
        CharacteristicDamper(velocities_m_s=[0.1, 0.1], compression_forces_n=[1, 2], rebound_forces_n=[-1, -2])
    with pytest.raises(ValidationError, match="less than or equal to 0"):
        CharacteristicDamper.from_points([0.1], [100.0], [50.0])  # rebound force must be <= 0 (thesis sign)
    with pytest.raises(ValidationError, match="same length"):
        CharacteristicDamper(velocities_m_s=[0.1, 0.2], compression_forces_n=[1], rebound_forces_n=[-1, -2])


def test_a_linear_table_is_the_linear_damper():
    """One case solved two ways: a characteristic c v equals LinearDamper(c)."""
    table = CharacteristicDamper.from_points([0.1, 0.5], [153.0, 765.0], [-153.0, -765.0])
    a = simulate_quarter_car(CAR, table, StepForce(force_n=300.0), 1.0)
    b = simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=1530.0), StepForce(force_n=300.0), 1.0)
    np.testing.assert_allclose(a.series.z_sprung_m, b.series.z_sprung_m, rtol=0, atol=1e-10)
    assert a.metrics.damping_ratio == pytest.approx(b.metrics.damping_ratio)


def test_from_peak_velocity_diagram_reads_the_diagram_and_averages_equal_speeds():
    pvp = PeakVelocityDiagram(
        amplitude_m=np.array([0.013, 0.026, 0.013, 0.013]),
        frequency_hz=np.array([1.6, 0.8, 0.8, 3.2]),
        peak_velocity_m_s=np.array([0.1307, 0.1307, 0.0653, 0.2614]),
        compression_force_n=np.array([300.0, 310.0, 280.0, 370.0]),
        rebound_force_n=np.array([-230.0, -240.0, -215.0, -283.0]),
    )
    damper = CharacteristicDamper.from_peak_velocity_diagram(pvp, knee_velocity_compression_m_s=0.05)
    assert damper.velocities_m_s == pytest.approx([0.0653, 0.1307, 0.2614])
    assert damper.compression_forces_n == pytest.approx([280.0, 305.0, 370.0])
    assert damper.rebound_forces_n == pytest.approx([-215.0, -235.0, -283.0])
    assert damper.knee_velocities_m_s() == (0.05, None)


def test_section_6_5_step_with_the_damper_model_characteristic(twin_tube):
    """Section 6.5: the 300 N step on the thesis car with the Cane Creek characteristic from a solved PVP."""
    from app.physics import AdjusterSettings, PeakVelocitySeries
    from app.physics.diagrams import peak_velocity_diagram

    series = PeakVelocitySeries(
        amplitudes_m=[0.013] * 7, frequencies_hz=[0.1, 0.25, 0.5, 0.8, 1.6, 3.2, 4.8], steps_per_cycle=200
    )
    pvp = peak_velocity_diagram(twin_tube, AdjusterSettings(), series)
    damper = CharacteristicDamper.from_peak_velocity_diagram(
        pvp, knee_velocity_compression_m_s=0.04, knee_velocity_rebound_m_s=0.04
    )
    np.testing.assert_allclose(damper.force_n(pvp.peak_velocity_m_s), pvp.compression_force_n, rtol=1e-12)
    np.testing.assert_allclose(damper.force_n(-pvp.peak_velocity_m_s), pvp.rebound_force_n, rtol=1e-12)
    result = simulate_quarter_car(CAR, damper, StepForce(force_n=-300.0), 1.0)  # load onto the corner: down
    s, m = result.series, result.metrics
    np.testing.assert_allclose(s.damper_force_n, damper.force_n(s.damper_velocity_m_s))
    assert np.all(s.z_sprung_m <= 1e-12)  # the body goes down ...
    assert np.min(s.damper_velocity_m_s) >= -1e-9 and np.max(s.damper_velocity_m_s) > 0.04  # ... compressing
    assert 0.0 < m.fraction_above_knee < 1.0
    assert m.fraction_above_knee == m.fraction_above_knee_compression + m.fraction_above_knee_rebound
    assert m.fraction_above_knee == pytest.approx(np.mean(s.damper_velocity_m_s > 0.04))
    assert m.damping_ratio > 1.0  # the bleed and friction make the low-speed nose stiff
    # Asymmetry matters: the same step upwards (rebound) gives a different response.
    up = simulate_quarter_car(CAR, damper, StepForce(force_n=300.0), 1.0).series
    assert np.max(np.abs(up.z_sprung_m + s.z_sprung_m)) > 1e-4


# --- road inputs -------------------------------------------------------------------------------------


def test_ideal_road_step_with_tyre_damping_matches_the_matrix_exponential():
    """The C_t impulse of an ideal step is a jump C_t h / m_us of the unsprung velocity, then free response."""
    car = QuarterCar(**{**CAR.model_dump(), "tyre_damping_n_s_m": 150.0})
    h, c = 0.01, 1530.0
    result = simulate_quarter_car(car, LinearDamper(coefficient_n_s_m=c), RoadStep(height_m=h), 1.0)
    s = result.series
    x0 = np.array([0.0, 0.0, 0.0, 150.0 * h / 12.0])
    exact = expm_response(car, c, s.t_s[::20], np.array([0.0, 0.0, h, 0.0]), x0)
    np.testing.assert_allclose(s.z_sprung_m[::20], exact[0], rtol=0, atol=1e-6 * h)
    np.testing.assert_allclose(s.z_unsprung_m[::20], exact[1], rtol=0, atol=1e-6 * h)
    assert s.z_road_m[0] == h and s.tyre_load_variation_n[0] == pytest.approx(120_000 * h - 150.0 * x0[3])
    assert result.metrics.final_z_sprung_m == h and result.metrics.overshoot_percent > 0


def test_ramped_road_step_settles_on_the_new_level():
    result = simulate_quarter_car(
        CAR, LinearDamper(coefficient_n_s_m=1530.0), RoadStep(height_m=0.02, at_s=0.1, rise_time_s=0.02), 3.0
    )
    assert result.series.z_sprung_m[-1] == pytest.approx(0.02, rel=1e-5)
    assert result.metrics.settling_time_s is not None and result.integration.segments == 3


@pytest.mark.parametrize("shape", ["half_sine", "cosine"])
def test_a_bump_leaves_no_tyre_load_variation_far_after_it(shape):
    bump = RoadBump(height_m=0.03, length_m=0.5, speed_m_s=10.0, at_s=0.1, shape=shape)
    result = simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=1530.0), bump, 3.0)
    s, m = result.series, result.metrics
    assert np.max(s.z_road_m) == pytest.approx(0.03, rel=1e-3) and s.z_road_m[-1] == 0.0
    late = s.t_s > 2.5
    assert np.max(np.abs(s.tyre_load_variation_n[late])) < 1e-6 * m.peak_tyre_load_variation_n
    assert np.max(np.abs(s.z_sprung_m[late])) < 1e-8
    assert m.overshoot_percent is None and m.settling_time_s is None
    # Road velocity is the derivative of the road height.
    mid = (s.t_s > 0.11) & (s.t_s < 0.14)
    np.testing.assert_allclose(np.gradient(s.z_road_m, s.t_s)[mid], s.v_road_m_s[mid], rtol=5e-3, atol=1e-9)


def test_sine_road_reaches_the_linear_frequency_response():
    """Steady-state amplitude of z_s under z_road = A sin(2 pi f t) equals |H(j w)| A of the state space."""
    c, f, amp = 1530.0, 4.0, 0.005
    result = simulate_quarter_car(
        CAR, LinearDamper(coefficient_n_s_m=c), SineRoad(amplitude_m=amp, frequency_hz=f), 4.0
    )
    ss = linear_state_space(CAR, c)
    w = 2 * math.pi * f
    x = np.linalg.solve(1j * w * np.eye(4) - ss.a, ss.b @ np.array([0.0, 0.0, 1.0, 1j * w]))
    tail = result.series.t_s > 3.0
    assert np.max(np.abs(result.series.z_sprung_m[tail])) == pytest.approx(abs(x[0]) * amp, rel=2e-3)


def test_iso8608_class_levels_and_class_c_psd_of_the_generated_profile():
    """G_d(n0) geometric means (A 16e-6 m^3, x4 per class); the profile's Welch PSD has class C's level."""
    assert CLASS_PSD_AT_N0_M3["A"] == pytest.approx(16e-6) and CLASS_PSD_AT_N0_M3["C"] == pytest.approx(256e-6)
    assert CLASS_PSD_AT_N0_M3["H"] == pytest.approx(262_144e-6)
    assert road_psd_m3("C", 0.2) == pytest.approx(256e-6 / 4)  # w = 2
    road = Iso8608Road(road_class="C", speed_m_s=20.0, seed=7, components=500)
    dx = 0.1
    z = road.profile().height_m(np.arange(0.0, 1000.0, dx))
    n, g = scipy.signal.welch(z, fs=1.0 / dx, nperseg=2048)
    band = (n > 0.03) & (n < 1.0)
    level_at_n0 = np.mean(g[band] * (n[band] / 0.1) ** 2)  # G_d(n) (n/n0)^w = G_d(n0) for every n
    assert level_at_n0 == pytest.approx(256e-6, rel=0.2)
    near_n0 = (n > 0.07) & (n < 0.14)
    assert np.mean(g[near_n0] * (n[near_n0] / 0.1) ** 2) == pytest.approx(256e-6, rel=0.2)
    assert z[0] == pytest.approx(0.0, abs=1e-15)
    assert Iso8608Road(road_class="C", speed_m_s=20.0, seed=7, components=500).profile().phase_rad == pytest.approx(
        road.profile().phase_rad
    )  # seeded


def test_iso8608_road_run_is_the_profile_at_vehicle_speed():
    road = Iso8608Road(road_class="B", speed_m_s=15.0, seed=3, components=200)
    result = simulate_quarter_car(
        CAR, LinearDamper(coefficient_n_s_m=1530.0), road, 1.0, SimulationOptions(metrics_start_s=0.5)
    )
    s, m = result.series, result.metrics
    np.testing.assert_allclose(s.z_road_m, road.profile().height_m(15.0 * s.t_s))
    np.testing.assert_allclose(
        np.gradient(s.z_road_m, s.t_s)[1:-1], s.v_road_m_s[1:-1], rtol=0, atol=0.02 * np.max(np.abs(s.v_road_m_s))
    )
    assert m.rms_sprung_acceleration_m_s2 > 0 and m.peak_tyre_load_variation_n >= m.rms_tyre_load_variation_n
    assert m.rms_tyre_load_variation_n == pytest.approx(np.sqrt(np.mean(s.tyre_load_variation_n[s.t_s >= 0.5] ** 2)))
    assert m.overshoot_percent is None and m.fraction_above_knee is None and 0.0 <= m.tyre_lift_fraction <= 1.0
    assert result.integration.max_step_s == pytest.approx(1.0 / (2.83 * 15.0) / 10.0)


# --- contract ------------------------------------------------------------------------------------


def test_an_integrator_failure_names_time_segment_and_tolerances(monkeypatch):
    """A solver that gives up after one step at t = 0.3 s: the error carries where and with which tolerances."""
    import scipy.integrate

    from app.vehicle import simulation

    class Stopped(scipy.integrate.LSODA):
        def _step_impl(self):
            self.t_old, self.t = self.t, 0.3
            return (False, "Required step size is less than spacing between numbers.") if self.t_old else (True, None)

    monkeypatch.setitem(simulation._SOLVERS, "LSODA", Stopped)
    with pytest.raises(VehicleIntegrationError, match=r"t = 0.3 s.*spacing between numbers") as caught:
        simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=660), StepForce(force_n=1.0), 1.0)
    assert (caught.value.segment, caught.value.rtol, caught.value.atol, caught.value.steps) == (0, 1e-8, 1e-12, 1)


def test_inputs_and_dampers_parse_from_json_by_kind():
    inputs = TypeAdapter(Excitation)
    assert isinstance(inputs.validate_python({"kind": "step_force", "force_n": 200}), StepForce)
    assert isinstance(inputs.validate_python({"kind": "iso8608_road", "road_class": "D", "speed_m_s": 25}), Iso8608Road)
    with pytest.raises(ValidationError):
        inputs.validate_python({"kind": "iso8608_road", "road_class": "Z", "speed_m_s": 25})
    with pytest.raises(ValidationError):
        inputs.validate_python({"kind": "road_bump", "height_m": 0.02, "length_m": 0.5, "speed_m_s": 10, "width_m": 1})
    dampers = TypeAdapter(VehicleDamper)
    assert isinstance(dampers.validate_python({"kind": "linear", "coefficient_n_s_m": 660}), LinearDamper)
    with pytest.raises(ValidationError):
        QuarterCar(sprung_mass_kg=-1, unsprung_mass_kg=12, spring_stiffness_n_m=1, tyre_stiffness_n_m=1)
    with pytest.raises(DamperInputError, match="duration_s"):
        simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=660), StepForce(force_n=1.0), -1.0)
    with pytest.raises(DamperInputError, match="samples"):
        simulate_quarter_car(
            CAR, LinearDamper(coefficient_n_s_m=660), StepForce(force_n=1.0), 1e4, SimulationOptions(output_step_s=1e-3)
        )


def test_runs_beyond_the_limits_are_refused_before_integrating():
    """What the fuzzer sent: numbers valid one by one, but a car whose wheel hop underflows to 0 Hz,
    and runs whose forced integrator steps or samples are beyond the limits."""
    from app.vehicle import check_run_size

    values = {
        "sprung_mass_kg": 4.3e16,
        "unsprung_mass_kg": 6.2e307,
        "spring_stiffness_n_m": 4.4e307,
        "tyre_stiffness_n_m": 5e-324,
        "tyre_damping_n_s_m": 0.886,
        "motion_ratio": 5e-324,
    }
    with pytest.raises(ValidationError, match="sprung_mass_kg"):  # the car's own bounds refuse it now
        QuarterCar(**values)
    absurd = QuarterCar.model_construct(**values)  # and the integrator's guard still holds without them
    with pytest.raises(DamperInputError, match="wheel-hop frequency") as refused:
        check_run_size(absurd, StepForce(force_n=1.0), 1.0)
    assert refused.value.field == "car"
    with pytest.raises(DamperInputError, match="at most 2000000") as steps:
        check_run_size(CAR, StepForce(force_n=1.0), 100.0, SimulationOptions(max_step_s=1e-5))
    assert steps.value.field == "options.max_step_s"
    with pytest.raises(DamperInputError, match="samples") as samples:
        check_run_size(CAR, StepForce(force_n=1.0), 1.0, SimulationOptions(output_step_s=1e-300))
    assert samples.value.field == "options.output_step_s"
    check_run_size(CAR, StepForce(force_n=1.0), 1.0)  # an ordinary run passes


# --- guards on the worker: monitor, non-finite states, collapsed steps, the step estimate --------------


def test_a_monitor_sees_the_run_advance_and_changes_nothing(monkeypatch):
    """The worker's progress and cancel hook: called between steps with a non-decreasing fraction
    ending at 1, and the result is bit for bit the run without it."""
    from app.vehicle import simulation

    monkeypatch.setattr(simulation, "MONITOR_INTERVAL_S", 0.0)  # every step, so the test needs no long run
    road = RoadBump(height_m=0.03, length_m=0.5, speed_m_s=10.0, at_s=0.1)
    damper = LinearDamper(coefficient_n_s_m=1530.0)
    seen: list[float] = []
    watched = simulate_quarter_car(CAR, damper, road, 1.0, monitor=seen.append)
    plain = simulate_quarter_car(CAR, damper, road, 1.0)
    assert len(seen) >= watched.integration.steps
    assert seen == sorted(seen) and seen[0] >= 0.0 and seen[-1] == 1.0
    for name, column in plain.series.columns().items():
        np.testing.assert_array_equal(watched.series.columns()[name], column, err_msg=name)
    assert watched.integration == plain.integration


def test_what_the_monitor_raises_propagates():
    """Cooperative cancel: the monitor's exception leaves the integration as it is, not as an
    integration error (nor swallowed)."""

    class Withdrawn(Exception):
        pass

    def cancel(fraction: float) -> None:
        if fraction > 0.2:
            raise Withdrawn(fraction)

    with pytest.raises(Withdrawn):
        simulate_quarter_car(
            CAR, LinearDamper(coefficient_n_s_m=1530.0), RoadStep(height_m=0.01, at_s=0.5), 1.0, monitor=cancel
        )


class _RunawayDamper:
    """A force law that turns NaN past 0.05 m/s: what an overflowing characteristic does to the state."""

    def force_and_slope(self, v: float) -> tuple[float, float]:
        return (math.nan, math.nan) if abs(v) > 0.05 else (1530.0 * v, 1530.0)

    def force_n(self, v):
        return 1530.0 * np.asarray(v, dtype=float)


def test_a_non_finite_state_ends_the_run_with_an_integration_error():
    """Guards the internal 500 "array must not contain infs or NaNs": a state that turns non-finite
    is a VehicleIntegrationError naming the time and segment (the worker answers 422 not-converged)."""
    for method in ("LSODA", "Radau", "RK45"):
        with pytest.raises(VehicleIntegrationError) as caught:
            simulate_quarter_car(
                CAR, _RunawayDamper(), StepForce(force_n=-300.0, at_s=0.1), 1.0, SimulationOptions(method=method)
            )
        assert caught.value.segment == 1 and 0.1 <= caught.value.time_s < 1.0, (method, caught.value)
        # scipy's own methods reject the step and their step size collapses; LSODA accepts it and the
        # check after the step stops it.
        if method == "LSODA":
            assert "not finite" in caught.value.reason, caught.value


@pytest.mark.parametrize("method", ["LSODA", "Radau", "BDF", "RK45"])
def test_a_step_force_of_1e300_n_fails_at_once_instead_of_holding_the_worker(method):
    """Guards a worker held for its whole 600 s JOB_TIMEOUT_S: LSODA took steps of zero length at
    t = 0 forever, Radau raised ValueError from its LU factorisation (a 500). The service refuses such
    a force at submission now; the worker's guard is tested past that bound (model_construct)."""
    force = StepForce.model_construct(kind="step_force", force_n=1e300, at_s=0.0)
    with pytest.raises(VehicleIntegrationError) as caught:
        simulate_quarter_car(CAR, LinearDamper(coefficient_n_s_m=1530.0), force, 1.0, SimulationOptions(method=method))
    assert caught.value.segment == 0 and caught.value.method == method
    assert caught.value.steps <= 10_000  # stopped at the first pace check at the latest, not at 2 million steps


@pytest.mark.parametrize("method", ["LSODA", "RK45", "DOP853", "Radau", "BDF"])
@pytest.mark.parametrize("case", ["step", "stiff tyre", "sine 50 Hz", "iso road", "bump"])
def test_the_step_estimate_bounds_the_steps_taken(method, case):
    """The submission check refuses on an estimate: it must be above what the integrator then takes,
    or a refused run would have been fine and an accepted one could exceed what was promised."""
    from app.vehicle import check_run_size

    stiff = QuarterCar(
        sprung_mass_kg=60.0, unsprung_mass_kg=12.0, spring_stiffness_n_m=20_000.0, tyre_stiffness_n_m=1e8
    )
    car, excitation, duration = {
        "step": (CAR, StepForce(force_n=-300.0), 1.0),
        "stiff tyre": (stiff, StepForce(force_n=-300.0), 0.3),
        "sine 50 Hz": (CAR, SineRoad(amplitude_m=0.01, frequency_hz=50.0), 0.5),
        "iso road": (CAR, Iso8608Road(road_class="C", speed_m_s=50.0, components=200), 0.5),
        "bump": (CAR, RoadBump(height_m=0.03, length_m=0.5, speed_m_s=10.0), 1.0),
    }[case]
    damper, options = LinearDamper(coefficient_n_s_m=1530.0), SimulationOptions(method=method)
    estimate = check_run_size(car, excitation, duration, options, damper)
    taken = simulate_quarter_car(car, damper, excitation, duration, options).integration.steps
    assert estimate.steps >= taken, (estimate, taken)
    assert estimate.seconds == pytest.approx(estimate.steps * _step_cost(method, excitation))


def _step_cost(method: str, excitation) -> float:
    from app.vehicle import simulation

    factor = 1.0 + excitation.components / 250.0 if isinstance(excitation, Iso8608Road) else 1.0
    return simulation.STEP_COST_S[method] * factor


def test_a_run_heading_past_the_step_cap_stops_naming_the_cap(monkeypatch):
    """The worker's last guard when the estimate is wrong: a run that has taken MAX_INTEGRATOR_STEPS
    stops with a reason naming the cap."""
    from app.vehicle import simulation

    monkeypatch.setattr(simulation, "MAX_INTEGRATOR_STEPS", 200)
    with pytest.raises(VehicleIntegrationError, match="MAX_INTEGRATOR_STEPS = 200") as caught:
        simulate_quarter_car(
            CAR, LinearDamper(coefficient_n_s_m=1530.0), SineRoad(amplitude_m=0.01, frequency_hz=5.0), 2.0
        )
    assert caught.value.steps == 201
