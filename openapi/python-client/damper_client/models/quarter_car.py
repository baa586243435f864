from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="QuarterCar")


@_attrs_define
class QuarterCar:
    """One corner of the vehicle (thesis figure 2.1) with a motion ratio between wheel and damper.

    The bounds hold every real corner, from a bicycle's (the thesis car) to a heavy truck's, and
    keep the integrator's work bounded: beyond them the wheel-hop mode runs away from the body mode
    (``MAX_TYRE_TO_WHEEL_RATE``, ``MAX_SPRUNG_TO_UNSPRUNG_MASS``, ``MAX_UNSPRUNG_TO_SPRUNG_MASS``)
    and the numbers leave any physical range.

        Attributes:
            spring_stiffness_n_m (float): Suspension spring rate at the damper, k [N/m]; the wheel rate is k MR^2; 10 N/m to
                1e7 N/m.
            sprung_mass_kg (float): Sprung mass on this corner, m_s [kg]; 1 to 10,000 kg.
            tyre_stiffness_n_m (float): Tyre vertical stiffness, K_t [N/m]; 1e3 to 1e9 N/m (a very stiff tyre approximates a
                single-mass system).
            unsprung_mass_kg (float): Unsprung mass (wheel, tyre, upright, half the links), m_us [kg]; 0.1 to 2,000 kg.
            motion_ratio (float | Unset): Damper (and spring) travel per wheel travel, MR [-]; 1 = spring and damper at the
                wheel; 0.1 to 5. Default: 1.0.
            tyre_damping_n_s_m (float | Unset): Tyre damping, C_t [N s/m]; the thesis neglects it (0); at most 1e5 N s/m.
                Default: 0.0.
    """

    spring_stiffness_n_m: float
    sprung_mass_kg: float
    tyre_stiffness_n_m: float
    unsprung_mass_kg: float
    motion_ratio: float | Unset = 1.0
    tyre_damping_n_s_m: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        spring_stiffness_n_m = self.spring_stiffness_n_m

        sprung_mass_kg = self.sprung_mass_kg

        tyre_stiffness_n_m = self.tyre_stiffness_n_m

        unsprung_mass_kg = self.unsprung_mass_kg

        motion_ratio = self.motion_ratio

        tyre_damping_n_s_m = self.tyre_damping_n_s_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "spring_stiffness_n_m": spring_stiffness_n_m,
                "sprung_mass_kg": sprung_mass_kg,
                "tyre_stiffness_n_m": tyre_stiffness_n_m,
                "unsprung_mass_kg": unsprung_mass_kg,
            }
        )
        if motion_ratio is not UNSET:
            field_dict["motion_ratio"] = motion_ratio
        if tyre_damping_n_s_m is not UNSET:
            field_dict["tyre_damping_n_s_m"] = tyre_damping_n_s_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        spring_stiffness_n_m = d.pop("spring_stiffness_n_m")

        sprung_mass_kg = d.pop("sprung_mass_kg")

        tyre_stiffness_n_m = d.pop("tyre_stiffness_n_m")

        unsprung_mass_kg = d.pop("unsprung_mass_kg")

        motion_ratio = d.pop("motion_ratio", UNSET)

        tyre_damping_n_s_m = d.pop("tyre_damping_n_s_m", UNSET)

        quarter_car = cls(
            spring_stiffness_n_m=spring_stiffness_n_m,
            sprung_mass_kg=sprung_mass_kg,
            tyre_stiffness_n_m=tyre_stiffness_n_m,
            unsprung_mass_kg=unsprung_mass_kg,
            motion_ratio=motion_ratio,
            tyre_damping_n_s_m=tyre_damping_n_s_m,
        )

        return quarter_car
