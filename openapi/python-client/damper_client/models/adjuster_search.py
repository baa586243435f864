from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="AdjusterSearch")


@_attrs_define
class AdjusterSearch:
    """Search every click of the low-speed adjusters and every ``turn_step`` of the high-speed ones.

    Attributes:
        turn_step (float | Unset): Step of the high-speed adjusters searched [turns]. Default: 1.0.
    """

    turn_step: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        turn_step = self.turn_step

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if turn_step is not UNSET:
            field_dict["turn_step"] = turn_step

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        turn_step = d.pop("turn_step", UNSET)

        adjuster_search = cls(
            turn_step=turn_step,
        )

        return adjuster_search
