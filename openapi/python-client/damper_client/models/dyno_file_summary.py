from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DynoFileSummary")


@_attrs_define
class DynoFileSummary:
    """
    Attributes:
        content_sha256 (str):
        created_at (datetime.datetime):
        filename (str):
        id (str):
        size_bytes (int): Size of the original file [bytes].
    """

    content_sha256: str
    created_at: datetime.datetime
    filename: str
    id: str
    size_bytes: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        content_sha256 = self.content_sha256

        created_at = self.created_at.isoformat()

        filename = self.filename

        id = self.id

        size_bytes = self.size_bytes

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "content_sha256": content_sha256,
                "created_at": created_at,
                "filename": filename,
                "id": id,
                "size_bytes": size_bytes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        content_sha256 = d.pop("content_sha256")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        filename = d.pop("filename")

        id = d.pop("id")

        size_bytes = d.pop("size_bytes")

        dyno_file_summary = cls(
            content_sha256=content_sha256,
            created_at=created_at,
            filename=filename,
            id=id,
            size_bytes=size_bytes,
        )

        dyno_file_summary.additional_properties = d
        return dyno_file_summary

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
