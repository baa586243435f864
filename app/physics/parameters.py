"""The one definition of a damper's parameters, its adjuster settings, the effects and solver options.

Every physical field carries its SI unit in its name (``_m``, ``_m2``, ``_pa_gauge``, ``_n_m`` ...).
The JSON form of :class:`DamperParameters` (``model_dump(mode="json")``) is exactly what
``damper show`` prints and ``damper solve --damper FILE.json`` reads back.

Geometry symbols follow the thesis (section 4.2): A_c = pi D_p^2 / 4, A_rod = pi D_rod^2 / 4,
A_r = A_c - A_rod.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal, NamedTuple, TypeVar

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeFloat,
    PositiveFloat,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from .adjusters import (
    ClickTablePreloadAdjuster,
    FixedBleedAdjuster,
    FixedPreloadAdjuster,
    HighSpeedAdjuster,
    LowSpeedAdjuster,
    NeedleBleedAdjuster,
    TableBleedAdjuster,
    TablePreloadAdjuster,
    ThreadPreloadAdjuster,
)
from .errors import DamperInputError
from .strict import FieldConstraint as _Constraint
from .strict import StrictModel as _Strict
from .valve_parts import CheckValve, ShimStack

ATMOSPHERIC_PRESSURE_PA = 101_325.0
"""Absolute pressure of the atmosphere [Pa]; gauge + this = absolute."""

SEAT_LEAKAGE_GAP_M = 1.55e-4
SEAT_LAND_LENGTH_M = 1.0e-3
"""Default seat gap h [m] and land length L [m] of the valve seat leak (docs/physics.md 12.4)."""

PRELOAD_SPREAD = 0.2
"""Default spread w [-] of a valve's seat preload over [F_p (1 - w), F_p (1 + w)]
(effects.preload_spread, docs/physics.md 12.11): an estimate, not measured. A shim's flatness and a
seat's, a few hundredths of a millimetre, against a preload deflection of about a tenth (a 0.1-0.2 mm
ring or dish), vary the local preload by about a fifth; a poppet cocked on its seat does the like."""

VALVE_MASS_KG = 5.0e-3
VALVE_DAMPING_N_S_M = 10.0
"""Default moving mass [kg] and viscous damping [N s/m] of a valve (effects.valve_dynamics,
docs/physics.md 12.10): estimates, a few shims or a small poppet, damped near half critical on the
preset's 20 N/mm spring (2 sqrt(k m) = 20 N s/m), not measured."""

MIN_TEMPERATURE_K = 233.15
"""Coldest temperature a damper's oil, gas or run may be given at, -40 C [K]."""

MAX_TEMPERATURE_K = 423.15
"""Hottest, 150 C [K]: beyond it a damper oil is past its use, and the viscosity law its data."""

TemperatureK = Annotated[float, Field(ge=MIN_TEMPERATURE_K, le=MAX_TEMPERATURE_K)]
MAX_TEMPERATURE_SERIES_STEPS = 1_000_000
"""Most entries of a temperature series [-], as many as a sine's steps_per_cycle may be."""

TemperatureSeriesK = Annotated[tuple[TemperatureK, ...], Field(min_length=1, max_length=MAX_TEMPERATURE_SERIES_STEPS)]
"""A temperature per time step [K], each within the bounds of TemperatureK; a tuple, so that the frozen
Effects stays hashable."""

DataSheetViscosity = Annotated[float, Field(ge=2e-6, le=1e-2)]
"""A data-sheet kinematic viscosity [m^2/s]: 2 to 10,000 mm^2/s, where ASTM D341's simple form holds."""


class FluidProperties(_Strict):
    """Damper oil at the test temperature.

    The last four fields are optional oil data for ``effects.temperature`` (docs/physics.md 12.5):
    density and viscosity are then the values at ``reference_temperature_k`` and follow the oil's
    data sheet from there. Without them a damper is the thesis's, at one temperature.
    """

    density_kg_m3: PositiveFloat = Field(description="Fluid density [kg/m^3].")
    dynamic_viscosity_pa_s: PositiveFloat = Field(description="Dynamic viscosity [Pa s].")
    vapour_pressure_pa_abs: NonNegativeFloat = Field(
        description="Vapour pressure, absolute [Pa]; a node below it is flagged as cavitating."
    )
    reference_temperature_k: TemperatureK | None = Field(
        None, description="Temperature at which density_kg_m3 and dynamic_viscosity_pa_s hold [K]."
    )
    kinematic_viscosity_40c_m2_s: DataSheetViscosity | None = Field(
        None, description="The oil's data-sheet kinematic viscosity at 40 C [m^2/s] (1 mm^2/s = 1e-6)."
    )
    kinematic_viscosity_100c_m2_s: DataSheetViscosity | None = Field(
        None, description="The oil's data-sheet kinematic viscosity at 100 C [m^2/s]."
    )
    thermal_expansion_1_k: Annotated[float, Field(gt=0.0, le=2e-3)] | None = Field(
        None, description="Volumetric thermal expansion coefficient alpha of the oil [1/K] (mineral oil ~7e-4)."
    )
    # The effective bulk modulus law (effects.compressibility; docs/physics.md 12.8).
    bulk_modulus_pa: Annotated[float, Field(ge=1.0e7, le=1.0e15)] = Field(
        1.5e9,
        description="Bulk modulus B_l of the gas-free oil [Pa] (mineral oil 1.4-1.8 GPa, Merritt 1967); used by "
        "effects.compressibility.",
    )
    entrained_gas_fraction: Annotated[float, Field(ge=0.0, le=0.2)] = Field(
        0.001,
        description="Volume of undissolved gas per volume of oil at atmospheric pressure X_0 [-] (estimate: "
        "0.1 %); used by effects.compressibility.",
    )
    entrained_gas_polytropic_exponent: Annotated[float, Field(ge=1.0, le=1.4)] = Field(
        1.0,
        description="Polytropic exponent of the entrained gas bubbles [-]; 1 = isothermal (small bubbles exchange "
        "heat with the oil faster than a stroke); used by effects.compressibility.",
    )

    @model_validator(mode="after")
    def _viscosities(self) -> FluidProperties:
        nu_40, nu_100 = self.kinematic_viscosity_40c_m2_s, self.kinematic_viscosity_100c_m2_s
        if (nu_40 is None) != (nu_100 is None):
            missing = "kinematic_viscosity_100c_m2_s" if nu_100 is None else "kinematic_viscosity_40c_m2_s"
            raise _Constraint(missing, None, "give both data-sheet viscosities (40 C and 100 C) or neither")
        if nu_40 is not None and nu_100 is not None and not nu_100 < nu_40:
            raise _Constraint(
                "kinematic_viscosity_100c_m2_s", nu_100, f"must be below the 40 C viscosity ({nu_40:g} m^2/s)"
            )
        return self


class GasChamber(_Strict):
    """Gas spring behind the floating piston (thesis section 4.2.7, eqs 4.28-4.34).

    Give the chamber either by ``volume_m3`` or by ``length_m`` (gas column length, so that the
    volume is the floating-piston area times it), both at ``charge_position_m``.
    """

    charge_pressure_pa_gauge: NonNegativeFloat = Field(
        description="Gas charge, gauge [Pa], at the rod position charge_position_m."
    )
    charge_position_m: float = Field(
        0.0, description="Rod position at which the charge is stated [m]; 0 = midstroke, + = rod inserted."
    )
    floating_piston_diameter_m: PositiveFloat = Field(description="Floating (gas) piston diameter [m].")
    volume_m3: PositiveFloat | None = Field(None, description="Gas volume at the charge position [m^3].")
    length_m: PositiveFloat | None = Field(None, description="Gas column length at the charge position [m].")
    polytropic_exponent: Annotated[float, Field(ge=1.0, le=1.67)] = Field(
        1.0, description="Polytropic exponent n of P V^n = const [-]; 1 = isothermal (thesis eq 4.28)."
    )
    floating_piston_mass_kg: NonNegativeFloat = Field(0.0, description="Floating piston mass [kg] (eq 4.34).")
    charge_temperature_k: TemperatureK | None = Field(
        None,
        description="Gas temperature at which the charge is stated [K]; None = fluid.reference_temperature_k "
        "(used by effects.temperature only).",
    )

    # The JSON schema states what _one_size checks, so that a schema-valid chamber is a valid one.
    model_config = ConfigDict(
        json_schema_extra={
            "oneOf": [
                {
                    "title": "By volume",
                    "required": ["volume_m3"],
                    "properties": {
                        "volume_m3": {"type": "number", "description": "Gas volume [m^3]."},
                        "length_m": {"type": "null"},
                    },
                },
                {
                    "title": "By length",
                    "required": ["length_m"],
                    "properties": {
                        "length_m": {"type": "number", "description": "Gas column length [m]."},
                        "volume_m3": {"type": "null"},
                    },
                },
            ]
        }
    )

    @model_validator(mode="after")
    def _one_size(self) -> GasChamber:
        if (self.volume_m3 is None) == (self.length_m is None):
            raise ValueError("give exactly one of volume_m3 and length_m")
        return self

    @property
    def floating_piston_area_m2(self) -> float:
        """A_gp [m^2]."""
        return math.pi * self.floating_piston_diameter_m**2 / 4.0

    @property
    def volume_at_charge_m3(self) -> float:
        """V0 = A_gp L_g (eq 4.29) or the volume given [m^3]."""
        if self.volume_m3 is not None:
            return self.volume_m3
        if self.length_m is None:  # never once validated: _one_size refuses a chamber given neither
            raise ValueError("give exactly one of volume_m3 and length_m")
        return self.floating_piston_area_m2 * self.length_m


class Passage(_Strict):
    """External annular passage of a modern twin tube (thesis section 4.4); ignored for a monotube.

    ``model``: ``none`` (no passage loss), ``thesis`` (eq 4.44: circular-pipe Hagen-Poiseuille with
    D = 2 b_t, laminar only, to reproduce chapter 6), ``annulus`` (thin-annulus laminar law
    Q = pi D_m b_t^3 dP / (12 mu L) with a Blasius turbulent branch above Re ~ 2000).
    """

    model: Literal["none", "thesis", "annulus"] = Field("annulus", description="Viscous loss law of the passage.")
    width_m: PositiveFloat = Field(description="Radial gap b_t of the annulus [m].")
    length_m: PositiveFloat = Field(description="Passage length L [m].")
    mean_diameter_m: PositiveFloat = Field(description="Mean diameter D_m of the annulus [m].")

    @property
    def area_m2(self) -> float:
        """Flow cross-section pi D_m b_t [m^2] (used by the inertia term, eq 4.37)."""
        return math.pi * self.mean_diameter_m * self.width_m


class ValveCircuit(_Strict):
    """One direction's valving (thesis sections 4.2.3-4.2.5, eqs 4.13-4.22).

    ``series`` (eq 4.15, Cane Creek): orifice first, then valve and bleed side by side.
    ``parallel`` (eq 4.14): bleed beside the orifice-then-valve branch.

    ``valve_kind`` ``spring`` (the default, the thesis's coil-spring poppet) is described by
    ``valve_diameter_m``, ``pressure_area_m2`` and ``spring_stiffness_n_m``; ``shim_stack`` by a
    ``shim_stack`` instead, whose plate stiffness gives all three (docs/physics.md 14). Exactly one
    description is given. The high-speed adjuster preloads either: a thread adds k * pitch per turn.
    """

    valve_kind: Literal["spring", "shim_stack"] = Field(
        "spring", description="'spring' (a coil-spring poppet, the thesis's) or 'shim_stack'."
    )
    topology: Literal["series", "parallel"] = Field(description="Bleed/valve layout.")
    bleed_discharge_coefficient: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        description="C_Db of the bleed orifice [-] (eq 4.13)."
    )
    low_speed_adjuster: LowSpeedAdjuster = Field(description="Clicks -> bleed area A_b.")
    orifice_area_m2: PositiveFloat = Field(description="Valve orifice area A_o [m^2] (eq 4.14).")
    orifice_discharge_coefficient: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        description="C_Do of the valve orifice [-]."
    )
    valve_diameter_m: PositiveFloat | None = Field(
        None, description="Valve diameter D_v [m] (eq 4.16); spring valves only (a shim stack's is its seat's)."
    )
    flow_correction_alpha: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        description="Area flow correction alpha [-] (eq 4.16)."
    )
    valve_discharge_coefficient: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        description="C_Dv of the valve curtain [-] (eq 4.17)."
    )
    pressure_area_m2: PositiveFloat | None = Field(
        None, description="Area A_v the valve pressure acts on [m^2] (eq 4.18); spring valves only."
    )
    spring_stiffness_n_m: PositiveFloat | None = Field(
        None, description="Valve spring rate k [N/m]; spring valves only."
    )
    shim_stack: ShimStack | None = Field(None, description="The shim stack of a 'shim_stack' valve.")
    high_speed_adjuster: HighSpeedAdjuster = Field(description="Turns -> preload F_p.")
    momentum_coefficient: NonNegativeFloat = Field(description="C_f of the jet momentum force [-] (eq 4.21).")
    max_lift_m: PositiveFloat = Field(description="Valve travel to its stop y_max [m].")
    # The laminar limit of the bleed and orifice (used only with effects.discharge = "reynolds";
    # docs/physics.md 12.3).
    bleed_laminar_flow_coefficient: Annotated[float, Field(gt=0.0, le=1.0e6)] = Field(
        0.2,
        description="delta_b of the bleed [-]: C_d -> delta_b sqrt(Re) at low Reynolds number (Merritt 1967, "
        "sharp-edged orifice 0.2); large values tend to the constant C_Db.",
    )
    orifice_laminar_flow_coefficient: Annotated[float, Field(gt=0.0, le=1.0e6)] = Field(
        0.2,
        description="delta_o of the valve orifice [-]: C_d -> delta_o sqrt(Re) at low Reynolds number "
        "(Merritt 1967, sharp-edged orifice 0.2); large values tend to the constant C_Do.",
    )
    # The leak across the closed valve's seat (used only with effects.seat_leakage; docs/physics.md
    # 12.4; the land's length also by effects.curtain_discharge 'reynolds', 12.3.1). Defaults are estimates, calibrated on the thesis's knee (section 6.1.2), not measured.
    seat_leakage_gap_m: Annotated[float, Field(gt=0.0, le=5.0e-4)] = Field(
        SEAT_LEAKAGE_GAP_M,
        description="Mean height h of the gap between the closed valve and its seat [m] (a flat or "
        "imperfect seat; laminar leak G = pi D_v h^3 / (12 mu L)).",
    )
    seat_land_length_m: Annotated[float, Field(ge=1.0e-4, le=0.02)] = Field(
        SEAT_LAND_LENGTH_M,
        description="Radial length L of the seat land the leak crosses [m]; also the length of the open "
        "valve's laminar curtain gap (effects.curtain_discharge 'reynolds').",
    )
    # The preload spread over the seat (used only with effects.preload_spread; docs/physics.md 12.11).
    preload_spread: Annotated[float, Field(ge=0.0, le=1.0)] = Field(
        PRELOAD_SPREAD,
        description="Spread w of the seat preload [-]: the valve's parts crack at preloads spread uniformly over "
        "F_p (1 - w) to F_p (1 + w) (a shim's contact force between ports and lands, a cocked poppet), so the knee "
        "bends over a range of velocity; 0 = one crack (the thesis).",
    )
    # The valve's motion as a state (used only with effects.valve_dynamics; docs/physics.md 12.10).
    valve_mass_kg: Annotated[float, Field(gt=0.0, le=0.5)] = Field(
        VALVE_MASS_KG,
        description="Moving mass m of the valve [kg]: a poppet's, or a shim stack's effective mass "
        "(m y'' + c y' joins the force balance of eq 4.22).",
    )
    valve_damping_n_s_m: Annotated[float, Field(ge=0.0, le=1.0e4)] = Field(
        VALVE_DAMPING_N_S_M,
        description="Viscous damping c of the valve's motion [N s/m] (the oil squeezed behind a shim "
        "or poppet and the stack's internal friction, lumped).",
    )
    refill_check_valve: CheckValve | None = Field(
        None,
        description="Twin tube only: the check valve that refills the chamber held at gas pressure during this "
        "circuit's stroke (compression: the rebound chamber's; rebound: the compression chamber's), with a cracking "
        "pressure; None = ideal (the thesis).",
    )

    @model_validator(mode="after")
    def _one_description(self) -> ValveCircuit:
        spring_fields = ("valve_diameter_m", "pressure_area_m2", "spring_stiffness_n_m")
        if self.valve_kind == "spring":
            if self.shim_stack is not None:
                raise _Constraint("shim_stack", None, "is used only with valve_kind 'shim_stack'")
            for name in spring_fields:
                if getattr(self, name) is None:
                    raise _Constraint(name, None, "is required for a valve_kind 'spring' valve")
            return self
        if self.shim_stack is None:
            raise _Constraint("shim_stack", None, "is required for a valve_kind 'shim_stack' valve")
        for name in spring_fields:
            if getattr(self, name) is not None:
                raise _Constraint(
                    name, getattr(self, name), "is not used by a valve_kind 'shim_stack' valve: the stack gives it"
                )
        return self

    @property
    def curtain_diameter_m(self) -> float:
        """D_v of the curtain pi D_v y (eq 4.16) [m]: the spring valve's, or the stack's seat."""
        if self.shim_stack is not None:
            return self.shim_stack.ports.seat_diameter_m
        return _given(self.valve_diameter_m, "valve_diameter_m")

    @property
    def valve_pressure_area_m2(self) -> float:
        """A_v (eq 4.18) [m^2]: the spring valve's, or the stack's equivalent area."""
        if self.shim_stack is not None:
            return self.shim_stack.spring.pressure_area_m2
        return _given(self.pressure_area_m2, "pressure_area_m2")

    @property
    def spring_rate_n_m(self) -> float:
        """k of eq 4.22 [N/m]: the coil spring's, or the stack's first stage at the seat."""
        if self.shim_stack is not None:
            return self.shim_stack.spring.stiffness_n_m
        return _given(self.spring_stiffness_n_m, "spring_stiffness_n_m")

    def preload_at_n(self, turns: float) -> float:
        """Valve preload F_p at turns from full soft [N]: the adjuster's (a thread adds k pitch per
        turn), plus for a shim stack the ring or dish's forced deflection through the stack's spring."""
        return self.valve_spring(turns).preload_n

    def valve_spring(self, turns: float) -> ValveSpring:
        """The valve's spring in the kernel's terms at turns from full soft (the stack's plate
        solution is computed once here)."""
        if self.shim_stack is None:
            k = _given(self.spring_stiffness_n_m, "spring_stiffness_n_m")
            return ValveSpring(
                curtain_diameter_m=_given(self.valve_diameter_m, "valve_diameter_m"),
                pressure_area_m2=_given(self.pressure_area_m2, "pressure_area_m2"),
                stiffness_n_m=k,
                preload_n=self.high_speed_adjuster.preload_n(turns, k),
                second_stage_stiffness_n_m=0.0,
                crossover_lift_m=0.0,
            )
        spring = self.shim_stack.spring
        preload = self.high_speed_adjuster.preload_n(turns, spring.stiffness_n_m)
        preload += spring.force_n(spring.preload_lift_m)
        k1, f_p, k2, y_cross = spring.kernel_spring(preload)
        return ValveSpring(
            curtain_diameter_m=spring.curtain_diameter_m,
            pressure_area_m2=spring.pressure_area_m2,
            stiffness_n_m=k1,
            preload_n=f_p,
            second_stage_stiffness_n_m=k2,
            crossover_lift_m=y_cross,
        )


class ValveSpring(NamedTuple):
    """A valve's spring as eq 4.22 and the kernel see it (docs/physics.md 14): the curtain
    diameter D_v [m], pressure area A_v [m^2], rate k [N/m], preload F_p [N], and for a two-stage
    shim stack the rate k_2 [N/m] that joins at lift y_cross [m] (0, 0 otherwise)."""

    curtain_diameter_m: float
    pressure_area_m2: float
    stiffness_n_m: float
    preload_n: float
    second_stage_stiffness_n_m: float
    crossover_lift_m: float


def _given(value: float | None, name: str) -> float:
    if value is None:  # never once validated: _one_description requires it for a spring valve
        raise ValueError(f"{name} is required for a valve_kind 'spring' valve")
    return value


class BaseValve(ValveCircuit):
    """The base valve of a conventional twin tube (``architecture`` ``twin_tube_base_valve``,
    docs/physics.md 17): a circuit between the compression chamber and the reservoir that meters
    the rod's displaced flow A_rod v in compression, of any valve kind, and its refill check valve.

    Its adjusters, where it has any, are set in the damper (``ls_clicks``, ``hs_turns``, counted as
    their maker counts them): a base adjuster is set on the bench, not among the four trackside
    settings; a base without adjusters has ``fixed`` ones. ``refill_check_valve`` is the base's
    check valve that refills the compression chamber from the reservoir in rebound (None = ideal).
    """

    ls_clicks: Annotated[int, Field(ge=0)] = Field(
        0, description="The base's low-speed setting [clicks], from the end its adjuster counts from."
    )
    hs_turns: NonNegativeFloat = Field(
        0.0,
        description="The base's high-speed setting [turns; clicks for a click_table adjuster], from the end its "
        "adjuster counts from.",
    )

    @model_validator(mode="after")
    def _setting_in_range(self) -> BaseValve:
        low, high = self.low_speed_adjuster, self.high_speed_adjuster
        if self.ls_clicks > low.max_clicks:
            raise _Constraint(
                "ls_clicks", self.ls_clicks, f"{_low_end(low)}, must be between 0 and {low.max_clicks} clicks"
            )
        if self.hs_turns > high.max_turns + 1e-12:
            unit = "clicks" if high.kind == "click_table" else "turns"
            raise _Constraint(
                "hs_turns", self.hs_turns, f"{_high_end(high)}, must be between 0 and {high.max_turns:g} {unit}"
            )
        return self

    def model_positions(self) -> tuple[float, float]:
        """The base's setting in the model's convention: clicks from closed, turns from soft."""
        return (
            self.low_speed_adjuster.clicks_from_closed(self.ls_clicks),
            self.high_speed_adjuster.turns_from_soft(self.hs_turns),
        )


class Valves(_Strict):
    compression: ValveCircuit = Field(description="The compression circuit (the piston's, with a base valve).")
    rebound: ValveCircuit = Field(description="The rebound circuit (the piston's, with a base valve).")
    base: BaseValve | None = Field(
        None, description="twin_tube_base_valve only: the base valve between compression chamber and reservoir."
    )


class DamperParameters(_Strict):
    """A damper: geometry, fluid, gas, friction, passage and both valve circuits."""

    name: str = Field("custom", description="Free-text name.")
    architecture: Literal["monotube", "twin_tube", "through_rod", "twin_tube_base_valve"] = Field(
        description="Where the valving and gas act: 'monotube' and 'twin_tube' as the thesis (PHYSICS.md flow "
        "table); 'through_rod' a monotube whose rod passes through both ends, so both chambers act on the annulus "
        "and the rod displaces no oil: no static gas force, the gas only sets the pressure level (docs/physics.md 16); "
        "'twin_tube_base_valve' a conventional twin tube, compression and rebound valves on the piston and a base "
        "valve (valves.base) between the compression chamber and the reservoir (docs/physics.md 17)."
    )
    piston_diameter_m: PositiveFloat = Field(description="Main piston diameter D_p [m].")
    rod_diameter_m: PositiveFloat = Field(description="Rod diameter D_rod [m].")
    piston_length_m: PositiveFloat = Field(description="Length l of the piston leakage gap [m] (eq 4.23).")
    piston_leakage_gap_m: PositiveFloat = Field(description="Radial clearance b of the piston [m] (eq 4.23).")
    stroke_m: PositiveFloat = Field(description="Total stroke [m]; x spans -stroke/2 .. +stroke/2.")
    rod_piston_mass_kg: NonNegativeFloat = Field(description="Moving mass m_rp of rod and piston [kg] (eq 4.3).")
    friction_compression_n: NonNegativeFloat = Field(description="Coulomb friction in compression F_fc [N].")
    friction_rebound_n: NonNegativeFloat = Field(description="Coulomb friction in rebound F_fr [N].")
    # The smooth law's shape (used only with effects.friction = "smooth"; docs/physics.md 12.6).
    friction_velocity_m_s: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        0.0005,
        description="Velocity scale v_f of the smooth friction law [m/s]: F_f = F tanh(v / v_f), 76 % of the "
        "sliding friction at |v| = v_f; Coulomb is its limit v_f -> 0. The default keeps 99 % of F at the "
        "1.3 mm/s where thesis 6.1.1 measured the friction.",
    )
    friction_breakaway_ratio: Annotated[float, Field(ge=1.0, le=5.0)] = Field(
        1.0,
        description="Stribeck peak of the smooth law: breakaway over sliding friction F_s / F [-]; "
        "1 = no peak (thesis 6.1.1 measured one friction per direction).",
    )
    friction_stribeck_velocity_m_s: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        0.005, description="Stribeck velocity v_s over which the breakaway excess decays [m/s] (smooth law)."
    )
    # Chamber geometry and compliance (effects.compressibility, effects.cavitation; docs/physics.md 12.8).
    compression_chamber_length_m: PositiveFloat | None = Field(
        None,
        description="Oil column length of the compression chamber at x = 0 [m], piston face to the floating "
        "piston (monotube) or to the base valve (twin tube); None = 0.75 stroke_m (estimate). Must exceed "
        "stroke_m / 2 so that the chamber keeps oil over the whole stroke.",
    )
    rebound_chamber_length_m: PositiveFloat | None = Field(
        None,
        description="Oil column length of the rebound chamber at x = 0 [m], piston to the rod guide; None = "
        "0.75 stroke_m (estimate). Must exceed stroke_m / 2.",
    )
    chamber_compliance_m3_pa: NonNegativeFloat = Field(
        3.0e-15,
        description="Volume each chamber's tube and seals add per pascal of pressure [m^3/Pa] (estimate: a 1.5 mm "
        "steel tube of 25 mm bore over 43 mm swells 1.6e-15 m^3/Pa, doubled for the seals); used by "
        "effects.compressibility.",
    )
    fluid: FluidProperties
    gas: GasChamber
    passage: Passage
    valves: Valves
    provenance: dict[str, str] = Field(
        default_factory=dict, description="Where values come from, by dotted path (thesis section or estimate)."
    )

    @model_validator(mode="after")
    def _physical(self) -> DamperParameters:
        try:
            return self._check_physical()
        except OverflowError as exc:  # e.g. a diameter of 1e300 m: its area is beyond a float
            raise _Constraint(
                "damper", None, f"values so large that its areas and volumes overflow a float ({exc})"
            ) from exc

    def _check_physical(self) -> DamperParameters:
        if self.rod_diameter_m >= self.piston_diameter_m:
            raise _Constraint("rod_diameter_m", self.rod_diameter_m, "must be smaller than piston_diameter_m")
        swept = self.displaced_rod_area_m2 * self.stroke_m
        if self.gas.volume_at_charge_m3 <= swept:
            field = "gas.volume_m3" if self.gas.volume_m3 is not None else "gas.length_m"
            raise _Constraint(
                field,
                self.gas.volume_m3 if self.gas.volume_m3 is not None else self.gas.length_m,
                f"gas volume must be larger than the rod volume swept over the stroke ({swept:.4g} m^3)",
            )
        if abs(self.gas.charge_position_m) > self.stroke_m / 2:
            raise _Constraint("gas.charge_position_m", self.gas.charge_position_m, "must lie within +-stroke_m/2")
        for name in ("compression_chamber_length_m", "rebound_chamber_length_m"):
            length = getattr(self, name)
            if length is not None and length <= self.stroke_m / 2:
                raise _Constraint(
                    name, length, f"must exceed half the stroke ({self.stroke_m / 2:.4g} m): the chamber empties"
                )
        base_valve = self.architecture == "twin_tube_base_valve"
        if base_valve and self.valves.base is None:
            raise _Constraint("valves.base", None, "is required for a twin_tube_base_valve damper (its base valve)")
        if not base_valve and self.valves.base is not None:
            raise _Constraint(
                "valves.base", None, f"is used only by a twin_tube_base_valve damper, not a {self.architecture} one"
            )
        if self.architecture != "twin_tube":
            for direction in ("compression", "rebound"):
                if getattr(self.valves, direction).refill_check_valve is not None:
                    reason = (
                        "the piston's circuits refill nothing; the base's check valve, valves.base.refill_check_valve, "
                        "refills the compression chamber"
                        if base_valve
                        else "its compression chamber is at gas pressure"
                    )
                    raise _Constraint(
                        f"valves.{direction}.refill_check_valve",
                        None,
                        f"a {self.architecture} damper has no refill check valve ({reason}): twin tube only",
                    )
        couette = math.pi * self.piston_diameter_m * self.piston_leakage_gap_m / 2
        if couette >= self.rebound_area_m2:
            raise _Constraint("piston_leakage_gap_m", self.piston_leakage_gap_m, "gap too wide for the piston")
        return self

    @property
    def compression_area_m2(self) -> float:
        """A_c, the area the compression chamber's pressure acts on [m^2]: pi D_p^2 / 4, or the annulus
        A_c - A_rod for a through rod (the rod passes through the compression chamber too)."""
        full = math.pi * self.piston_diameter_m**2 / 4.0
        return full - self.rod_area_m2 if self.architecture == "through_rod" else full

    @property
    def displaced_rod_area_m2(self) -> float:
        """Area of rod whose insertion pushes oil into the gas [m^2]: A_rod, 0 for a through rod
        (as much rod leaves one end as enters the other)."""
        return 0.0 if self.architecture == "through_rod" else self.rod_area_m2

    @property
    def rod_area_m2(self) -> float:
        """A_rod = pi D_rod^2 / 4 [m^2]."""
        return math.pi * self.rod_diameter_m**2 / 4.0

    @property
    def rebound_area_m2(self) -> float:
        """A_r = pi D_p^2 / 4 - A_rod, the annulus the rebound chamber's pressure acts on [m^2]."""
        return math.pi * self.piston_diameter_m**2 / 4.0 - self.rod_area_m2

    @property
    def chamber_lengths_m(self) -> tuple[float, float]:
        """(compression, rebound) oil column lengths at x = 0 [m], the 0.75 stroke_m estimate where
        not given."""
        default = 0.75 * self.stroke_m
        c, r = self.compression_chamber_length_m, self.rebound_chamber_length_m
        return (default if c is None else c, default if r is None else r)


class AdjusterSettings(_Strict):
    """The four external adjusters (section 5.2), each as its maker counts it: from the end its
    adjuster's ``counts_from`` names (the Cane Creek's clicks count out from full stiff, its turns
    in from the softest preload). The physics converts them (``clicks_from_closed``,
    ``turns_from_soft``)."""

    ls_compression_clicks: Annotated[int, Field(ge=0)] = Field(
        12, description="Low-speed compression [clicks], from the end the adjuster counts from."
    )
    hs_compression_turns: NonNegativeFloat = Field(
        2.0,
        description="High-speed compression [turns; clicks for a click_table adjuster], from the end the adjuster "
        "counts from.",
    )
    ls_rebound_clicks: Annotated[int, Field(ge=0)] = Field(
        12, description="Low-speed rebound [clicks], from the end the adjuster counts from."
    )
    hs_rebound_turns: NonNegativeFloat = Field(
        2.0,
        description="High-speed rebound [turns; clicks for a click_table adjuster], from the end the adjuster "
        "counts from.",
    )


class Effects(_Strict):
    """Which passage effects of section 4.4 are included (twin tube only), and the effects beyond
    the thesis (docs/physics.md 12), each off by default so that the thesis model is the default."""

    viscous: bool = Field(True, description="Viscous pressure drop in the external passage (eq 4.44/4.45).")
    inertia: bool = Field(True, description="Fluid inertia in the external passage (eqs 4.38-4.39).")
    friction: Literal["coulomb", "smooth"] = Field(
        "coulomb",
        description="Friction law of eq 4.3: 'coulomb' (the thesis; steps by F_fc + F_fr at a reversal) or "
        "'smooth' (tanh through zero velocity with an optional Stribeck peak; the damper's "
        "friction_velocity_m_s, friction_breakaway_ratio and friction_stribeck_velocity_m_s; docs/physics.md 12.6).",
    )
    discharge: Literal["constant", "reynolds"] = Field(
        "constant",
        description="Discharge law of the bleeds and valve orifices: 'constant' C_d (the thesis, eq 4.12) or "
        "'reynolds' (laminar plus turbulent drop, C_d = (1/C_d^2 + 1/(delta^2 Re))^-1/2, the circuits' "
        "bleed_laminar_flow_coefficient and orifice_laminar_flow_coefficient; docs/physics.md 12.3).",
    )
    curtain_discharge: Literal["constant", "reynolds"] = Field(
        "constant",
        description="Discharge law of the valve curtains: 'constant' C_Dv (the thesis, eq 4.17) or 'reynolds' "
        "(the laminar gap law over the seat land in series with eq 4.17, s = 12 mu L Q / (pi D_v y^3) + "
        "Q^2 / (C_v y)^2, the circuits' seat_land_length_m; docs/physics.md 12.3.1); the bleeds and orifices "
        "follow discharge. Not yet with seat_leakage.",
    )
    temperature: bool = Field(
        False,
        description="Take the oil's viscosity and density and the gas charge to temperature_k (docs/physics.md "
        "12.5); needs the fluid's oil data.",
    )
    temperature_k: TemperatureK | TemperatureSeriesK | None = Field(
        None,
        description="Oil and gas temperature of the run [K]: one value, or one per time step of the motion (a "
        "series, solved in windows of nearly constant viscosity; docs/physics.md 12.5); with temperature on, "
        "None = the fluid's reference temperature.",
    )
    seat_leakage: bool = Field(
        False,
        description="A laminar leak across each valve's seat, beside the valve, G = pi D_v h^3 / (12 mu L) (the "
        "circuits' seat_leakage_gap_m and seat_land_length_m; docs/physics.md 12.4): the knee bends instead of "
        "breaking. Not yet with discharge or curtain_discharge 'reynolds'.",
    )
    preload_spread: bool = Field(
        False,
        description="The valve's seat preload spread uniformly over F_p (1 - w) to F_p (1 + w), so that parts of "
        "the seat lift before others (the circuits' preload_spread w; docs/physics.md 12.11): the knee bends over "
        "a range of velocity instead of breaking at one crack.",
    )

    compressibility: bool = Field(
        False,
        description="Oil compressibility with entrained gas and chamber compliance (docs/physics.md 12.8): the "
        "solved chamber's pressure becomes a state, so force lags velocity (hysteresis). The fluid's "
        "bulk_modulus_pa, entrained_gas_fraction and entrained_gas_polytropic_exponent and the damper's "
        "chamber_compliance_m3_pa and chamber lengths. A twin tube's two chambers both become states, each "
        "draining through its circuit and the passage (with its fluid inertia) and refilling through its check "
        "valve. Not yet for a twin_tube_base_valve damper.",
    )
    cavitation: Literal["flag", "vapour"] = Field(
        "flag",
        description="'flag' (the thesis): a node below the vapour pressure is flagged only. 'vapour' (docs/physics.md "
        "12.9): a monotube's rebound chamber holds the vapour pressure and a vapour volume opens instead, which the "
        "flow must refill before pressure builds again.",
    )
    valve_dynamics: bool = Field(
        False,
        description="The valve's lift becomes a state, m y'' + c y' + F_spring = s A_v + F_momentum (the "
        "circuits' valve_mass_kg and valve_damping_n_s_m; docs/physics.md 12.10): the valve lags the flow, so the "
        "knee spreads over a range of velocity with hysteresis. Not yet with compressibility, cavitation 'vapour' "
        "or a twin_tube_base_valve damper.",
    )

    @field_validator("seat_leakage", mode="after")
    @classmethod
    def _seat_leakage_constant_discharge(cls, value: bool, info: ValidationInfo) -> bool:
        # The two-term orifice law and the seat leak each keep the valve regimes explicit, but the
        # kernel has no branch with both yet (docs/physics.md 12.4).
        if value and info.data.get("discharge") == "reynolds":
            raise ValueError("is not yet supported with effects.discharge 'reynolds': use 'constant'")
        if value and info.data.get("curtain_discharge") == "reynolds":
            raise ValueError("is not yet supported with effects.curtain_discharge 'reynolds': use 'constant'")
        return value

    @field_validator("temperature_k", mode="before")
    @classmethod
    def _temperatures_in_range(cls, value: object) -> object:
        # Checked before the union of a value and a series, whose own errors would name the union's
        # branches instead of the entry; a series names its first bad entry by index.
        if value is None:
            return value
        if _not_a_number(value) and not isinstance(value, (list, tuple)):
            raise ValueError("must be a temperature [K], or a list of them, one per time step of the motion")
        if isinstance(value, (list, tuple)):
            if not value:
                raise ValueError("a series needs one temperature [K] per time step of the motion, got none")
            wrong = next((i for i, entry in enumerate(value) if _not_a_number(entry)), None)
            if wrong is not None:
                raise _Constraint(str(wrong), value[wrong], f"entry {wrong} of the series must be a temperature [K]")
        values = np.asarray(value, dtype=float)
        bad = np.flatnonzero(~(np.isfinite(values) & (values >= MIN_TEMPERATURE_K) & (values <= MAX_TEMPERATURE_K)))
        if bad.size:
            rule = f"must be a temperature between {MIN_TEMPERATURE_K} and {MAX_TEMPERATURE_K} K (-40 to 150 C)"
            if values.ndim == 0:
                raise ValueError(rule)
            first = int(bad[0])
            raise _Constraint(str(first), float(values[first]), f"entry {first} of the series {rule}")
        return value

    @field_validator("temperature_k", mode="after")
    @classmethod
    def _temperature_on(
        cls, value: float | tuple[float, ...] | None, info: ValidationInfo
    ) -> float | tuple[float, ...] | None:
        # A field validator, so that the error's path is the field's; `temperature` comes first.
        if value is not None and info.data.get("temperature") is False:
            raise ValueError("is used only with effects.temperature true")
        return value


def _not_a_number(value: object) -> bool:
    return isinstance(value, bool) or not isinstance(value, (int, float))


class SolverOptions(_Strict):
    """Convergence criteria of eqs 4.50-4.51 and the iteration cap.

    ``step_tolerance`` (epsilon, eq 4.50) is relative to the unknown itself and counts only once the
    bracket around the root has closed to the same width; ``residual_tolerance`` (delta, eq 4.51) is
    relative to the flow the piston displaces (plus the passage flow carried over by inertia).
    Deviation: eq 4.51 tests the change of the residual between iterations; here the residual itself
    must fall below delta, because a stalled iteration would otherwise pass.
    """

    step_tolerance: Annotated[float, Field(gt=0.0, lt=1e-2)] = Field(
        1e-13, description="epsilon of eq 4.50, relative to the unknown [-]."
    )
    residual_tolerance: Annotated[float, Field(gt=0.0, lt=1e-2)] = Field(
        1e-11, description="delta of eq 4.51, relative to the displaced flow [-]."
    )
    max_iterations: Annotated[int, Field(ge=5, le=500)] = Field(
        100,
        description="Newton iterations a step may take [-]; twice as many for a root decades below its bracket "
        "(a second, geometric pass: docs/physics.md 12.7).",
    )


def parse_damper(data: object) -> DamperParameters:
    """Validate a damper from JSON-like data, raising :class:`DamperInputError` naming the field."""
    return _parse(DamperParameters, data, prefix="")


def parse_settings(data: object) -> AdjusterSettings:
    return _parse(AdjusterSettings, data, prefix="settings.")


def parse_effects(data: object) -> Effects:
    """Validate effects, raising :class:`DamperInputError` naming the field (``effects.*``)."""
    return _parse(Effects, data, prefix="effects.")


_Model = TypeVar("_Model", bound=BaseModel)


def _parse(model: type[_Model], data: object, prefix: str) -> _Model:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise _as_input_error(exc, prefix) from None


def _as_input_error(exc: ValidationError, prefix: str) -> DamperInputError:
    error = exc.errors(include_url=False)[0]
    ctx_error = (error.get("ctx") or {}).get("error")
    loc = [
        str(part)
        for part in error["loc"]
        if str(part) not in ("needle", "table", "thread", "click_table", "fixed", "ring", "dish")
    ]
    if isinstance(ctx_error, _Constraint):
        # A constraint of a nested model (an adjuster) names its field within that model.
        return DamperInputError(prefix + ".".join([*loc, ctx_error.field]), ctx_error.value, ctx_error.constraint)
    field = prefix + ".".join(loc) if loc else prefix.rstrip(".") or "damper"
    message = error["msg"].removeprefix("Value error, ")
    return DamperInputError(field, error.get("input"), message)


def check_settings(damper: DamperParameters, settings: AdjusterSettings) -> None:
    """Check each setting against its adjuster's range (raises :class:`DamperInputError`).

    The message states the end the adjuster counts from and the range, since a user who counts
    from the other end would otherwise read the refusal as a typo; the range comes last, so that
    the sheet's "(got n)" follows it."""
    for direction in ("compression", "rebound"):
        circuit: ValveCircuit = getattr(damper.valves, direction)
        clicks = getattr(settings, f"ls_{direction}_clicks")
        turns = getattr(settings, f"hs_{direction}_turns")
        low = circuit.low_speed_adjuster
        top = low.max_clicks
        if clicks > top:
            raise DamperInputError(
                f"settings.ls_{direction}_clicks", clicks, f"{_low_end(low)}, must be between 0 and {top} clicks"
            )
        high = circuit.high_speed_adjuster
        top_turns = high.max_turns
        if turns > top_turns + 1e-12:
            unit = "clicks" if high.kind == "click_table" else "turns"
            raise DamperInputError(
                f"settings.hs_{direction}_turns",
                turns,
                f"{_high_end(high)}, must be between 0 and {top_turns:g} {unit}",
            )


def _low_end(adjuster: NeedleBleedAdjuster | TableBleedAdjuster | FixedBleedAdjuster) -> str:
    if adjuster.counts_from == "closed":
        return "counted out from closed (click 0 = full stiff)"
    return "counted in from open (click 0 = full soft)"


def _high_end(
    adjuster: ThreadPreloadAdjuster | TablePreloadAdjuster | ClickTablePreloadAdjuster | FixedPreloadAdjuster,
) -> str:
    if adjuster.counts_from == "soft":
        return "counted from full soft (0 = least preload)"
    return "counted from full stiff (0 = most preload)"
