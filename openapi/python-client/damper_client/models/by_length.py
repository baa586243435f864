from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="ByLength")


@_attrs_define
class ByLength:
    """
    Attributes:
        length_m (float): Gas column length [m].
        volume_m3 (None | Unset):
    """

    length_m: float
    volume_m3: None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        length_m = self.length_m

        volume_m3 = self.volume_m3

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "length_m": length_m,
            }
        )
        if volume_m3 is not UNSET:
            field_dict["volume_m3"] = volume_m3

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length_m = d.pop("length_m")

        volume_m3 = d.pop("volume_m3", UNSET)

        by_length = cls(
            length_m=length_m,
            volume_m3=volume_m3,
        )

        by_length.additional_properties = d
        return by_length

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
