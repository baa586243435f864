from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.thread_preload_adjuster_counts_from import ThreadPreloadAdjusterCountsFrom
from ..types import UNSET, Unset

T = TypeVar("T", bound="ThreadPreloadAdjuster")


@_attrs_define
class ThreadPreloadAdjuster:
    """High-speed adjuster: a threaded spring seat; F_p = base + k * pitch * t (section 6.1.3), t in
    turns from full soft.

    ``counts_from`` says which end the maker's turn 0 is: ``soft`` (the least preload, the Cane
    Creek's) or ``stiff`` (the most); :meth:`turns_from_soft` converts the maker's count.

        Attributes:
            base_preload_n (float): Spring preload at full soft (0 turns from soft) [N].
            kind (Literal['thread']):  Default: 'thread'.
            max_turns (float): Turns of adjustment from end to end [-].
            thread_pitch_m (float): Adjuster thread pitch [m per turn].
            counts_from (ThreadPreloadAdjusterCountsFrom | Unset): Which end the maker's turn 0 is: 'soft' (least preload)
                or 'stiff' (most). Default: ThreadPreloadAdjusterCountsFrom.SOFT.
    """

    base_preload_n: float
    max_turns: float
    thread_pitch_m: float
    kind: Literal["thread"] = "thread"
    counts_from: ThreadPreloadAdjusterCountsFrom | Unset = ThreadPreloadAdjusterCountsFrom.SOFT

    def to_dict(self) -> dict[str, Any]:
        base_preload_n = self.base_preload_n

        kind = self.kind

        max_turns = self.max_turns

        thread_pitch_m = self.thread_pitch_m

        counts_from: str | Unset = UNSET
        if not isinstance(self.counts_from, Unset):
            counts_from = self.counts_from.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "base_preload_n": base_preload_n,
                "kind": kind,
                "max_turns": max_turns,
                "thread_pitch_m": thread_pitch_m,
            }
        )
        if counts_from is not UNSET:
            field_dict["counts_from"] = counts_from

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        base_preload_n = d.pop("base_preload_n")

        kind = cast(Literal["thread"], d.pop("kind"))
        if kind != "thread":
            raise ValueError(f"kind must match const 'thread', got '{kind}'")

        max_turns = d.pop("max_turns")

        thread_pitch_m = d.pop("thread_pitch_m")

        _counts_from = d.pop("counts_from", UNSET)
        counts_from: ThreadPreloadAdjusterCountsFrom | Unset
        if isinstance(_counts_from, Unset):
            counts_from = UNSET
        else:
            counts_from = ThreadPreloadAdjusterCountsFrom(_counts_from)

        thread_preload_adjuster = cls(
            base_preload_n=base_preload_n,
            kind=kind,
            max_turns=max_turns,
            thread_pitch_m=thread_pitch_m,
            counts_from=counts_from,
        )

        return thread_preload_adjuster
