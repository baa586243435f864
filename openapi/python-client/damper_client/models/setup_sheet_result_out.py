from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.setup_sheet_result_out_dampers import SetupSheetResultOutDampers
    from ..models.setup_sheet_result_out_setups_item import SetupSheetResultOutSetupsItem


T = TypeVar("T", bound="SetupSheetResultOut")


@_attrs_define
class SetupSheetResultOut:
    """The filled sheet as JSON: one object per setup row.

    Attributes:
        dampers (SetupSheetResultOutDampers): Damper name -> the damper (id, version or preset) used.
        job_id (str):
        setups (list[SetupSheetResultOutSetupsItem]): Per setup: its `row` [-] in the sheet, `setup` name and the cells
            filled in (in the SI unit each key's suffix names: _n [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none).
    """

    dampers: SetupSheetResultOutDampers
    job_id: str
    setups: list[SetupSheetResultOutSetupsItem]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        dampers = self.dampers.to_dict()

        job_id = self.job_id

        setups = []
        for setups_item_data in self.setups:
            setups_item = setups_item_data.to_dict()
            setups.append(setups_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "dampers": dampers,
                "job_id": job_id,
                "setups": setups,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.setup_sheet_result_out_dampers import SetupSheetResultOutDampers  # noqa: PLC0415
        from ..models.setup_sheet_result_out_setups_item import SetupSheetResultOutSetupsItem  # noqa: PLC0415

        d = dict(src_dict)
        dampers = SetupSheetResultOutDampers.from_dict(d.pop("dampers"))

        job_id = d.pop("job_id")

        setups = []
        _setups = d.pop("setups")
        for setups_item_data in _setups:
            setups_item = SetupSheetResultOutSetupsItem.from_dict(setups_item_data)

            setups.append(setups_item)

        setup_sheet_result_out = cls(
            dampers=dampers,
            job_id=job_id,
            setups=setups,
        )

        setup_sheet_result_out.additional_properties = d
        return setup_sheet_result_out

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
