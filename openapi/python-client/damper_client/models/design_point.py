from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DesignPoint")


@_attrs_define
class DesignPoint:
    """
    Attributes:
        error_n (float | None): Model - target [N].
        model_force_n (float | None): The candidate's force [N].
        target_force_n (float): Wanted force [N].
        velocity_m_s (float): Peak velocity of the target point [m/s].
    """

    error_n: float | None
    model_force_n: float | None
    target_force_n: float
    velocity_m_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        error_n: float | None
        error_n = self.error_n

        model_force_n: float | None
        model_force_n = self.model_force_n

        target_force_n = self.target_force_n

        velocity_m_s = self.velocity_m_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "error_n": error_n,
                "model_force_n": model_force_n,
                "target_force_n": target_force_n,
                "velocity_m_s": velocity_m_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_error_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        error_n = _parse_error_n(d.pop("error_n"))

        def _parse_model_force_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        model_force_n = _parse_model_force_n(d.pop("model_force_n"))

        target_force_n = d.pop("target_force_n")

        velocity_m_s = d.pop("velocity_m_s")

        design_point = cls(
            error_n=error_n,
            model_force_n=model_force_n,
            target_force_n=target_force_n,
            velocity_m_s=velocity_m_s,
        )

        design_point.additional_properties = d
        return design_point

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
