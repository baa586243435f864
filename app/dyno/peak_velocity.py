"""Force-velocity (peak-velocity) tables, one row per test speed, to a ``DynoLog`` of kind
``peak_velocity`` in SI: one :class:`~app.dyno.model.FvTable` per setting of the file.

Which columns form which setting, and the table's shape, is told by ``fv_tables``. Then per shape:

- ``compression_rebound`` and ``per_direction``: velocities are peak speeds, so magnitudes: a
  velocity column written all negative is taken by absolute value (recorded); mixed signs are an
  error. Forces follow ``sign.peak_velocity_forces``: compression positive, rebound negative. A
  blank force cell is a direction not measured at that speed; a force beside a blank velocity is
  an error.
- ``direction_column``: the C/R cell gives each row's direction; velocities are taken by magnitude,
  forces as ``peak_velocity_forces`` says.
- ``signed``: the sign gives the direction (``sign.signed_table_directions``).

A table of one setting whose directions share one velocity column and every row keeps the
``pv_*`` arrays of earlier versions, row by row.
"""

from __future__ import annotations

import dataclasses
from pathlib import PurePath

import numpy as np
import numpy.typing as npt

from . import units as U
from .columns import MAX_SI_DEFAULT, Column, Selection, calibration, unit_of
from .datablock import Block, CellParser, FloatParser, extract, report
from .fv_tables import BlankFloatParser, DirectionParser, Pair, SettingColumns, TableLayout, lay_out
from .layout import Layout, Source
from .model import (
    Detected,
    DynoFormatError,
    DynoLog,
    FvTable,
    ParseHints,
    SignConvention,
    SignRecord,
    TableSettingRecord,
)
from .sign import peak_velocity_forces, signed_table_directions

Array = npt.NDArray[np.float64]


def _convention(hints: ParseHints) -> SignConvention:
    force = hints.force_direction
    return "auto" if force == "auto" else "compression_positive" if force == "compression" else "compression_negative"


class _Columns:
    """Each used column's values in SI (NaN where blank), converted once."""

    def __init__(self, block: Block, hints: ParseHints, detected: Detected) -> None:
        self.block, self.hints, self.detected = block, hints, detected
        self.si: dict[int, Array] = {}
        self.units: dict[int, dict[str, str]] = {}
        self.notes: dict[int, str] = {}

    def values(self, col: Column, quantity: str) -> Array:
        if col.index in self.si:
            return self.si[col.index]
        raw = np.asarray(self.block.values[col.index], dtype=np.float64)
        finite = raw[np.isfinite(raw)]
        # a table's calibration applies to every column of its role (each force column of each
        # setting), before the unit: (value * scale + offset) in the unit, as for a time series
        scale = (self.hints.scale or {}).get(quantity, 1.0)  # type: ignore[call-overload]
        offset = (self.hints.offset or {}).get(quantity, 0.0)  # type: ignore[call-overload]
        with np.errstate(over="ignore", invalid="ignore"):
            scaled = finite * scale + offset
        entry = unit_of(dataclasses.replace(col, quantity=quantity), scaled[np.isfinite(scaled)], self.hints)
        self.units[col.index] = entry
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow is found below, by its row
            si = U.to_si(raw * scale + offset, quantity, entry["unit"])
            beyond = np.flatnonzero(np.abs(si) > MAX_SI_DEFAULT)
        if beyond.size:
            k = int(beyond[0])
            raise DynoFormatError(
                f"{raw[k]:g} {entry['unit']} in column {col.name!r} is beyond any dyno's range: check the column's "
                f"unit (ParseHints.units[{quantity!r}])",
                line=int(self.block.lines[k]),
                column=col.number,
            )
        self.si[col.index] = si
        return si

    def magnitudes(self, col: Column) -> Array:
        """A velocity column of peak speeds: all negative is taken by magnitude, mixed signs refused."""
        v = self.values(col, "velocity")
        given = v[np.isfinite(v)]
        if np.any(given < 0):
            if np.all(given <= 0):
                self.notes[col.index] = "velocities given negative: magnitudes used"
                return -v
            first = np.sign(given[given != 0][0])
            k = int(np.flatnonzero(np.sign(v) == -first)[0])
            raise DynoFormatError(
                f"peak velocities change sign ({self.block.values[col.index][k]:g}) in {col.name!r}: expected "
                f"magnitudes, one row per test speed; a signed table has one force column per setting "
                f"(or map its columns with ParseHints.columns)",
                line=int(self.block.lines[k]),
                column=col.number,
            )
        return v


def _points(cols: _Columns, pair: Pair, speeds: Array) -> tuple[Array, Array, npt.NDArray[np.bool_]]:
    """(velocity, force, rows kept) of a pair: the rows where both are given (blanks are read only in a
    table with a velocity column per direction); one of the two blank is refused."""
    force = cols.values(pair.force.column, "force")
    kept = np.isfinite(force) & np.isfinite(speeds)
    for given, blank, what in ((force, speeds, "velocity"), (speeds, force, "force")):
        alone = np.flatnonzero(np.isfinite(given) & ~np.isfinite(blank))
        if alone.size:
            k = int(alone[0])
            col = pair.velocity.column if what == "velocity" else pair.force.column
            other = pair.force.column if what == "velocity" else pair.velocity.column
            raise DynoFormatError(
                f"{col.name!r} is blank beside {cols.block.values[other.index][k]:g} in {other.name!r}: a pair of "
                f"columns is given or blank together",
                line=int(cols.block.lines[k]),
                column=col.number,
            )
    return speeds[kept], force[kept], kept


def _by_direction(
    cols: _Columns, setting: SettingColumns, convention: SignConvention
) -> tuple[FvTable, SignRecord, str]:
    comp_v = comp_f = reb_v = reb_f = np.zeros(0)
    columns: dict[str, str] = {}
    if setting.compression is not None:
        p = setting.compression
        comp_v, comp_f, _ = _points(cols, p, cols.magnitudes(p.velocity.column))
        columns |= {"compression_velocity": p.velocity.column.name, "compression_force": p.force.column.name}
    if setting.rebound is not None:
        p = setting.rebound
        reb_v, reb_f, _ = _points(cols, p, cols.magnitudes(p.velocity.column))
        columns |= {"rebound_velocity": p.velocity.column.name, "rebound_force": p.force.column.name}
    comp_f, reb_f, record, note = peak_velocity_forces(comp_f, reb_f, convention)
    return FvTable(setting.label, comp_v, comp_f, reb_v, reb_f, columns), record, note


def _with_direction_column(
    cols: _Columns, setting: SettingColumns, direction: npt.NDArray[np.int8], column: Column, convention: SignConvention
) -> tuple[FvTable, SignRecord, str]:
    assert setting.signed is not None
    pair = setting.signed
    v = cols.values(pair.velocity.column, "velocity")
    speed, force, kept = _points(cols, pair, v)
    if np.any(speed < 0):
        cols.notes[pair.velocity.column.index] = "signed velocities: magnitudes used, the direction column says which"
    speed = np.abs(speed)
    comp = direction[kept] > 0
    comp_f, reb_f, record, note = peak_velocity_forces(force[comp], force[~comp], convention)
    columns = {"velocity": pair.velocity.column.name, "force": pair.force.column.name, "direction": column.name}
    return FvTable(setting.label, speed[comp], comp_f, speed[~comp], reb_f, columns), record, note


def _signed(
    cols: _Columns, setting: SettingColumns, hints: ParseHints, detected: Detected
) -> tuple[FvTable, SignRecord, str]:
    assert setting.signed is not None
    pair = setting.signed
    v, force, kept = _points(cols, pair, cols.values(pair.velocity.column, "velocity"))
    lines = cols.block.lines[kept]
    zero = v == 0
    if zero.any():
        detected["warnings"].append(
            f"{int(zero.sum())} row(s) of {pair.force.column.name!r} at zero velocity (line {int(lines[zero][0])}): "
            f"no direction, left out"
        )
        v, force, lines = v[~zero], force[~zero], lines[~zero]
    compression, sign, record = signed_table_directions(
        v, force, hints.force_direction, pair.force.column.name, pair.force.column.number, [int(n) for n in lines]
    )
    speed, thesis_force = np.abs(v), sign * force
    columns = {"velocity": pair.velocity.column.name, "force": pair.force.column.name}
    table = FvTable(
        setting.label, speed[compression], thesis_force[compression], speed[~compression], thesis_force[~compression]
    )
    return dataclasses.replace(table, columns=columns), record, "signed: the sign gives the direction"


def _parsers(layout: TableLayout) -> dict[int, CellParser]:
    number = BlankFloatParser if layout.shape == "per_direction" else FloatParser
    parsers: dict[int, CellParser] = {tc.column.index: number() for tc in layout.used}
    if layout.direction is not None:
        parsers[layout.direction.column.index] = DirectionParser()
    return parsers


def build(
    source: Source, layout: Layout, selection: Selection, hints: ParseHints, detected: Detected, names: dict[int, str]
) -> DynoLog:
    table = lay_out(selection, layout.header_line)
    for tc in table.used:  # select() kept one column per quantity; a table may use several
        detected["ignored_columns"].pop(tc.column.name, None)
    detected["ignored_columns"] |= table.ignored
    for quantity, col in selection.used.items():
        if quantity in ("time", "position") and col.name not in detected["ignored_columns"]:
            detected["ignored_columns"][col.name] = f"{quantity} column: not used in a force-velocity table"
    detected["columns"] = {tc.column.name: tc.quantity for tc in table.used}
    block = extract(source, layout.data_start, layout.ncols, _parsers(table), names)
    report(block, detected)
    if block.rows < 1:
        raise DynoFormatError("no data rows in the peak-velocity table", line=layout.header_line)
    cols = _Columns(block, hints, detected)
    convention = _convention(hints)
    tables: list[FvTable] = []
    records: list[TableSettingRecord] = []
    notes: list[str] = []
    for setting in table.settings:
        if table.direction is not None:
            direction = block.values[table.direction.column.index]
            fv, record, note = _with_direction_column(cols, setting, direction, table.direction.column, convention)
        elif table.shape == "signed":
            fv, record, note = _signed(cols, setting, hints, detected)
        else:
            fv, record, note = _by_direction(cols, setting, convention)
        tables.append(fv)
        notes.append(note)
        units = {role: cols.units[c.index]["unit"] for role, c in _columns_of(setting).items()}
        records.append(
            {
                "label": fv.label,
                "columns": fv.columns,
                "points": fv.points,
                "max_velocity_m_s": _fastest(fv),
                "sign_convention": record,
                "units": units,
            }
        )
        if fv.compression_force_n.size and float(np.median(fv.compression_force_n)) < 0:
            detected["warnings"].append(
                f"compression forces of {fv.label or 'the table'!r} are negative after the sign convention was applied"
            )
    detected["units"] = _units(table, cols)
    if hints.scale or hints.offset:
        detected["calibration"] = calibration(hints)
    detected["sign_convention"] = records[0]["sign_convention"]
    detected["rebound_force"] = notes[0]
    velocity_notes = set(cols.notes.values())
    if velocity_notes:
        detected["velocity_note"] = "; ".join(sorted(velocity_notes))
    detected["table"] = {"shape": table.shape, "settings": records}
    if hints.position_increases != "auto":
        detected["warnings"].append("ParseHints.position_increases ignored: a peak-velocity table has no position")
    return DynoLog(
        kind="peak_velocity",
        tables=tuple(tables),
        metadata=layout.metadata,
        detected=detected,
        **_rows(table, tables, block.rows),
    )


def _fastest(fv: FvTable) -> float:
    """The setting's fastest point [m/s] (0 without points): the submission bounds its tests by it."""
    speeds = np.concatenate([fv.compression_velocity_m_s, fv.rebound_velocity_m_s])
    return float(np.max(speeds)) if speeds.size else 0.0


def _columns_of(setting: SettingColumns) -> dict[str, Column]:
    out: dict[str, Column] = {}
    for name, pair in (("compression", setting.compression), ("rebound", setting.rebound), ("", setting.signed)):
        if pair is not None:
            prefix = f"{name}_" if name else ""
            out[f"{prefix}velocity"] = pair.velocity.column
            out[f"{prefix}force"] = pair.force.column
    return out


def _units(table: TableLayout, cols: _Columns) -> dict[str, dict[str, str]]:
    """Units by quantity, as earlier versions reported them (velocity, compression_force,
    rebound_force, or force), from the first column of each."""
    units: dict[str, dict[str, str]] = {}
    for tc in table.used:
        if tc.column.index not in cols.units:
            continue
        units.setdefault(tc.quantity, cols.units[tc.column.index])
    return units


def _rows(table: TableLayout, tables: list[FvTable], rows: int) -> dict[str, Array]:
    """The ``pv_*`` arrays of earlier versions, for a one-setting table whose directions share one
    velocity column and every row: {} otherwise."""
    if len(tables) != 1 or table.shape != "compression_rebound":
        return {}
    fv = tables[0]
    if fv.points != {"compression": rows, "rebound": rows}:
        return {}
    return {
        "pv_velocity_m_s": fv.compression_velocity_m_s,
        "pv_compression_force_n": fv.compression_force_n,
        "pv_rebound_force_n": fv.rebound_force_n,
    }


def name_settings(log: DynoLog, filename: str) -> DynoLog:
    """A table's settings with an empty label named after the file (``shock_12clicks.csv`` ->
    ``shock_12clicks``): a file per setting names its setting so."""
    if log.kind != "peak_velocity" or all(t.label for t in log.tables):
        return log
    stem = PurePath(filename).stem or "table"
    tables = tuple(t if t.label else dataclasses.replace(t, label=stem) for t in log.tables)
    for record in log.detected.get("table", {}).get("settings", []):
        if not record["label"]:
            record["label"] = stem
    return dataclasses.replace(log, tables=tables)
