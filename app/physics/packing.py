"""Turn validated parameters and settings into the flat coefficient row the compiled solver reads.

All derived coefficients are SI. Orifice laws Q = C_d A sqrt(2 dP / rho) (eq 4.12) are folded into
one conductance-like constant per orifice, C = C_d A sqrt(2 / rho) [m^3/s per sqrt(Pa)], so that
Q = C sqrt(dP). Effects that are switched off, and the passage of a monotube, become zero
coefficients: the compiled code has no flags for them.
"""

from __future__ import annotations

import math

import numpy as np

from .arrays import FloatArray
from .errors import DamperInputError
from .parameters import (
    ATMOSPHERIC_PRESSURE_PA,
    AdjusterSettings,
    BaseValve,
    DamperParameters,
    Effects,
    ValveCircuit,
    ValveSpring,
    check_settings,
)
from .temperature import at_run_temperature

# Global coefficients.
A_C, A_R, A_ROD = 0, 1, 2
LEAK_P = 3  # pi D_p b^3 / (12 mu l)  [m^3/s per Pa]  (eq 4.25)
LEAK_C = 4  # pi D_p b / 2            [m^2]            (eq 4.26)
MASS = 5  # m_rp [kg]
FRIC_C, FRIC_R = 6, 7  # [N]
RHO = 8  # [kg/m^3]
P_VAP_GAUGE = 9  # vapour pressure expressed as gauge [Pa]
GAS_P_REF_ABS, GAS_V_REF, GAS_X_REF, GAS_N, GAS_INERTIA = 10, 11, 12, 13, 14
TWIN = 15  # 1.0 for a twin tube
PASS_R_LAM = 16  # laminar resistance [Pa s/m^3]
PASS_INERTANCE = 17  # rho L / A [Pa s^2/m^3]       (eq 4.37)
PASS_K_TURB = 18  # Blasius: dP = K |Q|^1.75       [Pa (s/m^3)^1.75]
PASS_RE_PER_Q = 19  # Reynolds number per unit flow [s/m^3]
STATIC_FORCE_REF = 20  # P_g(x = 0) A_rod [N], subtracted for force_net
# Circuit blocks: compression at CIRCUIT_BASE, rebound at CIRCUIT_BASE + CIRCUIT_SIZE.
CIRCUIT_BASE = 21
TOPOLOGY, C_O, C_B, C_V, A_V, K_SPRING, F_PRELOAD, Y_MAX, BETA, A_FLOW = range(10)
CIRCUIT_SIZE = 10
# The smooth friction law (docs/physics.md 12.6), after the circuits so that no index above moves.
FRIC_V = CIRCUIT_BASE + 2 * CIRCUIT_SIZE  # tanh velocity scale v_f [m/s]; 0 = Coulomb (the thesis)
FRIC_STRIBECK = FRIC_V + 1  # breakaway ratio F_s / F - 1 [-]; 0 = no Stribeck peak
FRIC_V_STRIBECK = FRIC_V + 2  # Stribeck velocity v_s [m/s]
# The Reynolds-number discharge law (docs/physics.md 12.3), after the friction law.
DISCHARGE_MU = FRIC_V + 3  # viscosity the laminar terms use [Pa s]; 0 = constant C_d (the thesis)
# Per direction (compression first): laminar resistances dP = R Q + Q |Q| / C^2, zero when off.
DISCHARGE_BASE = DISCHARGE_MU + 1
R_BLEED, R_ORIFICE = 0, 1  # bleed and valve orifice [Pa s/m^3]
DISCHARGE_SIZE = 2
# Valve seat leakage (docs/physics.md 12.4), after the discharge law: per direction (compression
# first) the laminar seat-gap conductance G = pi D_v h^3 / (12 mu L) [m^3/s per Pa]; 0 = no leak.
SEAT_BASE = DISCHARGE_BASE + 2 * DISCHARGE_SIZE
# Two-stage shim stacks (docs/physics.md 14), after the seat leak: per direction (compression first)
# the second stage's stiffness K2 [N/m] that joins at lift Y_CROSS [m]; K2 = 0 = one spring rate.
SHIM_BASE = SEAT_BASE + 2
K2, Y_CROSS = 0, 1
SHIM_SIZE = 2
# Refill check valves of a twin tube (docs/physics.md 14.5), per direction (compression first): the
# cracking pressure [Pa] and the open valve's constant C = C_d A sqrt(2 / rho) [m^3/s per sqrt(Pa)];
# C = 0 = the ideal check valve of the thesis.
CHECK_BASE = SHIM_BASE + 2 * SHIM_SIZE
P_CRACK, C_CHECK = 0, 1
CHECK_SIZE = 2
# Compressibility and cavitation with vapour (docs/physics.md 12.8-12.9), after the check valves.
COMPLIANT = CHECK_BASE + 2 * CHECK_SIZE  # 1.0: the rebound chamber's pressure is a state (kernel.march_compliant)
COMP_INV_B = COMPLIANT + 1  # 1 / B_l of the gas-free oil [1/Pa]; 0 = incompressible oil
COMP_GAS_X0 = COMPLIANT + 2  # entrained gas per oil volume at atmospheric pressure X_0 [-]
COMP_GAS_N = COMPLIANT + 3  # polytropic exponent of the entrained gas [-]
COMP_WALL = COMPLIANT + 4  # wall and seal compliance of a chamber [m^3/Pa]
VAPOUR = COMPLIANT + 5  # 1.0: a chamber holds the vapour pressure and opens a vapour volume
# Chamber oil volumes V(x) = V_0 + (dV/dx) x, packed whatever the effects (outputs).
VOL_C0, VOL_C_PER_X = COMPLIANT + 6, COMPLIANT + 7  # [m^3], [m^3/m]
VOL_R0, VOL_R_PER_X = COMPLIANT + 8, COMPLIANT + 9  # [m^3], [m^3/m]
# The base valve of a conventional twin tube (docs/physics.md 17), after the compressibility block: a flag,
# the base circuit's block (CIRCUIT_SIZE columns as a piston circuit's, A_FLOW = A_rod) and its own
# auxiliary columns, laid out as one direction's of the blocks above: the discharge law's laminar
# resistances, the seat-leak conductance, a two-stage stack's K2 and Y_CROSS, and the base's refill
# check valve. The kernel copies them into a piston circuit's places of a scratch row
# (kernel.base_valve_row), so every circuit function reads the base as it reads a piston circuit.
BASE_VALVE = COMPLIANT + 10  # 1.0 for a twin_tube_base_valve damper; 0 = none
BASE_CIRCUIT = BASE_VALVE + 1
BASE_DISCHARGE = BASE_CIRCUIT + CIRCUIT_SIZE  # + R_BLEED, R_ORIFICE [Pa s/m^3]
BASE_SEAT = BASE_DISCHARGE + DISCHARGE_SIZE  # seat-leak conductance G [m^3/s per Pa]
BASE_SHIM = BASE_SEAT + 1  # + K2 [N/m], Y_CROSS [m]
BASE_CHECK = BASE_SHIM + SHIM_SIZE  # + P_CRACK [Pa], C_CHECK [m^3/s per sqrt(Pa)]; C = 0 = ideal
# Valve dynamics (docs/physics.md 12.10), after the base valve: a flag, then per direction
# (compression first) the valve's moving mass [kg] and viscous damping [N s/m]; zeros when off.
VALVE_DYNAMICS = BASE_CHECK + CHECK_SIZE  # 1.0: the valve's lift is a state (kernel.march)
DYNAMICS_BASE = VALVE_DYNAMICS + 1
V_MASS, V_DAMPING = 0, 1
DYNAMICS_SIZE = 2
# The preload spread over the valve's seat (docs/physics.md 12.11), after the valve dynamics: per
# direction (compression first) the spread fraction w [-] (pack_base), and for the settings'
# preload F_p its half-width D = w F_p [N] and the valve's static spring rate k_s [N/m]
# (pack_settings, which packs F_PRELOAD as the first part's crack F_p - D); then the base valve's
# three. Zeros without effects.preload_spread, and D = 0 takes the thesis's path.
SPREAD_BASE = DYNAMICS_BASE + 2 * DYNAMICS_SIZE
SPREAD_W, SPREAD_D, SPREAD_K = 0, 1, 2
SPREAD_SIZE = 3
BASE_SPREAD = SPREAD_BASE + 2 * SPREAD_SIZE  # + SPREAD_W, SPREAD_D, SPREAD_K of the base circuit
# The valve curtain's laminar term (docs/physics.md 12.3.1), after the preload spread: per direction
# (compression first), then the base valve's, K_V = 12 mu L / (pi D_v) [Pa s], so that the curtain's
# laminar resistance at lift y is R_v = K_V / y^3 [Pa s/m^3]. Zeros without effects.curtain_discharge
# 'reynolds', and K_V = 0 takes the thesis's curtain (eq 4.17).
CURTAIN_BASE = BASE_SPREAD + SPREAD_SIZE
BASE_CURTAIN = CURTAIN_BASE + 2
ROW_SIZE = BASE_CURTAIN + 1

SERIES, PARALLEL = 0.0, 1.0


def gas_pressure_pa_gauge(damper: DamperParameters, x_m: FloatArray | float) -> FloatArray | float:
    """Gas pressure at rod position x, gauge [Pa] (eq 4.31, polytropic).

    Deviation: eq 4.31 scales the gauge charge; an ideal gas obeys P V^n = const in absolute
    pressure, so the law is applied to gauge + atmospheric and converted back.
    """
    gas = damper.gas
    v_ref = gas.volume_at_charge_m3
    volume = v_ref - damper.displaced_rod_area_m2 * (np.asarray(x_m) - gas.charge_position_m)
    p_abs = (gas.charge_pressure_pa_gauge + ATMOSPHERIC_PRESSURE_PA) * (v_ref / volume) ** gas.polytropic_exponent
    return p_abs - ATMOSPHERIC_PRESSURE_PA


def static_force_n(damper: DamperParameters, x_m: float = 0.0) -> float:
    """Static gas force F_s = P_g A_rod at rod position x [N] (eq 4.2)."""
    return float(gas_pressure_pa_gauge(damper, x_m)) * damper.displaced_rod_area_m2


def pack(damper: DamperParameters, settings: AdjusterSettings, effects: Effects) -> FloatArray:
    """The coefficient row for one configuration (checks the settings against the adjusters).

    Parameters
    ----------
    damper : DamperParameters
        The damper, every field in SI units (lengths [m], areas [m^2], pressures [Pa], spring
        rates [N/m], masses [kg], forces [N]).
    settings : AdjusterSettings
        The four adjusters [clicks out, turns in], each within its adjuster's range.
    effects : Effects
        Which passage effects are on; one switched off (or the passage of a monotube) packs as
        zero coefficients. With ``temperature`` on, the fluid and gas are packed at
        ``temperature_k`` [K].

    Returns
    -------
    ndarray of float64, shape (ROW_SIZE,)
        SI coefficients at the indices this module names, each with its unit beside it: areas
        [m^2], leakage [m^3/s per Pa], mass [kg], friction [N], density [kg/m^3], gas state [Pa,
        m^3, m], passage resistance [Pa s/m^3] and inertance [Pa s^2/m^3] ...; then the valve
        circuits, compression at CIRCUIT_BASE and rebound at CIRCUIT_BASE + CIRCUIT_SIZE: orifice
        and bleed conductances [m^3/s per sqrt(Pa)], valve area [m^2], spring rate [N/m], preload
        [N], stop [m] ...; then the smooth friction law (FRIC_V [m/s], FRIC_STRIBECK [-],
        FRIC_V_STRIBECK [m/s]; zeros for Coulomb friction); then the discharge law (DISCHARGE_MU [Pa s]
        and per direction the bleed and orifice laminar resistances [Pa s/m^3]; zeros for constant
        C_d); then per direction the seat-leak conductance (SEAT_BASE [m^3/s per Pa]; zeros without
        effects.seat_leakage); then per direction a two-stage shim stack's K2 [N/m] and Y_CROSS [m]
        (SHIM_BASE; zeros for one spring rate); then per direction the refill check valve's
        cracking pressure [Pa] and constant [m^3/s per sqrt(Pa)] (CHECK_BASE; zeros when ideal);
        then a twin_tube_base_valve's base valve (BASE_VALVE flag, the BASE_CIRCUIT block and its
        own auxiliary columns; zeros for every other layout); then the VALVE_DYNAMICS flag and per
        direction the valve's mass [kg] and damping [N s/m] (DYNAMICS_BASE; zeros without
        effects.valve_dynamics); then per direction, and for the base valve, the preload spread's
        fraction [-], half-width D [N] and static spring rate [N/m] (SPREAD_BASE, BASE_SPREAD; zeros
        without effects.preload_spread; with it F_PRELOAD is the first crack F_p - D); then per
        direction, and for the base valve, the curtain's laminar coefficient K_V [Pa s] (CURTAIN_BASE,
        BASE_CURTAIN; zeros without effects.curtain_discharge 'reynolds').

    Raises
    ------
    DamperInputError
        A setting beyond its adjuster's range (``settings.ls_compression_clicks`` ...).

    Examples
    --------
    The static gas force at midstroke [N] and the compression valve's preload at 2 turns [N]
    (18 N at 0 turns plus 20 N/mm over 0.75 mm a turn, thesis 6.1.3):

    >>> from app.physics import AdjusterSettings, Effects, load_preset
    >>> row = pack(load_preset("cane-creek-double-barrel"), AdjusterSettings(), Effects())
    >>> row.shape == (ROW_SIZE,)
    True
    >>> print(f"{row[STATIC_FORCE_REF]:.2f} N, {row[CIRCUIT_BASE + F_PRELOAD]:.1f} N")
    23.12 N, 48.0 N
    """
    row = pack_base(damper, effects)
    pack_settings(row, damper, settings)
    return row


def pack_base(damper: DamperParameters, effects: Effects) -> FloatArray:
    """The part of the row that does not depend on the adjuster settings; `pack_settings` fills
    the rest. A sweep over settings packs this once and copies it (two thirds of `pack`'s time).

    With ``effects.temperature`` the damper's fluid and gas are first taken to the run's
    temperature (:mod:`.temperature`), so the row carries them and the kernel needs no flag."""
    damper = at_run_temperature(damper, effects)
    row = np.zeros(ROW_SIZE)
    fluid, gas = damper.fluid, damper.gas
    mu, rho = fluid.dynamic_viscosity_pa_s, fluid.density_kg_m3
    d_p, gap = damper.piston_diameter_m, damper.piston_leakage_gap_m
    row[A_C], row[A_R] = damper.compression_area_m2, damper.rebound_area_m2
    row[A_ROD] = damper.displaced_rod_area_m2  # the gas law's (eq 4.31): 0 for a through rod
    row[LEAK_P] = math.pi * d_p * gap**3 / (12.0 * mu * damper.piston_length_m)
    row[LEAK_C] = math.pi * d_p * gap / 2.0
    row[MASS] = damper.rod_piston_mass_kg
    row[FRIC_C], row[FRIC_R] = damper.friction_compression_n, damper.friction_rebound_n
    if effects.friction == "smooth":
        row[FRIC_V] = damper.friction_velocity_m_s
        row[FRIC_STRIBECK] = damper.friction_breakaway_ratio - 1.0
        row[FRIC_V_STRIBECK] = damper.friction_stribeck_velocity_m_s
    row[RHO] = rho
    if effects.discharge == "reynolds":
        row[DISCHARGE_MU] = mu  # the run temperature's with effects.temperature
    row[P_VAP_GAUGE] = fluid.vapour_pressure_pa_abs - ATMOSPHERIC_PRESSURE_PA
    row[GAS_P_REF_ABS] = gas.charge_pressure_pa_gauge + ATMOSPHERIC_PRESSURE_PA
    row[GAS_V_REF] = gas.volume_at_charge_m3
    row[GAS_X_REF] = gas.charge_position_m
    row[GAS_N] = gas.polytropic_exponent
    row[GAS_INERTIA] = damper.displaced_rod_area_m2 * gas.floating_piston_mass_kg / gas.floating_piston_area_m2**2
    twin = damper.architecture == "twin_tube"
    row[TWIN] = 1.0 if twin else 0.0
    _pack_passage(row, damper, effects, active=twin)
    row[STATIC_FORCE_REF] = static_force_n(damper, 0.0)
    if effects.seat_leakage:
        for i, direction in enumerate(("compression", "rebound")):
            row[SEAT_BASE + i] = seat_conductance_m3_s_pa(getattr(damper.valves, direction), mu)
    if effects.curtain_discharge == "reynolds":
        for i, direction in enumerate(("compression", "rebound")):
            row[CURTAIN_BASE + i] = curtain_laminar_coefficient_pa_s(getattr(damper.valves, direction), mu)
    for i, direction in enumerate(("compression", "rebound")):
        check = getattr(damper.valves, direction).refill_check_valve
        if check is not None and twin:
            c = CHECK_BASE + i * CHECK_SIZE
            row[c + P_CRACK] = check.cracking_pressure_pa
            row[c + C_CHECK] = check.discharge_coefficient * check.flow_area_m2 * math.sqrt(2.0 / rho)
    _pack_chambers(row, damper, effects)
    if effects.valve_dynamics:
        row[VALVE_DYNAMICS] = 1.0
        for i, direction in enumerate(("compression", "rebound")):
            circuit = getattr(damper.valves, direction)
            row[DYNAMICS_BASE + i * DYNAMICS_SIZE + V_MASS] = circuit.valve_mass_kg
            row[DYNAMICS_BASE + i * DYNAMICS_SIZE + V_DAMPING] = circuit.valve_damping_n_s_m
    if effects.preload_spread:
        for i, direction in enumerate(("compression", "rebound")):
            row[SPREAD_BASE + i * SPREAD_SIZE + SPREAD_W] = getattr(damper.valves, direction).preload_spread
    base = damper.valves.base
    if base is not None:
        row[BASE_VALVE] = 1.0
        if effects.preload_spread:
            row[BASE_SPREAD + SPREAD_W] = base.preload_spread
        if effects.seat_leakage:
            row[BASE_SEAT] = seat_conductance_m3_s_pa(base, mu)
        if effects.curtain_discharge == "reynolds":
            row[BASE_CURTAIN] = curtain_laminar_coefficient_pa_s(base, mu)
        if base.refill_check_valve is not None:
            check = base.refill_check_valve
            row[BASE_CHECK + P_CRACK] = check.cracking_pressure_pa
            row[BASE_CHECK + C_CHECK] = check.discharge_coefficient * check.flow_area_m2 * math.sqrt(2.0 / rho)
    return row


def check_effects(damper: DamperParameters, effects: Effects) -> None:
    """Refuse effects this damper's architecture cannot take yet (:class:`DamperInputError`
    naming the effect): vapour in a twin tube with a cracking refill check valve, whose refilling
    chamber may fall below the vapour pressure with no vapour volume to open; a base-valve twin tube's
    compressibility and vapour, whose base circuit the
    compliant march does not solve yet (docs/physics.md 17); and valve dynamics with a
    chamber-pressure state or a base valve, whose marches do not carry the valve's motion yet
    (docs/physics.md 12.10)."""
    if effects.valve_dynamics:
        for name, on in (
            ("effects.compressibility", effects.compressibility),
            ("effects.cavitation 'vapour'", effects.cavitation == "vapour"),
            ("a twin_tube_base_valve damper", damper.architecture == "twin_tube_base_valve"),
        ):
            if on:
                raise DamperInputError(
                    "effects.valve_dynamics",
                    True,
                    f"is not yet built with {name} (only the incompressible march carries the valve's motion; "
                    "docs/physics.md 12.10)",
                )
    if damper.architecture == "twin_tube" and effects.cavitation == "vapour":
        for direction in ("compression", "rebound"):
            if getattr(damper.valves, direction).refill_check_valve is not None:
                raise DamperInputError(
                    "effects.cavitation",
                    effects.cavitation,
                    f"'vapour' is not yet built for a twin tube with a cracking refill check valve (valves.{direction}."
                    "refill_check_valve: the chamber refilling through it may fall below the vapour pressure, and "
                    "the twin tube's marches open no vapour volume; 'flag' flags it; docs/physics.md 12.9)",
                )
    if damper.architecture == "twin_tube_base_valve":
        for name, on in (("compressibility", effects.compressibility), ("cavitation", effects.cavitation == "vapour")):
            if on:
                raise DamperInputError(
                    f"effects.{name}",
                    getattr(effects, name),
                    "is not yet built for a twin_tube_base_valve damper (its base circuit is solved by the "
                    "incompressible march only; docs/physics.md 17)",
                )


def _pack_chambers(row: FloatArray, damper: DamperParameters, effects: Effects) -> None:
    """Chamber volumes, and the compliance of the rebound chamber of a monotube (docs/physics.md 12.8).

    Rebound chamber V_r = A_r (L_r + x). Compression chamber: a monotube's floating piston takes
    the rod's volume, so V_c = A_c L_c - A_r x; a twin tube's base valve is fixed, V_c = A_c (L_c - x).
    """
    check_effects(damper, effects)
    twin = damper.architecture == "twin_tube"
    length_c, length_r = damper.chamber_lengths_m
    a_c, a_r = damper.compression_area_m2, damper.rebound_area_m2
    row[VOL_C0], row[VOL_C_PER_X] = a_c * length_c, -(a_c if twin else a_r)
    row[VOL_R0], row[VOL_R_PER_X] = a_r * length_r, a_r
    vapour = effects.cavitation == "vapour" and not twin  # a twin tube's chambers sit at or above P_g
    if not (effects.compressibility or vapour):
        return
    row[COMPLIANT] = 1.0
    row[VAPOUR] = 1.0 if vapour else 0.0
    row[COMP_GAS_N] = 1.0  # keeps the gas law defined when X_0 = 0
    if effects.compressibility:
        fluid = damper.fluid
        row[COMP_INV_B] = 1.0 / fluid.bulk_modulus_pa
        row[COMP_GAS_X0] = fluid.entrained_gas_fraction
        row[COMP_GAS_N] = fluid.entrained_gas_polytropic_exponent
        row[COMP_WALL] = damper.chamber_compliance_m3_pa


def seat_conductance_m3_s_pa(circuit: ValveCircuit, viscosity_pa_s: float) -> float:
    """Laminar conductance of the leak across a closed valve's seat, G = pi D_v h^3 / (12 mu L)
    [m^3/s per Pa] (docs/physics.md 12.4).

    The plane-Poiseuille flow through a gap of height h and length L over the seat circumference
    pi D_v (Merritt, *Hydraulic Control Systems*, 1967), with D_v the valve diameter [m], h the
    circuit's seat_leakage_gap_m [m], L its seat_land_length_m [m] and mu [Pa s] the run's viscosity.

    >>> from app.physics.presets import load_preset
    >>> circuit = load_preset("cane-creek-double-barrel").valves.compression
    >>> g = seat_conductance_m3_s_pa(circuit, 0.01)
    >>> expected = math.pi * circuit.curtain_diameter_m * circuit.seat_leakage_gap_m**3 / (
    ...     12.0 * 0.01 * circuit.seat_land_length_m
    ... )
    >>> bool(math.isclose(g, expected, rel_tol=1e-15))
    True
    """
    gap = circuit.seat_leakage_gap_m
    return math.pi * circuit.curtain_diameter_m * gap**3 / (12.0 * viscosity_pa_s * circuit.seat_land_length_m)


def curtain_laminar_coefficient_pa_s(circuit: ValveCircuit, viscosity_pa_s: float) -> float:
    """K_V = 12 mu L / (pi D_v) [Pa s] of the valve curtain's laminar resistance R_v = K_V / y^3
    [Pa s/m^3] at lift y [m] (docs/physics.md 12.3.1).

    The curtain at a small lift is a gap of height y over the seat land: the plane-Poiseuille law
    Q = pi D_v y^3 s / (12 mu L) of the seat leak (docs/physics.md 12.4; Merritt, *Hydraulic Control
    Systems*, 1967) with the lift as the gap, D_v the curtain diameter [m] (eq 4.16), L the
    circuit's seat_land_length_m [m] and mu [Pa s] the run's viscosity.

    >>> from app.physics.presets import load_preset
    >>> circuit = load_preset("cane-creek-double-barrel").valves.compression
    >>> k_v = curtain_laminar_coefficient_pa_s(circuit, 0.01)

    At a lift y it is the seat leak's law at a gap of y (docs/physics.md 12.4):

    >>> y = 1e-4
    >>> gap_y = circuit.model_copy(update={"seat_leakage_gap_m": y})
    >>> bool(math.isclose(y**3 / k_v, seat_conductance_m3_s_pa(gap_y, 0.01), rel_tol=1e-14))
    True
    """
    return 12.0 * viscosity_pa_s * circuit.seat_land_length_m / (math.pi * circuit.curtain_diameter_m)


def pack_settings(row: FloatArray, damper: DamperParameters, settings: AdjusterSettings) -> None:
    """Fill the valve circuits of a `pack_base` row for these settings (checked against the adjusters)."""
    check_settings(damper, settings)
    rho = float(row[RHO])  # the base row's, which is the run temperature's with effects.temperature
    twin = damper.architecture == "twin_tube"
    flow_areas = {
        "compression": damper.compression_area_m2 if twin else damper.rebound_area_m2,
        "rebound": damper.rebound_area_m2,
    }
    for i, direction in enumerate(("compression", "rebound")):
        circuit: ValveCircuit = getattr(damper.valves, direction)
        clicks, turns = model_positions(damper, settings, direction)
        spring = circuit.valve_spring(turns)
        _pack_circuit(row, CIRCUIT_BASE + i * CIRCUIT_SIZE, circuit, spring, clicks, rho, flow_areas[direction])
        _pack_spread(row, CIRCUIT_BASE + i * CIRCUIT_SIZE, SPREAD_BASE + i * SPREAD_SIZE, spring)
        row[SHIM_BASE + i * SHIM_SIZE + K2] = spring.second_stage_stiffness_n_m
        row[SHIM_BASE + i * SHIM_SIZE + Y_CROSS] = spring.crossover_lift_m
        d = DISCHARGE_BASE + i * DISCHARGE_SIZE
        mu = float(row[DISCHARGE_MU])  # 0 with the constant law, which zeroes both resistances
        row[d + R_BLEED] = laminar_resistance_pa_s_m3(
            mu, circuit.bleed_laminar_flow_coefficient, circuit.low_speed_adjuster.area_m2(clicks)
        )
        row[d + R_ORIFICE] = laminar_resistance_pa_s_m3(
            mu, circuit.orifice_laminar_flow_coefficient, circuit.orifice_area_m2
        )
    if damper.valves.base is not None:
        _pack_base_valve(row, damper.valves.base, damper.rod_area_m2, rho)


def _pack_base_valve(row: FloatArray, base: BaseValve, rod_area_m2: float, rho: float) -> None:
    """The base circuit's block and auxiliary columns at its own setting (docs/physics.md 17): it
    meters the rod's displaced flow A_rod v, so that is its A_FLOW [m^2]."""
    clicks, turns = base.model_positions()
    spring = base.valve_spring(turns)
    _pack_circuit(row, BASE_CIRCUIT, base, spring, clicks, rho, rod_area_m2)
    _pack_spread(row, BASE_CIRCUIT, BASE_SPREAD, spring)
    row[BASE_SHIM + K2] = spring.second_stage_stiffness_n_m
    row[BASE_SHIM + Y_CROSS] = spring.crossover_lift_m
    mu = float(row[DISCHARGE_MU])
    row[BASE_DISCHARGE + R_BLEED] = laminar_resistance_pa_s_m3(
        mu, base.bleed_laminar_flow_coefficient, base.low_speed_adjuster.area_m2(clicks)
    )
    row[BASE_DISCHARGE + R_ORIFICE] = laminar_resistance_pa_s_m3(
        mu, base.orifice_laminar_flow_coefficient, base.orifice_area_m2
    )


def _pack_spread(row: FloatArray, block: int, spread: int, spring: ValveSpring) -> None:
    """The preload spread's half-width D = w F_p [N] and static rate k_s [N/m] at this setting's
    preload, and the circuit's preload packed as the first part's crack F_p - D (docs/physics.md
    12.11), for the fraction w that `pack_base` wrote (0: nothing changes, the thesis's row)."""
    fraction = float(row[spread + SPREAD_W])
    half_width = fraction * spring.preload_n
    if half_width <= 0.0:
        row[spread + SPREAD_D] = 0.0
        row[spread + SPREAD_K] = 0.0
        return
    row[block + F_PRELOAD] = spring.preload_n - half_width
    row[spread + SPREAD_D] = half_width
    row[spread + SPREAD_K] = spring.stiffness_n_m


def laminar_resistance_pa_s_m3(viscosity_pa_s: float, laminar_flow_coefficient: float, area_m2: float) -> float:
    """Laminar resistance R = mu / (2 delta^2 d A) of a sharp-edged orifice [Pa s/m^3].

    The laminar limit C_d = delta sqrt(Re) of an orifice (Merritt, *Hydraulic Control Systems*,
    1967), with Re = rho Q d / (mu A) on the orifice's equivalent diameter d = sqrt(4 A / pi),
    put into Q = C_d A sqrt(2 dP / rho) gives dP = R Q. Added to the turbulent drop of the
    constant C_d, it makes C_d = (1 / C_d^2 + 1 / (delta^2 Re))^-1/2 (docs/physics.md 12.3).

    Parameters
    ----------
    viscosity_pa_s : float
        Dynamic viscosity mu [Pa s]; 0 gives 0 (the constant-C_d law).
    laminar_flow_coefficient : float
        delta [-], 0.2 for a sharp edge.
    area_m2 : float
        Orifice area A [m^2].

    Returns
    -------
    float
        R [Pa s/m^3].

    Examples
    --------
    A 1 mm^2 bleed in a 0.0283 Pa s oil: d = 1.128 mm, R = 0.0283 / (2 0.04 1.128e-3 1e-6):

    >>> print(f"{laminar_resistance_pa_s_m3(0.0283, 0.2, 1e-6):.4g} Pa s/m^3")
    3.135e+08 Pa s/m^3
    """
    if viscosity_pa_s == 0.0:
        return 0.0
    diameter_m = math.sqrt(4.0 * area_m2 / math.pi)
    return viscosity_pa_s / (2.0 * laminar_flow_coefficient**2 * diameter_m * area_m2)


def model_positions(damper: DamperParameters, settings: AdjusterSettings, direction: str) -> tuple[float, float]:
    """One direction's settings, given as the maker counts them, in the model's convention.

    Parameters
    ----------
    damper : DamperParameters
        The damper, whose adjusters state the end each counts from (``counts_from``).
    settings : AdjusterSettings
        The settings as the maker counts them [clicks, turns].
    direction : str
        ``compression`` or ``rebound``.

    Returns
    -------
    tuple of float
        Clicks out from full stiff (closed) [clicks] and turns in from full soft [turns; positions
        for a click table]; unchanged for adjusters counting from those ends (the thesis's).
    """
    circuit: ValveCircuit = getattr(damper.valves, direction)
    clicks = circuit.low_speed_adjuster.clicks_from_closed(getattr(settings, f"ls_{direction}_clicks"))
    turns = circuit.high_speed_adjuster.turns_from_soft(getattr(settings, f"hs_{direction}_turns"))
    return clicks, turns


def _pack_passage(row: FloatArray, damper: DamperParameters, effects: Effects, *, active: bool) -> None:
    passage = damper.passage
    if not active or passage.model == "none":
        return
    mu, rho = damper.fluid.dynamic_viscosity_pa_s, damper.fluid.density_kg_m3
    b, length, d_m = passage.width_m, passage.length_m, passage.mean_diameter_m
    area = passage.area_m2
    d_h = 2.0 * b  # eq 4.43
    row[PASS_RE_PER_Q] = rho * d_h / (mu * area)  # eq 4.41 with V = Q / A
    if effects.viscous:
        if passage.model == "thesis":
            row[PASS_R_LAM] = 8.0 * mu * length / (math.pi * b**4)  # eq 4.44 (pipe of diameter 2 b_t)
        else:
            row[PASS_R_LAM] = 12.0 * mu * length / (math.pi * d_m * b**3)  # thin annulus
            # Blasius f = 0.316 Re^-0.25 in Darcy-Weisbach dP = f (L / D_H) rho V^2 / 2.
            row[PASS_K_TURB] = 0.158 * length * rho**0.75 * mu**0.25 * d_h**-1.25 * area**-1.75
    if effects.inertia:
        row[PASS_INERTANCE] = rho * length / area  # eq 4.37


def _pack_circuit(
    row: FloatArray, base: int, circuit: ValveCircuit, spring: ValveSpring, clicks: float, rho: float, flow_area: float
) -> None:
    root = math.sqrt(2.0 / rho)
    bleed_area = circuit.low_speed_adjuster.area_m2(clicks)
    c_v = (
        circuit.valve_discharge_coefficient * circuit.flow_correction_alpha * math.pi * spring.curtain_diameter_m * root
    )
    row[base + TOPOLOGY] = SERIES if circuit.topology == "series" else PARALLEL
    row[base + C_O] = circuit.orifice_discharge_coefficient * circuit.orifice_area_m2 * root
    row[base + C_B] = circuit.bleed_discharge_coefficient * bleed_area * root
    row[base + C_V] = c_v
    row[base + A_V] = spring.pressure_area_m2
    row[base + K_SPRING] = spring.stiffness_n_m
    row[base + F_PRELOAD] = spring.preload_n
    row[base + Y_MAX] = circuit.max_lift_m
    # F_m = rho C_f Q_v^2 / A_o (eq 4.21) with Q_v = C_v y sqrt(s): F_m = BETA y^2 s.
    row[base + BETA] = rho * circuit.momentum_coefficient * c_v**2 / circuit.orifice_area_m2
    row[base + A_FLOW] = flow_area


def bleed_area_m2(damper: DamperParameters, settings: AdjusterSettings, direction: str) -> float:
    """Bleed area of one direction at the given settings (as the maker counts them) [m^2]."""
    circuit: ValveCircuit = getattr(damper.valves, direction)
    clicks, _ = model_positions(damper, settings, direction)
    return circuit.low_speed_adjuster.area_m2(clicks)


def preload_n(damper: DamperParameters, settings: AdjusterSettings, direction: str) -> float:
    """Valve preload of one direction at the given settings (as the maker counts them) [N]."""
    circuit: ValveCircuit = getattr(damper.valves, direction)
    _, turns = model_positions(damper, settings, direction)
    return circuit.preload_at_n(turns)
