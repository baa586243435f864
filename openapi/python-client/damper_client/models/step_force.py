from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="StepForce")


@_attrs_define
class StepForce:
    """A force step on the sprung mass (thesis section 2.1: 200 N; section 6.5: 300 N).

    Attributes:
        force_n (float): Force on the sprung mass from at_s on, positive up [N]; |F| <= 1e5 N.
        kind (Literal['step_force']):  Default: 'step_force'.
        at_s (float | Unset): Time of the step [s]; 0 to 120 s. Default: 0.0.
    """

    force_n: float
    kind: Literal["step_force"] = "step_force"
    at_s: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        force_n = self.force_n

        kind = self.kind

        at_s = self.at_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "force_n": force_n,
                "kind": kind,
            }
        )
        if at_s is not UNSET:
            field_dict["at_s"] = at_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force_n = d.pop("force_n")

        kind = cast(Literal["step_force"], d.pop("kind"))
        if kind != "step_force":
            raise ValueError(f"kind must match const 'step_force', got '{kind}'")

        at_s = d.pop("at_s", UNSET)

        step_force = cls(
            force_n=force_n,
            kind=kind,
            at_s=at_s,
        )

        return step_force
