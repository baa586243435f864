from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.road_bump_shape import RoadBumpShape
from ..types import UNSET, Unset

T = TypeVar("T", bound="RoadBump")


@_attrs_define
class RoadBump:
    """A bump of ``height_m`` and ``length_m`` driven over at ``speed_m_s``.

    ``half_sine``: z = h sin(pi s / L) (slope jumps at both ends); ``cosine``: z = h (1 - cos(2 pi s / L)) / 2
    (smooth), s = distance travelled over the bump [m].

        Attributes:
            height_m (float): Bump height, positive up (negative = pothole) [m]; |h| <= 1 m.
            kind (Literal['road_bump']):  Default: 'road_bump'.
            length_m (float): Bump length along the road [m]; 0.01 to 1000 m.
            speed_m_s (float): Vehicle speed [m/s]; 0.1 to 150 m/s.
            at_s (float | Unset): Time the tyre reaches the bump [s]; 0 to 120 s. Default: 0.0.
            shape (RoadBumpShape | Unset): Bump shape. Default: RoadBumpShape.HALF_SINE.
    """

    height_m: float
    length_m: float
    speed_m_s: float
    kind: Literal["road_bump"] = "road_bump"
    at_s: float | Unset = 0.0
    shape: RoadBumpShape | Unset = RoadBumpShape.HALF_SINE

    def to_dict(self) -> dict[str, Any]:
        height_m = self.height_m

        kind = self.kind

        length_m = self.length_m

        speed_m_s = self.speed_m_s

        at_s = self.at_s

        shape: str | Unset = UNSET
        if not isinstance(self.shape, Unset):
            shape = self.shape.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "height_m": height_m,
                "kind": kind,
                "length_m": length_m,
                "speed_m_s": speed_m_s,
            }
        )
        if at_s is not UNSET:
            field_dict["at_s"] = at_s
        if shape is not UNSET:
            field_dict["shape"] = shape

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        height_m = d.pop("height_m")

        kind = cast(Literal["road_bump"], d.pop("kind"))
        if kind != "road_bump":
            raise ValueError(f"kind must match const 'road_bump', got '{kind}'")

        length_m = d.pop("length_m")

        speed_m_s = d.pop("speed_m_s")

        at_s = d.pop("at_s", UNSET)

        _shape = d.pop("shape", UNSET)
        shape: RoadBumpShape | Unset
        if isinstance(_shape, Unset):
            shape = UNSET
        else:
            shape = RoadBumpShape(_shape)

        road_bump = cls(
            height_m=height_m,
            kind=kind,
            length_m=length_m,
            speed_m_s=speed_m_s,
            at_s=at_s,
            shape=shape,
        )

        return road_bump
