from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.simulation_options_method import SimulationOptionsMethod
from ..types import UNSET, Unset

T = TypeVar("T", bound="SimulationOptions")


@_attrs_define
class SimulationOptions:
    """How to integrate and sample one quarter-car run.

    Attributes:
        atol (float | Unset): Absolute tolerance on every state [m and m/s]; 1e-15 to 1. Default: 1e-12.
        max_step_s (float | None | Unset): Largest integrator step [s]; default a tenth of the input's time scale (none
            for steps).
        method (SimulationOptionsMethod | Unset): solve_ivp method. Default: SimulationOptionsMethod.LSODA.
        metrics_start_s (float | Unset): RMS, peak and time-above-knee metrics use t >= this [s] (skip a start-up
            transient). Default: 0.0.
        output_step_s (float | None | Unset): Output sample spacing [s]; default min(1 ms, wheel-hop period / 20, input
            time scale / 20).
        rtol (float | Unset): Relative tolerance [-]; 1e-12 to 1e-2. Default: 1e-08.
        settling_band (float | Unset): Settling band, fraction of the step [-]. Default: 0.05.
    """

    atol: float | Unset = 1e-12
    max_step_s: float | None | Unset = UNSET
    method: SimulationOptionsMethod | Unset = SimulationOptionsMethod.LSODA
    metrics_start_s: float | Unset = 0.0
    output_step_s: float | None | Unset = UNSET
    rtol: float | Unset = 1e-08
    settling_band: float | Unset = 0.05

    def to_dict(self) -> dict[str, Any]:
        atol = self.atol

        max_step_s: float | None | Unset
        if isinstance(self.max_step_s, Unset):
            max_step_s = UNSET
        else:
            max_step_s = self.max_step_s

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        metrics_start_s = self.metrics_start_s

        output_step_s: float | None | Unset
        if isinstance(self.output_step_s, Unset):
            output_step_s = UNSET
        else:
            output_step_s = self.output_step_s

        rtol = self.rtol

        settling_band = self.settling_band

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if atol is not UNSET:
            field_dict["atol"] = atol
        if max_step_s is not UNSET:
            field_dict["max_step_s"] = max_step_s
        if method is not UNSET:
            field_dict["method"] = method
        if metrics_start_s is not UNSET:
            field_dict["metrics_start_s"] = metrics_start_s
        if output_step_s is not UNSET:
            field_dict["output_step_s"] = output_step_s
        if rtol is not UNSET:
            field_dict["rtol"] = rtol
        if settling_band is not UNSET:
            field_dict["settling_band"] = settling_band

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        atol = d.pop("atol", UNSET)

        def _parse_max_step_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_step_s = _parse_max_step_s(d.pop("max_step_s", UNSET))

        _method = d.pop("method", UNSET)
        method: SimulationOptionsMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = SimulationOptionsMethod(_method)

        metrics_start_s = d.pop("metrics_start_s", UNSET)

        def _parse_output_step_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        output_step_s = _parse_output_step_s(d.pop("output_step_s", UNSET))

        rtol = d.pop("rtol", UNSET)

        settling_band = d.pop("settling_band", UNSET)

        simulation_options = cls(
            atol=atol,
            max_step_s=max_step_s,
            method=method,
            metrics_start_s=metrics_start_s,
            output_step_s=output_step_s,
            rtol=rtol,
            settling_band=settling_band,
        )

        return simulation_options
