from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="TablePreloadAdjuster")


@_attrs_define
class TablePreloadAdjuster:
    """High-speed adjuster given as a table of (turns, preload) points, linearly interpolated.

    Attributes:
        kind (Literal['table']):  Default: 'table'.
        preloads_n (list[float]): Preload at each setting [N].
        turns (list[float]): Turn settings, increasing [-].
    """

    preloads_n: list[float]
    turns: list[float]
    kind: Literal["table"] = "table"

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        preloads_n = self.preloads_n

        turns = self.turns

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "preloads_n": preloads_n,
                "turns": turns,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["table"], d.pop("kind"))
        if kind != "table":
            raise ValueError(f"kind must match const 'table', got '{kind}'")

        preloads_n = cast(list[float], d.pop("preloads_n"))

        turns = cast(list[float], d.pop("turns"))

        table_preload_adjuster = cls(
            kind=kind,
            preloads_n=preloads_n,
            turns=turns,
        )

        return table_preload_adjuster
