"""Named parameter sets. Every value records where it comes from (thesis section, or estimate).

``cane-creek-double-barrel`` is the damper of the thesis (sections 5.2 and 6.1). Values the thesis
does not give are estimates, marked so in ``provenance`` and calibrated with
``bench/calibrate_preset.py`` against the chapter 6 figures listed in PHYSICS.md (the script prints
target against achieved). ``cane-creek-double-barrel-monotube`` is the same inputs built as a
monotube (section 6.3). The oil's data-sheet viscosities and expansion (typical of a 5W damper
oil, estimates) serve ``effects.temperature`` only; the fitted viscosity, about ten times that
oil's at 22 C, is kept until the preset is calibrated again with the temperature law.

``shim-stack-race-monotube`` is the second, documented example (issue 14 item 3): a 46 mm piston,
14 mm rod race monotube with shim-stack valves (docs/physics.md 14). Every value is an estimate and
marked so: geometry and stacks typical of published FSAE and race-damper stacks (a 12 mm clamp;
three 36 mm face shims of 0.15 mm tapering to 28 mm in compression; a two-stage rebound stack, four
34 mm face shims on a 0.5 deg dish, then a taper that joins after 0.15 mm of lift), a 5W damper oil
near 30 C, a usual 10 bar charge. The stacks were chosen so that the curve has a race damper's
shape, rebound above compression by 1.3 to 2 times (at 3.2 Hz and 13 mm, about 350 N compression
and 630 N rebound): a shape, not a measurement. It is not one product and is calibrated against no
measurement.

``twin-tube-base-valve-example`` is a conventional twin tube (docs/physics.md 17): a 36 mm piston,
12.5 mm rod, compression and rebound shim stacks on the piston (a light 0.10 mm compression stack;
four 30 mm rebound shims of 0.15 mm on a 0.5 deg dish with a tapered second stage), a base valve of
seven shims from 26 to 18 mm with a fixed bleed notch and no adjuster, a refill check valve that
cracks at 0.1 bar, and a 4 bar charge over the oil in the outer tube. Every value is an estimate and
marked so; the stacks were chosen for a road or club-race twin tube's shape (rebound 1.7 to 2.7
times compression, the rebound chamber within 0.25 bar of the reservoir's pressure), not measured.
"""

from __future__ import annotations

import copy
import functools
import json
from typing import Any

from .errors import unknown_name_error
from .parameters import (
    PRELOAD_SPREAD,
    SEAT_LAND_LENGTH_M,
    SEAT_LEAKAGE_GAP_M,
    VALVE_DAMPING_N_S_M,
    VALVE_MASS_KG,
    DamperParameters,
    parse_damper,
)

_ESTIMATE = "estimate"
_CALIBRATED = "estimate, calibrated to chapter 6 (bench/calibrate_preset.py)"
_OIL_ESTIMATE = (
    "estimate: typical data-sheet value of a 5W damper oil, not one product; the fitted viscosity is not yet "
    "recalibrated to it"
)


def _circuit(*, bleed_cd: float, base_preload_n: float) -> dict[str, Any]:
    return {
        "topology": "series",
        "bleed_discharge_coefficient": bleed_cd,
        "low_speed_adjuster": {
            "kind": "needle",
            "orifice_diameter_m": 1.5e-3,
            "needle_half_angle_deg": 6.0,
            "thread_pitch_m": 0.5e-3,
            "clicks_per_turn": 6,
            "click_range": 24,
            "closed_lift_m": 0.659e-3,
            "counts_from": "closed",
        },
        "orifice_area_m2": 1.545e-5,
        "orifice_discharge_coefficient": 0.68,
        "valve_diameter_m": 10.0e-3,
        "flow_correction_alpha": 1.0,
        "valve_discharge_coefficient": 0.886,
        "pressure_area_m2": 1.029e-4,
        "spring_stiffness_n_m": 20_000.0,
        "high_speed_adjuster": {
            "kind": "thread",
            "base_preload_n": base_preload_n,
            "thread_pitch_m": 0.75e-3,
            "max_turns": 4.0,
            "counts_from": "soft",
        },
        "momentum_coefficient": 0.3,
        "max_lift_m": 1.5e-3,
        # Used by effects.discharge = "reynolds" only (off by default).
        "bleed_laminar_flow_coefficient": 0.2,
        "orifice_laminar_flow_coefficient": 0.2,
        # Used by effects.seat_leakage only (off by default).
        "seat_leakage_gap_m": SEAT_LEAKAGE_GAP_M,
        "seat_land_length_m": SEAT_LAND_LENGTH_M,
        # Used by effects.preload_spread only (off by default).
        "preload_spread": PRELOAD_SPREAD,
        # Used by effects.valve_dynamics only (off by default).
        "valve_mass_kg": VALVE_MASS_KG,
        "valve_damping_n_s_m": VALVE_DAMPING_N_S_M,
    }


def _circuit_provenance(direction: str, bleed_cd_source: str, preload_source: str) -> dict[str, str]:
    p = f"valves.{direction}."
    needle = p + "low_speed_adjuster."
    return {
        p + "topology": "thesis 5.2 (valve and bleed in series)",
        p + "bleed_discharge_coefficient": bleed_cd_source,
        needle + "orifice_diameter_m": "thesis 5.2 (1.5 mm bleed orifice)",
        needle + "needle_half_angle_deg": _ESTIMATE,
        needle + "thread_pitch_m": _ESTIMATE,
        needle + "clicks_per_turn": "thesis 5.2 (one click = 1/6 turn)",
        needle + "click_range": "thesis 5.2 (24 clicks)",
        needle + "closed_lift_m": _CALIBRATED + " (the needle always covers part of the orifice, 5.2)",
        needle
        + "counts_from": "thesis 5.2 (clockwise is stiffer; clicks counted out from fully closed: click 0 = full stiff)",
        p + "orifice_area_m2": _CALIBRATED + " (4.4 mm equivalent diameter)",
        p + "orifice_discharge_coefficient": "thesis 6.1.4 (0.68)",
        p + "valve_diameter_m": "thesis 5.2 (about 10 mm)",
        p + "flow_correction_alpha": "estimate: a coil-spring poppet lifts all round (4.2.5: alpha = 1)",
        p + "valve_discharge_coefficient": _CALIBRATED,
        p + "pressure_area_m2": _CALIBRATED,
        p + "spring_stiffness_n_m": "thesis 6.1.3 (20 N/mm)",
        p + "high_speed_adjuster.base_preload_n": preload_source,
        p + "high_speed_adjuster.thread_pitch_m": "thesis 6.1.3 (0.75 mm thread; 15 N a turn)",
        p + "high_speed_adjuster.max_turns": "thesis 5.2 (4 turns)",
        p
        + "high_speed_adjuster.counts_from": "thesis 6.1.3 (each turn stiffer from soft adds 15 N of preload: turn 0 = least preload)",
        p + "momentum_coefficient": "thesis 4.2.5 (Lang: 0.3)",
        p + "max_lift_m": _ESTIMATE,
        p + "bleed_laminar_flow_coefficient": "estimate: Merritt 1967, sharp-edged orifice (0.2; Reynolds law)",
        p + "orifice_laminar_flow_coefficient": "estimate: Merritt 1967, sharp-edged orifice (0.2; Reynolds law)",
        p + "seat_leakage_gap_m": "estimate, calibrated: the full-soft knee at 1.6 Hz at the ~0.09 m/s of thesis 6.1.2 "
        "(seat leakage, docs/physics.md 12.4)",
        p + "seat_land_length_m": _ESTIMATE + " (1 mm seat land; seat leakage)",
        p + "preload_spread": _ESTIMATE
        + " (0.2: seat and shim flatness against the preload deflection; preload spread, docs/physics.md 12.11)",
        p + "valve_mass_kg": _ESTIMATE + " (5 g: a small poppet or a few shims; valve dynamics, docs/physics.md 12.10)",
        p + "valve_damping_n_s_m": _ESTIMATE + " (10 N s/m, half of critical on the 20 N/mm spring; valve dynamics)",
    }


_CANE_CREEK: dict[str, Any] = {
    "name": "Cane Creek Double Barrel (thesis chapters 5-6)",
    "architecture": "twin_tube",
    "piston_diameter_m": 25.0e-3,
    "rod_diameter_m": 8.0e-3,
    "piston_length_m": 0.144e-3,
    "piston_leakage_gap_m": 0.04e-3,
    "stroke_m": 57.0e-3,
    "rod_piston_mass_kg": 0.12,
    "friction_compression_n": 38.0,
    "friction_rebound_n": 30.0,
    "friction_velocity_m_s": 0.0005,
    "friction_breakaway_ratio": 1.0,
    "friction_stribeck_velocity_m_s": 0.005,
    # Used by effects.compressibility and effects.cavitation only (off by default).
    "compression_chamber_length_m": 0.043,
    "rebound_chamber_length_m": 0.043,
    "chamber_compliance_m3_pa": 3.0e-15,
    "fluid": {
        "density_kg_m3": 870.0,
        "dynamic_viscosity_pa_s": 0.283,
        "vapour_pressure_pa_abs": 2000.0,
        # Used by effects.temperature only (off by default): the chapter 6 figures do not see them.
        "reference_temperature_k": 295.15,
        "kinematic_viscosity_40c_m2_s": 16.0e-6,
        "kinematic_viscosity_100c_m2_s": 5.8e-6,
        "thermal_expansion_1_k": 7.0e-4,
        "bulk_modulus_pa": 1.5e9,
        "entrained_gas_fraction": 0.001,
        "entrained_gas_polytropic_exponent": 1.0,
    },
    "gas": {
        "charge_pressure_pa_gauge": 4.6e5,
        "charge_position_m": 0.0,
        "floating_piston_diameter_m": 20.0e-3,
        "volume_m3": 9.29e-6,
        "polytropic_exponent": 1.0,
        "floating_piston_mass_kg": 0.01,
    },
    "passage": {"model": "thesis", "width_m": 2.20e-3, "length_m": 0.0356, "mean_diameter_m": 27.0e-3},
    "valves": {
        "compression": _circuit(bleed_cd=0.66, base_preload_n=18.0),
        "rebound": _circuit(bleed_cd=0.68, base_preload_n=10.0),
    },
    "provenance": {
        "architecture": "thesis 5.2 (Ohlins twin tube technology)",
        "piston_diameter_m": "thesis 5.2 (25 mm)",
        "rod_diameter_m": "thesis 5.2 (8 mm)",
        "piston_length_m": _CALIBRATED + " (leakage study 6.4.4)",
        "piston_leakage_gap_m": "thesis 6.4.4 (0.04 mm)",
        "stroke_m": "thesis 5.2 (57 mm)",
        "rod_piston_mass_kg": _ESTIMATE,
        "friction_compression_n": "thesis 6.1.1 (38 N)",
        "friction_rebound_n": "thesis 6.1.1 (30 N)",
        "friction_velocity_m_s": "estimate: 99 % of the sliding friction at the 1.3 mm/s of thesis 6.1.1 (smooth law)",
        "friction_breakaway_ratio": "estimate: no Stribeck peak (the thesis measured none)",
        "friction_stribeck_velocity_m_s": "estimate (acts only with a breakaway ratio above 1)",
        "compression_chamber_length_m": "estimate: half the 57 mm stroke plus 14.5 mm (compressibility)",
        "rebound_chamber_length_m": "estimate: half the 57 mm stroke plus 14.5 mm (compressibility)",
        "chamber_compliance_m3_pa": "estimate: a 1.5 mm steel tube of 25 mm bore over 43 mm, doubled for the "
        "seals (compressibility)",
        "fluid.bulk_modulus_pa": "estimate: gas-free mineral oil, 1.5 GPa (Merritt 1967; compressibility)",
        "fluid.entrained_gas_fraction": "estimate: 0.1 % free gas at 1 atm, a bled damper (compressibility)",
        "fluid.entrained_gas_polytropic_exponent": "estimate: isothermal bubbles (compressibility)",
        "fluid.density_kg_m3": "estimate: mineral damper oil at 20 C",
        "fluid.dynamic_viscosity_pa_s": _CALIBRATED + " (passage drop 1.28 bar, 6.2)",
        "fluid.vapour_pressure_pa_abs": "estimate (air release of a mineral oil)",
        "fluid.reference_temperature_k": "thesis chapter 6 (tested at 22 +- 2 C)",
        "fluid.kinematic_viscosity_40c_m2_s": _OIL_ESTIMATE,
        "fluid.kinematic_viscosity_100c_m2_s": _OIL_ESTIMATE,
        "fluid.thermal_expansion_1_k": "estimate: typical of a mineral oil",
        "gas.charge_pressure_pa_gauge": "thesis 6.1.1 (4.6 bar at midstroke from the 23.4 N static force)",
        "gas.charge_position_m": "thesis 6.1.1 (midstroke)",
        "gas.floating_piston_diameter_m": _ESTIMATE,
        "gas.volume_m3": _CALIBRATED + " (0.85 bar swing over +-13 mm at 5 bar, 6.3)",
        "gas.polytropic_exponent": "thesis 4.2.7 (isothermal)",
        "gas.floating_piston_mass_kg": _ESTIMATE,
        "passage.model": "thesis eq 4.44, to reproduce chapter 6 (the annulus law is the physical choice)",
        "passage.width_m": "thesis 6.4.5 (2.20 mm)",
        "passage.length_m": _CALIBRATED + " (inertia at most 0.21 N, 6.2)",
        "passage.mean_diameter_m": "estimate: inside the 30 mm main cylinder (5.2)",
        **_circuit_provenance("compression", "thesis 6.1.2 (0.66 at medium)", "thesis 6.1.3 (18 N)"),
        **_circuit_provenance("rebound", "thesis 6.1.2 (0.68 at medium)", "thesis 6.1.3 (10 N)"),
    },
}


def _monotube(twin: dict[str, Any]) -> dict[str, Any]:
    data = copy.deepcopy(twin)
    data["name"] = "Cane Creek Double Barrel inputs built as a monotube (thesis 6.3)"
    data["architecture"] = "monotube"
    data["provenance"]["architecture"] = "thesis 6.3 (the twin tube's inputs as a monotube)"
    return data


def _shims(diameters_mm: tuple[float, ...], thickness_mm: float, bore_mm: float = 8.0) -> list[dict[str, float]]:
    return [
        {"outer_diameter_m": d * 1e-3, "inner_diameter_m": bore_mm * 1e-3, "thickness_m": thickness_mm * 1e-3}
        for d in diameters_mm
    ]


def _race_circuit(*, stack: dict[str, Any], port_area_m2: float, high_speed: dict[str, Any]) -> dict[str, Any]:
    return {
        "valve_kind": "shim_stack",
        "topology": "parallel",
        "bleed_discharge_coefficient": 0.65,
        "low_speed_adjuster": {
            "kind": "needle",
            "orifice_diameter_m": 2.0e-3,
            "needle_half_angle_deg": 8.0,
            "thread_pitch_m": 0.5e-3,
            "clicks_per_turn": 8,
            "click_range": 20,
            "closed_lift_m": 0.3e-3,
            "counts_from": "closed",
        },
        "orifice_area_m2": port_area_m2,
        "orifice_discharge_coefficient": 0.7,
        "flow_correction_alpha": 0.8,
        "valve_discharge_coefficient": 0.7,
        "shim_stack": stack,
        "high_speed_adjuster": high_speed,
        "momentum_coefficient": 0.3,
        "max_lift_m": 1.5e-3,
    }


_RACE_COMPRESSION_STACK: dict[str, Any] = {
    "clamp_diameter_m": 12.0e-3,
    # Three 36 mm face shims, then a short taper of single shims.
    "shims": _shims((36.0,) * 3 + (34.0, 32.0, 30.0, 28.0), 0.15),
    "ports": {"seat_diameter_m": 34.0e-3, "inner_diameter_m": 24.0e-3, "area_m2": 2.4e-4},
}
_RACE_REBOUND_STACK: dict[str, Any] = {
    "clamp_diameter_m": 12.0e-3,
    # A first stage of four 34 mm shims on a dish; 0.15 mm of lift later a tapered second stage joins.
    "shims": _shims((34.0,) * 4, 0.15),
    "preload": {"kind": "dish", "angle_deg": 0.5},
    "crossover_gap_m": 0.15e-3,
    "second_stage": _shims((32.0, 30.0, 28.0, 26.0, 24.0, 22.0, 20.0), 0.15),
    "ports": {"seat_diameter_m": 32.0e-3, "inner_diameter_m": 22.0e-3, "area_m2": 1.6e-4},
}
_RACE_ESTIMATE = "estimate: typical of published race-damper stacks and geometry, not one product"
_RACE_PASSAGE = "estimate (a monotube has no external passage: not used)"


def _every_value_an_estimate(
    data: dict[str, Any], estimate: str = _RACE_ESTIMATE, passage: str = _RACE_PASSAGE
) -> dict[str, Any]:
    """The damper data with an estimate note for each of its values: every leaf of the validated
    damper (defaults included) but names, the kinds of adjusters and preloads, and nulls; the
    unused passage's leaves get ``passage``, every other leaf ``estimate``."""
    dumped = parse_damper(data).model_dump(mode="json", exclude={"provenance"})

    def leaves(node: object, prefix: str) -> list[tuple[str, object]]:
        if isinstance(node, dict):
            return [leaf for key, child in node.items() for leaf in leaves(child, f"{prefix}{key}.")]
        if isinstance(node, list):
            return [leaf for i, child in enumerate(node) for leaf in leaves(child, f"{prefix}{i}.")]
        return [(prefix.rstrip("."), node)]

    notes = {
        path: passage if path.startswith("passage.") else estimate
        for path, value in leaves(dumped, "")
        if value is not None and path.rsplit(".", 1)[-1] not in ("name", "kind")
    }
    return {**data, "provenance": notes}


_RACE_MONOTUBE: dict[str, Any] = _every_value_an_estimate(
    {
        "name": "Shim-stack race monotube (estimates: a typical FSAE / race damper, not one product)",
        "architecture": "monotube",
        "piston_diameter_m": 46.0e-3,
        "rod_diameter_m": 14.0e-3,
        "piston_length_m": 10.0e-3,
        "piston_leakage_gap_m": 0.02e-3,
        "stroke_m": 57.0e-3,
        "rod_piston_mass_kg": 0.35,
        "friction_compression_n": 40.0,
        "friction_rebound_n": 35.0,
        # For effects.compressibility (off by default): 45 mm oil columns; a 2 mm wall of 46 mm bore
        # swells 7.8e-15 m^3/Pa over them, doubled for the seals (docs/physics.md 12.8).
        "compression_chamber_length_m": 0.045,
        "rebound_chamber_length_m": 0.045,
        "chamber_compliance_m3_pa": 1.6e-14,
        "fluid": {
            "density_kg_m3": 860.0,
            "dynamic_viscosity_pa_s": 0.02,
            "vapour_pressure_pa_abs": 2000.0,
            # A 5W damper oil's data sheet, for effects.temperature (off by default).
            "reference_temperature_k": 303.15,
            "kinematic_viscosity_40c_m2_s": 16.0e-6,
            "kinematic_viscosity_100c_m2_s": 5.8e-6,
            "thermal_expansion_1_k": 7.0e-4,
            "bulk_modulus_pa": 1.5e9,
            "entrained_gas_fraction": 0.001,
            "entrained_gas_polytropic_exponent": 1.0,
        },
        "gas": {
            "charge_pressure_pa_gauge": 10.0e5,
            "charge_position_m": 0.0,
            "floating_piston_diameter_m": 46.0e-3,
            "length_m": 40.0e-3,
            "polytropic_exponent": 1.0,
            "floating_piston_mass_kg": 0.05,
        },
        "passage": {"model": "none", "width_m": 1.0e-3, "length_m": 0.05, "mean_diameter_m": 50.0e-3},
        "valves": {
            "compression": _race_circuit(
                stack=_RACE_COMPRESSION_STACK,
                port_area_m2=2.4e-4,
                high_speed={
                    "kind": "thread",
                    "base_preload_n": 0.0,
                    "thread_pitch_m": 0.05e-3,
                    "max_turns": 3.0,
                    "counts_from": "soft",
                },
            ),
            "rebound": _race_circuit(
                stack=_RACE_REBOUND_STACK,
                port_area_m2=1.6e-4,
                high_speed={"kind": "click_table", "preloads_n": [0.0, 0.6, 1.2, 1.8, 2.4, 3.0], "counts_from": "soft"},
            ),
        },
    }
)


_BASE_VALVE_ESTIMATE = "estimate: typical of a conventional twin tube's piston and base valving, not one product"


def _base_valve_circuit(stack: dict[str, Any]) -> dict[str, Any]:
    """The base valve: a shim stack over the base's ports with a fixed bleed notch and no adjuster,
    and a refill check valve with a light cracking pressure (docs/physics.md 17)."""
    circuit = _race_circuit(stack=stack, port_area_m2=1.0e-4, high_speed={"kind": "fixed", "valve_preload_n": 0.0})
    circuit["low_speed_adjuster"] = {"kind": "fixed", "bleed_area_m2": 0.3e-6}
    circuit["refill_check_valve"] = {
        "cracking_pressure_pa": 0.1e5,
        "flow_area_m2": 1.5e-4,
        "discharge_coefficient": 0.7,
    }
    return circuit


_TWIN_TUBE_BASE_VALVE: dict[str, Any] = _every_value_an_estimate(
    {
        "name": "Conventional twin tube with piston and base valves (estimates: a typical damper, not one product)",
        "architecture": "twin_tube_base_valve",
        "piston_diameter_m": 36.0e-3,
        "rod_diameter_m": 12.5e-3,
        "piston_length_m": 10.0e-3,
        "piston_leakage_gap_m": 0.02e-3,
        "stroke_m": 80.0e-3,
        "rod_piston_mass_kg": 0.4,
        "friction_compression_n": 30.0,
        "friction_rebound_n": 25.0,
        "fluid": {
            "density_kg_m3": 860.0,
            "dynamic_viscosity_pa_s": 0.02,
            "vapour_pressure_pa_abs": 2000.0,
            # The race preset's 5W damper oil data sheet, for effects.temperature (off by default).
            "reference_temperature_k": 303.15,
            "kinematic_viscosity_40c_m2_s": 16.0e-6,
            "kinematic_viscosity_100c_m2_s": 5.8e-6,
            "thermal_expansion_1_k": 7.0e-4,
        },
        # The reservoir's gas over the oil in the outer tube: no floating piston, so no mass.
        "gas": {
            "charge_pressure_pa_gauge": 4.0e5,
            "charge_position_m": 0.0,
            "floating_piston_diameter_m": 50.0e-3,
            "volume_m3": 60.0e-6,
            "polytropic_exponent": 1.0,
            "floating_piston_mass_kg": 0.0,
        },
        "passage": {"model": "none", "width_m": 1.0e-3, "length_m": 0.05, "mean_diameter_m": 50.0e-3},
        "valves": {
            # The piston's compression valve is a light stack: the base meters the rod's flow.
            "compression": _race_circuit(
                stack={
                    "clamp_diameter_m": 10.0e-3,
                    "shims": _shims((30.0, 30.0, 26.0, 22.0), 0.10),
                    "ports": {"seat_diameter_m": 28.0e-3, "inner_diameter_m": 20.0e-3, "area_m2": 1.2e-4},
                },
                port_area_m2=1.2e-4,
                high_speed={
                    "kind": "thread",
                    "base_preload_n": 0.0,
                    "thread_pitch_m": 0.05e-3,
                    "max_turns": 3.0,
                    "counts_from": "soft",
                },
            ),
            "rebound": _race_circuit(
                stack={
                    "clamp_diameter_m": 10.0e-3,
                    "shims": _shims((30.0,) * 4, 0.15),
                    "preload": {"kind": "dish", "angle_deg": 0.5},
                    "crossover_gap_m": 0.15e-3,
                    "second_stage": _shims((28.0, 26.0, 24.0, 22.0, 20.0), 0.15),
                    "ports": {"seat_diameter_m": 28.0e-3, "inner_diameter_m": 20.0e-3, "area_m2": 1.2e-4},
                },
                port_area_m2=1.2e-4,
                high_speed={"kind": "click_table", "preloads_n": [0.0, 0.6, 1.2, 1.8, 2.4, 3.0], "counts_from": "soft"},
            ),
            "base": _base_valve_circuit(
                {
                    "clamp_diameter_m": 8.0e-3,
                    "shims": _shims((26.0, 26.0, 26.0, 24.0, 22.0, 20.0, 18.0), 0.15, bore_mm=6.0),
                    "ports": {"seat_diameter_m": 24.0e-3, "inner_diameter_m": 16.0e-3, "area_m2": 1.0e-4},
                }
            ),
        },
    },
    estimate=_BASE_VALVE_ESTIMATE,
    passage="estimate (a conventional twin tube has no external passage: not used)",
)


_PRESETS: dict[str, dict[str, Any]] = {
    "cane-creek-double-barrel": _CANE_CREEK,
    "cane-creek-double-barrel-monotube": _monotube(_CANE_CREEK),
    "shim-stack-race-monotube": _RACE_MONOTUBE,
    "twin-tube-base-valve-example": _TWIN_TUBE_BASE_VALVE,
}


def preset_names() -> list[str]:
    return sorted(_PRESETS)


def preset_data(name: str) -> dict[str, Any]:
    """The preset as JSON-like data (a fresh copy: parsing its JSON text is 5x cheaper than a deep
    copy, and every submit that names a preset asks for it)."""
    if name not in _PRESETS:
        raise unknown_name_error("preset", name, _PRESETS)
    data: dict[str, Any] = json.loads(_preset_json(name))
    return data


@functools.cache
def _preset_json(name: str) -> str:
    # Every field, defaults included, so that each value a preset takes by default (a seat gap, a
    # valve mass) is a path an override, a sweep or a calibration can name.
    return json.dumps(parse_damper(_PRESETS[name]).model_dump(mode="json"))


@functools.cache
def preset_dump(name: str) -> dict[str, Any]:
    """`load_preset(name).model_dump(mode="json")`, computed once: shared, so never to be changed."""
    return load_preset(name).model_dump(mode="json")


@functools.cache
def load_preset(name: str) -> DamperParameters:
    """The validated preset (cached: the model is frozen, so sharing it is safe)."""
    return parse_damper(preset_data(name))
