from __future__ import annotations

from collections.abc import Mapping
from io import BytesIO
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from .. import types
from ..models.dyno_file_upload_force_positive import DynoFileUploadForcePositive
from ..models.dyno_file_upload_force_unit import DynoFileUploadForceUnit
from ..models.dyno_file_upload_position_increases import DynoFileUploadPositionIncreases
from ..models.dyno_file_upload_position_unit import DynoFileUploadPositionUnit
from ..models.dyno_file_upload_sign_convention import DynoFileUploadSignConvention
from ..models.dyno_file_upload_time_unit import DynoFileUploadTimeUnit
from ..models.dyno_file_upload_velocity_unit import DynoFileUploadVelocityUnit
from ..types import UNSET, File, Unset

T = TypeVar("T", bound="DynoFileUpload")


@_attrs_define
class DynoFileUpload:
    """
    Attributes:
        file (File): The dyno export: delimited text, XLSX or legacy .xls.
        columns (str | Unset): JSON {role: column name or number (1 = first)}, e.g. {"force": "Load (kg)", "position":
            2}; roles: time, position, velocity, force, temperature, pressure, sample_rate.
        force_positive (DynoFileUploadForcePositive | Unset): In which direction the file's force is positive; auto
            decides from the static gas force. Default: DynoFileUploadForcePositive.AUTO.
        force_unit (DynoFileUploadForceUnit | Unset): Unit of force.
        offset (str | Unset): JSON {role: value} added after the scale, in the role's unit.
        position_increases (DynoFileUploadPositionIncreases | Unset): Which way the file's position grows; auto decides
            from the gas force. Default: DynoFileUploadPositionIncreases.AUTO.
        position_unit (DynoFileUploadPositionUnit | Unset): Unit of position.
        sample_rate_hz (float | Unset): Sampling rate [Hz] without a time column.
        scale (str | Unset): JSON {role: factor} applied to the file's numbers, e.g. {"force": 9.80665}.
        sheet (str | Unset): Workbook sheet: its name, or its number (1 = first).
        sign_convention (DynoFileUploadSignConvention | Unset): Whether compression force is positive in the file.
            Default: DynoFileUploadSignConvention.AUTO.
        time_unit (DynoFileUploadTimeUnit | Unset): Unit of time when the file has none.
        units (str | Unset): JSON {role: unit}, e.g. {"force": "kg"}; replaces the unit the file states.
        velocity_unit (DynoFileUploadVelocityUnit | Unset): Unit of velocity.
    """

    file: File
    columns: str | Unset = UNSET
    force_positive: DynoFileUploadForcePositive | Unset = DynoFileUploadForcePositive.AUTO
    force_unit: DynoFileUploadForceUnit | Unset = UNSET
    offset: str | Unset = UNSET
    position_increases: DynoFileUploadPositionIncreases | Unset = DynoFileUploadPositionIncreases.AUTO
    position_unit: DynoFileUploadPositionUnit | Unset = UNSET
    sample_rate_hz: float | Unset = UNSET
    scale: str | Unset = UNSET
    sheet: str | Unset = UNSET
    sign_convention: DynoFileUploadSignConvention | Unset = DynoFileUploadSignConvention.AUTO
    time_unit: DynoFileUploadTimeUnit | Unset = UNSET
    units: str | Unset = UNSET
    velocity_unit: DynoFileUploadVelocityUnit | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        file = self.file.to_tuple()

        columns = self.columns

        force_positive: str | Unset = UNSET
        if not isinstance(self.force_positive, Unset):
            force_positive = self.force_positive.value

        force_unit: str | Unset = UNSET
        if not isinstance(self.force_unit, Unset):
            force_unit = self.force_unit.value

        offset = self.offset

        position_increases: str | Unset = UNSET
        if not isinstance(self.position_increases, Unset):
            position_increases = self.position_increases.value

        position_unit: str | Unset = UNSET
        if not isinstance(self.position_unit, Unset):
            position_unit = self.position_unit.value

        sample_rate_hz = self.sample_rate_hz

        scale = self.scale

        sheet = self.sheet

        sign_convention: str | Unset = UNSET
        if not isinstance(self.sign_convention, Unset):
            sign_convention = self.sign_convention.value

        time_unit: str | Unset = UNSET
        if not isinstance(self.time_unit, Unset):
            time_unit = self.time_unit.value

        units = self.units

        velocity_unit: str | Unset = UNSET
        if not isinstance(self.velocity_unit, Unset):
            velocity_unit = self.velocity_unit.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "file": file,
            }
        )
        if columns is not UNSET:
            field_dict["columns"] = columns
        if force_positive is not UNSET:
            field_dict["force_positive"] = force_positive
        if force_unit is not UNSET:
            field_dict["force_unit"] = force_unit
        if offset is not UNSET:
            field_dict["offset"] = offset
        if position_increases is not UNSET:
            field_dict["position_increases"] = position_increases
        if position_unit is not UNSET:
            field_dict["position_unit"] = position_unit
        if sample_rate_hz is not UNSET:
            field_dict["sample_rate_hz"] = sample_rate_hz
        if scale is not UNSET:
            field_dict["scale"] = scale
        if sheet is not UNSET:
            field_dict["sheet"] = sheet
        if sign_convention is not UNSET:
            field_dict["sign_convention"] = sign_convention
        if time_unit is not UNSET:
            field_dict["time_unit"] = time_unit
        if units is not UNSET:
            field_dict["units"] = units
        if velocity_unit is not UNSET:
            field_dict["velocity_unit"] = velocity_unit

        return field_dict

    def to_multipart(self) -> types.RequestFiles:
        files: types.RequestFiles = []

        files.append(("file", self.file.to_tuple()))

        if not isinstance(self.columns, Unset):
            files.append(("columns", (None, str(self.columns).encode(), "text/plain")))

        if not isinstance(self.force_positive, Unset):
            files.append(("force_positive", (None, str(self.force_positive.value).encode(), "text/plain")))

        if not isinstance(self.force_unit, Unset):
            files.append(("force_unit", (None, str(self.force_unit.value).encode(), "text/plain")))

        if not isinstance(self.offset, Unset):
            files.append(("offset", (None, str(self.offset).encode(), "text/plain")))

        if not isinstance(self.position_increases, Unset):
            files.append(("position_increases", (None, str(self.position_increases.value).encode(), "text/plain")))

        if not isinstance(self.position_unit, Unset):
            files.append(("position_unit", (None, str(self.position_unit.value).encode(), "text/plain")))

        if not isinstance(self.sample_rate_hz, Unset):
            files.append(("sample_rate_hz", (None, str(self.sample_rate_hz).encode(), "text/plain")))

        if not isinstance(self.scale, Unset):
            files.append(("scale", (None, str(self.scale).encode(), "text/plain")))

        if not isinstance(self.sheet, Unset):
            files.append(("sheet", (None, str(self.sheet).encode(), "text/plain")))

        if not isinstance(self.sign_convention, Unset):
            files.append(("sign_convention", (None, str(self.sign_convention.value).encode(), "text/plain")))

        if not isinstance(self.time_unit, Unset):
            files.append(("time_unit", (None, str(self.time_unit.value).encode(), "text/plain")))

        if not isinstance(self.units, Unset):
            files.append(("units", (None, str(self.units).encode(), "text/plain")))

        if not isinstance(self.velocity_unit, Unset):
            files.append(("velocity_unit", (None, str(self.velocity_unit.value).encode(), "text/plain")))

        for prop_name, prop in self.additional_properties.items():
            files.append((prop_name, (None, str(prop).encode(), "text/plain")))

        return files

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        file = File(payload=BytesIO(d.pop("file")))

        columns = d.pop("columns", UNSET)

        _force_positive = d.pop("force_positive", UNSET)
        force_positive: DynoFileUploadForcePositive | Unset
        if isinstance(_force_positive, Unset):
            force_positive = UNSET
        else:
            force_positive = DynoFileUploadForcePositive(_force_positive)

        _force_unit = d.pop("force_unit", UNSET)
        force_unit: DynoFileUploadForceUnit | Unset
        if isinstance(_force_unit, Unset):
            force_unit = UNSET
        else:
            force_unit = DynoFileUploadForceUnit(_force_unit)

        offset = d.pop("offset", UNSET)

        _position_increases = d.pop("position_increases", UNSET)
        position_increases: DynoFileUploadPositionIncreases | Unset
        if isinstance(_position_increases, Unset):
            position_increases = UNSET
        else:
            position_increases = DynoFileUploadPositionIncreases(_position_increases)

        _position_unit = d.pop("position_unit", UNSET)
        position_unit: DynoFileUploadPositionUnit | Unset
        if isinstance(_position_unit, Unset):
            position_unit = UNSET
        else:
            position_unit = DynoFileUploadPositionUnit(_position_unit)

        sample_rate_hz = d.pop("sample_rate_hz", UNSET)

        scale = d.pop("scale", UNSET)

        sheet = d.pop("sheet", UNSET)

        _sign_convention = d.pop("sign_convention", UNSET)
        sign_convention: DynoFileUploadSignConvention | Unset
        if isinstance(_sign_convention, Unset):
            sign_convention = UNSET
        else:
            sign_convention = DynoFileUploadSignConvention(_sign_convention)

        _time_unit = d.pop("time_unit", UNSET)
        time_unit: DynoFileUploadTimeUnit | Unset
        if isinstance(_time_unit, Unset):
            time_unit = UNSET
        else:
            time_unit = DynoFileUploadTimeUnit(_time_unit)

        units = d.pop("units", UNSET)

        _velocity_unit = d.pop("velocity_unit", UNSET)
        velocity_unit: DynoFileUploadVelocityUnit | Unset
        if isinstance(_velocity_unit, Unset):
            velocity_unit = UNSET
        else:
            velocity_unit = DynoFileUploadVelocityUnit(_velocity_unit)

        dyno_file_upload = cls(
            file=file,
            columns=columns,
            force_positive=force_positive,
            force_unit=force_unit,
            offset=offset,
            position_increases=position_increases,
            position_unit=position_unit,
            sample_rate_hz=sample_rate_hz,
            scale=scale,
            sheet=sheet,
            sign_convention=sign_convention,
            time_unit=time_unit,
            units=units,
            velocity_unit=velocity_unit,
        )

        dyno_file_upload.additional_properties = d
        return dyno_file_upload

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
