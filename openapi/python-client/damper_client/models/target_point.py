from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TargetPoint")


@_attrs_define
class TargetPoint:
    """
    Attributes:
        force_n (float): Wanted force at that speed, static force removed [N].
        velocity_m_s (float): Damper speed [m/s].
        weight (float | Unset): Relative weight of the point [-]. Default: 1.0.
    """

    force_n: float
    velocity_m_s: float
    weight: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        force_n = self.force_n

        velocity_m_s = self.velocity_m_s

        weight = self.weight

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "force_n": force_n,
                "velocity_m_s": velocity_m_s,
            }
        )
        if weight is not UNSET:
            field_dict["weight"] = weight

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force_n = d.pop("force_n")

        velocity_m_s = d.pop("velocity_m_s")

        weight = d.pop("weight", UNSET)

        target_point = cls(
            force_n=force_n,
            velocity_m_s=velocity_m_s,
            weight=weight,
        )

        return target_point
