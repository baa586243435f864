from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="PointsDamperIn")


@_attrs_define
class PointsDamperIn:
    """A measured or wanted characteristic: forces at damper speeds per direction (rebound negative).

    Attributes:
        compression_forces_n (list[float]): Forces [N], >= 0; at most 1e6 N.
        kind (Literal['points']):  Default: 'points'.
        rebound_forces_n (list[float]): Forces [N], <= 0; at least -1e6 N.
        velocities_m_s (list[float]): Damper speeds [m/s]; 1e-4 to 20 m/s.
    """

    compression_forces_n: list[float]
    rebound_forces_n: list[float]
    velocities_m_s: list[float]
    kind: Literal["points"] = "points"

    def to_dict(self) -> dict[str, Any]:
        compression_forces_n = self.compression_forces_n

        kind = self.kind

        rebound_forces_n = self.rebound_forces_n

        velocities_m_s = self.velocities_m_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "compression_forces_n": compression_forces_n,
                "kind": kind,
                "rebound_forces_n": rebound_forces_n,
                "velocities_m_s": velocities_m_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        compression_forces_n = cast(list[float], d.pop("compression_forces_n"))

        kind = cast(Literal["points"], d.pop("kind"))
        if kind != "points":
            raise ValueError(f"kind must match const 'points', got '{kind}'")

        rebound_forces_n = cast(list[float], d.pop("rebound_forces_n"))

        velocities_m_s = cast(list[float], d.pop("velocities_m_s"))

        points_damper_in = cls(
            compression_forces_n=compression_forces_n,
            kind=kind,
            rebound_forces_n=rebound_forces_n,
            velocities_m_s=velocities_m_s,
        )

        return points_damper_in
