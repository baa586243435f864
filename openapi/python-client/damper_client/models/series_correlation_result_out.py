from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.point_error_metrics import PointErrorMetrics
    from ..models.series_correlation_provenance import SeriesCorrelationProvenance
    from ..models.series_correlation_result_out_by_direction import SeriesCorrelationResultOutByDirection
    from ..models.series_correlation_result_out_points import SeriesCorrelationResultOutPoints


T = TypeVar("T", bound="SeriesCorrelationResultOut")


@_attrs_define
class SeriesCorrelationResultOut:
    """A series' PVP points against the model's force at the same peak velocities.

    Attributes:
        by_direction (SeriesCorrelationResultOutByDirection):
        id (str):
        kind (Literal['points']):
        label (str):
        overall (PointErrorMetrics): Measured against model force at the points, per direction or overall.
        points (SeriesCorrelationResultOutPoints): Per direction (compression, rebound).
        provenance (SeriesCorrelationProvenance):
        series_warnings (list[str]): The series' own warnings (near speeds, odd static forces).
        static_force_n (float): Static force the points were taken net of (the series' median) [N].
    """

    by_direction: SeriesCorrelationResultOutByDirection
    id: str
    kind: Literal["points"]
    label: str
    overall: PointErrorMetrics
    points: SeriesCorrelationResultOutPoints
    provenance: SeriesCorrelationProvenance
    series_warnings: list[str]
    static_force_n: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        by_direction = self.by_direction.to_dict()

        id = self.id

        kind = self.kind

        label = self.label

        overall = self.overall.to_dict()

        points = self.points.to_dict()

        provenance = self.provenance.to_dict()

        series_warnings = self.series_warnings

        static_force_n = self.static_force_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "by_direction": by_direction,
                "id": id,
                "kind": kind,
                "label": label,
                "overall": overall,
                "points": points,
                "provenance": provenance,
                "series_warnings": series_warnings,
                "static_force_n": static_force_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.point_error_metrics import PointErrorMetrics  # noqa: PLC0415
        from ..models.series_correlation_provenance import SeriesCorrelationProvenance  # noqa: PLC0415
        from ..models.series_correlation_result_out_by_direction import SeriesCorrelationResultOutByDirection  # noqa: PLC0415
        from ..models.series_correlation_result_out_points import SeriesCorrelationResultOutPoints  # noqa: PLC0415

        d = dict(src_dict)
        by_direction = SeriesCorrelationResultOutByDirection.from_dict(d.pop("by_direction"))

        id = d.pop("id")

        kind = cast(Literal["points"], d.pop("kind"))
        if kind != "points":
            raise ValueError(f"kind must match const 'points', got '{kind}'")

        label = d.pop("label")

        overall = PointErrorMetrics.from_dict(d.pop("overall"))

        points = SeriesCorrelationResultOutPoints.from_dict(d.pop("points"))

        provenance = SeriesCorrelationProvenance.from_dict(d.pop("provenance"))

        series_warnings = cast(list[str], d.pop("series_warnings"))

        static_force_n = d.pop("static_force_n")

        series_correlation_result_out = cls(
            by_direction=by_direction,
            id=id,
            kind=kind,
            label=label,
            overall=overall,
            points=points,
            provenance=provenance,
            series_warnings=series_warnings,
            static_force_n=static_force_n,
        )

        series_correlation_result_out.additional_properties = d
        return series_correlation_result_out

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
