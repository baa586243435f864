from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.vehicle_result_out_damper import VehicleResultOutDamper
    from ..models.vehicle_result_out_integration import VehicleResultOutIntegration
    from ..models.vehicle_result_out_metrics import VehicleResultOutMetrics
    from ..models.vehicle_result_out_series import VehicleResultOutSeries


T = TypeVar("T", bound="VehicleResultOut")


@_attrs_define
class VehicleResultOut:
    """Time series and metrics of a quarter-car run.

    Attributes:
        damper (VehicleResultOutDamper): The damper characteristic the car used.
        integration (VehicleResultOutIntegration): What the integrator did: method, tolerances, steps [-].
        job_id (str):
        metrics (VehicleResultOutMetrics): Figures of merit (thesis section 2.1) (in the SI unit each key's suffix
            names: _n [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none).
        series (VehicleResultOutSeries): name -> one value per output time (in the SI unit each key's suffix names: _n
            [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none).
    """

    damper: VehicleResultOutDamper
    integration: VehicleResultOutIntegration
    job_id: str
    metrics: VehicleResultOutMetrics
    series: VehicleResultOutSeries
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        damper = self.damper.to_dict()

        integration = self.integration.to_dict()

        job_id = self.job_id

        metrics = self.metrics.to_dict()

        series = self.series.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "damper": damper,
                "integration": integration,
                "job_id": job_id,
                "metrics": metrics,
                "series": series,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.vehicle_result_out_damper import VehicleResultOutDamper  # noqa: PLC0415
        from ..models.vehicle_result_out_integration import VehicleResultOutIntegration  # noqa: PLC0415
        from ..models.vehicle_result_out_metrics import VehicleResultOutMetrics  # noqa: PLC0415
        from ..models.vehicle_result_out_series import VehicleResultOutSeries  # noqa: PLC0415

        d = dict(src_dict)
        damper = VehicleResultOutDamper.from_dict(d.pop("damper"))

        integration = VehicleResultOutIntegration.from_dict(d.pop("integration"))

        job_id = d.pop("job_id")

        metrics = VehicleResultOutMetrics.from_dict(d.pop("metrics"))

        series = VehicleResultOutSeries.from_dict(d.pop("series"))

        vehicle_result_out = cls(
            damper=damper,
            integration=integration,
            job_id=job_id,
            metrics=metrics,
            series=series,
        )

        vehicle_result_out.additional_properties = d
        return vehicle_result_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
