from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.iso_8608_road import Iso8608Road
    from ..models.linear_damper_in import LinearDamperIn
    from ..models.model_damper_in import ModelDamperIn
    from ..models.points_damper_in import PointsDamperIn
    from ..models.quarter_car import QuarterCar
    from ..models.road_bump import RoadBump
    from ..models.road_step import RoadStep
    from ..models.simulation_options import SimulationOptions
    from ..models.sine_road import SineRoad
    from ..models.step_force import StepForce
    from ..models.unsprung_step_force import UnsprungStepForce


T = TypeVar("T", bound="VehicleSimulationCreate")


@_attrs_define
class VehicleSimulationCreate:
    """
    Attributes:
        car (QuarterCar): One corner of the vehicle (thesis figure 2.1) with a motion ratio between wheel and damper.

            The bounds hold every real corner, from a bicycle's (the thesis car) to a heavy truck's, and
            keep the integrator's work bounded: beyond them the wheel-hop mode runs away from the body mode
            (``MAX_TYRE_TO_WHEEL_RATE``, ``MAX_SPRUNG_TO_UNSPRUNG_MASS``, ``MAX_UNSPRUNG_TO_SPRUNG_MASS``)
            and the numbers leave any physical range.
        damper (LinearDamperIn | ModelDamperIn | PointsDamperIn):
        duration_s (float): Simulated time [s].
        excitation (Iso8608Road | RoadBump | RoadStep | SineRoad | StepForce | UnsprungStepForce):
        options (SimulationOptions | Unset): How to integrate and sample one quarter-car run.
    """

    car: QuarterCar
    damper: LinearDamperIn | ModelDamperIn | PointsDamperIn
    duration_s: float
    excitation: Iso8608Road | RoadBump | RoadStep | SineRoad | StepForce | UnsprungStepForce
    options: SimulationOptions | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.linear_damper_in import LinearDamperIn  # noqa: PLC0415
        from ..models.points_damper_in import PointsDamperIn  # noqa: PLC0415
        from ..models.road_bump import RoadBump  # noqa: PLC0415
        from ..models.road_step import RoadStep  # noqa: PLC0415
        from ..models.sine_road import SineRoad  # noqa: PLC0415
        from ..models.step_force import StepForce  # noqa: PLC0415
        from ..models.unsprung_step_force import UnsprungStepForce  # noqa: PLC0415

        car = self.car.to_dict()

        damper: dict[str, Any]
        if isinstance(self.damper, LinearDamperIn):
            damper = self.damper.to_dict()
        elif isinstance(self.damper, PointsDamperIn):
            damper = self.damper.to_dict()
        else:
            damper = self.damper.to_dict()

        duration_s = self.duration_s

        excitation: dict[str, Any]
        if isinstance(self.excitation, StepForce):
            excitation = self.excitation.to_dict()
        elif isinstance(self.excitation, UnsprungStepForce):
            excitation = self.excitation.to_dict()
        elif isinstance(self.excitation, RoadStep):
            excitation = self.excitation.to_dict()
        elif isinstance(self.excitation, RoadBump):
            excitation = self.excitation.to_dict()
        elif isinstance(self.excitation, SineRoad):
            excitation = self.excitation.to_dict()
        else:
            excitation = self.excitation.to_dict()

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "car": car,
                "damper": damper,
                "duration_s": duration_s,
                "excitation": excitation,
            }
        )
        if options is not UNSET:
            field_dict["options"] = options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.iso_8608_road import Iso8608Road  # noqa: PLC0415
        from ..models.linear_damper_in import LinearDamperIn  # noqa: PLC0415
        from ..models.model_damper_in import ModelDamperIn  # noqa: PLC0415
        from ..models.points_damper_in import PointsDamperIn  # noqa: PLC0415
        from ..models.quarter_car import QuarterCar  # noqa: PLC0415
        from ..models.road_bump import RoadBump  # noqa: PLC0415
        from ..models.road_step import RoadStep  # noqa: PLC0415
        from ..models.simulation_options import SimulationOptions  # noqa: PLC0415
        from ..models.sine_road import SineRoad  # noqa: PLC0415
        from ..models.step_force import StepForce  # noqa: PLC0415
        from ..models.unsprung_step_force import UnsprungStepForce  # noqa: PLC0415

        d = dict(src_dict)
        car = QuarterCar.from_dict(d.pop("car"))

        def _parse_damper(data: object) -> LinearDamperIn | ModelDamperIn | PointsDamperIn:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                damper_type_0 = LinearDamperIn.from_dict(data)

                return damper_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                damper_type_1 = PointsDamperIn.from_dict(data)

                return damper_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            damper_type_2 = ModelDamperIn.from_dict(data)

            return damper_type_2

        damper = _parse_damper(d.pop("damper"))

        duration_s = d.pop("duration_s")

        def _parse_excitation(
            data: object,
        ) -> Iso8608Road | RoadBump | RoadStep | SineRoad | StepForce | UnsprungStepForce:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_0 = StepForce.from_dict(data)

                return excitation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_1 = UnsprungStepForce.from_dict(data)

                return excitation_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_2 = RoadStep.from_dict(data)

                return excitation_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_3 = RoadBump.from_dict(data)

                return excitation_type_3
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                excitation_type_4 = SineRoad.from_dict(data)

                return excitation_type_4
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            excitation_type_5 = Iso8608Road.from_dict(data)

            return excitation_type_5

        excitation = _parse_excitation(d.pop("excitation"))

        _options = d.pop("options", UNSET)
        options: SimulationOptions | Unset
        if isinstance(_options, Unset):
            options = UNSET
        else:
            options = SimulationOptions.from_dict(_options)

        vehicle_simulation_create = cls(
            car=car,
            damper=damper,
            duration_s=duration_s,
            excitation=excitation,
            options=options,
        )

        return vehicle_simulation_create
