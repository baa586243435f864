from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.iso_8608_road_road_class import Iso8608RoadRoadClass
from ..types import UNSET, Unset

T = TypeVar("T", bound="Iso8608Road")


@_attrs_define
class Iso8608Road:
    """A random road of an ISO 8608 class driven at ``speed_m_s`` (sum of sinusoids, see ``iso8608``).

    The road is z(v t); its velocity is v dz/dx, differentiated analytically. The run starts at rest on
    the road at z = 0, so the first second or so is a start-up transient (see SimulationOptions.metrics_start_s).

        Attributes:
            kind (Literal['iso8608_road']):  Default: 'iso8608_road'.
            road_class (Iso8608RoadRoadClass): ISO 8608 class A (best) .. H (worst).
            speed_m_s (float): Vehicle speed [m/s]; 0.1 to 150 m/s.
            components (int | Unset): Number of sinusoids (equal bins) [-]. Default: 1000.
            max_spatial_frequency_cycles_m (float | Unset): Highest spatial frequency of the band [cycles/m]; at most 100 (1
                cm). Default: 2.83.
            min_spatial_frequency_cycles_m (float | Unset): Lowest spatial frequency of the band [cycles/m] (ISO 8608 range
                0.011 .. 2.83); 1e-3 to 100. Default: 0.011.
            seed (int | Unset): Seed of the random phases (numpy default_rng) [-]. Default: 0.
            waviness (float | Unset): Exponent w of G_d(n) = G_d(n0) (n/n0)^-w [-]; ISO 8608 takes 2; 1 to 4. Default: 2.0.
    """

    road_class: Iso8608RoadRoadClass
    speed_m_s: float
    kind: Literal["iso8608_road"] = "iso8608_road"
    components: int | Unset = 1000
    max_spatial_frequency_cycles_m: float | Unset = 2.83
    min_spatial_frequency_cycles_m: float | Unset = 0.011
    seed: int | Unset = 0
    waviness: float | Unset = 2.0

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        road_class = self.road_class.value

        speed_m_s = self.speed_m_s

        components = self.components

        max_spatial_frequency_cycles_m = self.max_spatial_frequency_cycles_m

        min_spatial_frequency_cycles_m = self.min_spatial_frequency_cycles_m

        seed = self.seed

        waviness = self.waviness

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "road_class": road_class,
                "speed_m_s": speed_m_s,
            }
        )
        if components is not UNSET:
            field_dict["components"] = components
        if max_spatial_frequency_cycles_m is not UNSET:
            field_dict["max_spatial_frequency_cycles_m"] = max_spatial_frequency_cycles_m
        if min_spatial_frequency_cycles_m is not UNSET:
            field_dict["min_spatial_frequency_cycles_m"] = min_spatial_frequency_cycles_m
        if seed is not UNSET:
            field_dict["seed"] = seed
        if waviness is not UNSET:
            field_dict["waviness"] = waviness

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["iso8608_road"], d.pop("kind"))
        if kind != "iso8608_road":
            raise ValueError(f"kind must match const 'iso8608_road', got '{kind}'")

        road_class = Iso8608RoadRoadClass(d.pop("road_class"))

        speed_m_s = d.pop("speed_m_s")

        components = d.pop("components", UNSET)

        max_spatial_frequency_cycles_m = d.pop("max_spatial_frequency_cycles_m", UNSET)

        min_spatial_frequency_cycles_m = d.pop("min_spatial_frequency_cycles_m", UNSET)

        seed = d.pop("seed", UNSET)

        waviness = d.pop("waviness", UNSET)

        iso_8608_road = cls(
            kind=kind,
            road_class=road_class,
            speed_m_s=speed_m_s,
            components=components,
            max_spatial_frequency_cycles_m=max_spatial_frequency_cycles_m,
            min_spatial_frequency_cycles_m=min_spatial_frequency_cycles_m,
            seed=seed,
            waviness=waviness,
        )

        return iso_8608_road
