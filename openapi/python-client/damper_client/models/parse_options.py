from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.parse_options_force_positive import ParseOptionsForcePositive
from ..models.parse_options_force_unit_type_0 import ParseOptionsForceUnitType0
from ..models.parse_options_position_increases import ParseOptionsPositionIncreases
from ..models.parse_options_position_unit_type_0 import ParseOptionsPositionUnitType0
from ..models.parse_options_sign_convention import ParseOptionsSignConvention
from ..models.parse_options_time_unit_type_0 import ParseOptionsTimeUnitType0
from ..models.parse_options_velocity_unit_type_0 import ParseOptionsVelocityUnitType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.parse_options_columns_type_0 import ParseOptionsColumnsType0
    from ..models.parse_options_offset_type_0 import ParseOptionsOffsetType0
    from ..models.parse_options_scale_type_0 import ParseOptionsScaleType0
    from ..models.parse_options_units_type_0 import ParseOptionsUnitsType0


T = TypeVar("T", bound="ParseOptions")


@_attrs_define
class ParseOptions:
    """The parse options of a dyno file: ParseHints, whose descriptions the HTTP document completes
    with the units of the mapping fields (numbers there are column numbers, factors and offsets).

        Attributes:
            columns (None | ParseOptionsColumnsType0 | Unset): Which file column is which role: a column name as in the
                names row, or a column number (1 = first). Mapped columns replace the guessed ones; a table without a names row
                needs it. [-]
            force_positive (ParseOptionsForcePositive | Unset): In which direction the file's force is positive; auto
                decides from the static gas force where the data allow. sign_convention is the older name of this option.
                Default: ParseOptionsForcePositive.AUTO.
            force_unit (None | ParseOptionsForceUnitType0 | Unset): Unit of the force column.
            offset (None | ParseOptionsOffsetType0 | Unset): Added per role after the scale, in the role's unit (value *
                scale + offset). [the role's unit]
            position_increases (ParseOptionsPositionIncreases | Unset): Which way the file's position grows: 'compression'
                (rod going in) or 'extension'; auto decides from the gas force where the data allow. Default:
                ParseOptionsPositionIncreases.AUTO.
            position_unit (None | ParseOptionsPositionUnitType0 | Unset): Unit of the position column.
            sample_rate_hz (float | None | Unset): Sampling rate [Hz] for files without a time column.
            scale (None | ParseOptionsScaleType0 | Unset): Factor per role applied to the file's numbers (raw counts or
                volts to the unit). [the role's unit per unit of the file's numbers]
            sheet (int | None | str | Unset): Workbook sheet to read: its name, or its number (1 = first). Default: the
                first with data. [-]
            sign_convention (ParseOptionsSignConvention | Unset): Whether compression force is positive in the file; auto
                detects it where the data allow. Default: ParseOptionsSignConvention.AUTO.
            time_unit (None | ParseOptionsTimeUnitType0 | Unset): Unit of the time column when the file has none.
            units (None | ParseOptionsUnitsType0 | Unset): Unit per role (e.g. lbs, kgf, kp, g, in, ips, cm/s, mm/s, bar,
                Hz); replaces the unit the file states. With a scale, the unit of the scaled values.
            velocity_unit (None | ParseOptionsVelocityUnitType0 | Unset): Unit of the velocity column.
    """

    columns: None | ParseOptionsColumnsType0 | Unset = UNSET
    force_positive: ParseOptionsForcePositive | Unset = ParseOptionsForcePositive.AUTO
    force_unit: None | ParseOptionsForceUnitType0 | Unset = UNSET
    offset: None | ParseOptionsOffsetType0 | Unset = UNSET
    position_increases: ParseOptionsPositionIncreases | Unset = ParseOptionsPositionIncreases.AUTO
    position_unit: None | ParseOptionsPositionUnitType0 | Unset = UNSET
    sample_rate_hz: float | None | Unset = UNSET
    scale: None | ParseOptionsScaleType0 | Unset = UNSET
    sheet: int | None | str | Unset = UNSET
    sign_convention: ParseOptionsSignConvention | Unset = ParseOptionsSignConvention.AUTO
    time_unit: None | ParseOptionsTimeUnitType0 | Unset = UNSET
    units: None | ParseOptionsUnitsType0 | Unset = UNSET
    velocity_unit: None | ParseOptionsVelocityUnitType0 | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.parse_options_columns_type_0 import ParseOptionsColumnsType0  # noqa: PLC0415
        from ..models.parse_options_offset_type_0 import ParseOptionsOffsetType0  # noqa: PLC0415
        from ..models.parse_options_scale_type_0 import ParseOptionsScaleType0  # noqa: PLC0415
        from ..models.parse_options_units_type_0 import ParseOptionsUnitsType0  # noqa: PLC0415

        columns: dict[str, Any] | None | Unset
        if isinstance(self.columns, Unset):
            columns = UNSET
        elif isinstance(self.columns, ParseOptionsColumnsType0):
            columns = self.columns.to_dict()
        else:
            columns = self.columns

        force_positive: str | Unset = UNSET
        if not isinstance(self.force_positive, Unset):
            force_positive = self.force_positive.value

        force_unit: None | str | Unset
        if isinstance(self.force_unit, Unset):
            force_unit = UNSET
        elif isinstance(self.force_unit, ParseOptionsForceUnitType0):
            force_unit = self.force_unit.value
        else:
            force_unit = self.force_unit

        offset: dict[str, Any] | None | Unset
        if isinstance(self.offset, Unset):
            offset = UNSET
        elif isinstance(self.offset, ParseOptionsOffsetType0):
            offset = self.offset.to_dict()
        else:
            offset = self.offset

        position_increases: str | Unset = UNSET
        if not isinstance(self.position_increases, Unset):
            position_increases = self.position_increases.value

        position_unit: None | str | Unset
        if isinstance(self.position_unit, Unset):
            position_unit = UNSET
        elif isinstance(self.position_unit, ParseOptionsPositionUnitType0):
            position_unit = self.position_unit.value
        else:
            position_unit = self.position_unit

        sample_rate_hz: float | None | Unset
        if isinstance(self.sample_rate_hz, Unset):
            sample_rate_hz = UNSET
        else:
            sample_rate_hz = self.sample_rate_hz

        scale: dict[str, Any] | None | Unset
        if isinstance(self.scale, Unset):
            scale = UNSET
        elif isinstance(self.scale, ParseOptionsScaleType0):
            scale = self.scale.to_dict()
        else:
            scale = self.scale

        sheet: int | None | str | Unset
        if isinstance(self.sheet, Unset):
            sheet = UNSET
        else:
            sheet = self.sheet

        sign_convention: str | Unset = UNSET
        if not isinstance(self.sign_convention, Unset):
            sign_convention = self.sign_convention.value

        time_unit: None | str | Unset
        if isinstance(self.time_unit, Unset):
            time_unit = UNSET
        elif isinstance(self.time_unit, ParseOptionsTimeUnitType0):
            time_unit = self.time_unit.value
        else:
            time_unit = self.time_unit

        units: dict[str, Any] | None | Unset
        if isinstance(self.units, Unset):
            units = UNSET
        elif isinstance(self.units, ParseOptionsUnitsType0):
            units = self.units.to_dict()
        else:
            units = self.units

        velocity_unit: None | str | Unset
        if isinstance(self.velocity_unit, Unset):
            velocity_unit = UNSET
        elif isinstance(self.velocity_unit, ParseOptionsVelocityUnitType0):
            velocity_unit = self.velocity_unit.value
        else:
            velocity_unit = self.velocity_unit

        field_dict: dict[str, Any] = {}

        field_dict.update({})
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

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.parse_options_columns_type_0 import ParseOptionsColumnsType0  # noqa: PLC0415
        from ..models.parse_options_offset_type_0 import ParseOptionsOffsetType0  # noqa: PLC0415
        from ..models.parse_options_scale_type_0 import ParseOptionsScaleType0  # noqa: PLC0415
        from ..models.parse_options_units_type_0 import ParseOptionsUnitsType0  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_columns(data: object) -> None | ParseOptionsColumnsType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                columns_type_0 = ParseOptionsColumnsType0.from_dict(data)

                return columns_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsColumnsType0 | Unset, data)

        columns = _parse_columns(d.pop("columns", UNSET))

        _force_positive = d.pop("force_positive", UNSET)
        force_positive: ParseOptionsForcePositive | Unset
        if isinstance(_force_positive, Unset):
            force_positive = UNSET
        else:
            force_positive = ParseOptionsForcePositive(_force_positive)

        def _parse_force_unit(data: object) -> None | ParseOptionsForceUnitType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                force_unit_type_0 = ParseOptionsForceUnitType0(data)

                return force_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsForceUnitType0 | Unset, data)

        force_unit = _parse_force_unit(d.pop("force_unit", UNSET))

        def _parse_offset(data: object) -> None | ParseOptionsOffsetType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                offset_type_0 = ParseOptionsOffsetType0.from_dict(data)

                return offset_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsOffsetType0 | Unset, data)

        offset = _parse_offset(d.pop("offset", UNSET))

        _position_increases = d.pop("position_increases", UNSET)
        position_increases: ParseOptionsPositionIncreases | Unset
        if isinstance(_position_increases, Unset):
            position_increases = UNSET
        else:
            position_increases = ParseOptionsPositionIncreases(_position_increases)

        def _parse_position_unit(data: object) -> None | ParseOptionsPositionUnitType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                position_unit_type_0 = ParseOptionsPositionUnitType0(data)

                return position_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsPositionUnitType0 | Unset, data)

        position_unit = _parse_position_unit(d.pop("position_unit", UNSET))

        def _parse_sample_rate_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sample_rate_hz = _parse_sample_rate_hz(d.pop("sample_rate_hz", UNSET))

        def _parse_scale(data: object) -> None | ParseOptionsScaleType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                scale_type_0 = ParseOptionsScaleType0.from_dict(data)

                return scale_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsScaleType0 | Unset, data)

        scale = _parse_scale(d.pop("scale", UNSET))

        def _parse_sheet(data: object) -> int | None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | str | Unset, data)

        sheet = _parse_sheet(d.pop("sheet", UNSET))

        _sign_convention = d.pop("sign_convention", UNSET)
        sign_convention: ParseOptionsSignConvention | Unset
        if isinstance(_sign_convention, Unset):
            sign_convention = UNSET
        else:
            sign_convention = ParseOptionsSignConvention(_sign_convention)

        def _parse_time_unit(data: object) -> None | ParseOptionsTimeUnitType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                time_unit_type_0 = ParseOptionsTimeUnitType0(data)

                return time_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsTimeUnitType0 | Unset, data)

        time_unit = _parse_time_unit(d.pop("time_unit", UNSET))

        def _parse_units(data: object) -> None | ParseOptionsUnitsType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                units_type_0 = ParseOptionsUnitsType0.from_dict(data)

                return units_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsUnitsType0 | Unset, data)

        units = _parse_units(d.pop("units", UNSET))

        def _parse_velocity_unit(data: object) -> None | ParseOptionsVelocityUnitType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                velocity_unit_type_0 = ParseOptionsVelocityUnitType0(data)

                return velocity_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ParseOptionsVelocityUnitType0 | Unset, data)

        velocity_unit = _parse_velocity_unit(d.pop("velocity_unit", UNSET))

        parse_options = cls(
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

        return parse_options
