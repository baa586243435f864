from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.table_preload_adjuster_counts_from import TablePreloadAdjusterCountsFrom
from ..types import UNSET, Unset

T = TypeVar("T", bound="TablePreloadAdjuster")


@_attrs_define
class TablePreloadAdjuster:
    """High-speed adjuster given as a table of (turns, preload) points, linearly interpolated.

    The points are at the maker's turns; with ``counts_from`` ``stiff`` turn 0 is the stiff end.

        Attributes:
            kind (Literal['table']):  Default: 'table'.
            preloads_n (list[float]): Preload at each setting [N].
            turns (list[float]): Turn settings, increasing [-].
            counts_from (TablePreloadAdjusterCountsFrom | Unset): Which end the maker's turn 0 is: 'soft' (least preload) or
                'stiff' (most). Default: TablePreloadAdjusterCountsFrom.SOFT.
    """

    preloads_n: list[float]
    turns: list[float]
    kind: Literal["table"] = "table"
    counts_from: TablePreloadAdjusterCountsFrom | Unset = TablePreloadAdjusterCountsFrom.SOFT

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        preloads_n = self.preloads_n

        turns = self.turns

        counts_from: str | Unset = UNSET
        if not isinstance(self.counts_from, Unset):
            counts_from = self.counts_from.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "preloads_n": preloads_n,
                "turns": turns,
            }
        )
        if counts_from is not UNSET:
            field_dict["counts_from"] = counts_from

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["table"], d.pop("kind"))
        if kind != "table":
            raise ValueError(f"kind must match const 'table', got '{kind}'")

        preloads_n = cast(list[float], d.pop("preloads_n"))

        turns = cast(list[float], d.pop("turns"))

        _counts_from = d.pop("counts_from", UNSET)
        counts_from: TablePreloadAdjusterCountsFrom | Unset
        if isinstance(_counts_from, Unset):
            counts_from = UNSET
        else:
            counts_from = TablePreloadAdjusterCountsFrom(_counts_from)

        table_preload_adjuster = cls(
            kind=kind,
            preloads_n=preloads_n,
            turns=turns,
            counts_from=counts_from,
        )

        return table_preload_adjuster
