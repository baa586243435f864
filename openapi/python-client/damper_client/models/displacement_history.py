from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.displacement_history_scheme import DisplacementHistoryScheme
from ..types import UNSET, Unset

T = TypeVar("T", bound="DisplacementHistory")


@_attrs_define
class DisplacementHistory:
    """A measured or designed displacement history x(t).

    Velocity and acceleration come from ``scheme``: ``central`` uses second-order finite
    differences on the (possibly uneven) time base (numpy.gradient with edge_order=2);
    ``spline`` differentiates a cubic smoothing-free interpolating spline (scipy CubicSpline).

        Attributes:
            kind (Literal['history']):  Default: 'history'.
            t_s (list[float]): Sample times, strictly increasing [s].
            x_m (list[float]): Displacement at each time [m].
            scheme (DisplacementHistoryScheme | Unset): Differentiation scheme. Default: DisplacementHistoryScheme.CENTRAL.
    """

    t_s: list[float]
    x_m: list[float]
    kind: Literal["history"] = "history"
    scheme: DisplacementHistoryScheme | Unset = DisplacementHistoryScheme.CENTRAL

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        t_s = self.t_s

        x_m = self.x_m

        scheme: str | Unset = UNSET
        if not isinstance(self.scheme, Unset):
            scheme = self.scheme.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "t_s": t_s,
                "x_m": x_m,
            }
        )
        if scheme is not UNSET:
            field_dict["scheme"] = scheme

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["history"], d.pop("kind"))
        if kind != "history":
            raise ValueError(f"kind must match const 'history', got '{kind}'")

        t_s = cast(list[float], d.pop("t_s"))

        x_m = cast(list[float], d.pop("x_m"))

        _scheme = d.pop("scheme", UNSET)
        scheme: DisplacementHistoryScheme | Unset
        if isinstance(_scheme, Unset):
            scheme = UNSET
        else:
            scheme = DisplacementHistoryScheme(_scheme)

        displacement_history = cls(
            kind=kind,
            t_s=t_s,
            x_m=x_m,
            scheme=scheme,
        )

        return displacement_history
