from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.target_point import TargetPoint


T = TypeVar("T", bound="Target")


@_attrs_define
class Target:
    """Points per direction: compression forces > 0, rebound forces < 0 (speeds are positive).

    Attributes:
        compression (list[TargetPoint] | Unset):
        rebound (list[TargetPoint] | Unset):
    """

    compression: list[TargetPoint] | Unset = UNSET
    rebound: list[TargetPoint] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        compression: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.compression, Unset):
            compression = []
            for compression_item_data in self.compression:
                compression_item = compression_item_data.to_dict()
                compression.append(compression_item)

        rebound: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.rebound, Unset):
            rebound = []
            for rebound_item_data in self.rebound:
                rebound_item = rebound_item_data.to_dict()
                rebound.append(rebound_item)

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if compression is not UNSET:
            field_dict["compression"] = compression
        if rebound is not UNSET:
            field_dict["rebound"] = rebound

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.target_point import TargetPoint  # noqa: PLC0415

        d = dict(src_dict)
        _compression = d.pop("compression", UNSET)
        compression: list[TargetPoint] | Unset = UNSET
        if _compression is not UNSET:
            compression = []
            for compression_item_data in _compression:
                compression_item = TargetPoint.from_dict(compression_item_data)

                compression.append(compression_item)

        _rebound = d.pop("rebound", UNSET)
        rebound: list[TargetPoint] | Unset = UNSET
        if _rebound is not UNSET:
            rebound = []
            for rebound_item_data in _rebound:
                rebound_item = TargetPoint.from_dict(rebound_item_data)

                rebound.append(rebound_item)

        target = cls(
            compression=compression,
            rebound=rebound,
        )

        return target
