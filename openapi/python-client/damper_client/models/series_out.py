from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.series_run_out import SeriesRunOut


T = TypeVar("T", bound="SeriesOut")


@_attrs_define
class SeriesOut:
    """
    Attributes:
        correlations (list[str]): Ids of the series' correlations (`/v1/correlations/{id}`).
        created_at (datetime.datetime):
        id (str):
        name (str):
        runs (list[SeriesRunOut]):
        static_force_n (float): Median of the runs' static forces [N].
        warnings (list[str]):
    """

    correlations: list[str]
    created_at: datetime.datetime
    id: str
    name: str
    runs: list[SeriesRunOut]
    static_force_n: float
    warnings: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        correlations = self.correlations

        created_at = self.created_at.isoformat()

        id = self.id

        name = self.name

        runs = []
        for runs_item_data in self.runs:
            runs_item = runs_item_data.to_dict()
            runs.append(runs_item)

        static_force_n = self.static_force_n

        warnings = self.warnings

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "correlations": correlations,
                "created_at": created_at,
                "id": id,
                "name": name,
                "runs": runs,
                "static_force_n": static_force_n,
                "warnings": warnings,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.series_run_out import SeriesRunOut  # noqa: PLC0415

        d = dict(src_dict)
        correlations = cast(list[str], d.pop("correlations"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        id = d.pop("id")

        name = d.pop("name")

        runs = []
        _runs = d.pop("runs")
        for runs_item_data in _runs:
            runs_item = SeriesRunOut.from_dict(runs_item_data)

            runs.append(runs_item)

        static_force_n = d.pop("static_force_n")

        warnings = cast(list[str], d.pop("warnings"))

        series_out = cls(
            correlations=correlations,
            created_at=created_at,
            id=id,
            name=name,
            runs=runs,
            static_force_n=static_force_n,
            warnings=warnings,
        )

        series_out.additional_properties = d
        return series_out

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
