from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="PresetRef")


@_attrs_define
class PresetRef:
    """A named preset (``GET /v1/presets``).

    Attributes:
        preset (str): Preset name, e.g. cane-creek-double-barrel.
    """

    preset: str

    def to_dict(self) -> dict[str, Any]:
        preset = self.preset

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "preset": preset,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        preset = d.pop("preset")

        preset_ref = cls(
            preset=preset,
        )

        return preset_ref
