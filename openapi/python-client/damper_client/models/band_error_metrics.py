from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="BandErrorMetrics")


@_attrs_define
class BandErrorMetrics:
    """Measured against model force in one velocity band of the log (error = measured - model).

    Attributes:
        bias_n (float): Mean error, measured - model [N].
        bias_pct (float | None): Bias in % of the band's mean measured |force| [%].
        lower_m_s (float): Lower edge of the band's speed |v| [m/s].
        max_error_n (float): Largest absolute error [N].
        max_error_pct (float | None): Largest |error| in % of the band's mean measured |force| [%].
        max_error_pct_of_peak (float | None): Largest |error| in % of the direction's peak measured |force| [%].
        mean_abs_measured_n (float): Mean measured |force| in the band [N].
        n (int): Samples in the band [-].
        rmse_n (float): Root-mean-square error [N].
        rmse_pct (float | None): RMSE in % of the band's mean measured |force| [%].
        rmse_pct_of_peak (float | None): RMSE in % of the direction's peak measured |force| [%].
        upper_m_s (float): Upper edge of the band's speed |v| [m/s].
    """

    bias_n: float
    bias_pct: float | None
    lower_m_s: float
    max_error_n: float
    max_error_pct: float | None
    max_error_pct_of_peak: float | None
    mean_abs_measured_n: float
    n: int
    rmse_n: float
    rmse_pct: float | None
    rmse_pct_of_peak: float | None
    upper_m_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bias_n = self.bias_n

        bias_pct: float | None
        bias_pct = self.bias_pct

        lower_m_s = self.lower_m_s

        max_error_n = self.max_error_n

        max_error_pct: float | None
        max_error_pct = self.max_error_pct

        max_error_pct_of_peak: float | None
        max_error_pct_of_peak = self.max_error_pct_of_peak

        mean_abs_measured_n = self.mean_abs_measured_n

        n = self.n

        rmse_n = self.rmse_n

        rmse_pct: float | None
        rmse_pct = self.rmse_pct

        rmse_pct_of_peak: float | None
        rmse_pct_of_peak = self.rmse_pct_of_peak

        upper_m_s = self.upper_m_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bias_n": bias_n,
                "bias_pct": bias_pct,
                "lower_m_s": lower_m_s,
                "max_error_n": max_error_n,
                "max_error_pct": max_error_pct,
                "max_error_pct_of_peak": max_error_pct_of_peak,
                "mean_abs_measured_n": mean_abs_measured_n,
                "n": n,
                "rmse_n": rmse_n,
                "rmse_pct": rmse_pct,
                "rmse_pct_of_peak": rmse_pct_of_peak,
                "upper_m_s": upper_m_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        bias_n = d.pop("bias_n")

        def _parse_bias_pct(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        bias_pct = _parse_bias_pct(d.pop("bias_pct"))

        lower_m_s = d.pop("lower_m_s")

        max_error_n = d.pop("max_error_n")

        def _parse_max_error_pct(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_error_pct = _parse_max_error_pct(d.pop("max_error_pct"))

        def _parse_max_error_pct_of_peak(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_error_pct_of_peak = _parse_max_error_pct_of_peak(d.pop("max_error_pct_of_peak"))

        mean_abs_measured_n = d.pop("mean_abs_measured_n")

        n = d.pop("n")

        rmse_n = d.pop("rmse_n")

        def _parse_rmse_pct(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        rmse_pct = _parse_rmse_pct(d.pop("rmse_pct"))

        def _parse_rmse_pct_of_peak(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        rmse_pct_of_peak = _parse_rmse_pct_of_peak(d.pop("rmse_pct_of_peak"))

        upper_m_s = d.pop("upper_m_s")

        band_error_metrics = cls(
            bias_n=bias_n,
            bias_pct=bias_pct,
            lower_m_s=lower_m_s,
            max_error_n=max_error_n,
            max_error_pct=max_error_pct,
            max_error_pct_of_peak=max_error_pct_of_peak,
            mean_abs_measured_n=mean_abs_measured_n,
            n=n,
            rmse_n=rmse_n,
            rmse_pct=rmse_pct,
            rmse_pct_of_peak=rmse_pct_of_peak,
            upper_m_s=upper_m_s,
        )

        band_error_metrics.additional_properties = d
        return band_error_metrics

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
