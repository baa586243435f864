from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PointErrorMetrics")


@_attrs_define
class PointErrorMetrics:
    """Measured against model force at the points, per direction or overall.

    Attributes:
        bias_n (float | None): Mean error, measured - model [N].
        max_abs_error_percent (float | None): Largest |error| [% of |measured|].
        max_error_n (float | None): Largest absolute error [N].
        mean_abs_error_percent (float | None): Mean |error| [% of |measured|].
        n (int): Points compared [-].
        rmse_n (float | None): Root-mean-square error [N].
    """

    bias_n: float | None
    max_abs_error_percent: float | None
    max_error_n: float | None
    mean_abs_error_percent: float | None
    n: int
    rmse_n: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bias_n: float | None
        bias_n = self.bias_n

        max_abs_error_percent: float | None
        max_abs_error_percent = self.max_abs_error_percent

        max_error_n: float | None
        max_error_n = self.max_error_n

        mean_abs_error_percent: float | None
        mean_abs_error_percent = self.mean_abs_error_percent

        n = self.n

        rmse_n: float | None
        rmse_n = self.rmse_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bias_n": bias_n,
                "max_abs_error_percent": max_abs_error_percent,
                "max_error_n": max_error_n,
                "mean_abs_error_percent": mean_abs_error_percent,
                "n": n,
                "rmse_n": rmse_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_bias_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        bias_n = _parse_bias_n(d.pop("bias_n"))

        def _parse_max_abs_error_percent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_abs_error_percent = _parse_max_abs_error_percent(d.pop("max_abs_error_percent"))

        def _parse_max_error_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_error_n = _parse_max_error_n(d.pop("max_error_n"))

        def _parse_mean_abs_error_percent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mean_abs_error_percent = _parse_mean_abs_error_percent(d.pop("mean_abs_error_percent"))

        n = d.pop("n")

        def _parse_rmse_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        rmse_n = _parse_rmse_n(d.pop("rmse_n"))

        point_error_metrics = cls(
            bias_n=bias_n,
            max_abs_error_percent=max_abs_error_percent,
            max_error_n=max_error_n,
            mean_abs_error_percent=mean_abs_error_percent,
            n=n,
            rmse_n=rmse_n,
        )

        point_error_metrics.additional_properties = d
        return point_error_metrics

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
