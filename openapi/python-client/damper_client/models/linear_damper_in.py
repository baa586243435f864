from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="LinearDamperIn")


@_attrs_define
class LinearDamperIn:
    """
    Attributes:
        coefficient_n_s_m (float): Damping coefficient [N s/m]; at most 1e6 N s/m.
        kind (Literal['linear']):  Default: 'linear'.
    """

    coefficient_n_s_m: float
    kind: Literal["linear"] = "linear"

    def to_dict(self) -> dict[str, Any]:
        coefficient_n_s_m = self.coefficient_n_s_m

        kind = self.kind

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "coefficient_n_s_m": coefficient_n_s_m,
                "kind": kind,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        coefficient_n_s_m = d.pop("coefficient_n_s_m")

        kind = cast(Literal["linear"], d.pop("kind"))
        if kind != "linear":
            raise ValueError(f"kind must match const 'linear', got '{kind}'")

        linear_damper_in = cls(
            coefficient_n_s_m=coefficient_n_s_m,
            kind=kind,
        )

        return linear_damper_in
