from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.valve_circuit_topology import ValveCircuitTopology
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.click_table_preload_adjuster import ClickTablePreloadAdjuster
    from ..models.needle_bleed_adjuster import NeedleBleedAdjuster
    from ..models.table_bleed_adjuster import TableBleedAdjuster
    from ..models.table_preload_adjuster import TablePreloadAdjuster
    from ..models.thread_preload_adjuster import ThreadPreloadAdjuster


T = TypeVar("T", bound="ValveCircuit")


@_attrs_define
class ValveCircuit:
    """One direction's valving (thesis sections 4.2.3-4.2.5, eqs 4.13-4.22).

    ``series`` (eq 4.15, Cane Creek): orifice first, then valve and bleed side by side.
    ``parallel`` (eq 4.14): bleed beside the orifice-then-valve branch.

        Attributes:
            bleed_discharge_coefficient (float): C_Db of the bleed orifice [-] (eq 4.13).
            flow_correction_alpha (float): Area flow correction alpha [-] (eq 4.16).
            high_speed_adjuster (ClickTablePreloadAdjuster | TablePreloadAdjuster | ThreadPreloadAdjuster): Turns -> preload
                F_p.
            low_speed_adjuster (NeedleBleedAdjuster | TableBleedAdjuster): Clicks -> bleed area A_b.
            max_lift_m (float): Valve travel to its stop y_max [m].
            momentum_coefficient (float): C_f of the jet momentum force [-] (eq 4.21).
            orifice_area_m2 (float): Valve orifice area A_o [m^2] (eq 4.14).
            orifice_discharge_coefficient (float): C_Do of the valve orifice [-].
            pressure_area_m2 (float): Area A_v the valve pressure acts on [m^2] (eq 4.18).
            spring_stiffness_n_m (float): Valve spring rate k [N/m].
            topology (ValveCircuitTopology): Bleed/valve layout.
            valve_diameter_m (float): Valve diameter D_v [m] (eq 4.16).
            valve_discharge_coefficient (float): C_Dv of the valve curtain [-] (eq 4.17).
            bleed_laminar_flow_coefficient (float | Unset): delta_b of the bleed [-]: C_d -> delta_b sqrt(Re) at low
                Reynolds number (Merritt 1967, sharp-edged orifice 0.2); large values tend to the constant C_Db. Default: 0.2.
            orifice_laminar_flow_coefficient (float | Unset): delta_o of the valve orifice [-]: C_d -> delta_o sqrt(Re) at
                low Reynolds number (Merritt 1967, sharp-edged orifice 0.2); large values tend to the constant C_Do. Default:
                0.2.
            seat_land_length_m (float | Unset): Radial length L of the seat land the leak crosses [m]. Default: 0.001.
            seat_leakage_gap_m (float | Unset): Mean height h of the gap between the closed valve and its seat [m] (a flat
                or imperfect seat; laminar leak G = pi D_v h^3 / (12 mu L)). Default: 0.000155.
    """

    bleed_discharge_coefficient: float
    flow_correction_alpha: float
    high_speed_adjuster: ClickTablePreloadAdjuster | TablePreloadAdjuster | ThreadPreloadAdjuster
    low_speed_adjuster: NeedleBleedAdjuster | TableBleedAdjuster
    max_lift_m: float
    momentum_coefficient: float
    orifice_area_m2: float
    orifice_discharge_coefficient: float
    pressure_area_m2: float
    spring_stiffness_n_m: float
    topology: ValveCircuitTopology
    valve_diameter_m: float
    valve_discharge_coefficient: float
    bleed_laminar_flow_coefficient: float | Unset = 0.2
    orifice_laminar_flow_coefficient: float | Unset = 0.2
    seat_land_length_m: float | Unset = 0.001
    seat_leakage_gap_m: float | Unset = 0.000155

    def to_dict(self) -> dict[str, Any]:
        from ..models.needle_bleed_adjuster import NeedleBleedAdjuster  # noqa: PLC0415
        from ..models.table_preload_adjuster import TablePreloadAdjuster  # noqa: PLC0415
        from ..models.thread_preload_adjuster import ThreadPreloadAdjuster  # noqa: PLC0415

        bleed_discharge_coefficient = self.bleed_discharge_coefficient

        flow_correction_alpha = self.flow_correction_alpha

        high_speed_adjuster: dict[str, Any]
        if isinstance(self.high_speed_adjuster, ThreadPreloadAdjuster):
            high_speed_adjuster = self.high_speed_adjuster.to_dict()
        elif isinstance(self.high_speed_adjuster, TablePreloadAdjuster):
            high_speed_adjuster = self.high_speed_adjuster.to_dict()
        else:
            high_speed_adjuster = self.high_speed_adjuster.to_dict()

        low_speed_adjuster: dict[str, Any]
        if isinstance(self.low_speed_adjuster, NeedleBleedAdjuster):
            low_speed_adjuster = self.low_speed_adjuster.to_dict()
        else:
            low_speed_adjuster = self.low_speed_adjuster.to_dict()

        max_lift_m = self.max_lift_m

        momentum_coefficient = self.momentum_coefficient

        orifice_area_m2 = self.orifice_area_m2

        orifice_discharge_coefficient = self.orifice_discharge_coefficient

        pressure_area_m2 = self.pressure_area_m2

        spring_stiffness_n_m = self.spring_stiffness_n_m

        topology = self.topology.value

        valve_diameter_m = self.valve_diameter_m

        valve_discharge_coefficient = self.valve_discharge_coefficient

        bleed_laminar_flow_coefficient = self.bleed_laminar_flow_coefficient

        orifice_laminar_flow_coefficient = self.orifice_laminar_flow_coefficient

        seat_land_length_m = self.seat_land_length_m

        seat_leakage_gap_m = self.seat_leakage_gap_m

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
                "pressure_area_m2": pressure_area_m2,
                "spring_stiffness_n_m": spring_stiffness_n_m,
                "topology": topology,
                "valve_diameter_m": valve_diameter_m,
                "valve_discharge_coefficient": valve_discharge_coefficient,
            }
        )
        if bleed_laminar_flow_coefficient is not UNSET:
            field_dict["bleed_laminar_flow_coefficient"] = bleed_laminar_flow_coefficient
        if orifice_laminar_flow_coefficient is not UNSET:
            field_dict["orifice_laminar_flow_coefficient"] = orifice_laminar_flow_coefficient
        if seat_land_length_m is not UNSET:
            field_dict["seat_land_length_m"] = seat_land_length_m
        if seat_leakage_gap_m is not UNSET:
            field_dict["seat_leakage_gap_m"] = seat_leakage_gap_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.click_table_preload_adjuster import ClickTablePreloadAdjuster  # noqa: PLC0415
        from ..models.needle_bleed_adjuster import NeedleBleedAdjuster  # noqa: PLC0415
        from ..models.table_bleed_adjuster import TableBleedAdjuster  # noqa: PLC0415
        from ..models.table_preload_adjuster import TablePreloadAdjuster  # noqa: PLC0415
        from ..models.thread_preload_adjuster import ThreadPreloadAdjuster  # noqa: PLC0415

        d = dict(src_dict)
        bleed_discharge_coefficient = d.pop("bleed_discharge_coefficient")

        flow_correction_alpha = d.pop("flow_correction_alpha")

        def _parse_high_speed_adjuster(
            data: object,
        ) -> ClickTablePreloadAdjuster | TablePreloadAdjuster | ThreadPreloadAdjuster:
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
            if not isinstance(data, dict):
                raise TypeError()
            high_speed_adjuster_type_2 = ClickTablePreloadAdjuster.from_dict(data)

            return high_speed_adjuster_type_2

        high_speed_adjuster = _parse_high_speed_adjuster(d.pop("high_speed_adjuster"))

        def _parse_low_speed_adjuster(data: object) -> NeedleBleedAdjuster | TableBleedAdjuster:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                low_speed_adjuster_type_0 = NeedleBleedAdjuster.from_dict(data)

                return low_speed_adjuster_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            low_speed_adjuster_type_1 = TableBleedAdjuster.from_dict(data)

            return low_speed_adjuster_type_1

        low_speed_adjuster = _parse_low_speed_adjuster(d.pop("low_speed_adjuster"))

        max_lift_m = d.pop("max_lift_m")

        momentum_coefficient = d.pop("momentum_coefficient")

        orifice_area_m2 = d.pop("orifice_area_m2")

        orifice_discharge_coefficient = d.pop("orifice_discharge_coefficient")

        pressure_area_m2 = d.pop("pressure_area_m2")

        spring_stiffness_n_m = d.pop("spring_stiffness_n_m")

        topology = ValveCircuitTopology(d.pop("topology"))

        valve_diameter_m = d.pop("valve_diameter_m")

        valve_discharge_coefficient = d.pop("valve_discharge_coefficient")

        bleed_laminar_flow_coefficient = d.pop("bleed_laminar_flow_coefficient", UNSET)

        orifice_laminar_flow_coefficient = d.pop("orifice_laminar_flow_coefficient", UNSET)

        seat_land_length_m = d.pop("seat_land_length_m", UNSET)

        seat_leakage_gap_m = d.pop("seat_leakage_gap_m", UNSET)

        valve_circuit = cls(
            bleed_discharge_coefficient=bleed_discharge_coefficient,
            flow_correction_alpha=flow_correction_alpha,
            high_speed_adjuster=high_speed_adjuster,
            low_speed_adjuster=low_speed_adjuster,
            max_lift_m=max_lift_m,
            momentum_coefficient=momentum_coefficient,
            orifice_area_m2=orifice_area_m2,
            orifice_discharge_coefficient=orifice_discharge_coefficient,
            pressure_area_m2=pressure_area_m2,
            spring_stiffness_n_m=spring_stiffness_n_m,
            topology=topology,
            valve_diameter_m=valve_diameter_m,
            valve_discharge_coefficient=valve_discharge_coefficient,
            bleed_laminar_flow_coefficient=bleed_laminar_flow_coefficient,
            orifice_laminar_flow_coefficient=orifice_laminar_flow_coefficient,
            seat_land_length_m=seat_land_length_m,
            seat_leakage_gap_m=seat_leakage_gap_m,
        )

        return valve_circuit
