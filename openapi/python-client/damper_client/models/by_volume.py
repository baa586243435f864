from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="ByVolume")


@_attrs_define
class ByVolume:
    """
    Attributes:
        volume_m3 (float): Gas volume [m^3].
        length_m (None | Unset):
    """

    volume_m3: float
    length_m: None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        volume_m3 = self.volume_m3

        length_m = self.length_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "volume_m3": volume_m3,
            }
        )
        if length_m is not UNSET:
            field_dict["length_m"] = length_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        volume_m3 = d.pop("volume_m3")

        length_m = d.pop("length_m", UNSET)

        by_volume = cls(
            volume_m3=volume_m3,
            length_m=length_m,
        )

        by_volume.additional_properties = d
        return by_volume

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
