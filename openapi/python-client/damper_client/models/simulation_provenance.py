from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.damper_used import DamperUsed
    from ..models.simulation_provenance_inputs import SimulationProvenanceInputs


T = TypeVar("T", bound="SimulationProvenance")


@_attrs_define
class SimulationProvenance:
    """
    Attributes:
        damper (DamperUsed):
        finished_at (None | str): When the job finished (ISO 8601).
        inputs (SimulationProvenanceInputs): The job's fully resolved inputs: enough to solve it again exactly.
        model_version (str): Version of the damper model that solved it.
    """

    damper: DamperUsed
    finished_at: None | str
    inputs: SimulationProvenanceInputs
    model_version: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        damper = self.damper.to_dict()

        finished_at: None | str
        finished_at = self.finished_at

        inputs = self.inputs.to_dict()

        model_version = self.model_version

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "damper": damper,
                "finished_at": finished_at,
                "inputs": inputs,
                "model_version": model_version,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_used import DamperUsed  # noqa: PLC0415
        from ..models.simulation_provenance_inputs import SimulationProvenanceInputs  # noqa: PLC0415

        d = dict(src_dict)
        damper = DamperUsed.from_dict(d.pop("damper"))

        def _parse_finished_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        inputs = SimulationProvenanceInputs.from_dict(d.pop("inputs"))

        model_version = d.pop("model_version")

        simulation_provenance = cls(
            damper=damper,
            finished_at=finished_at,
            inputs=inputs,
            model_version=model_version,
        )

        simulation_provenance.additional_properties = d
        return simulation_provenance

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
