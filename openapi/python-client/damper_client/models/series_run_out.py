from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.series_run_out_static_force_from import SeriesRunOutStaticForceFrom

T = TypeVar("T", bound="SeriesRunOut")


@_attrs_define
class SeriesRunOut:
    """One run's point of the PVP (thesis section 2.3), forces net of the run's static force.

    Attributes:
        amplitude_m (float): Amplitude of the model's sine test, stroke / 2 [m].
        compression_force_net_n (float): Mean force at peak compression velocity, net [N] (> 0).
        compression_peak_speed_m_s (float): Mean peak compression speed [m/s].
        cycle_count (int): Steady cycles averaged [-].
        dyno_file_id (None | str):
        flags (list[str]): `near_speed_<direction>:runs[j]`: nearly the speed of run j.
        frequency_hz (float): Frequency of the run [Hz].
        rebound_force_net_n (float): Mean force at peak rebound velocity, net [N] (< 0).
        rebound_peak_speed_m_s (float): Mean peak rebound speed, a magnitude [m/s].
        run (str): `file name#segment k`.
        segment (int): Segment of the file [-], from 0.
        static_force_from (SeriesRunOutStaticForceFrom): `file`: the run's file's own; `series_median`: its file had
            none.
        static_force_n (float): Static (gas) force taken off this run's forces [N].
        stroke_m (float): Peak-to-peak stroke of the run [m].
    """

    amplitude_m: float
    compression_force_net_n: float
    compression_peak_speed_m_s: float
    cycle_count: int
    dyno_file_id: None | str
    flags: list[str]
    frequency_hz: float
    rebound_force_net_n: float
    rebound_peak_speed_m_s: float
    run: str
    segment: int
    static_force_from: SeriesRunOutStaticForceFrom
    static_force_n: float
    stroke_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        amplitude_m = self.amplitude_m

        compression_force_net_n = self.compression_force_net_n

        compression_peak_speed_m_s = self.compression_peak_speed_m_s

        cycle_count = self.cycle_count

        dyno_file_id: None | str
        dyno_file_id = self.dyno_file_id

        flags = self.flags

        frequency_hz = self.frequency_hz

        rebound_force_net_n = self.rebound_force_net_n

        rebound_peak_speed_m_s = self.rebound_peak_speed_m_s

        run = self.run

        segment = self.segment

        static_force_from = self.static_force_from.value

        static_force_n = self.static_force_n

        stroke_m = self.stroke_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "amplitude_m": amplitude_m,
                "compression_force_net_n": compression_force_net_n,
                "compression_peak_speed_m_s": compression_peak_speed_m_s,
                "cycle_count": cycle_count,
                "dyno_file_id": dyno_file_id,
                "flags": flags,
                "frequency_hz": frequency_hz,
                "rebound_force_net_n": rebound_force_net_n,
                "rebound_peak_speed_m_s": rebound_peak_speed_m_s,
                "run": run,
                "segment": segment,
                "static_force_from": static_force_from,
                "static_force_n": static_force_n,
                "stroke_m": stroke_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        amplitude_m = d.pop("amplitude_m")

        compression_force_net_n = d.pop("compression_force_net_n")

        compression_peak_speed_m_s = d.pop("compression_peak_speed_m_s")

        cycle_count = d.pop("cycle_count")

        def _parse_dyno_file_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        dyno_file_id = _parse_dyno_file_id(d.pop("dyno_file_id"))

        flags = cast(list[str], d.pop("flags"))

        frequency_hz = d.pop("frequency_hz")

        rebound_force_net_n = d.pop("rebound_force_net_n")

        rebound_peak_speed_m_s = d.pop("rebound_peak_speed_m_s")

        run = d.pop("run")

        segment = d.pop("segment")

        static_force_from = SeriesRunOutStaticForceFrom(d.pop("static_force_from"))

        static_force_n = d.pop("static_force_n")

        stroke_m = d.pop("stroke_m")

        series_run_out = cls(
            amplitude_m=amplitude_m,
            compression_force_net_n=compression_force_net_n,
            compression_peak_speed_m_s=compression_peak_speed_m_s,
            cycle_count=cycle_count,
            dyno_file_id=dyno_file_id,
            flags=flags,
            frequency_hz=frequency_hz,
            rebound_force_net_n=rebound_force_net_n,
            rebound_peak_speed_m_s=rebound_peak_speed_m_s,
            run=run,
            segment=segment,
            static_force_from=static_force_from,
            static_force_n=static_force_n,
            stroke_m=stroke_m,
        )

        series_run_out.additional_properties = d
        return series_run_out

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
