from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.correlation_summary_kind import CorrelationSummaryKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="CorrelationSummary")


@_attrs_define
class CorrelationSummary:
    """
    Attributes:
        created_at (datetime.datetime):
        damper_id (None | str):
        dyno_file_id (None | str):
        id (str):
        kind (CorrelationSummaryKind): A dyno file's correlation, or a test series' (then dyno_file_id is null).
        preset (None | str):
        status (str):
        damper_version (int | None | Unset): Damper version used [-].
        rmse_n (float | None | Unset): Overall RMSE of force [N].
        test_series_id (None | str | Unset): The test series correlated (series correlations only).
    """

    created_at: datetime.datetime
    damper_id: None | str
    dyno_file_id: None | str
    id: str
    kind: CorrelationSummaryKind
    preset: None | str
    status: str
    damper_version: int | None | Unset = UNSET
    rmse_n: float | None | Unset = UNSET
    test_series_id: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        created_at = self.created_at.isoformat()

        damper_id: None | str
        damper_id = self.damper_id

        dyno_file_id: None | str
        dyno_file_id = self.dyno_file_id

        id = self.id

        kind = self.kind.value

        preset: None | str
        preset = self.preset

        status = self.status

        damper_version: int | None | Unset
        if isinstance(self.damper_version, Unset):
            damper_version = UNSET
        else:
            damper_version = self.damper_version

        rmse_n: float | None | Unset
        if isinstance(self.rmse_n, Unset):
            rmse_n = UNSET
        else:
            rmse_n = self.rmse_n

        test_series_id: None | str | Unset
        if isinstance(self.test_series_id, Unset):
            test_series_id = UNSET
        else:
            test_series_id = self.test_series_id

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created_at": created_at,
                "damper_id": damper_id,
                "dyno_file_id": dyno_file_id,
                "id": id,
                "kind": kind,
                "preset": preset,
                "status": status,
            }
        )
        if damper_version is not UNSET:
            field_dict["damper_version"] = damper_version
        if rmse_n is not UNSET:
            field_dict["rmse_n"] = rmse_n
        if test_series_id is not UNSET:
            field_dict["test_series_id"] = test_series_id

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        def _parse_damper_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        damper_id = _parse_damper_id(d.pop("damper_id"))

        def _parse_dyno_file_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        dyno_file_id = _parse_dyno_file_id(d.pop("dyno_file_id"))

        id = d.pop("id")

        kind = CorrelationSummaryKind(d.pop("kind"))

        def _parse_preset(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        preset = _parse_preset(d.pop("preset"))

        status = d.pop("status")

        def _parse_damper_version(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        damper_version = _parse_damper_version(d.pop("damper_version", UNSET))

        def _parse_rmse_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rmse_n = _parse_rmse_n(d.pop("rmse_n", UNSET))

        def _parse_test_series_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        test_series_id = _parse_test_series_id(d.pop("test_series_id", UNSET))

        correlation_summary = cls(
            created_at=created_at,
            damper_id=damper_id,
            dyno_file_id=dyno_file_id,
            id=id,
            kind=kind,
            preset=preset,
            status=status,
            damper_version=damper_version,
            rmse_n=rmse_n,
            test_series_id=test_series_id,
        )

        correlation_summary.additional_properties = d
        return correlation_summary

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
