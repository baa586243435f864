from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="PeakVelocityPointOut")


@_attrs_define
class PeakVelocityPointOut:
    """One measured peak-velocity point (a table's row, a series' run) against the model's sine
    test at the same peak velocity (``app.dyno.pvp_points``).

        Attributes:
            amplitude_m (float): Amplitude of the model's sine test [m].
            error_n (float): Measured - model [N].
            error_percent (float | None): Error [% of |measured|]; null for a measured force of 0.
            measured_force_n (float): The measured force less the static force [N].
            model_force_n (float): The model's force at the peak velocity, no static force [N].
            velocity_m_s (float): Peak velocity of the point [m/s], a magnitude.
            run (None | str | Unset): The series' run the point is (absent for a table's rows).
    """

    amplitude_m: float
    error_n: float
    error_percent: float | None
    measured_force_n: float
    model_force_n: float
    velocity_m_s: float
    run: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        amplitude_m = self.amplitude_m

        error_n = self.error_n

        error_percent: float | None
        error_percent = self.error_percent

        measured_force_n = self.measured_force_n

        model_force_n = self.model_force_n

        velocity_m_s = self.velocity_m_s

        run: None | str | Unset
        if isinstance(self.run, Unset):
            run = UNSET
        else:
            run = self.run

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "amplitude_m": amplitude_m,
                "error_n": error_n,
                "error_percent": error_percent,
                "measured_force_n": measured_force_n,
                "model_force_n": model_force_n,
                "velocity_m_s": velocity_m_s,
            }
        )
        if run is not UNSET:
            field_dict["run"] = run

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        amplitude_m = d.pop("amplitude_m")

        error_n = d.pop("error_n")

        def _parse_error_percent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        error_percent = _parse_error_percent(d.pop("error_percent"))

        measured_force_n = d.pop("measured_force_n")

        model_force_n = d.pop("model_force_n")

        velocity_m_s = d.pop("velocity_m_s")

        def _parse_run(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        run = _parse_run(d.pop("run", UNSET))

        peak_velocity_point_out = cls(
            amplitude_m=amplitude_m,
            error_n=error_n,
            error_percent=error_percent,
            measured_force_n=measured_force_n,
            model_force_n=model_force_n,
            velocity_m_s=velocity_m_s,
            run=run,
        )

        peak_velocity_point_out.additional_properties = d
        return peak_velocity_point_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
