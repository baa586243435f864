from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.valve_circuit_topology import ValveCircuitTopology
from ..models.valve_circuit_valve_kind import ValveCircuitValveKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.check_valve import CheckValve
    from ..models.click_table_preload_adjuster import ClickTablePreloadAdjuster
    from ..models.fixed_bleed_adjuster import FixedBleedAdjuster
    from ..models.fixed_preload_adjuster import FixedPreloadAdjuster
    from ..models.needle_bleed_adjuster import NeedleBleedAdjuster
    from ..models.shim_stack import ShimStack
    from ..models.table_bleed_adjuster import TableBleedAdjuster
    from ..models.table_preload_adjuster import TablePreloadAdjuster
    from ..models.thread_preload_adjuster import ThreadPreloadAdjuster


T = TypeVar("T", bound="ValveCircuit")


@_attrs_define
class ValveCircuit:
    """One direction's valving (thesis sections 4.2.3-4.2.5, eqs 4.13-4.22).

    ``series`` (eq 4.15, Cane Creek): orifice first, then valve and bleed side by side.
    ``parallel`` (eq 4.14): bleed beside the orifice-then-valve branch.

    ``valve_kind`` ``spring`` (the default, the thesis's coil-spring poppet) is described by
    ``valve_diameter_m``, ``pressure_area_m2`` and ``spring_stiffness_n_m``; ``shim_stack`` by a
    ``shim_stack`` instead, whose plate stiffness gives all three (docs/physics.md 14). Exactly one
    description is given. The high-speed adjuster preloads either: a thread adds k * pitch per turn.

        Attributes:
            bleed_discharge_coefficient (float): C_Db of the bleed orifice [-] (eq 4.13).
            flow_correction_alpha (float): Area flow correction alpha [-] (eq 4.16).
            high_speed_adjuster (ClickTablePreloadAdjuster | FixedPreloadAdjuster | TablePreloadAdjuster |
                ThreadPreloadAdjuster): Turns -> preload F_p.
            low_speed_adjuster (FixedBleedAdjuster | NeedleBleedAdjuster | TableBleedAdjuster): Clicks -> bleed area A_b.
            max_lift_m (float): Valve travel to its stop y_max [m].
            momentum_coefficient (float): C_f of the jet momentum force [-] (eq 4.21).
            orifice_area_m2 (float): Valve orifice area A_o [m^2] (eq 4.14).
            orifice_discharge_coefficient (float): C_Do of the valve orifice [-].
            topology (ValveCircuitTopology): Bleed/valve layout.
            valve_discharge_coefficient (float): C_Dv of the valve curtain [-] (eq 4.17).
            bleed_laminar_flow_coefficient (float | Unset): delta_b of the bleed [-]: C_d -> delta_b sqrt(Re) at low
                Reynolds number (Merritt 1967, sharp-edged orifice 0.2); large values tend to the constant C_Db. Default: 0.2.
            orifice_laminar_flow_coefficient (float | Unset): delta_o of the valve orifice [-]: C_d -> delta_o sqrt(Re) at
                low Reynolds number (Merritt 1967, sharp-edged orifice 0.2); large values tend to the constant C_Do. Default:
                0.2.
            preload_spread (float | Unset): Spread w of the seat preload [-]: the valve's parts crack at preloads spread
                uniformly over F_p (1 - w) to F_p (1 + w) (a shim's contact force between ports and lands, a cocked poppet), so
                the knee bends over a range of velocity; 0 = one crack (the thesis). Default: 0.2.
            pressure_area_m2 (float | None | Unset): Area A_v the valve pressure acts on [m^2] (eq 4.18); spring valves
                only.
            refill_check_valve (CheckValve | None | Unset): Twin tube only: the check valve that refills the chamber held at
                gas pressure during this circuit's stroke (compression: the rebound chamber's; rebound: the compression
                chamber's), with a cracking pressure; None = ideal (the thesis).
            seat_land_length_m (float | Unset): Radial length L of the seat land the leak crosses [m]; also the length of
                the open valve's laminar curtain gap (effects.curtain_discharge 'reynolds'). Default: 0.001.
            seat_leakage_gap_m (float | Unset): Mean height h of the gap between the closed valve and its seat [m] (a flat
                or imperfect seat; laminar leak G = pi D_v h^3 / (12 mu L)). Default: 0.000155.
            shim_stack (None | ShimStack | Unset): The shim stack of a 'shim_stack' valve.
            spring_stiffness_n_m (float | None | Unset): Valve spring rate k [N/m]; spring valves only.
            valve_damping_n_s_m (float | Unset): Viscous damping c of the valve's motion [N s/m] (the oil squeezed behind a
                shim or poppet and the stack's internal friction, lumped). Default: 10.0.
            valve_diameter_m (float | None | Unset): Valve diameter D_v [m] (eq 4.16); spring valves only (a shim stack's is
                its seat's).
            valve_kind (ValveCircuitValveKind | Unset): 'spring' (a coil-spring poppet, the thesis's) or 'shim_stack'.
                Default: ValveCircuitValveKind.SPRING.
            valve_mass_kg (float | Unset): Moving mass m of the valve [kg]: a poppet's, or a shim stack's effective mass (m
                y'' + c y' joins the force balance of eq 4.22). Default: 0.005.
    """

    bleed_discharge_coefficient: float
    flow_correction_alpha: float
    high_speed_adjuster: ClickTablePreloadAdjuster | FixedPreloadAdjuster | TablePreloadAdjuster | ThreadPreloadAdjuster
    low_speed_adjuster: FixedBleedAdjuster | NeedleBleedAdjuster | TableBleedAdjuster
    max_lift_m: float
    momentum_coefficient: float
    orifice_area_m2: float
    orifice_discharge_coefficient: float
    topology: ValveCircuitTopology
    valve_discharge_coefficient: float
    bleed_laminar_flow_coefficient: float | Unset = 0.2
    orifice_laminar_flow_coefficient: float | Unset = 0.2
    preload_spread: float | Unset = 0.2
    pressure_area_m2: float | None | Unset = UNSET
    refill_check_valve: CheckValve | None | Unset = UNSET
    seat_land_length_m: float | Unset = 0.001
    seat_leakage_gap_m: float | Unset = 0.000155
    shim_stack: None | ShimStack | Unset = UNSET
    spring_stiffness_n_m: float | None | Unset = UNSET
    valve_damping_n_s_m: float | Unset = 10.0
    valve_diameter_m: float | None | Unset = UNSET
    valve_kind: ValveCircuitValveKind | Unset = ValveCircuitValveKind.SPRING
    valve_mass_kg: float | Unset = 0.005

    def to_dict(self) -> dict[str, Any]:
        from ..models.check_valve import CheckValve  # noqa: PLC0415
        from ..models.click_table_preload_adjuster import ClickTablePreloadAdjuster  # noqa: PLC0415
        from ..models.needle_bleed_adjuster import NeedleBleedAdjuster  # noqa: PLC0415
        from ..models.shim_stack import ShimStack  # noqa: PLC0415
        from ..models.table_bleed_adjuster import TableBleedAdjuster  # noqa: PLC0415
        from ..models.table_preload_adjuster import TablePreloadAdjuster  # noqa: PLC0415
        from ..models.thread_preload_adjuster import ThreadPreloadAdjuster  # noqa: PLC0415

        bleed_discharge_coefficient = self.bleed_discharge_coefficient

        flow_correction_alpha = self.flow_correction_alpha

        high_speed_adjuster: dict[str, Any]
        if isinstance(self.high_speed_adjuster, ThreadPreloadAdjuster):
            high_speed_adjuster = self.high_speed_adjuster.to_dict()
        elif isinstance(self.high_speed_adjuster, TablePreloadAdjuster):
            high_speed_adjuster = self.high_speed_adjuster.to_dict()
        elif isinstance(self.high_speed_adjuster, ClickTablePreloadAdjuster):
            high_speed_adjuster = self.high_speed_adjuster.to_dict()
        else:
            high_speed_adjuster = self.high_speed_adjuster.to_dict()

        low_speed_adjuster: dict[str, Any]
        if isinstance(self.low_speed_adjuster, NeedleBleedAdjuster):
            low_speed_adjuster = self.low_speed_adjuster.to_dict()
        elif isinstance(self.low_speed_adjuster, TableBleedAdjuster):
            low_speed_adjuster = self.low_speed_adjuster.to_dict()
        else:
            low_speed_adjuster = self.low_speed_adjuster.to_dict()

        max_lift_m = self.max_lift_m

        momentum_coefficient = self.momentum_coefficient

        orifice_area_m2 = self.orifice_area_m2

        orifice_discharge_coefficient = self.orifice_discharge_coefficient

        topology = self.topology.value

        valve_discharge_coefficient = self.valve_discharge_coefficient

        bleed_laminar_flow_coefficient = self.bleed_laminar_flow_coefficient

        orifice_laminar_flow_coefficient = self.orifice_laminar_flow_coefficient

        preload_spread = self.preload_spread

        pressure_area_m2: float | None | Unset
        if isinstance(self.pressure_area_m2, Unset):
            pressure_area_m2 = UNSET
        else:
            pressure_area_m2 = self.pressure_area_m2

        refill_check_valve: dict[str, Any] | None | Unset
        if isinstance(self.refill_check_valve, Unset):
            refill_check_valve = UNSET
        elif isinstance(self.refill_check_valve, CheckValve):
            refill_check_valve = self.refill_check_valve.to_dict()
        else:
            refill_check_valve = self.refill_check_valve

        seat_land_length_m = self.seat_land_length_m

        seat_leakage_gap_m = self.seat_leakage_gap_m

        shim_stack: dict[str, Any] | None | Unset
        if isinstance(self.shim_stack, Unset):
            shim_stack = UNSET
        elif isinstance(self.shim_stack, ShimStack):
            shim_stack = self.shim_stack.to_dict()
        else:
            shim_stack = self.shim_stack

        spring_stiffness_n_m: float | None | Unset
        if isinstance(self.spring_stiffness_n_m, Unset):
            spring_stiffness_n_m = UNSET
        else:
            spring_stiffness_n_m = self.spring_stiffness_n_m

        valve_damping_n_s_m = self.valve_damping_n_s_m

        valve_diameter_m: float | None | Unset
        if isinstance(self.valve_diameter_m, Unset):
            valve_diameter_m = UNSET
        else:
            valve_diameter_m = self.valve_diameter_m

        valve_kind: str | Unset = UNSET
        if not isinstance(self.valve_kind, Unset):
            valve_kind = self.valve_kind.value

        valve_mass_kg = self.valve_mass_kg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "bleed_discharge_coefficient": bleed_discharge_coefficient,
                "flow_correction_alpha": flow_correction_alpha,
                "high_speed_adjuster": high_speed_adjuster,
                "low_speed_adjuster": low_speed_adjuster,
                "max_lift_m": max_lift_m,
                "momentum_coefficient": momentum_coefficient,
                "orifice_area_m2": orifice_area_m2,
                "orifice_discharge_coefficient": orifice_discharge_coefficient,
                "topology": topology,
                "valve_discharge_coefficient": valve_discharge_coefficient,
            }
        )
        if bleed_laminar_flow_coefficient is not UNSET:
            field_dict["bleed_laminar_flow_coefficient"] = bleed_laminar_flow_coefficient
        if orifice_laminar_flow_coefficient is not UNSET:
            field_dict["orifice_laminar_flow_coefficient"] = orifice_laminar_flow_coefficient
        if preload_spread is not UNSET:
            field_dict["preload_spread"] = preload_spread
        if pressure_area_m2 is not UNSET:
            field_dict["pressure_area_m2"] = pressure_area_m2
        if refill_check_valve is not UNSET:
            field_dict["refill_check_valve"] = refill_check_valve
        if seat_land_length_m is not UNSET:
            field_dict["seat_land_length_m"] = seat_land_length_m
        if seat_leakage_gap_m is not UNSET:
            field_dict["seat_leakage_gap_m"] = seat_leakage_gap_m
        if shim_stack is not UNSET:
            field_dict["shim_stack"] = shim_stack
        if spring_stiffness_n_m is not UNSET:
            field_dict["spring_stiffness_n_m"] = spring_stiffness_n_m
        if valve_damping_n_s_m is not UNSET:
            field_dict["valve_damping_n_s_m"] = valve_damping_n_s_m
        if valve_diameter_m is not UNSET:
            field_dict["valve_diameter_m"] = valve_diameter_m
        if valve_kind is not UNSET:
            field_dict["valve_kind"] = valve_kind
        if valve_mass_kg is not UNSET:
            field_dict["valve_mass_kg"] = valve_mass_kg

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.check_valve import CheckValve  # noqa: PLC0415
        from ..models.click_table_preload_adjuster import ClickTablePreloadAdjuster  # noqa: PLC0415
        from ..models.fixed_bleed_adjuster import FixedBleedAdjuster  # noqa: PLC0415
        from ..models.fixed_preload_adjuster import FixedPreloadAdjuster  # noqa: PLC0415
        from ..models.needle_bleed_adjuster import NeedleBleedAdjuster  # noqa: PLC0415
        from ..models.shim_stack import ShimStack  # noqa: PLC0415
        from ..models.table_bleed_adjuster import TableBleedAdjuster  # noqa: PLC0415
        from ..models.table_preload_adjuster import TablePreloadAdjuster  # noqa: PLC0415
        from ..models.thread_preload_adjuster import ThreadPreloadAdjuster  # noqa: PLC0415

        d = dict(src_dict)
        bleed_discharge_coefficient = d.pop("bleed_discharge_coefficient")

        flow_correction_alpha = d.pop("flow_correction_alpha")

        def _parse_high_speed_adjuster(
            data: object,
        ) -> ClickTablePreloadAdjuster | FixedPreloadAdjuster | TablePreloadAdjuster | ThreadPreloadAdjuster:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                high_speed_adjuster_type_0 = ThreadPreloadAdjuster.from_dict(data)

                return high_speed_adjuster_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                high_speed_adjuster_type_1 = TablePreloadAdjuster.from_dict(data)

                return high_speed_adjuster_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                high_speed_adjuster_type_2 = ClickTablePreloadAdjuster.from_dict(data)

                return high_speed_adjuster_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            high_speed_adjuster_type_3 = FixedPreloadAdjuster.from_dict(data)

            return high_speed_adjuster_type_3

        high_speed_adjuster = _parse_high_speed_adjuster(d.pop("high_speed_adjuster"))

        def _parse_low_speed_adjuster(data: object) -> FixedBleedAdjuster | NeedleBleedAdjuster | TableBleedAdjuster:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                low_speed_adjuster_type_0 = NeedleBleedAdjuster.from_dict(data)

                return low_speed_adjuster_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                low_speed_adjuster_type_1 = TableBleedAdjuster.from_dict(data)

                return low_speed_adjuster_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            low_speed_adjuster_type_2 = FixedBleedAdjuster.from_dict(data)

            return low_speed_adjuster_type_2

        low_speed_adjuster = _parse_low_speed_adjuster(d.pop("low_speed_adjuster"))

        max_lift_m = d.pop("max_lift_m")

        momentum_coefficient = d.pop("momentum_coefficient")

        orifice_area_m2 = d.pop("orifice_area_m2")

        orifice_discharge_coefficient = d.pop("orifice_discharge_coefficient")

        topology = ValveCircuitTopology(d.pop("topology"))

        valve_discharge_coefficient = d.pop("valve_discharge_coefficient")

        bleed_laminar_flow_coefficient = d.pop("bleed_laminar_flow_coefficient", UNSET)

        orifice_laminar_flow_coefficient = d.pop("orifice_laminar_flow_coefficient", UNSET)

        preload_spread = d.pop("preload_spread", UNSET)

        def _parse_pressure_area_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pressure_area_m2 = _parse_pressure_area_m2(d.pop("pressure_area_m2", UNSET))

        def _parse_refill_check_valve(data: object) -> CheckValve | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                refill_check_valve_type_0 = CheckValve.from_dict(data)

                return refill_check_valve_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CheckValve | None | Unset, data)

        refill_check_valve = _parse_refill_check_valve(d.pop("refill_check_valve", UNSET))

        seat_land_length_m = d.pop("seat_land_length_m", UNSET)

        seat_leakage_gap_m = d.pop("seat_leakage_gap_m", UNSET)

        def _parse_shim_stack(data: object) -> None | ShimStack | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                shim_stack_type_0 = ShimStack.from_dict(data)

                return shim_stack_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ShimStack | Unset, data)

        shim_stack = _parse_shim_stack(d.pop("shim_stack", UNSET))

        def _parse_spring_stiffness_n_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        spring_stiffness_n_m = _parse_spring_stiffness_n_m(d.pop("spring_stiffness_n_m", UNSET))

        valve_damping_n_s_m = d.pop("valve_damping_n_s_m", UNSET)

        def _parse_valve_diameter_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        valve_diameter_m = _parse_valve_diameter_m(d.pop("valve_diameter_m", UNSET))

        _valve_kind = d.pop("valve_kind", UNSET)
        valve_kind: ValveCircuitValveKind | Unset
        if isinstance(_valve_kind, Unset):
            valve_kind = UNSET
        else:
            valve_kind = ValveCircuitValveKind(_valve_kind)

        valve_mass_kg = d.pop("valve_mass_kg", UNSET)

        valve_circuit = cls(
            bleed_discharge_coefficient=bleed_discharge_coefficient,
            flow_correction_alpha=flow_correction_alpha,
            high_speed_adjuster=high_speed_adjuster,
            low_speed_adjuster=low_speed_adjuster,
            max_lift_m=max_lift_m,
            momentum_coefficient=momentum_coefficient,
            orifice_area_m2=orifice_area_m2,
            orifice_discharge_coefficient=orifice_discharge_coefficient,
            topology=topology,
            valve_discharge_coefficient=valve_discharge_coefficient,
            bleed_laminar_flow_coefficient=bleed_laminar_flow_coefficient,
            orifice_laminar_flow_coefficient=orifice_laminar_flow_coefficient,
            preload_spread=preload_spread,
            pressure_area_m2=pressure_area_m2,
            refill_check_valve=refill_check_valve,
            seat_land_length_m=seat_land_length_m,
            seat_leakage_gap_m=seat_leakage_gap_m,
            shim_stack=shim_stack,
            spring_stiffness_n_m=spring_stiffness_n_m,
            valve_damping_n_s_m=valve_damping_n_s_m,
            valve_diameter_m=valve_diameter_m,
            valve_kind=valve_kind,
            valve_mass_kg=valve_mass_kg,
        )

        return valve_circuit
