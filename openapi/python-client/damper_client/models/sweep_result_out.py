from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.sweep_result_out_mode import SweepResultOutMode

if TYPE_CHECKING:
    from ..models.sweep_result_out_rows_item import SweepResultOutRowsItem


T = TypeVar("T", bound="SweepResultOut")


@_attrs_define
class SweepResultOut:
    """One summary row per configuration of a finished sweep.

    Attributes:
        job_id (str):
        mode (SweepResultOutMode):
        paths (list[str]): The dotted paths the sweep varied, in the order of `vary`.
        rows (list[SweepResultOutRowsItem]): Per configuration: `index` [-], the value of each varied path, then its
            summary (in the SI unit each key's suffix names: _n [N], _m_s [m/s], _pa [Pa], _j [J] ...; [-] where none).
    """

    job_id: str
    mode: SweepResultOutMode
    paths: list[str]
    rows: list[SweepResultOutRowsItem]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        job_id = self.job_id

        mode = self.mode.value

        paths = self.paths

        rows = []
        for rows_item_data in self.rows:
            rows_item = rows_item_data.to_dict()
            rows.append(rows_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "job_id": job_id,
                "mode": mode,
                "paths": paths,
                "rows": rows,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sweep_result_out_rows_item import SweepResultOutRowsItem  # noqa: PLC0415

        d = dict(src_dict)
        job_id = d.pop("job_id")

        mode = SweepResultOutMode(d.pop("mode"))

        paths = cast(list[str], d.pop("paths"))

        rows = []
        _rows = d.pop("rows")
        for rows_item_data in _rows:
            rows_item = SweepResultOutRowsItem.from_dict(rows_item_data)

            rows.append(rows_item)

        sweep_result_out = cls(
            job_id=job_id,
            mode=mode,
            paths=paths,
            rows=rows,
        )

        sweep_result_out.additional_properties = d
        return sweep_result_out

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
