from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="TableBleedAdjuster")


@_attrs_define
class TableBleedAdjuster:
    """Low-speed adjuster given as a measured table: areas_m2[i] is the bleed area at click i.

    Attributes:
        areas_m2 (list[float]): Bleed area per click from 0 [m^2], never falling with clicks.
        kind (Literal['table']):  Default: 'table'.
    """

    areas_m2: list[float]
    kind: Literal["table"] = "table"

    def to_dict(self) -> dict[str, Any]:
        areas_m2 = self.areas_m2

        kind = self.kind

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "areas_m2": areas_m2,
                "kind": kind,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        areas_m2 = cast(list[float], d.pop("areas_m2"))

        kind = cast(Literal["table"], d.pop("kind"))
        if kind != "table":
            raise ValueError(f"kind must match const 'table', got '{kind}'")

        table_bleed_adjuster = cls(
            areas_m2=areas_m2,
            kind=kind,
        )

        return table_bleed_adjuster
