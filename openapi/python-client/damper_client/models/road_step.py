from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="RoadStep")


@_attrs_define
class RoadStep:
    """A step in the road of ``height_m``; ideal (rise_time_s = 0) or a half-cosine ramp over rise_time_s.

    Attributes:
        height_m (float): Step height, positive up [m]; |h| <= 1 m.
        kind (Literal['road_step']):  Default: 'road_step'.
        at_s (float | Unset): Time the tyre reaches the step [s]; 0 to 120 s. Default: 0.0.
        rise_time_s (float | Unset): Duration of a half-cosine ramp [s]; 0 = ideal step (a C_t impulse if the tyre is
            damped), else 1e-4 to 120 s. Default: 0.0.
    """

    height_m: float
    kind: Literal["road_step"] = "road_step"
    at_s: float | Unset = 0.0
    rise_time_s: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        height_m = self.height_m

        kind = self.kind

        at_s = self.at_s

        rise_time_s = self.rise_time_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "height_m": height_m,
                "kind": kind,
            }
        )
        if at_s is not UNSET:
            field_dict["at_s"] = at_s
        if rise_time_s is not UNSET:
            field_dict["rise_time_s"] = rise_time_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        height_m = d.pop("height_m")

        kind = cast(Literal["road_step"], d.pop("kind"))
        if kind != "road_step":
            raise ValueError(f"kind must match const 'road_step', got '{kind}'")

        at_s = d.pop("at_s", UNSET)

        rise_time_s = d.pop("rise_time_s", UNSET)

        road_step = cls(
            height_m=height_m,
            kind=kind,
            at_s=at_s,
            rise_time_s=rise_time_s,
        )

        return road_step
