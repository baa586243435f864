from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="ThreadPreloadAdjuster")


@_attrs_define
class ThreadPreloadAdjuster:
    """High-speed adjuster: a threaded spring seat; F_p = base + k * pitch * turns (section 6.1.3).

    Attributes:
        base_preload_n (float): Spring preload at 0 turns [N].
        kind (Literal['thread']):  Default: 'thread'.
        max_turns (float): Turns of adjustment from 0 [-].
        thread_pitch_m (float): Adjuster thread pitch [m per turn].
    """

    base_preload_n: float
    max_turns: float
    thread_pitch_m: float
    kind: Literal["thread"] = "thread"

    def to_dict(self) -> dict[str, Any]:
        base_preload_n = self.base_preload_n

        kind = self.kind

        max_turns = self.max_turns

        thread_pitch_m = self.thread_pitch_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "base_preload_n": base_preload_n,
                "kind": kind,
                "max_turns": max_turns,
                "thread_pitch_m": thread_pitch_m,
            }
        )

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

        thread_preload_adjuster = cls(
            base_preload_n=base_preload_n,
            kind=kind,
            max_turns=max_turns,
            thread_pitch_m=thread_pitch_m,
        )

        return thread_preload_adjuster
