from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SavedDamperRef")


@_attrs_define
class SavedDamperRef:
    """A damper the team saved, at a version (the latest when omitted).

    Attributes:
        id (str): Id of the saved damper.
        version (int | None | Unset): Saved damper version [-]; latest when omitted.
    """

    id: str
    version: int | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        id = self.id

        version: int | None | Unset
        if isinstance(self.version, Unset):
            version = UNSET
        else:
            version = self.version

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "id": id,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        id = d.pop("id")

        def _parse_version(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        version = _parse_version(d.pop("version", UNSET))

        saved_damper_ref = cls(
            id=id,
            version=version,
        )

        return saved_damper_ref
