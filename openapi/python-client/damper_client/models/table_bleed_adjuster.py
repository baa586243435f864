from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.table_bleed_adjuster_counts_from import TableBleedAdjusterCountsFrom
from ..types import UNSET, Unset

T = TypeVar("T", bound="TableBleedAdjuster")


@_attrs_define
class TableBleedAdjuster:
    """Low-speed adjuster given as a measured table: areas_m2[i] is the bleed area at the maker's click i.

    With ``counts_from`` ``closed`` click 0 is full stiff and the areas never fall with clicks; with
    ``open`` click 0 is full soft and they never rise: either way the bleed opens toward soft.

        Attributes:
            areas_m2 (list[float]): Bleed area per click from the maker's click 0 [m^2], never falling toward full soft.
            kind (Literal['table']):  Default: 'table'.
            counts_from (TableBleedAdjusterCountsFrom | Unset): Which end the maker's click 0 is: 'closed' (full stiff) or
                'open' (full soft). Default: TableBleedAdjusterCountsFrom.CLOSED.
    """

    areas_m2: list[float]
    kind: Literal["table"] = "table"
    counts_from: TableBleedAdjusterCountsFrom | Unset = TableBleedAdjusterCountsFrom.CLOSED

    def to_dict(self) -> dict[str, Any]:
        areas_m2 = self.areas_m2

        kind = self.kind

        counts_from: str | Unset = UNSET
        if not isinstance(self.counts_from, Unset):
            counts_from = self.counts_from.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "areas_m2": areas_m2,
                "kind": kind,
            }
        )
        if counts_from is not UNSET:
            field_dict["counts_from"] = counts_from

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        areas_m2 = cast(list[float], d.pop("areas_m2"))

        kind = cast(Literal["table"], d.pop("kind"))
        if kind != "table":
            raise ValueError(f"kind must match const 'table', got '{kind}'")

        _counts_from = d.pop("counts_from", UNSET)
        counts_from: TableBleedAdjusterCountsFrom | Unset
        if isinstance(_counts_from, Unset):
            counts_from = UNSET
        else:
            counts_from = TableBleedAdjusterCountsFrom(_counts_from)

        table_bleed_adjuster = cls(
            areas_m2=areas_m2,
            kind=kind,
            counts_from=counts_from,
        )

        return table_bleed_adjuster
