"""A time-series table (time, position, force; optional velocity, temperature) to a ``DynoLog`` in SI.

Position is centred on the midpoint of its range, x - (max + min) / 2, because dyno software
often logs the absolute actuator or rod position (e.g. 120..146 mm); the offset removed is
recorded. Which way position and force run is decided by ``direction`` (hints, else the static gas
force, gas spring and work); a velocity column takes the position's sign and is then checked against
dx/dt (``sign.velocity_against_position``); temperature goes to kelvin.
"""

from __future__ import annotations

import numpy as np

from . import direction, timebase
from .columns import Column, Selection, calibration, convert, require, unit_of
from .datablock import CellParser, FloatParser, extract, report
from .layout import Layout, Source
from .model import Detected, DynoFormatError, DynoLog, ParseHints
from .sign import sign_record, velocity_against_position

POSITION_NAMES = "Position, Pos, Disp, Displacement, Travel or Stroke"
FORCE_NAMES = "Force or Load"


def _first_cell(source: Source, layout: Layout, index: int) -> str:
    cells = source.block_rows(layout.data_start, layout.data_start + 1)[0]
    return cells[index] if index < len(cells) else ""


def _rate_from_column(
    source: Source, layout: Layout, rate: Column, hints: ParseHints, units: dict[str, dict[str, str]]
) -> float:
    """The sampling rate [Hz] a sample-rate column states in its first data row."""
    cell = _first_cell(source, layout, rate.index).strip()
    problem = FloatParser().problem(cell)
    if problem is not None:
        raise DynoFormatError(
            f"the sample-rate column {rate.name!r} must hold the rate in its first data row: {problem}; "
            f"or give ParseHints.sample_rate_hz",
            line=layout.data_start + 1,
            column=rate.number,
        )
    raw = np.array([float(cell)])
    units["sample_rate"] = unit_of(rate, raw, hints)
    hz = float(convert(rate, raw, hints, units["sample_rate"], np.array([layout.data_start + 1]))[0])
    if not hz > 0:
        raise DynoFormatError(
            f"the sample-rate column {rate.name!r} says {cell}: expected a rate above 0 Hz",
            line=layout.data_start + 1,
            column=rate.number,
        )
    return hz


def build(
    source: Source, layout: Layout, selection: Selection, hints: ParseHints, detected: Detected, names: dict[int, str]
) -> DynoLog:
    header_line = layout.header_line
    position = require(selection, "position", header_line, POSITION_NAMES)
    force = require(selection, "force", header_line, FORCE_NAMES)
    time = selection.used.get("time")
    date = selection.used.get("date")
    if date is not None:
        if time is None:
            time = date
        else:
            detected["ignored_columns"][date.name] = f"date column: the time column {time.name!r} is used"
    velocity = selection.used.get("velocity")
    temperature = selection.used.get("temperature")
    pressure = selection.used.get("pressure")
    rate = selection.used.get("sample_rate")
    # a date column read as the time shows as time
    chosen = {
        "time": time,
        "position": position,
        "velocity": velocity,
        "force": force,
        "temperature": temperature,
        "pressure": pressure,
        "sample_rate": rate,
    }
    # the sample-rate column is read from its first data row only (loggers fill it once)
    used = [c for q, c in chosen.items() if c is not None and q != "sample_rate"]
    detected["columns"] = {c.name: quantity for quantity, c in chosen.items() if c is not None}
    for quantity in ("compression_force", "rebound_force"):
        if quantity in selection.used:
            col = selection.used[quantity]
            detected["ignored_columns"][col.name] = f"{quantity} column without its partner: not a peak-velocity table"

    parsers: dict[int, CellParser] = {c.index: FloatParser() for c in used}
    time_format: str | None = None
    if time is not None:
        parser, time_format = timebase.parser_for(
            _first_cell(source, layout, time.index), layout.data_start + 1, time.number
        )
        if time.quantity == "date" and time_format == "number":
            raise DynoFormatError(
                f"the column {time.name!r} holds numbers, not date-times: name the time "
                f"column 'Time' (with its unit) instead",
                line=header_line,
                column=time.number,
            )
        parsers[time.index] = parser
    block = extract(source, layout.data_start, layout.ncols, parsers, names)
    report(block, detected)
    if block.rows < 2:
        raise DynoFormatError(
            f"expected at least two data rows, found {block.rows}", line=int(block.lines[0]) if block.rows else None
        )

    units: dict[str, dict[str, str]] = {}
    if hints.scale or hints.offset:
        detected["calibration"] = calibration(hints)
    rate_hz = hints.sample_rate_hz
    if rate is not None and time is None:
        rate_hz = _rate_from_column(source, layout, rate, hints, units)
        if hints.sample_rate_hz is not None:
            detected["warnings"].append("ParseHints.sample_rate_hz ignored: the file has a sample-rate column")
    elif rate is not None:
        detected["columns"].pop(rate.name, None)
        detected["ignored_columns"][rate.name] = "sample-rate column: the time column is used"
    note = " (column 1 was taken as time: the table has no names row)" if header_line is None else ""
    if time is not None:
        assert time_format is not None  # set with the time column's parser above
        raw_t = block.values[time.index]
        if time_format == "number":
            units["time"] = unit_of(time, raw_t, hints)
            t_s = convert(time, raw_t, hints, units["time"], block.lines)
            t_s -= t_s[0]
            detected["time_format"] = "milliseconds" if units["time"]["unit"] == "ms" else "seconds"
            detected["time_start"] = float(raw_t[0])
        else:
            t_s = timebase.datetimes_to_seconds(raw_t, time_of_day=time_format == "time of day")
            units["time"] = {"unit": time_format, "source": "cells"}
            detected["time_format"] = time_format
            detected["time_start"] = str(raw_t[0])
            if hints.time_unit is not None:
                detected["warnings"].append(f"ParseHints.time_unit ignored: the time column holds {time_format}s")
        if hints.sample_rate_hz is not None:
            detected["warnings"].append("ParseHints.sample_rate_hz ignored: the file has a time column")
        timebase.check_increasing(t_s, block.lines, time.number, note)
    else:
        if rate_hz is None:
            what = (
                "a table without a names row and with 2 columns is read as position, force"
                if header_line is None
                else "the file has no time column"
            )
            raise DynoFormatError(
                f"{what}: give its sampling rate as ParseHints.sample_rate_hz [Hz], or map a time column with "
                f"ParseHints.columns['time']",
                line=header_line,
            )
        t_s = np.arange(block.rows, dtype=np.float64) / rate_hz
        detected["time_format"] = "sample rate" if rate is None else "sample-rate column"
        detected["sample_rate_hz"] = float(rate_hz)

    raw_x = block.values[position.index]
    units["position"] = unit_of(position, raw_x, hints)
    x_m = convert(position, raw_x, hints, units["position"], block.lines)
    offset = 0.5 * float(x_m.max()) + 0.5 * float(x_m.min())  # halves first: no overflow near 1e308
    x_m = x_m - offset
    detected["position_offset_m"] = offset

    raw_f = block.values[force.index]
    units["force"] = unit_of(force, raw_f, hints)
    force_n = convert(force, raw_f, hints, units["force"], block.lines)
    decision = direction.decide(direction.measure(t_s, x_m, force_n), hints.position_increases, hints.force_direction)
    x_m, force_n = decision.position_sign * x_m, decision.force_sign * force_n
    detected["direction"] = decision.record
    detected["sign_convention"] = sign_record(decision.record["force_positive"])
    detected["warnings"].extend(decision.warnings)
    v_m_s = None
    if velocity is not None:
        raw_v = block.values[velocity.index]
        units["velocity"] = unit_of(velocity, raw_v, hints)
        # the file's velocity follows its position: the position's sign, then the dx/dt check
        v_m_s, detected["velocity_sign"] = velocity_against_position(
            decision.position_sign * convert(velocity, raw_v, hints, units["velocity"], block.lines), t_s, x_m
        )
    temperature_k = None
    if temperature is not None:
        raw_temp = block.values[temperature.index]
        units["temperature"] = unit_of(temperature, raw_temp, hints)
        temperature_k = convert(temperature, raw_temp, hints, units["temperature"], block.lines)
    pressure_pa = None
    if pressure is not None:
        raw_p = block.values[pressure.index]
        units["pressure"] = unit_of(pressure, raw_p, hints)
        pressure_pa = convert(pressure, raw_p, hints, units["pressure"], block.lines)
    detected["units"] = units
    return DynoLog(
        kind="time_series",
        t_s=t_s,
        x_m=x_m,
        v_m_s=v_m_s,
        force_n=force_n,
        temperature_k=temperature_k,
        pressure_pa=pressure_pa,
        metadata=layout.metadata,
        detected=detected,
    )
