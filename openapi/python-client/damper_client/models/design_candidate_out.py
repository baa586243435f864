from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.design_candidate_out_kind import DesignCandidateOutKind

if TYPE_CHECKING:
    from ..models.design_candidate_out_overrides import DesignCandidateOutOverrides
    from ..models.design_point import DesignPoint


T = TypeVar("T", bound="DesignCandidateOut")


@_attrs_define
class DesignCandidateOut:
    """
    Attributes:
        curve (Any): The candidate's peak-velocity curve (velocities [m/s], forces [N]).
        index (int): Index in the adjuster grid [-]; -1 for the valving fit.
        kind (DesignCandidateOutKind):
        overrides (DesignCandidateOutOverrides): Dotted path -> value that makes this candidate.
        points (list[DesignPoint]):
        rank (int): Rank from 1, best first [-].
        rms_error_n (float | None): Weighted RMS error over the target points [N].
    """

    curve: Any
    index: int
    kind: DesignCandidateOutKind
    overrides: DesignCandidateOutOverrides
    points: list[DesignPoint]
    rank: int
    rms_error_n: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        curve = self.curve

        index = self.index

        kind = self.kind.value

        overrides = self.overrides.to_dict()

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        rank = self.rank

        rms_error_n: float | None
        rms_error_n = self.rms_error_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "curve": curve,
                "index": index,
                "kind": kind,
                "overrides": overrides,
                "points": points,
                "rank": rank,
                "rms_error_n": rms_error_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_candidate_out_overrides import DesignCandidateOutOverrides  # noqa: PLC0415
        from ..models.design_point import DesignPoint  # noqa: PLC0415

        d = dict(src_dict)
        curve = d.pop("curve")

        index = d.pop("index")

        kind = DesignCandidateOutKind(d.pop("kind"))

        overrides = DesignCandidateOutOverrides.from_dict(d.pop("overrides"))

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = DesignPoint.from_dict(points_item_data)

            points.append(points_item)

        rank = d.pop("rank")

        def _parse_rms_error_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        rms_error_n = _parse_rms_error_n(d.pop("rms_error_n"))

        design_candidate_out = cls(
            curve=curve,
            index=index,
            kind=kind,
            overrides=overrides,
            points=points,
            rank=rank,
            rms_error_n=rms_error_n,
        )

        design_candidate_out.additional_properties = d
        return design_candidate_out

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
