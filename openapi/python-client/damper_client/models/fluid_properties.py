from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="FluidProperties")


@_attrs_define
class FluidProperties:
    """Damper oil at the test temperature.

    Attributes:
        density_kg_m3 (float): Fluid density [kg/m^3].
        dynamic_viscosity_pa_s (float): Dynamic viscosity [Pa s].
        vapour_pressure_pa_abs (float): Vapour pressure, absolute [Pa]; a node below it is flagged as cavitating.
    """

    density_kg_m3: float
    dynamic_viscosity_pa_s: float
    vapour_pressure_pa_abs: float

    def to_dict(self) -> dict[str, Any]:
        density_kg_m3 = self.density_kg_m3

        dynamic_viscosity_pa_s = self.dynamic_viscosity_pa_s

        vapour_pressure_pa_abs = self.vapour_pressure_pa_abs

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "density_kg_m3": density_kg_m3,
                "dynamic_viscosity_pa_s": dynamic_viscosity_pa_s,
                "vapour_pressure_pa_abs": vapour_pressure_pa_abs,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        density_kg_m3 = d.pop("density_kg_m3")

        dynamic_viscosity_pa_s = d.pop("dynamic_viscosity_pa_s")

        vapour_pressure_pa_abs = d.pop("vapour_pressure_pa_abs")

        fluid_properties = cls(
            density_kg_m3=density_kg_m3,
            dynamic_viscosity_pa_s=dynamic_viscosity_pa_s,
            vapour_pressure_pa_abs=vapour_pressure_pa_abs,
        )

        return fluid_properties
