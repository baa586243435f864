from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Effects")


@_attrs_define
class Effects:
    """Which passage effects of section 4.4 are included (twin tube only).

    Attributes:
        inertia (bool | Unset): Fluid inertia in the external passage (eqs 4.38-4.39). Default: True.
        viscous (bool | Unset): Viscous pressure drop in the external passage (eq 4.44/4.45). Default: True.
    """

    inertia: bool | Unset = True
    viscous: bool | Unset = True

    def to_dict(self) -> dict[str, Any]:
        inertia = self.inertia

        viscous = self.viscous

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if inertia is not UNSET:
            field_dict["inertia"] = inertia
        if viscous is not UNSET:
            field_dict["viscous"] = viscous

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        inertia = d.pop("inertia", UNSET)

        viscous = d.pop("viscous", UNSET)

        effects = cls(
            inertia=inertia,
            viscous=viscous,
        )

        return effects
