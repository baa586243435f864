from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.effects_friction import EffectsFriction
from ..types import UNSET, Unset

T = TypeVar("T", bound="Effects")


@_attrs_define
class Effects:
    """Which effects are included: passage effects of section 4.4 (twin tube only), friction law of eq 4.3.

    Attributes:
        friction (EffectsFriction | Unset): Friction law of eq 4.3: 'coulomb' (the thesis; steps by F_fc + F_fr at a
            reversal) or 'smooth' (tanh through zero velocity with an optional Stribeck peak; the damper's
            friction_velocity_m_s, friction_breakaway_ratio and friction_stribeck_velocity_m_s; docs/physics.md 12.6).
            Default: EffectsFriction.COULOMB.
        inertia (bool | Unset): Fluid inertia in the external passage (eqs 4.38-4.39). Default: True.
        viscous (bool | Unset): Viscous pressure drop in the external passage (eq 4.44/4.45). Default: True.
    """

    friction: EffectsFriction | Unset = EffectsFriction.COULOMB
    inertia: bool | Unset = True
    viscous: bool | Unset = True

    def to_dict(self) -> dict[str, Any]:
        friction: str | Unset = UNSET
        if not isinstance(self.friction, Unset):
            friction = self.friction.value

        inertia = self.inertia

        viscous = self.viscous

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if friction is not UNSET:
            field_dict["friction"] = friction
        if inertia is not UNSET:
            field_dict["inertia"] = inertia
        if viscous is not UNSET:
            field_dict["viscous"] = viscous

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        _friction = d.pop("friction", UNSET)
        friction: EffectsFriction | Unset
        if isinstance(_friction, Unset):
            friction = UNSET
        else:
            friction = EffectsFriction(_friction)

        inertia = d.pop("inertia", UNSET)

        viscous = d.pop("viscous", UNSET)

        effects = cls(
            friction=friction,
            inertia=inertia,
            viscous=viscous,
        )

        return effects
