from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Bounds")


@_attrs_define
class Bounds:
    """
    Attributes:
        lower (float): Lower bound, in the parameter's own SI unit [as the path names].
        upper (float): Upper bound, in the parameter's own SI unit [as the path names].
    """

    lower: float
    upper: float

    def to_dict(self) -> dict[str, Any]:
        lower = self.lower

        upper = self.upper

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "lower": lower,
                "upper": upper,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        lower = d.pop("lower")

        upper = d.pop("upper")

        bounds = cls(
            lower=lower,
            upper=upper,
        )

        return bounds
