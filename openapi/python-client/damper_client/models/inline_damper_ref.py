from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.damper_parameters import DamperParameters


T = TypeVar("T", bound="InlineDamperRef")


@_attrs_define
class InlineDamperRef:
    """A damper's full parameters, given with the request.

    Attributes:
        parameters (DamperParameters): A damper: geometry, fluid, gas, friction, passage and both valve circuits.
    """

    parameters: DamperParameters

    def to_dict(self) -> dict[str, Any]:
        parameters = self.parameters.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "parameters": parameters,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_parameters import DamperParameters  # noqa: PLC0415

        d = dict(src_dict)
        parameters = DamperParameters.from_dict(d.pop("parameters"))

        inline_damper_ref = cls(
            parameters=parameters,
        )

        return inline_damper_ref
