from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.passage_model import PassageModel
from ..types import UNSET, Unset

T = TypeVar("T", bound="Passage")


@_attrs_define
class Passage:
    """External annular passage of a modern twin tube (thesis section 4.4); ignored for a monotube.

    ``model``: ``none`` (no passage loss), ``thesis`` (eq 4.44: circular-pipe Hagen-Poiseuille with
    D = 2 b_t, laminar only, to reproduce chapter 6), ``annulus`` (thin-annulus laminar law
    Q = pi D_m b_t^3 dP / (12 mu L) with a Blasius turbulent branch above Re ~ 2000).

        Attributes:
            length_m (float): Passage length L [m].
            mean_diameter_m (float): Mean diameter D_m of the annulus [m].
            width_m (float): Radial gap b_t of the annulus [m].
            model (PassageModel | Unset): Viscous loss law of the passage. Default: PassageModel.ANNULUS.
    """

    length_m: float
    mean_diameter_m: float
    width_m: float
    model: PassageModel | Unset = PassageModel.ANNULUS

    def to_dict(self) -> dict[str, Any]:
        length_m = self.length_m

        mean_diameter_m = self.mean_diameter_m

        width_m = self.width_m

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "length_m": length_m,
                "mean_diameter_m": mean_diameter_m,
                "width_m": width_m,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length_m = d.pop("length_m")

        mean_diameter_m = d.pop("mean_diameter_m")

        width_m = d.pop("width_m")

        _model = d.pop("model", UNSET)
        model: PassageModel | Unset
        if isinstance(_model, Unset):
            model = UNSET
        else:
            model = PassageModel(_model)

        passage = cls(
            length_m=length_m,
            mean_diameter_m=mean_diameter_m,
            width_m=width_m,
            model=model,
        )

        return passage
