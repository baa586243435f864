from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ErrorMetrics")


@_attrs_define
class ErrorMetrics:
    """Measured against model force (thesis eqs 5.7, 5.8).

    Attributes:
        bias_n (float): Mean error, measured - model [N].
        mae_n (float): Mean absolute error [N].
        max_error_n (float): Largest absolute error [N].
        n (int): Samples compared [-].
        r2 (float | None): Coefficient of determination [-]; null for a constant measured force.
        rmse_n (float): Root-mean-square error [N].
        s_w2_n2 (float): Variance of the error s_w^2 (eq 5.8) [N^2].
        ssw_n2 (float): Sum of squared errors, SSW (eq 5.7 squared) [N^2].
    """

    bias_n: float
    mae_n: float
    max_error_n: float
    n: int
    r2: float | None
    rmse_n: float
    s_w2_n2: float
    ssw_n2: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bias_n = self.bias_n

        mae_n = self.mae_n

        max_error_n = self.max_error_n

        n = self.n

        r2: float | None
        r2 = self.r2

        rmse_n = self.rmse_n

        s_w2_n2 = self.s_w2_n2

        ssw_n2 = self.ssw_n2

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bias_n": bias_n,
                "mae_n": mae_n,
                "max_error_n": max_error_n,
                "n": n,
                "r2": r2,
                "rmse_n": rmse_n,
                "s_w2_n2": s_w2_n2,
                "ssw_n2": ssw_n2,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        bias_n = d.pop("bias_n")

        mae_n = d.pop("mae_n")

        max_error_n = d.pop("max_error_n")

        n = d.pop("n")

        def _parse_r2(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        r2 = _parse_r2(d.pop("r2"))

        rmse_n = d.pop("rmse_n")

        s_w2_n2 = d.pop("s_w2_n2")

        ssw_n2 = d.pop("ssw_n2")

        error_metrics = cls(
            bias_n=bias_n,
            mae_n=mae_n,
            max_error_n=max_error_n,
            n=n,
            r2=r2,
            rmse_n=rmse_n,
            s_w2_n2=s_w2_n2,
            ssw_n2=ssw_n2,
        )

        error_metrics.additional_properties = d
        return error_metrics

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
