from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.click_table_preload_adjuster_counts_from import ClickTablePreloadAdjusterCountsFrom
from ..types import UNSET, Unset

T = TypeVar("T", bound="ClickTablePreloadAdjuster")


@_attrs_define
class ClickTablePreloadAdjuster:
    """High-speed adjuster given as measured preloads per click (or per marked turn): preloads_n[i]
    is the valve preload at the maker's position i, fractional positions linearly interpolated.

    With ``counts_from`` ``soft`` position 0 is the least preload and the preloads never fall with
    the index; with ``stiff`` it is the most and they never rise: either way the preload grows
    toward stiff, and a table that does not is refused naming the index.

        Attributes:
            kind (Literal['click_table']):  Default: 'click_table'.
            preloads_n (list[float]): Valve preload at each position from the maker's 0 [N], never falling toward stiff.
            counts_from (ClickTablePreloadAdjusterCountsFrom | Unset): Which end the maker's position 0 is: 'soft' (least
                preload) or 'stiff' (most). Default: ClickTablePreloadAdjusterCountsFrom.SOFT.
    """

    preloads_n: list[float]
    kind: Literal["click_table"] = "click_table"
    counts_from: ClickTablePreloadAdjusterCountsFrom | Unset = ClickTablePreloadAdjusterCountsFrom.SOFT

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        preloads_n = self.preloads_n

        counts_from: str | Unset = UNSET
        if not isinstance(self.counts_from, Unset):
            counts_from = self.counts_from.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "preloads_n": preloads_n,
            }
        )
        if counts_from is not UNSET:
            field_dict["counts_from"] = counts_from

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["click_table"], d.pop("kind"))
        if kind != "click_table":
            raise ValueError(f"kind must match const 'click_table', got '{kind}'")

        preloads_n = cast(list[float], d.pop("preloads_n"))

        _counts_from = d.pop("counts_from", UNSET)
        counts_from: ClickTablePreloadAdjusterCountsFrom | Unset
        if isinstance(_counts_from, Unset):
            counts_from = UNSET
        else:
            counts_from = ClickTablePreloadAdjusterCountsFrom(_counts_from)

        click_table_preload_adjuster = cls(
            kind=kind,
            preloads_n=preloads_n,
            counts_from=counts_from,
        )

        return click_table_preload_adjuster
