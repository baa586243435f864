from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SineMotion")


@_attrs_define
class SineMotion:
    """Sinusoidal dyno test, x = A sin(2 pi f t), sampled at steps_per_cycle points a cycle.

    Attributes:
        amplitude_m (float): Displacement amplitude A [m].
        frequency_hz (float): Frequency f [Hz].
        kind (Literal['sine']):  Default: 'sine'.
        cycles (int | Unset): Whole cycles [-]. Default: 1.
        steps_per_cycle (int | Unset): Samples per cycle [-]. Default: 1000.
    """

    amplitude_m: float
    frequency_hz: float
    kind: Literal["sine"] = "sine"
    cycles: int | Unset = 1
    steps_per_cycle: int | Unset = 1000

    def to_dict(self) -> dict[str, Any]:
        amplitude_m = self.amplitude_m

        frequency_hz = self.frequency_hz

        kind = self.kind

        cycles = self.cycles

        steps_per_cycle = self.steps_per_cycle

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "amplitude_m": amplitude_m,
                "frequency_hz": frequency_hz,
                "kind": kind,
            }
        )
        if cycles is not UNSET:
            field_dict["cycles"] = cycles
        if steps_per_cycle is not UNSET:
            field_dict["steps_per_cycle"] = steps_per_cycle

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        amplitude_m = d.pop("amplitude_m")

        frequency_hz = d.pop("frequency_hz")

        kind = cast(Literal["sine"], d.pop("kind"))
        if kind != "sine":
            raise ValueError(f"kind must match const 'sine', got '{kind}'")

        cycles = d.pop("cycles", UNSET)

        steps_per_cycle = d.pop("steps_per_cycle", UNSET)

        sine_motion = cls(
            amplitude_m=amplitude_m,
            frequency_hz=frequency_hz,
            kind=kind,
            cycles=cycles,
            steps_per_cycle=steps_per_cycle,
        )

        return sine_motion
