from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dyno_file_out_kind import DynoFileOutKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.dyno_file_characterisation import DynoFileCharacterisation
    from ..models.dyno_file_out_detected import DynoFileOutDetected
    from ..models.dyno_file_out_metadata import DynoFileOutMetadata
    from ..models.parse_options import ParseOptions


T = TypeVar("T", bound="DynoFileOut")


@_attrs_define
class DynoFileOut:
    """
    Attributes:
        content_sha256 (str):
        created_at (datetime.datetime):
        detected (DynoFileOutDetected): What the parser detected (separator, units, columns, sign ...).
        filename (str):
        hints (ParseOptions): The parse options of a dyno file: ParseHints, whose descriptions the HTTP document
            completes
            with the units of the mapping fields (numbers there are column numbers, factors and offsets).
        id (str):
        kind (DynoFileOutKind):
        metadata (DynoFileOutMetadata): Key/value preamble of the file.
        samples (int): Data rows read [-].
        size_bytes (int): Size of the original file [bytes].
        characterisation (DynoFileCharacterisation | None | Unset): Segments, cycles, static force, friction ...
        interpretation_of (None | str | Unset): Id of the oldest interpretation of the same bytes when this one was read
            after it (re-read, or the same bytes uploaded with other options); null for the oldest.
    """

    content_sha256: str
    created_at: datetime.datetime
    detected: DynoFileOutDetected
    filename: str
    hints: ParseOptions
    id: str
    kind: DynoFileOutKind
    metadata: DynoFileOutMetadata
    samples: int
    size_bytes: int
    characterisation: DynoFileCharacterisation | None | Unset = UNSET
    interpretation_of: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.dyno_file_characterisation import DynoFileCharacterisation  # noqa: PLC0415

        content_sha256 = self.content_sha256

        created_at = self.created_at.isoformat()

        detected = self.detected.to_dict()

        filename = self.filename

        hints = self.hints.to_dict()

        id = self.id

        kind = self.kind.value

        metadata = self.metadata.to_dict()

        samples = self.samples

        size_bytes = self.size_bytes

        characterisation: dict[str, Any] | None | Unset
        if isinstance(self.characterisation, Unset):
            characterisation = UNSET
        elif isinstance(self.characterisation, DynoFileCharacterisation):
            characterisation = self.characterisation.to_dict()
        else:
            characterisation = self.characterisation

        interpretation_of: None | str | Unset
        if isinstance(self.interpretation_of, Unset):
            interpretation_of = UNSET
        else:
            interpretation_of = self.interpretation_of

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "content_sha256": content_sha256,
                "created_at": created_at,
                "detected": detected,
                "filename": filename,
                "hints": hints,
                "id": id,
                "kind": kind,
                "metadata": metadata,
                "samples": samples,
                "size_bytes": size_bytes,
            }
        )
        if characterisation is not UNSET:
            field_dict["characterisation"] = characterisation
        if interpretation_of is not UNSET:
            field_dict["interpretation_of"] = interpretation_of

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.dyno_file_characterisation import DynoFileCharacterisation  # noqa: PLC0415
        from ..models.dyno_file_out_detected import DynoFileOutDetected  # noqa: PLC0415
        from ..models.dyno_file_out_metadata import DynoFileOutMetadata  # noqa: PLC0415
        from ..models.parse_options import ParseOptions  # noqa: PLC0415

        d = dict(src_dict)
        content_sha256 = d.pop("content_sha256")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        detected = DynoFileOutDetected.from_dict(d.pop("detected"))

        filename = d.pop("filename")

        hints = ParseOptions.from_dict(d.pop("hints"))

        id = d.pop("id")

        kind = DynoFileOutKind(d.pop("kind"))

        metadata = DynoFileOutMetadata.from_dict(d.pop("metadata"))

        samples = d.pop("samples")

        size_bytes = d.pop("size_bytes")

        def _parse_characterisation(data: object) -> DynoFileCharacterisation | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                characterisation_type_0 = DynoFileCharacterisation.from_dict(data)

                return characterisation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoFileCharacterisation | None | Unset, data)

        characterisation = _parse_characterisation(d.pop("characterisation", UNSET))

        def _parse_interpretation_of(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        interpretation_of = _parse_interpretation_of(d.pop("interpretation_of", UNSET))

        dyno_file_out = cls(
            content_sha256=content_sha256,
            created_at=created_at,
            detected=detected,
            filename=filename,
            hints=hints,
            id=id,
            kind=kind,
            metadata=metadata,
            samples=samples,
            size_bytes=size_bytes,
            characterisation=characterisation,
            interpretation_of=interpretation_of,
        )

        dyno_file_out.additional_properties = d
        return dyno_file_out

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
