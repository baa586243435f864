"""The time column: seconds, milliseconds, date-times or times of day -> t [s] from the first sample.

Formats (told from the first data cell of the time column):

- a number: seconds or milliseconds (unit from the file, the hint, else ``units.guess_unit``);
- ISO 8601 date-time, with a space or ``T`` and up to microseconds (``2024-05-01 10:15:02.123456``,
  ``2024-05-01T10:15:02.123456``, a trailing ``Z`` is accepted), parsed by numpy in one call;
- day.month.year date-time (``01.05.2024 10:15:02.123456``);
- a time of day (``10:15:02.123456``); a step back of more than 12 h is taken as midnight passing.

Without a time column the time base is ``arange(n) / ParseHints.sample_rate_hz``. The time must
increase strictly from row to row; where it does not, the error names the line.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from . import cells as C
from .datablock import CellParser, FloatParser
from .model import DynoFormatError

_DOTTED = re.compile(r"(\d{1,2})\.(\d{1,2})\.(\d{4})[ T](\d{1,2}):(\d{2})(?::(\d{2})([.,]\d+)?)?")
_DAY_S = 86_400.0


def _datetimes(cells: Sequence[str]) -> npt.NDArray[np.datetime64]:
    """numpy's datetime64 parse; its warnings (time zones, trailing junk) count as failures."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return np.array(cells, dtype="datetime64[us]")
        except (UserWarning, DeprecationWarning) as exc:
            raise ValueError(str(exc)) from None


def _iso(cell: str) -> str:
    cell = cell.strip().replace(",", ".")
    return cell.removesuffix("Z")


class IsoDateTimeParser:
    """ISO 8601 date-times -> datetime64[us]."""

    example = "2024-05-01 10:15:02.123456"

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.datetime64]:
        try:
            return _datetimes(cells)
        except ValueError:
            return _datetimes([_iso(c) for c in cells])

    def problem(self, cell: str) -> str | None:
        if C.time_kind(cell) == "iso":
            try:
                _datetimes([_iso(cell)])
                return None
            except ValueError:
                pass
        return (
            f"expected a date-time like {self.example}, got {cell.strip()!r}"
            if cell.strip()
            else f"expected a date-time like {self.example}, got an empty cell"
        )


class DottedDateTimeParser(IsoDateTimeParser):
    """day.month.year date-times -> datetime64[us]."""

    example = "01.05.2024 10:15:02.123456"

    @staticmethod
    def _to_iso(cell: str) -> str:
        m = _DOTTED.fullmatch(cell.strip())
        if m is None:
            return cell
        day, month, year, hour, minute, second, fraction = m.groups()
        return (
            f"{year}-{int(month):02d}-{int(day):02d}T{int(hour):02d}:{minute}:{second or '00'}"
            f"{(fraction or '').replace(',', '.')}"
        )

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.datetime64]:
        return _datetimes([self._to_iso(c) for c in cells])

    def problem(self, cell: str) -> str | None:
        try:
            if C.time_kind(cell) == "dotted":
                _datetimes([self._to_iso(cell)])
                return None
        except ValueError:
            pass
        return f"expected a date-time like {self.example}, got {cell.strip()!r}"


class TimeOfDayParser(IsoDateTimeParser):
    """HH:MM:SS.ffffff -> datetime64[us] on 1970-01-01 (midnight passing is undone later)."""

    example = "10:15:02.123456"

    @staticmethod
    def _to_iso(cell: str) -> str:
        cell = cell.strip().replace(",", ".")
        return f"1970-01-01T{'0' if cell[1:2] == ':' else ''}{cell}"

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.datetime64]:
        return _datetimes([self._to_iso(c) for c in cells])

    def problem(self, cell: str) -> str | None:
        try:
            if C.time_kind(cell) == "time_of_day":
                _datetimes([self._to_iso(cell)])
                return None
        except ValueError:
            pass
        return f"expected a time of day like {self.example}, got {cell.strip()!r}"


def parser_for(first_cell: str, line: int, column: int) -> tuple[CellParser, str]:
    """(cell parser, time format) for a time column whose first data cell is ``first_cell``."""
    if C.is_number(first_cell):
        return FloatParser(), "number"
    kind = C.time_kind(first_cell)
    if kind == "iso":
        return IsoDateTimeParser(), "date-time"
    if kind == "dotted":
        return DottedDateTimeParser(), "date-time (day.month.year)"
    if kind == "time_of_day":
        return TimeOfDayParser(), "time of day"
    if kind == "date":
        raise DynoFormatError(
            f"the time column holds dates without a time of day ({first_cell.strip()!r})", line=line, column=column
        )
    raise DynoFormatError(
        f"expected a time (a number or a date-time), got {first_cell.strip()!r}", line=line, column=column
    )


def datetimes_to_seconds(values: npt.NDArray[np.datetime64], time_of_day: bool) -> npt.NDArray[np.float64]:
    """datetime64 values -> seconds from the first one (times of day unwrapped over midnight)."""
    micro = (values - values[0]).astype("timedelta64[us]").astype(np.int64)
    if time_of_day and micro.size > 1:
        day_us = int(_DAY_S * 1_000_000)
        wraps = np.concatenate(([0], np.cumsum(np.diff(micro) < -day_us // 2)))
        micro = micro + wraps * day_us
    seconds: npt.NDArray[np.float64] = micro * 1e-6
    return seconds


def check_increasing(
    t: npt.NDArray[np.float64], lines: npt.NDArray[np.int64], column: int | None, note: str = ""
) -> None:
    """Raise naming the first line where the time does not increase."""
    if t.size < 2:
        return
    steps = np.diff(t)
    bad = np.flatnonzero(~(steps > 0))
    if bad.size:
        k = int(bad[0]) + 1
        raise DynoFormatError(
            f"time does not increase: {t[k]:.9g} s after {t[k - 1]:.9g} s (from line {int(lines[k - 1])}){note}",
            line=int(lines[k]),
            column=column,
        )
