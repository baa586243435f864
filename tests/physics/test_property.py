"""Property test over the valid parameter box: every damper either solves, with the volume
balance closed at every step, or is refused with the one named input error."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.physics import AdjusterSettings, DamperInputError, Effects, SineMotion, parse_damper, preset_data, simulate

f = st.floats


@st.composite
def circuits(draw):
    return {
        "topology": draw(st.sampled_from(["series", "parallel"])),
        "bleed_discharge_coefficient": draw(f(0.5, 0.9)),
        "low_speed_adjuster": {"kind": "table", "areas_m2": [draw(f(1e-8, 5e-6))]},
        "orifice_area_m2": draw(f(1e-6, 5e-5)),
        "orifice_discharge_coefficient": draw(f(0.5, 0.9)),
        "valve_diameter_m": draw(f(5e-3, 20e-3)),
        "flow_correction_alpha": draw(f(0.3, 1.0)),
        "valve_discharge_coefficient": draw(f(0.5, 0.95)),
        "pressure_area_m2": draw(f(1e-5, 5e-4)),
        "spring_stiffness_n_m": draw(f(1e3, 1e6)),
        "high_speed_adjuster": {"kind": "table", "turns": [0.0, 1.0], "preloads_n": [draw(f(0.0, 200.0))] * 2},
        "momentum_coefficient": draw(f(0.0, 1.0)),
        "max_lift_m": draw(f(0.1e-3, 5e-3)),
    }


@st.composite
def dampers(draw):
    piston = draw(f(0.015, 0.05))
    rod = piston * draw(f(0.15, 0.7))
    stroke = draw(f(0.03, 0.2))
    swept = math.pi * rod**2 / 4 * stroke
    return {
        "architecture": draw(st.sampled_from(["monotube", "twin_tube"])),
        "piston_diameter_m": piston,
        "rod_diameter_m": rod,
        "piston_length_m": draw(f(0.1e-3, 10e-3)),
        "piston_leakage_gap_m": draw(f(0.005e-3, 0.12e-3)),
        "stroke_m": stroke,
        "rod_piston_mass_kg": draw(f(0.0, 2.0)),
        "friction_compression_n": draw(f(0.0, 100.0)),
        "friction_rebound_n": draw(f(0.0, 100.0)),
        "fluid": {
            "density_kg_m3": draw(f(700.0, 1000.0)),
            "dynamic_viscosity_pa_s": draw(f(0.005, 0.5)),
            "vapour_pressure_pa_abs": draw(f(0.0, 5000.0)),
        },
        "gas": {
            "charge_pressure_pa_gauge": draw(f(0.0, 25e5)),
            "floating_piston_diameter_m": draw(f(0.01, 0.06)),
            "volume_m3": swept * draw(f(0.5, 20.0)),  # below 1: must be refused
            "polytropic_exponent": draw(f(1.0, 1.4)),
            "floating_piston_mass_kg": draw(f(0.0, 0.1)),
        },
        "passage": {
            "model": draw(st.sampled_from(["none", "thesis", "annulus"])),
            "width_m": draw(f(0.5e-3, 4e-3)),
            "length_m": draw(f(0.02, 0.3)),
            "mean_diameter_m": draw(f(0.015, 0.06)),
        },
        "valves": {"compression": draw(circuits()), "rebound": draw(circuits())},
    }


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    data=dampers(),
    frequency_hz=f(0.1, 20.0),
    travel=f(0.05, 1.2),
    steps=st.integers(40, 300),
    viscous=st.booleans(),
    inertia=st.booleans(),
)
def test_every_valid_damper_converges_or_is_refused_by_name(data, frequency_hz, travel, steps, viscous, inertia):
    motion = SineMotion(amplitude_m=travel * data["stroke_m"] / 2, frequency_hz=frequency_hz, steps_per_cycle=steps)
    try:
        damper = parse_damper(data)
        result = simulate(
            damper,
            AdjusterSettings(ls_compression_clicks=0, ls_rebound_clicks=0, hs_compression_turns=0, hs_rebound_turns=0),
            motion,
            Effects(viscous=viscous, inertia=inertia),
        )
    except DamperInputError as error:
        assert error.field in {"gas.volume_m3", "motion.amplitude_m"}
        return
    assert travel <= 1.0 + 1e-12
    assert data["gas"]["volume_m3"] > math.pi * data["rod_diameter_m"] ** 2 / 4 * data["stroke_m"]
    previous = np.roll(result.q_valve_m3_s + result.q_bleed_m3_s, 1)
    previous[0] = 0.0
    scale = np.abs(result.q_total_m3_s) + np.abs(previous) + 1e-300
    imbalance = result.q_valve_m3_s + result.q_bleed_m3_s + result.q_leak_m3_s - result.q_total_m3_s
    assert np.max(np.abs(imbalance) / scale) < 1e-9
    assert np.all(np.isfinite(result.force_n))
    assert result.summary["energy_per_cycle_j"] > 0.0


def test_a_damper_whose_areas_overflow_is_refused_naming_the_damper():
    """Found by the fuzzer: every value finite and positive, but a floating piston diameter of
    4e307 m has an area beyond a float, which raised OverflowError (a 500) instead of a 422."""
    data = preset_data("cane-creek-double-barrel")
    data["gas"]["floating_piston_diameter_m"] = 4e307
    data["gas"]["volume_m3"], data["gas"]["length_m"] = None, 1.0
    try:
        parse_damper(data)
    except DamperInputError as exc:
        assert exc.field == "damper" and "overflow" in exc.constraint
    else:
        raise AssertionError("an overflowing damper was accepted")
