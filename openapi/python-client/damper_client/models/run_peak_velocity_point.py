from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="RunPeakVelocityPoint")


@_attrs_define
class RunPeakVelocityPoint:
    """The force at one run's peak velocity in one direction, measured and model (a PVP point).

    Attributes:
        error_n (float): Measured - model [N].
        error_pct (float | None): Error in % of the measured |force| [%].
        measured_force_n (float): Measured force at the peak instants, without static force [N].
        model_force_n (float): Model force at the same instants [N].
        segment (int): The run (segment index of the log) [-].
        strokes (int): Strokes of the run averaged [-].
        velocity_m_s (float): Peak speed of the run, positive [m/s].
    """

    error_n: float
    error_pct: float | None
    measured_force_n: float
    model_force_n: float
    segment: int
    strokes: int
    velocity_m_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        error_n = self.error_n

        error_pct: float | None
        error_pct = self.error_pct

        measured_force_n = self.measured_force_n

        model_force_n = self.model_force_n

        segment = self.segment

        strokes = self.strokes

        velocity_m_s = self.velocity_m_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "error_n": error_n,
                "error_pct": error_pct,
                "measured_force_n": measured_force_n,
                "model_force_n": model_force_n,
                "segment": segment,
                "strokes": strokes,
                "velocity_m_s": velocity_m_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        error_n = d.pop("error_n")

        def _parse_error_pct(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        error_pct = _parse_error_pct(d.pop("error_pct"))

        measured_force_n = d.pop("measured_force_n")

        model_force_n = d.pop("model_force_n")

        segment = d.pop("segment")

        strokes = d.pop("strokes")

        velocity_m_s = d.pop("velocity_m_s")

        run_peak_velocity_point = cls(
            error_n=error_n,
            error_pct=error_pct,
            measured_force_n=measured_force_n,
            model_force_n=model_force_n,
            segment=segment,
            strokes=strokes,
            velocity_m_s=velocity_m_s,
        )

        run_peak_velocity_point.additional_properties = d
        return run_peak_velocity_point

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
