from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="PeakVelocitySeries")


@_attrs_define
class PeakVelocitySeries:
    """Several sine tests (amplitude, frequency pairs) for a peak-velocity diagram (section 2.3).

    Attributes:
        amplitudes_m (list[float]): Amplitude of each test [m].
        frequencies_hz (list[float]): Frequency of each test [Hz].
        kind (Literal['peak_velocity_series']):  Default: 'peak_velocity_series'.
        cycles (int | Unset): Cycles per test [-]. Default: 1.
        steps_per_cycle (int | Unset): Samples per cycle [-]. Default: 400.
    """

    amplitudes_m: list[float]
    frequencies_hz: list[float]
    kind: Literal["peak_velocity_series"] = "peak_velocity_series"
    cycles: int | Unset = 1
    steps_per_cycle: int | Unset = 400

    def to_dict(self) -> dict[str, Any]:
        amplitudes_m = self.amplitudes_m

        frequencies_hz = self.frequencies_hz

        kind = self.kind

        cycles = self.cycles

        steps_per_cycle = self.steps_per_cycle

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "amplitudes_m": amplitudes_m,
                "frequencies_hz": frequencies_hz,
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
        amplitudes_m = cast(list[float], d.pop("amplitudes_m"))

        frequencies_hz = cast(list[float], d.pop("frequencies_hz"))

        kind = cast(Literal["peak_velocity_series"], d.pop("kind"))
        if kind != "peak_velocity_series":
            raise ValueError(f"kind must match const 'peak_velocity_series', got '{kind}'")

        cycles = d.pop("cycles", UNSET)

        steps_per_cycle = d.pop("steps_per_cycle", UNSET)

        peak_velocity_series = cls(
            amplitudes_m=amplitudes_m,
            frequencies_hz=frequencies_hz,
            kind=kind,
            cycles=cycles,
            steps_per_cycle=steps_per_cycle,
        )

        return peak_velocity_series
