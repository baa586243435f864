from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="SineRoad")


@_attrs_define
class SineRoad:
    """A sinusoidal road in time, z = A sin(2 pi f t), from t = 0.

    Attributes:
        amplitude_m (float): Road amplitude A [m]; at most 1 m.
        frequency_hz (float): Input frequency f [Hz] (vehicle speed / wavelength); 1e-3 to 1000 Hz.
        kind (Literal['sine_road']):  Default: 'sine_road'.
    """

    amplitude_m: float
    frequency_hz: float
    kind: Literal["sine_road"] = "sine_road"

    def to_dict(self) -> dict[str, Any]:
        amplitude_m = self.amplitude_m

        frequency_hz = self.frequency_hz

        kind = self.kind

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "amplitude_m": amplitude_m,
                "frequency_hz": frequency_hz,
                "kind": kind,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        amplitude_m = d.pop("amplitude_m")

        frequency_hz = d.pop("frequency_hz")

        kind = cast(Literal["sine_road"], d.pop("kind"))
        if kind != "sine_road":
            raise ValueError(f"kind must match const 'sine_road', got '{kind}'")

        sine_road = cls(
            amplitude_m=amplitude_m,
            frequency_hz=frequency_hz,
            kind=kind,
        )

        return sine_road
