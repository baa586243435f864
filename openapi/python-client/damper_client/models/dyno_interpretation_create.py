from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.dyno_interpretation_create_force_positive import DynoInterpretationCreateForcePositive
from ..models.dyno_interpretation_create_force_unit_type_0 import DynoInterpretationCreateForceUnitType0
from ..models.dyno_interpretation_create_position_increases import DynoInterpretationCreatePositionIncreases
from ..models.dyno_interpretation_create_position_unit_type_0 import DynoInterpretationCreatePositionUnitType0
from ..models.dyno_interpretation_create_sign_convention import DynoInterpretationCreateSignConvention
from ..models.dyno_interpretation_create_time_unit_type_0 import DynoInterpretationCreateTimeUnitType0
from ..models.dyno_interpretation_create_velocity_unit_type_0 import DynoInterpretationCreateVelocityUnitType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.dyno_interpretation_create_columns_type_0 import DynoInterpretationCreateColumnsType0
    from ..models.dyno_interpretation_create_offset_type_0 import DynoInterpretationCreateOffsetType0
    from ..models.dyno_interpretation_create_scale_type_0 import DynoInterpretationCreateScaleType0
    from ..models.dyno_interpretation_create_units_type_0 import DynoInterpretationCreateUnitsType0


T = TypeVar("T", bound="DynoInterpretationCreate")


@_attrs_define
class DynoInterpretationCreate:
    """Parse options for reading a stored dyno file again: the names and meanings of the upload's
    form fields, the mappings as JSON objects rather than JSON text.

        Attributes:
            columns (DynoInterpretationCreateColumnsType0 | None | Unset): Which file column is which role: a column name as
                in the names row, or a column number (1 = first). Mapped columns replace the guessed ones; a table without a
                names row needs it. [-]
            force_positive (DynoInterpretationCreateForcePositive | Unset): In which direction the file's force is positive;
                auto decides from the static gas force where the data allow. sign_convention is the older name of this option.
                Default: DynoInterpretationCreateForcePositive.AUTO.
            force_unit (DynoInterpretationCreateForceUnitType0 | None | Unset): Unit of the force column.
            offset (DynoInterpretationCreateOffsetType0 | None | Unset): Added per role after the scale, in the role's unit
                (value * scale + offset). [the role's unit]
            position_increases (DynoInterpretationCreatePositionIncreases | Unset): Which way the file's position grows:
                'compression' (rod going in) or 'extension'; auto decides from the gas force where the data allow. Default:
                DynoInterpretationCreatePositionIncreases.AUTO.
            position_unit (DynoInterpretationCreatePositionUnitType0 | None | Unset): Unit of the position column.
            sample_rate_hz (float | None | Unset): Sampling rate [Hz] for files without a time column.
            scale (DynoInterpretationCreateScaleType0 | None | Unset): Factor per role applied to the file's numbers (raw
                counts or volts to the unit). [the role's unit per unit of the file's numbers]
            sheet (int | None | str | Unset): Workbook sheet to read: its name, or its number (1 = first). Default: the
                first with data. [-]
            sign_convention (DynoInterpretationCreateSignConvention | Unset): Whether compression force is positive in the
                file; auto detects it where the data allow. Default: DynoInterpretationCreateSignConvention.AUTO.
            time_unit (DynoInterpretationCreateTimeUnitType0 | None | Unset): Unit of the time column when the file has
                none.
            units (DynoInterpretationCreateUnitsType0 | None | Unset): Unit per role (e.g. lbs, kgf, kp, g, in, ips, cm/s,
                mm/s, bar, Hz); replaces the unit the file states. With a scale, the unit of the scaled values.
            velocity_unit (DynoInterpretationCreateVelocityUnitType0 | None | Unset): Unit of the velocity column.
    """

    columns: DynoInterpretationCreateColumnsType0 | None | Unset = UNSET
    force_positive: DynoInterpretationCreateForcePositive | Unset = DynoInterpretationCreateForcePositive.AUTO
    force_unit: DynoInterpretationCreateForceUnitType0 | None | Unset = UNSET
    offset: DynoInterpretationCreateOffsetType0 | None | Unset = UNSET
    position_increases: DynoInterpretationCreatePositionIncreases | Unset = (
        DynoInterpretationCreatePositionIncreases.AUTO
    )
    position_unit: DynoInterpretationCreatePositionUnitType0 | None | Unset = UNSET
    sample_rate_hz: float | None | Unset = UNSET
    scale: DynoInterpretationCreateScaleType0 | None | Unset = UNSET
    sheet: int | None | str | Unset = UNSET
    sign_convention: DynoInterpretationCreateSignConvention | Unset = DynoInterpretationCreateSignConvention.AUTO
    time_unit: DynoInterpretationCreateTimeUnitType0 | None | Unset = UNSET
    units: DynoInterpretationCreateUnitsType0 | None | Unset = UNSET
    velocity_unit: DynoInterpretationCreateVelocityUnitType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.dyno_interpretation_create_columns_type_0 import DynoInterpretationCreateColumnsType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_offset_type_0 import DynoInterpretationCreateOffsetType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_scale_type_0 import DynoInterpretationCreateScaleType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_units_type_0 import DynoInterpretationCreateUnitsType0  # noqa: PLC0415

        columns: dict[str, Any] | None | Unset
        if isinstance(self.columns, Unset):
            columns = UNSET
        elif isinstance(self.columns, DynoInterpretationCreateColumnsType0):
            columns = self.columns.to_dict()
        else:
            columns = self.columns

        force_positive: str | Unset = UNSET
        if not isinstance(self.force_positive, Unset):
            force_positive = self.force_positive.value

        force_unit: None | str | Unset
        if isinstance(self.force_unit, Unset):
            force_unit = UNSET
        elif isinstance(self.force_unit, DynoInterpretationCreateForceUnitType0):
            force_unit = self.force_unit.value
        else:
            force_unit = self.force_unit

        offset: dict[str, Any] | None | Unset
        if isinstance(self.offset, Unset):
            offset = UNSET
        elif isinstance(self.offset, DynoInterpretationCreateOffsetType0):
            offset = self.offset.to_dict()
        else:
            offset = self.offset

        position_increases: str | Unset = UNSET
        if not isinstance(self.position_increases, Unset):
            position_increases = self.position_increases.value

        position_unit: None | str | Unset
        if isinstance(self.position_unit, Unset):
            position_unit = UNSET
        elif isinstance(self.position_unit, DynoInterpretationCreatePositionUnitType0):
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
        elif isinstance(self.scale, DynoInterpretationCreateScaleType0):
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
        elif isinstance(self.time_unit, DynoInterpretationCreateTimeUnitType0):
            time_unit = self.time_unit.value
        else:
            time_unit = self.time_unit

        units: dict[str, Any] | None | Unset
        if isinstance(self.units, Unset):
            units = UNSET
        elif isinstance(self.units, DynoInterpretationCreateUnitsType0):
            units = self.units.to_dict()
        else:
            units = self.units

        velocity_unit: None | str | Unset
        if isinstance(self.velocity_unit, Unset):
            velocity_unit = UNSET
        elif isinstance(self.velocity_unit, DynoInterpretationCreateVelocityUnitType0):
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
        from ..models.dyno_interpretation_create_columns_type_0 import DynoInterpretationCreateColumnsType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_offset_type_0 import DynoInterpretationCreateOffsetType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_scale_type_0 import DynoInterpretationCreateScaleType0  # noqa: PLC0415
        from ..models.dyno_interpretation_create_units_type_0 import DynoInterpretationCreateUnitsType0  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_columns(data: object) -> DynoInterpretationCreateColumnsType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                columns_type_0 = DynoInterpretationCreateColumnsType0.from_dict(data)

                return columns_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateColumnsType0 | None | Unset, data)

        columns = _parse_columns(d.pop("columns", UNSET))

        _force_positive = d.pop("force_positive", UNSET)
        force_positive: DynoInterpretationCreateForcePositive | Unset
        if isinstance(_force_positive, Unset):
            force_positive = UNSET
        else:
            force_positive = DynoInterpretationCreateForcePositive(_force_positive)

        def _parse_force_unit(data: object) -> DynoInterpretationCreateForceUnitType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                force_unit_type_0 = DynoInterpretationCreateForceUnitType0(data)

                return force_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateForceUnitType0 | None | Unset, data)

        force_unit = _parse_force_unit(d.pop("force_unit", UNSET))

        def _parse_offset(data: object) -> DynoInterpretationCreateOffsetType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                offset_type_0 = DynoInterpretationCreateOffsetType0.from_dict(data)

                return offset_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateOffsetType0 | None | Unset, data)

        offset = _parse_offset(d.pop("offset", UNSET))

        _position_increases = d.pop("position_increases", UNSET)
        position_increases: DynoInterpretationCreatePositionIncreases | Unset
        if isinstance(_position_increases, Unset):
            position_increases = UNSET
        else:
            position_increases = DynoInterpretationCreatePositionIncreases(_position_increases)

        def _parse_position_unit(data: object) -> DynoInterpretationCreatePositionUnitType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                position_unit_type_0 = DynoInterpretationCreatePositionUnitType0(data)

                return position_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreatePositionUnitType0 | None | Unset, data)

        position_unit = _parse_position_unit(d.pop("position_unit", UNSET))

        def _parse_sample_rate_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sample_rate_hz = _parse_sample_rate_hz(d.pop("sample_rate_hz", UNSET))

        def _parse_scale(data: object) -> DynoInterpretationCreateScaleType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                scale_type_0 = DynoInterpretationCreateScaleType0.from_dict(data)

                return scale_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateScaleType0 | None | Unset, data)

        scale = _parse_scale(d.pop("scale", UNSET))

        def _parse_sheet(data: object) -> int | None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | str | Unset, data)

        sheet = _parse_sheet(d.pop("sheet", UNSET))

        _sign_convention = d.pop("sign_convention", UNSET)
        sign_convention: DynoInterpretationCreateSignConvention | Unset
        if isinstance(_sign_convention, Unset):
            sign_convention = UNSET
        else:
            sign_convention = DynoInterpretationCreateSignConvention(_sign_convention)

        def _parse_time_unit(data: object) -> DynoInterpretationCreateTimeUnitType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                time_unit_type_0 = DynoInterpretationCreateTimeUnitType0(data)

                return time_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateTimeUnitType0 | None | Unset, data)

        time_unit = _parse_time_unit(d.pop("time_unit", UNSET))

        def _parse_units(data: object) -> DynoInterpretationCreateUnitsType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                units_type_0 = DynoInterpretationCreateUnitsType0.from_dict(data)

                return units_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateUnitsType0 | None | Unset, data)

        units = _parse_units(d.pop("units", UNSET))

        def _parse_velocity_unit(data: object) -> DynoInterpretationCreateVelocityUnitType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                velocity_unit_type_0 = DynoInterpretationCreateVelocityUnitType0(data)

                return velocity_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynoInterpretationCreateVelocityUnitType0 | None | Unset, data)

        velocity_unit = _parse_velocity_unit(d.pop("velocity_unit", UNSET))

        dyno_interpretation_create = cls(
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

        return dyno_interpretation_create
