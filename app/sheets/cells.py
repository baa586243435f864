"""Cell values as the sheets read them: numbers, whole numbers, booleans and text.

XLSX cells arrive typed (int, float, bool, str, datetime, None); CSV cells as text. A text number
may use a decimal comma when the sheet's numbers do (a ``;``-separated CSV export).
"""

from __future__ import annotations

import math
import re

from openpyxl.utils import get_column_letter

_DECIMAL_COMMA = re.compile(r"^[+-]?\d*,\d+(?:[eE][+-]?\d+)?$")
_TRUE = ("true", "yes", "1", "on")
_FALSE = ("false", "no", "0", "off")


def column_letter(index: int) -> str:
    """The letter of a 1-based column index (1 -> A, 27 -> AA)."""
    letter: str = get_column_letter(index)  # openpyxl carries no types
    return letter


def is_blank(value: object) -> bool:
    return value is None or (isinstance(value, str) and not value.strip())


def text(value: object) -> str:
    """A cell as text: integral floats without '.0' (an id typed as 7 reads '7'), others by str."""
    if value is None:
        return ""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value).strip()


def number(value: object, *, decimal_comma: bool = False) -> float | None:
    """A finite number from a cell, or None when the cell does not hold one (booleans do not)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value) if math.isfinite(value) else None
    if not isinstance(value, str):
        return None
    raw = value.strip()
    if decimal_comma and _DECIMAL_COMMA.match(raw):
        raw = raw.replace(",", ".")
    try:
        result = float(raw)
    except ValueError:
        return None
    return result if math.isfinite(result) and raw.lower() not in ("nan", "inf", "infinity") else None


def whole_number(value: object, *, decimal_comma: bool = False) -> int | None:
    """An integer from a cell (12 and 12.0 both), or None."""
    result = number(value, decimal_comma=decimal_comma)
    return int(result) if result is not None and result.is_integer() else None


def boolean(value: object) -> bool | None:
    """A boolean from a cell (TRUE/FALSE, yes/no, 1/0, on/off), or None."""
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)) and value in (0, 1):
        return bool(value)
    if isinstance(value, str):
        word = value.strip().lower()
        if word in _TRUE:
            return True
        if word in _FALSE:
            return False
    return None


def shown(value: object) -> str:
    """A cell value as an error message quotes it: text in quotes, numbers plain."""
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)
