"""What one cell of a dyno table looks like: a number, a date-time, a time of day, or text.

Used to find where the data rows start, which separator gives a consistent table, and which rows
are inline events or comments. The conversion of whole columns is vectorised elsewhere
(``datablock``, ``timebase``); these per-cell tests only run on samples and on rows that failed.
"""

from __future__ import annotations

import re

NUMBER_DOT = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
NUMBER_ANY = re.compile(r"[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d+)?")
ISO_DATETIME = re.compile(r"\d{4}-\d{2}-\d{2}[ T]\d{2}:\d{2}(?::\d{2}(?:[.,]\d+)?)?Z?")
DOTTED_DATETIME = re.compile(r"\d{1,2}\.\d{1,2}\.\d{4}[ T]\d{1,2}:\d{2}(?::\d{2}(?:[.,]\d+)?)?")
TIME_OF_DAY = re.compile(r"\d{1,2}:\d{2}:\d{2}(?:[.,]\d+)?")
DATE = re.compile(r"\d{4}-\d{2}-\d{2}|\d{1,2}\.\d{1,2}\.\d{4}")
COMMENT_MARKERS = ("#", "//", "%", "!")


def is_number(cell: str, decimal_comma: bool = False) -> bool:
    """A plain decimal number ('1.5', '-2e3'; also '1,5' when decimal commas are allowed)."""
    return (NUMBER_ANY if decimal_comma else NUMBER_DOT).fullmatch(cell.strip()) is not None


def time_kind(cell: str) -> str | None:
    """'iso' / 'dotted' date-time, 'time_of_day', 'date', or None for anything else."""
    cell = cell.strip()
    if ISO_DATETIME.fullmatch(cell):
        return "iso"
    if DOTTED_DATETIME.fullmatch(cell):
        return "dotted"
    if TIME_OF_DAY.fullmatch(cell):
        return "time_of_day"
    if DATE.fullmatch(cell):
        return "date"
    return None


def is_value(cell: str, decimal_comma: bool = False) -> bool:
    """A cell a data row may hold: a number or a date/time."""
    return is_number(cell, decimal_comma) or time_kind(cell) is not None


def strip_trailing(cells: list[str]) -> list[str]:
    """Cells without the empty ones at the end (trailing separators)."""
    end = len(cells)
    while end and not cells[end - 1].strip():
        end -= 1
    return cells[:end]


DIRECTION_WORDS = {
    "compression": frozenset({"c", "comp", "compr", "compression", "bump", "druck"}),
    "rebound": frozenset({"r", "reb", "rebound", "ext", "extension", "tension", "droop", "zug"}),
}
"""What a force-velocity table's direction column writes for each direction (case-insensitive)."""
_DIRECTION_CELLS = DIRECTION_WORDS["compression"] | DIRECTION_WORDS["rebound"]


def is_direction(cell: str) -> bool:
    """A direction cell of a force-velocity table: C/R, comp/reb, bump/rebound ..."""
    return cell.strip().lower() in _DIRECTION_CELLS


def is_data_row(cells: list[str], decimal_comma: bool = False) -> bool:
    """At least two values, and every other non-empty cell a direction word (a force-velocity
    table's C/R column)."""
    filled = [c for c in cells if c.strip()]
    values = sum(is_value(c, decimal_comma) for c in filled)
    return values >= 2 and all(is_value(c, decimal_comma) or is_direction(c) for c in filled)


def is_comment(text: str) -> bool:
    """A line that starts with a comment marker (#, //, %, !)."""
    return text.lstrip().startswith(COMMENT_MARKERS)


def _floats(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def is_event_row(cells: list[str], text: str, decimal_comma: bool = False) -> bool:
    """An inline event or comment row: a comment marker, or some text and no value in any cell
    ('# valve change', 'EVENT: start 0.8Hz', ';;;Marker', 'Marker;;'). A row of 'nan' or 'inf'
    is numeric garbage, not an event."""
    if is_comment(text):
        return True
    filled = [c for c in cells if c.strip()]
    return bool(filled) and not any(is_value(c, decimal_comma) or _floats(c) for c in filled)
