from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.correlation_provenance import CorrelationProvenance
    from ..models.correlation_result_out_by_band import CorrelationResultOutByBand
    from ..models.correlation_result_out_model_summary import CorrelationResultOutModelSummary
    from ..models.correlation_result_out_series import CorrelationResultOutSeries
    from ..models.error_metrics import ErrorMetrics


T = TypeVar("T", bound="CorrelationResultOut")


@_attrs_define
class CorrelationResultOut:
    """Metrics overall, per direction and per velocity band, and the series behind the figures.

    Attributes:
        by_band (CorrelationResultOutByBand): Per direction (compression, rebound) and band (`.below_knee`, `.knee`,
            `.above_knee`).
        id (str):
        knee_velocity_compression_m_s (float | None): Valve crack speed, compression [m/s].
        knee_velocity_rebound_m_s (float | None): Valve crack speed, rebound [m/s].
        model_summary (CorrelationResultOutModelSummary): Summary of the model's run on the measured motion: name ->
            figure (in the SI unit each key's suffix names: _n [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none);
            `warnings` lists notes in words.
        overall (ErrorMetrics | None):
        provenance (CorrelationProvenance):
        series (CorrelationResultOutSeries): t_s, x_m, v_m_s, measured_force_n, model_force_n, error_n, decimated alike
            (in the SI unit each key's suffix names: _n [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none).
    """

    by_band: CorrelationResultOutByBand
    id: str
    knee_velocity_compression_m_s: float | None
    knee_velocity_rebound_m_s: float | None
    model_summary: CorrelationResultOutModelSummary
    overall: ErrorMetrics | None
    provenance: CorrelationProvenance
    series: CorrelationResultOutSeries
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.error_metrics import ErrorMetrics  # noqa: PLC0415

        by_band = self.by_band.to_dict()

        id = self.id

        knee_velocity_compression_m_s: float | None
        knee_velocity_compression_m_s = self.knee_velocity_compression_m_s

        knee_velocity_rebound_m_s: float | None
        knee_velocity_rebound_m_s = self.knee_velocity_rebound_m_s

        model_summary = self.model_summary.to_dict()

        overall: dict[str, Any] | None
        if isinstance(self.overall, ErrorMetrics):
            overall = self.overall.to_dict()
        else:
            overall = self.overall

        provenance = self.provenance.to_dict()

        series = self.series.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "by_band": by_band,
                "id": id,
                "knee_velocity_compression_m_s": knee_velocity_compression_m_s,
                "knee_velocity_rebound_m_s": knee_velocity_rebound_m_s,
                "model_summary": model_summary,
                "overall": overall,
                "provenance": provenance,
                "series": series,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.correlation_provenance import CorrelationProvenance  # noqa: PLC0415
        from ..models.correlation_result_out_by_band import CorrelationResultOutByBand  # noqa: PLC0415
        from ..models.correlation_result_out_model_summary import CorrelationResultOutModelSummary  # noqa: PLC0415
        from ..models.correlation_result_out_series import CorrelationResultOutSeries  # noqa: PLC0415
        from ..models.error_metrics import ErrorMetrics  # noqa: PLC0415

        d = dict(src_dict)
        by_band = CorrelationResultOutByBand.from_dict(d.pop("by_band"))

        id = d.pop("id")

        def _parse_knee_velocity_compression_m_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        knee_velocity_compression_m_s = _parse_knee_velocity_compression_m_s(d.pop("knee_velocity_compression_m_s"))

        def _parse_knee_velocity_rebound_m_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        knee_velocity_rebound_m_s = _parse_knee_velocity_rebound_m_s(d.pop("knee_velocity_rebound_m_s"))

        model_summary = CorrelationResultOutModelSummary.from_dict(d.pop("model_summary"))

        def _parse_overall(data: object) -> ErrorMetrics | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                overall_type_0 = ErrorMetrics.from_dict(data)

                return overall_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ErrorMetrics | None, data)

        overall = _parse_overall(d.pop("overall"))

        provenance = CorrelationProvenance.from_dict(d.pop("provenance"))

        series = CorrelationResultOutSeries.from_dict(d.pop("series"))

        correlation_result_out = cls(
            by_band=by_band,
            id=id,
            knee_velocity_compression_m_s=knee_velocity_compression_m_s,
            knee_velocity_rebound_m_s=knee_velocity_rebound_m_s,
            model_summary=model_summary,
            overall=overall,
            provenance=provenance,
            series=series,
        )

        correlation_result_out.additional_properties = d
        return correlation_result_out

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
