from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.needle_bleed_adjuster_counts_from import NeedleBleedAdjusterCountsFrom
from ..types import UNSET, Unset

T = TypeVar("T", bound="NeedleBleedAdjuster")


@_attrs_define
class NeedleBleedAdjuster:
    """Low-speed adjuster: a conical needle in a sharp-edged bleed orifice (section 5.2).

    ``counts_from`` says which end the maker's click 0 is: ``closed`` (full stiff, the Cane Creek's
    clicks counting out, thesis 5.2) or ``open`` (full soft). In clicks from closed c (see
    :meth:`clicks_from_closed`) the needle's retraction from the
    sealing position is h = closed_lift_m + c * thread_pitch_m / clicks_per_turn; the open
    area between cone and orifice edge is pi h sin(phi) (d_o - h sin(phi) cos(phi)), capped at the
    orifice area.

    Where the area rises: with the gap g = h sin(phi) the cone formula A(g) = pi g (d_o - g cos(phi))
    [m^2] peaks at g = d_o / (2 cos(phi)) at pi d_o^2 / (4 cos(phi)), above the orifice area
    A_o = pi d_o^2 / 4, so the capped area is A_o from where A(g) first reaches A_o up to where it
    falls back to it, g_fall = d_o (1 + sqrt(1 - cos(phi))) / (2 cos(phi)) [m]; beyond, it falls,
    to zero at g = d_o / cos(phi) and negative after. Over 0 < g <= g_fall the area is positive and
    never falls with clicks, so validation refuses a needle whose top click retracts it past
    h_fall = g_fall / sin(phi) = d_o (1 + sqrt(1 - cos(phi))) / sin(2 phi) [m], naming
    ``click_range`` (with the most clicks that fit), or ``closed_lift_m`` when click 0 already does.

        Attributes:
            click_range (int): Clicks from fully closed to fully open [-].
            clicks_per_turn (int): Detent clicks per turn [-].
            closed_lift_m (float): Needle retraction when fully closed (full stiff) [m]; > 0 because the needle never seals
                the bleed.
            kind (Literal['needle']):  Default: 'needle'.
            needle_half_angle_deg (float): Half-angle phi of the needle cone [deg].
            orifice_diameter_m (float): Bleed orifice diameter d_o [m].
            thread_pitch_m (float): Needle thread pitch [m per turn].
            counts_from (NeedleBleedAdjusterCountsFrom | Unset): Which end the maker's click 0 is: 'closed' (full stiff) or
                'open' (full soft). Default: NeedleBleedAdjusterCountsFrom.CLOSED.
    """

    click_range: int
    clicks_per_turn: int
    closed_lift_m: float
    needle_half_angle_deg: float
    orifice_diameter_m: float
    thread_pitch_m: float
    kind: Literal["needle"] = "needle"
    counts_from: NeedleBleedAdjusterCountsFrom | Unset = NeedleBleedAdjusterCountsFrom.CLOSED

    def to_dict(self) -> dict[str, Any]:
        click_range = self.click_range

        clicks_per_turn = self.clicks_per_turn

        closed_lift_m = self.closed_lift_m

        kind = self.kind

        needle_half_angle_deg = self.needle_half_angle_deg

        orifice_diameter_m = self.orifice_diameter_m

        thread_pitch_m = self.thread_pitch_m

        counts_from: str | Unset = UNSET
        if not isinstance(self.counts_from, Unset):
            counts_from = self.counts_from.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "click_range": click_range,
                "clicks_per_turn": clicks_per_turn,
                "closed_lift_m": closed_lift_m,
                "kind": kind,
                "needle_half_angle_deg": needle_half_angle_deg,
                "orifice_diameter_m": orifice_diameter_m,
                "thread_pitch_m": thread_pitch_m,
            }
        )
        if counts_from is not UNSET:
            field_dict["counts_from"] = counts_from

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        click_range = d.pop("click_range")

        clicks_per_turn = d.pop("clicks_per_turn")

        closed_lift_m = d.pop("closed_lift_m")

        kind = cast(Literal["needle"], d.pop("kind"))
        if kind != "needle":
            raise ValueError(f"kind must match const 'needle', got '{kind}'")

        needle_half_angle_deg = d.pop("needle_half_angle_deg")

        orifice_diameter_m = d.pop("orifice_diameter_m")

        thread_pitch_m = d.pop("thread_pitch_m")

        _counts_from = d.pop("counts_from", UNSET)
        counts_from: NeedleBleedAdjusterCountsFrom | Unset
        if isinstance(_counts_from, Unset):
            counts_from = UNSET
        else:
            counts_from = NeedleBleedAdjusterCountsFrom(_counts_from)

        needle_bleed_adjuster = cls(
            click_range=click_range,
            clicks_per_turn=clicks_per_turn,
            closed_lift_m=closed_lift_m,
            kind=kind,
            needle_half_angle_deg=needle_half_angle_deg,
            orifice_diameter_m=orifice_diameter_m,
            thread_pitch_m=thread_pitch_m,
            counts_from=counts_from,
        )

        return needle_bleed_adjuster
