from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="AdjusterSettings")


@_attrs_define
class AdjusterSettings:
    """The four external adjusters (section 5.2), each as its maker counts it: from the end its
    adjuster's ``counts_from`` names (the Cane Creek's clicks count out from full stiff, its turns
    in from the softest preload). The physics converts them (``clicks_from_closed``,
    ``turns_from_soft``).

        Attributes:
            hs_compression_turns (float | Unset): High-speed compression [turns; clicks for a click_table adjuster], from
                the end the adjuster counts from. Default: 2.0.
            hs_rebound_turns (float | Unset): High-speed rebound [turns; clicks for a click_table adjuster], from the end
                the adjuster counts from. Default: 2.0.
            ls_compression_clicks (int | Unset): Low-speed compression [clicks], from the end the adjuster counts from.
                Default: 12.
            ls_rebound_clicks (int | Unset): Low-speed rebound [clicks], from the end the adjuster counts from. Default: 12.
    """

    hs_compression_turns: float | Unset = 2.0
    hs_rebound_turns: float | Unset = 2.0
    ls_compression_clicks: int | Unset = 12
    ls_rebound_clicks: int | Unset = 12

    def to_dict(self) -> dict[str, Any]:
        hs_compression_turns = self.hs_compression_turns

        hs_rebound_turns = self.hs_rebound_turns

        ls_compression_clicks = self.ls_compression_clicks

        ls_rebound_clicks = self.ls_rebound_clicks

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if hs_compression_turns is not UNSET:
            field_dict["hs_compression_turns"] = hs_compression_turns
        if hs_rebound_turns is not UNSET:
            field_dict["hs_rebound_turns"] = hs_rebound_turns
        if ls_compression_clicks is not UNSET:
            field_dict["ls_compression_clicks"] = ls_compression_clicks
        if ls_rebound_clicks is not UNSET:
            field_dict["ls_rebound_clicks"] = ls_rebound_clicks

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hs_compression_turns = d.pop("hs_compression_turns", UNSET)

        hs_rebound_turns = d.pop("hs_rebound_turns", UNSET)

        ls_compression_clicks = d.pop("ls_compression_clicks", UNSET)

        ls_rebound_clicks = d.pop("ls_rebound_clicks", UNSET)

        adjuster_settings = cls(
            hs_compression_turns=hs_compression_turns,
            hs_rebound_turns=hs_rebound_turns,
            ls_compression_clicks=ls_compression_clicks,
            ls_rebound_clicks=ls_rebound_clicks,
        )

        return adjuster_settings
