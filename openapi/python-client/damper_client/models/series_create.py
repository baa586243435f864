from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.series_run_in import SeriesRunIn


T = TypeVar("T", bound="SeriesCreate")


@_attrs_define
class SeriesCreate:
    """
    Attributes:
        name (str):
        runs (list[SeriesRunIn]): Runs of the series; at least 2 and at most 100 once each file's segments are counted.
    """

    name: str
    runs: list[SeriesRunIn]

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        runs = []
        for runs_item_data in self.runs:
            runs_item = runs_item_data.to_dict()
            runs.append(runs_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "runs": runs,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.series_run_in import SeriesRunIn  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        runs = []
        _runs = d.pop("runs")
        for runs_item_data in _runs:
            runs_item = SeriesRunIn.from_dict(runs_item_data)

            runs.append(runs_item)

        series_create = cls(
            name=name,
            runs=runs,
        )

        return series_create
