from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.damper_used import DamperUsed
    from ..models.design_candidate_out import DesignCandidateOut
    from ..models.design_result_out_target import DesignResultOutTarget


T = TypeVar("T", bound="DesignResultOut")


@_attrs_define
class DesignResultOut:
    """Ranked candidates with the error at each target point and their curves.

    Attributes:
        candidates (list[DesignCandidateOut]):
        damper (DamperUsed):
        id (str):
        model_version (str):
        target (DesignResultOutTarget): The target as submitted.
    """

    candidates: list[DesignCandidateOut]
    damper: DamperUsed
    id: str
    model_version: str
    target: DesignResultOutTarget
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        candidates = []
        for candidates_item_data in self.candidates:
            candidates_item = candidates_item_data.to_dict()
            candidates.append(candidates_item)

        damper = self.damper.to_dict()

        id = self.id

        model_version = self.model_version

        target = self.target.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "candidates": candidates,
                "damper": damper,
                "id": id,
                "model_version": model_version,
                "target": target,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_used import DamperUsed  # noqa: PLC0415
        from ..models.design_candidate_out import DesignCandidateOut  # noqa: PLC0415
        from ..models.design_result_out_target import DesignResultOutTarget  # noqa: PLC0415

        d = dict(src_dict)
        candidates = []
        _candidates = d.pop("candidates")
        for candidates_item_data in _candidates:
            candidates_item = DesignCandidateOut.from_dict(candidates_item_data)

            candidates.append(candidates_item)

        damper = DamperUsed.from_dict(d.pop("damper"))

        id = d.pop("id")

        model_version = d.pop("model_version")

        target = DesignResultOutTarget.from_dict(d.pop("target"))

        design_result_out = cls(
            candidates=candidates,
            damper=damper,
            id=id,
            model_version=model_version,
            target=target,
        )

        design_result_out.additional_properties = d
        return design_result_out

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
