from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SeriesRunIn")


@_attrs_define
class SeriesRunIn:
    """
    Attributes:
        dyno_file_id (str):
        segment (int | None | Unset): Segment of the file [-], from 0; omitted: each segment is a run.
    """

    dyno_file_id: str
    segment: int | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        dyno_file_id = self.dyno_file_id

        segment: int | None | Unset
        if isinstance(self.segment, Unset):
            segment = UNSET
        else:
            segment = self.segment

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "dyno_file_id": dyno_file_id,
            }
        )
        if segment is not UNSET:
            field_dict["segment"] = segment

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        dyno_file_id = d.pop("dyno_file_id")

        def _parse_segment(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        segment = _parse_segment(d.pop("segment", UNSET))

        series_run_in = cls(
            dyno_file_id=dyno_file_id,
            segment=segment,
        )

        return series_run_in
