from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dyno_interpretation_summary_kind import DynoInterpretationSummaryKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.parse_options import ParseOptions


T = TypeVar("T", bound="DynoInterpretationSummary")


@_attrs_define
class DynoInterpretationSummary:
    """
    Attributes:
        created_at (datetime.datetime):
        filename (str):
        hints (ParseOptions): The parse options of a dyno file: ParseHints, whose descriptions the HTTP document
            completes
            with the units of the mapping fields (numbers there are column numbers, factors and offsets).
        id (str):
        kind (DynoInterpretationSummaryKind):
        samples (int): Data rows read [-].
        interpretation_of (None | str | Unset): Id of the oldest interpretation; null for it.
    """

    created_at: datetime.datetime
    filename: str
    hints: ParseOptions
    id: str
    kind: DynoInterpretationSummaryKind
    samples: int
    interpretation_of: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        created_at = self.created_at.isoformat()

        filename = self.filename

        hints = self.hints.to_dict()

        id = self.id

        kind = self.kind.value

        samples = self.samples

        interpretation_of: None | str | Unset
        if isinstance(self.interpretation_of, Unset):
            interpretation_of = UNSET
        else:
            interpretation_of = self.interpretation_of

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created_at": created_at,
                "filename": filename,
                "hints": hints,
                "id": id,
                "kind": kind,
                "samples": samples,
            }
        )
        if interpretation_of is not UNSET:
            field_dict["interpretation_of"] = interpretation_of

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.parse_options import ParseOptions  # noqa: PLC0415

        d = dict(src_dict)
        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        filename = d.pop("filename")

        hints = ParseOptions.from_dict(d.pop("hints"))

        id = d.pop("id")

        kind = DynoInterpretationSummaryKind(d.pop("kind"))

        samples = d.pop("samples")

        def _parse_interpretation_of(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        interpretation_of = _parse_interpretation_of(d.pop("interpretation_of", UNSET))

        dyno_interpretation_summary = cls(
            created_at=created_at,
            filename=filename,
            hints=hints,
            id=id,
            kind=kind,
            samples=samples,
            interpretation_of=interpretation_of,
        )

        dyno_interpretation_summary.additional_properties = d
        return dyno_interpretation_summary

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
