from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="FittedParameterOut")


@_attrs_define
class FittedParameterOut:
    """
    Attributes:
        at_bound (bool): Whether the fit ended on a bound.
        fitted (float): Fitted value [the path's SI unit].
        initial (float): Value before the fit [the path's SI unit].
        lower (float): Lower bound [the path's SI unit].
        path (str): Dotted path of the fitted parameter.
        standard_error (float | None): Standard error of the fitted value [the path's SI unit].
        upper (float): Upper bound [the path's SI unit].
    """

    at_bound: bool
    fitted: float
    initial: float
    lower: float
    path: str
    standard_error: float | None
    upper: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        at_bound = self.at_bound

        fitted = self.fitted

        initial = self.initial

        lower = self.lower

        path = self.path

        standard_error: float | None
        standard_error = self.standard_error

        upper = self.upper

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "at_bound": at_bound,
                "fitted": fitted,
                "initial": initial,
                "lower": lower,
                "path": path,
                "standard_error": standard_error,
                "upper": upper,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        at_bound = d.pop("at_bound")

        fitted = d.pop("fitted")

        initial = d.pop("initial")

        lower = d.pop("lower")

        path = d.pop("path")

        def _parse_standard_error(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        standard_error = _parse_standard_error(d.pop("standard_error"))

        upper = d.pop("upper")

        fitted_parameter_out = cls(
            at_bound=at_bound,
            fitted=fitted,
            initial=initial,
            lower=lower,
            path=path,
            standard_error=standard_error,
            upper=upper,
        )

        fitted_parameter_out.additional_properties = d
        return fitted_parameter_out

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
