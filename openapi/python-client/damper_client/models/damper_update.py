from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.damper_parameters import DamperParameters


T = TypeVar("T", bound="DamperUpdate")


@_attrs_define
class DamperUpdate:
    """A new version: new parameters, a new name, or both.

    Attributes:
        name (None | str | Unset):
        parameters (DamperParameters | None | Unset):
    """

    name: None | str | Unset = UNSET
    parameters: DamperParameters | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.damper_parameters import DamperParameters  # noqa: PLC0415

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        parameters: dict[str, Any] | None | Unset
        if isinstance(self.parameters, Unset):
            parameters = UNSET
        elif isinstance(self.parameters, DamperParameters):
            parameters = self.parameters.to_dict()
        else:
            parameters = self.parameters

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if name is not UNSET:
            field_dict["name"] = name
        if parameters is not UNSET:
            field_dict["parameters"] = parameters

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_parameters import DamperParameters  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_parameters(data: object) -> DamperParameters | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                parameters_type_0 = DamperParameters.from_dict(data)

                return parameters_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DamperParameters | None | Unset, data)

        parameters = _parse_parameters(d.pop("parameters", UNSET))

        damper_update = cls(
            name=name,
            parameters=parameters,
        )

        return damper_update
