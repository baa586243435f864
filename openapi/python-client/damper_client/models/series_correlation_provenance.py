from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.series_correlation_provenance_runs_item import SeriesCorrelationProvenanceRunsItem
    from ..models.series_correlation_provenance_settings import SeriesCorrelationProvenanceSettings


T = TypeVar("T", bound="SeriesCorrelationProvenance")


@_attrs_define
class SeriesCorrelationProvenance:
    """
    Attributes:
        correlation_id (str):
        created_at (None | str): ISO 8601.
        damper_id (str): Saved damper id, preset name, or `inline`.
        damper_name (None | str):
        damper_version (int | None): Damper version used [-].
        finished_at (None | str): ISO 8601.
        model_version (str):
        runs (list[SeriesCorrelationProvenanceRunsItem]): The runs: file id, name, SHA-256 and segment.
        settings (SeriesCorrelationProvenanceSettings): Adjuster settings of the model run.
        team_id (str):
        test_series_id (str):
        test_series_name (str):
    """

    correlation_id: str
    created_at: None | str
    damper_id: str
    damper_name: None | str
    damper_version: int | None
    finished_at: None | str
    model_version: str
    runs: list[SeriesCorrelationProvenanceRunsItem]
    settings: SeriesCorrelationProvenanceSettings
    team_id: str
    test_series_id: str
    test_series_name: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        correlation_id = self.correlation_id

        created_at: None | str
        created_at = self.created_at

        damper_id = self.damper_id

        damper_name: None | str
        damper_name = self.damper_name

        damper_version: int | None
        damper_version = self.damper_version

        finished_at: None | str
        finished_at = self.finished_at

        model_version = self.model_version

        runs = []
        for runs_item_data in self.runs:
            runs_item = runs_item_data.to_dict()
            runs.append(runs_item)

        settings = self.settings.to_dict()

        team_id = self.team_id

        test_series_id = self.test_series_id

        test_series_name = self.test_series_name

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "correlation_id": correlation_id,
                "created_at": created_at,
                "damper_id": damper_id,
                "damper_name": damper_name,
                "damper_version": damper_version,
                "finished_at": finished_at,
                "model_version": model_version,
                "runs": runs,
                "settings": settings,
                "team_id": team_id,
                "test_series_id": test_series_id,
                "test_series_name": test_series_name,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.series_correlation_provenance_runs_item import SeriesCorrelationProvenanceRunsItem  # noqa: PLC0415
        from ..models.series_correlation_provenance_settings import SeriesCorrelationProvenanceSettings  # noqa: PLC0415

        d = dict(src_dict)
        correlation_id = d.pop("correlation_id")

        def _parse_created_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        created_at = _parse_created_at(d.pop("created_at"))

        damper_id = d.pop("damper_id")

        def _parse_damper_name(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        damper_name = _parse_damper_name(d.pop("damper_name"))

        def _parse_damper_version(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        damper_version = _parse_damper_version(d.pop("damper_version"))

        def _parse_finished_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        model_version = d.pop("model_version")

        runs = []
        _runs = d.pop("runs")
        for runs_item_data in _runs:
            runs_item = SeriesCorrelationProvenanceRunsItem.from_dict(runs_item_data)

            runs.append(runs_item)

        settings = SeriesCorrelationProvenanceSettings.from_dict(d.pop("settings"))

        team_id = d.pop("team_id")

        test_series_id = d.pop("test_series_id")

        test_series_name = d.pop("test_series_name")

        series_correlation_provenance = cls(
            correlation_id=correlation_id,
            created_at=created_at,
            damper_id=damper_id,
            damper_name=damper_name,
            damper_version=damper_version,
            finished_at=finished_at,
            model_version=model_version,
            runs=runs,
            settings=settings,
            team_id=team_id,
            test_series_id=test_series_id,
            test_series_name=test_series_name,
        )

        series_correlation_provenance.additional_properties = d
        return series_correlation_provenance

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
