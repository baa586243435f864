from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.correlation_provenance import CorrelationProvenance
    from ..models.point_error_metrics import PointErrorMetrics
    from ..models.table_correlation_result_out_by_direction import TableCorrelationResultOutByDirection
    from ..models.table_correlation_result_out_dropped_points_item import TableCorrelationResultOutDroppedPointsItem
    from ..models.table_correlation_result_out_points import TableCorrelationResultOutPoints


T = TypeVar("T", bound="TableCorrelationResultOut")


@_attrs_define
class TableCorrelationResultOut:
    """A force-velocity table's setting against the model's exact peak-velocity points (docs/dyno-tables.md).

    Attributes:
        amplitude_m (float): Amplitude of the model's sine tests [m].
        by_direction (TableCorrelationResultOutByDirection): compression, rebound.
        dropped_points (list[TableCorrelationResultOutDroppedPointsItem]): Points at zero speed, left out: direction,
            force_n [N].
        id (str):
        kind (Literal['table']):
        label (str):
        log_warnings (list[str]): The reader's warnings about the table.
        overall (PointErrorMetrics): Measured against model force at the points, per direction or overall.
        points (TableCorrelationResultOutPoints): Per direction (compression, rebound).
        provenance (CorrelationProvenance):
        static_force_n (float): Static force taken off the table's forces [N].
        static_force_note (str):
        table_setting (str): Label of the table's setting correlated.
    """

    amplitude_m: float
    by_direction: TableCorrelationResultOutByDirection
    dropped_points: list[TableCorrelationResultOutDroppedPointsItem]
    id: str
    kind: Literal["table"]
    label: str
    log_warnings: list[str]
    overall: PointErrorMetrics
    points: TableCorrelationResultOutPoints
    provenance: CorrelationProvenance
    static_force_n: float
    static_force_note: str
    table_setting: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        amplitude_m = self.amplitude_m

        by_direction = self.by_direction.to_dict()

        dropped_points = []
        for dropped_points_item_data in self.dropped_points:
            dropped_points_item = dropped_points_item_data.to_dict()
            dropped_points.append(dropped_points_item)

        id = self.id

        kind = self.kind

        label = self.label

        log_warnings = self.log_warnings

        overall = self.overall.to_dict()

        points = self.points.to_dict()

        provenance = self.provenance.to_dict()

        static_force_n = self.static_force_n

        static_force_note = self.static_force_note

        table_setting = self.table_setting

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "amplitude_m": amplitude_m,
                "by_direction": by_direction,
                "dropped_points": dropped_points,
                "id": id,
                "kind": kind,
                "label": label,
                "log_warnings": log_warnings,
                "overall": overall,
                "points": points,
                "provenance": provenance,
                "static_force_n": static_force_n,
                "static_force_note": static_force_note,
                "table_setting": table_setting,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.correlation_provenance import CorrelationProvenance  # noqa: PLC0415
        from ..models.point_error_metrics import PointErrorMetrics  # noqa: PLC0415
        from ..models.table_correlation_result_out_by_direction import TableCorrelationResultOutByDirection  # noqa: PLC0415
        from ..models.table_correlation_result_out_dropped_points_item import TableCorrelationResultOutDroppedPointsItem  # noqa: PLC0415
        from ..models.table_correlation_result_out_points import TableCorrelationResultOutPoints  # noqa: PLC0415

        d = dict(src_dict)
        amplitude_m = d.pop("amplitude_m")

        by_direction = TableCorrelationResultOutByDirection.from_dict(d.pop("by_direction"))

        dropped_points = []
        _dropped_points = d.pop("dropped_points")
        for dropped_points_item_data in _dropped_points:
            dropped_points_item = TableCorrelationResultOutDroppedPointsItem.from_dict(dropped_points_item_data)

            dropped_points.append(dropped_points_item)

        id = d.pop("id")

        kind = cast(Literal["table"], d.pop("kind"))
        if kind != "table":
            raise ValueError(f"kind must match const 'table', got '{kind}'")

        label = d.pop("label")

        log_warnings = cast(list[str], d.pop("log_warnings"))

        overall = PointErrorMetrics.from_dict(d.pop("overall"))

        points = TableCorrelationResultOutPoints.from_dict(d.pop("points"))

        provenance = CorrelationProvenance.from_dict(d.pop("provenance"))

        static_force_n = d.pop("static_force_n")

        static_force_note = d.pop("static_force_note")

        table_setting = d.pop("table_setting")

        table_correlation_result_out = cls(
            amplitude_m=amplitude_m,
            by_direction=by_direction,
            dropped_points=dropped_points,
            id=id,
            kind=kind,
            label=label,
            log_warnings=log_warnings,
            overall=overall,
            points=points,
            provenance=provenance,
            static_force_n=static_force_n,
            static_force_note=static_force_note,
            table_setting=table_setting,
        )

        table_correlation_result_out.additional_properties = d
        return table_correlation_result_out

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
