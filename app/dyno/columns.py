"""Which file column is which quantity, and in which unit.

A column name is split into a name and a unit: ``Time [s]``, ``Position (mm)``, ``Force_N``,
``Disp_in``, ``Load (lbf)``, ``Time_ms`` (a trailing ``_unit`` or `` unit`` counts only when it is a
recognised unit spelling, so ``T_oil`` stays a name). The name is then matched case-insensitively,
in this order (first match wins):

1. raw channel: unit V, mV, raw, counts ... or a name with ``raw``, ``volt``, ``adc`` -> used only
   when ``ParseHints.columns`` maps it and ``ParseHints.scale`` converts it;
2. sample rate: ``sample rate``, ``sampling rate``, ``rate``, ``fs``, ``sr`` (only its first value
   is read, and only without a time column: loggers write it once); pressure: ``press``, ``pressure``, ``p_gas``;
   temperature: ``temp``, ``temperature``, ``T_<something>`` (``T_oil``);
3. velocity: ``vel``, ``speed``, ``v``;
4. a force-velocity table's direction column: ``direction``, ``dir`` (cells C/R, comp/reb, bump/rebound);
   peak-velocity compression force: ``comp``, ``compression``, ``bump``;
   rebound force: ``reb``, ``rebound``, ``ext``, ``extension``, ``tension``, ``droop``
   (only with a force unit or none: ``Extension (mm)`` falls through to the unit rule below);
5. force: ``force``, ``load``, ``kraft``, ``f``;
6. position: ``disp`` (displacement), ``pos``, ``travel``, ``stroke``, ``x``, ``weg``;
7. time: ``time``, ``timestamp``, ``t``, ``zeit``, ``elapsed``; a column named ``date`` alone is a date.

A name that matches nothing but carries a unit of exactly one quantity (``Ch3 [mm]``) is taken as
that quantity. Headerless tables: 3 columns are time, position, force; 2 columns are position,
force (the time base then comes from ``ParseHints.sample_rate_hz``); any other count needs a mapping.

An explicit mapping (``ParseHints.columns``: role -> column name or number, 1 = first) wins over
all of the above: mapped columns take their role, and a column the rules gave a mapped role is
left out (listed in ``ignored_columns``). A name is matched against the whole header cell and
against the name without its unit, case-insensitively.

Conversion (:func:`convert`): ``si = (value * scale + offset)`` in the column's unit, then to SI;
scale and offset come from ``ParseHints.scale``/``offset`` (default 1 and 0), the unit from
``ParseHints.units`` (which replaces the file's), else the file, else the old per-quantity hints,
else the documented guess. Factor and offset are folded into one multiply-add per column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from . import units as U
from .model import DynoFormatError, ParseHints

_BRACKETED = re.compile(r"^(?P<name>.*?)\s*(?P<open>[\[(])(?P<unit>[^\[\]()]*)[\])]\s*$")
_SUFFIX = re.compile(r"^(?P<name>.*?)[_\s]+(?P<unit>[A-Za-z°/]+)$")

_PATTERNS: tuple[tuple[str, re.Pattern[str]], ...] = (
    # a force-velocity table's C/R column; whole names only, so 'Dir. of travel [mm]' is no such column
    ("direction", re.compile(r"^(dir|direction|richtung|stroke direction|test direction)$")),
    # not 'frequency': on a dyno that is the test's frequency, which a log may carry per row
    ("sample_rate", re.compile(r"sampl\w* ?rate|^rate$|^fs$|^sr$")),
    ("pressure", re.compile(r"\bpress|\bp (gas|oil|res|comp|reb)\b")),
    ("temperature", re.compile(r"\btemp|^t [a-z]")),
    ("velocity", re.compile(r"\bvel|speed|^v\b")),
    ("compression_force", re.compile(r"\b(comp|compr|compression|bump)\b")),
    ("rebound_force", re.compile(r"\b(reb|rebound|ext|extension|tension|droop)\b")),
    ("force", re.compile(r"force|load|kraft|^f\b")),
    ("position", re.compile(r"disp|pos|travel|stroke|^x\b|^weg\b")),
    ("time", re.compile(r"time|^t\b|zeit|elapsed")),
    ("date", re.compile(r"^(date|datum)$")),
)
_RAW_NAME = re.compile(r"\braw\b|volt|\badc\b|\bcounts?\b")

HINT_FIELDS = {"time": "time_unit", "position": "position_unit", "force": "force_unit", "velocity": "velocity_unit"}


def unit_quantity(quantity: str) -> str:
    """The quantity whose units a column uses (peak-velocity forces use force units)."""
    return "force" if quantity in ("compression_force", "rebound_force") else quantity


@dataclass(frozen=True)
class Column:
    """One file column. ``index`` is 0-based (messages say index + 1); ``unit_text`` is what the
    file says (header or units row), ``unit_line`` the 1-based line that says it."""

    index: int
    name: str
    quantity: str | None
    raw: bool = False
    unit_text: str | None = None
    unit_source: str | None = None
    unit_line: int | None = None
    mapped: bool = False
    displaced: str | None = None  # the role the name rules gave it, taken by a mapped column

    @property
    def number(self) -> int:
        return self.index + 1


def split_name(header: str) -> tuple[str, str | None]:
    """'Position (mm)' -> ('Position', 'mm'); 'Force_N' -> ('Force', 'N'); 'T_oil' -> ('T_oil', None).

    Square brackets always hold a unit; parentheses hold one when it is a unit spelling or short
    and unit-like (``Position (LVDT 2)`` stays a name)."""
    header = header.strip()
    match = _BRACKETED.match(header)
    if match and match.group("name"):
        unit = match.group("unit").strip()
        if match.group("open") == "[" or U.is_unit(unit) or len(unit) <= 4 or "/" in unit:
            return match.group("name").strip(), unit
    match = _SUFFIX.match(header)
    if match and match.group("name") and U.is_unit(match.group("unit")):
        return match.group("name").strip(), match.group("unit")
    return header, None


def classify(name: str, unit: str | None) -> tuple[str | None, bool]:
    """(quantity or None, raw?) of a column name without its unit."""
    key = re.sub(r"[_.\-]+", " ", name.lower()).strip()
    key = re.sub(r"\s+", " ", key)
    raw = bool(unit and U.is_raw(unit)) or bool(_RAW_NAME.search(key))
    for quantity, pattern in _PATTERNS:
        if not pattern.search(key):
            continue
        if (
            quantity in ("compression_force", "rebound_force")
            and unit
            and not raw
            and U.canonical("force", unit) is None
        ):
            continue  # 'Extension (mm)' is a position, not a rebound force
        return quantity, raw
    if unit:
        candidates = U.quantities_of(unit)
        if len(candidates) == 1:
            return candidates[0], raw
    return None, raw


def from_header(
    names: list[str], units_row: list[str] | None, header_line: int | None, units_line: int | None
) -> list[Column]:
    """Columns described by a names row (and a units row under it, if any)."""
    columns = []
    seen: set[str] = set()
    for j, header in enumerate(names):
        header = header.strip()
        name, unit = split_name(header) if header else ("", None)
        source, line = ("header", header_line) if unit else (None, None)
        row_unit = (units_row[j].strip() if units_row and j < len(units_row) else "") or None
        if row_unit in ("-", "--", "[]", "()"):
            row_unit = None
        if row_unit is not None:
            if unit is not None and U.normalise(unit) != U.normalise(row_unit):
                raise DynoFormatError(
                    f"the header says {unit!r} for {header!r} but the units row says {row_unit!r}",
                    line=units_line,
                    column=j + 1,
                )
            unit, source, line = row_unit, "units row", units_line
        quantity, raw = classify(name, unit) if name else (None, False)
        label = header or f"column {j + 1}"
        if label in seen:  # names are the keys of detected["columns"]: keep them unique
            label = f"{label} (column {j + 1})"
        seen.add(label)
        columns.append(
            Column(index=j, name=label, quantity=quantity, raw=raw, unit_text=unit, unit_source=source, unit_line=line)
        )
    return columns


def _option(role: str) -> str:
    return f"ParseHints.columns[{role!r}]"


def map_columns(columns: list[Column], hints: ParseHints, header_line: int | None) -> list[Column]:
    """The columns with ``ParseHints.columns`` applied (see the module docstring)."""
    mapping = hints.columns or {}
    if not mapping:
        return columns
    chosen: dict[int, str] = {}  # column index -> role
    for role, wanted in mapping.items():
        if isinstance(wanted, int):
            if wanted > len(columns):
                raise DynoFormatError(
                    f"{_option(role)} is column {wanted} but the table has {len(columns)} columns: give a number "
                    f"from 1 to {len(columns)}",
                    line=header_line,
                    column=wanted,
                )
            index = wanted - 1
        else:
            if header_line is None:
                raise DynoFormatError(
                    f"{_option(role)} names the column {wanted!r} but the table has no names row: give the "
                    f"column's number (1 = first) instead",
                )
            key = wanted.strip().lower()
            matches = [c.index for c in columns if key in (c.name.lower(), split_name(c.name)[0].lower())]
            if not matches:
                names = ", ".join(repr(c.name) for c in columns)
                raise DynoFormatError(
                    f"{_option(role)} names the column {wanted!r}, which is not in the names row ({names}): "
                    f"give one of those names or a column number (1 = first)",
                    line=header_line,
                )
            index = matches[0]
        if index in chosen:
            raise DynoFormatError(
                f"{_option(role)} and {_option(chosen[index])} both name column {index + 1}: map each column once",
                line=header_line,
                column=index + 1,
            )
        chosen[index] = role
    scaled = set(hints.scale or {})
    mapped: list[Column] = []
    for col in columns:
        if (taken := chosen.get(col.index)) is not None:
            mapped.append(
                Column(
                    index=col.index,
                    name=col.name,
                    quantity=taken,
                    raw=col.raw and taken not in scaled,
                    unit_text=None if col.raw and taken in scaled else col.unit_text,
                    unit_source=col.unit_source,
                    unit_line=col.unit_line,
                    mapped=True,
                )
            )
        elif col.quantity in mapping:
            mapped.append(Column(index=col.index, name=col.name, quantity=None, displaced=col.quantity))
        else:
            mapped.append(col)
    return mapped


def headerless(ncols: int, first_line: int, hints: ParseHints | None = None) -> list[Column]:
    """Columns of a table without a names row, inferred from their number (or all named by the
    mapping ``ParseHints.columns``, which then leaves the other columns out)."""
    if hints is not None and hints.columns:
        return [Column(index=j, name=f"column {j + 1}", quantity=None) for j in range(ncols)]
    order: tuple[str, ...]
    if ncols == 3:
        order = ("time", "position", "force")
    elif ncols == 2:
        order = ("position", "force")
    else:
        raise DynoFormatError(
            f"a table without a names row needs 2 columns (position, force, with ParseHints.sample_rate_hz) "
            f"or 3 (time, position, force); this one has {ncols}: add a names row such as "
            f"'Time [s];Position [mm];Force [N]', or map the columns with ParseHints.columns "
            f'(e.g. {{"time": 1, "position": 2, "force": 3}})',
            line=first_line,
        )
    return [Column(index=j, name=f"column {j + 1}", quantity=q) for j, q in enumerate(order)]


@dataclass(frozen=True)
class Selection:
    """The columns used, one per quantity, and why every other column was left out."""

    used: dict[str, Column]
    ignored: dict[str, str]
    raw: dict[str, Column]
    columns: tuple[Column, ...] = ()
    """Every column of the file, in file order (a force-velocity table may use several of one quantity)."""

    @property
    def kind(self) -> str:
        """``peak_velocity`` for a table of compression and rebound forces, or for one with a velocity
        but neither time nor position (a signed or per-setting force-velocity table); else ``time_series``."""
        used = self.used.keys()
        if {"compression_force", "rebound_force"} <= used:
            return "peak_velocity"
        if "velocity" in used and not {"time", "position"} & used:
            return "peak_velocity"
        return "time_series"


def select(columns: list[Column]) -> Selection:
    """First converted column of each quantity; raw-volt columns and duplicates are ignored."""
    used: dict[str, Column] = {}
    ignored: dict[str, str] = {}
    raw: dict[str, Column] = {}
    for col in columns:
        if col.displaced is not None:
            ignored[col.name] = f"looks like {col.displaced}, but ParseHints.columns maps another column to it"
        elif col.quantity is None:
            ignored[col.name] = "name not recognised" if not col.name.startswith("column ") else "not mapped"
        elif col.raw:
            raw.setdefault(col.quantity, col)
            ignored[col.name] = f"raw channel ({col.quantity} in volts or counts): never used"
        elif col.quantity in used:
            ignored[col.name] = f"second {col.quantity} column: {used[col.quantity].name!r} is used"
        else:
            used[col.quantity] = col
    return Selection(used=used, ignored=ignored, raw=raw, columns=tuple(columns))


def require(selection: Selection, quantity: str, header_line: int | None, wanted: str) -> Column:
    """The column of a quantity, or an error saying what name was expected (and if only a raw
    channel of it exists, that the parser will not use volts)."""
    if quantity in selection.used:
        return selection.used[quantity]
    if quantity in selection.raw:
        col = selection.raw[quantity]
        raise DynoFormatError(
            f"{quantity} is only given as the raw channel {col.name!r}: the parser reads volts or counts only "
            f"with a calibration; export the converted {quantity} channel, or map it with "
            f"ParseHints.columns[{quantity!r}] and give ParseHints.scale[{quantity!r}] (and units, offset)",
            line=header_line,
            column=col.number,
        )
    raise DynoFormatError(
        f"no {quantity} column: expected a name like {wanted}, or map one with ParseHints.columns[{quantity!r}]",
        line=header_line,
    )


def unit_of(col: Column, values: npt.NDArray[np.float64], hints: ParseHints) -> dict[str, str]:
    """The unit of a column and where it came from: the file (header, units row), else the hint,
    else the documented guess (``units.guess_unit``). Raises on a unit the quantity cannot have."""
    quantity = unit_quantity(col.quantity or "")
    hint_field = HINT_FIELDS.get(quantity)
    hinted = getattr(hints, hint_field) if hint_field else None
    given = (hints.units or {}).get(quantity)  # type: ignore[call-overload]  # quantity is a Role here
    if given is not None:
        unit = U.canonical(quantity, given)
        assert unit is not None  # ParseHints checked it
        entry = {"unit": unit, "source": "hint (units)"}
        if col.unit_text and U.canonical(quantity, col.unit_text) != unit:
            entry["file_said"] = col.unit_text
        return entry
    if col.unit_text:
        unit = U.canonical(quantity, col.unit_text)
        if unit is None:
            raise DynoFormatError(
                f"unknown {quantity} unit {col.unit_text!r} for column {col.name!r}: expected one of "
                f"{U.expected(quantity)}, or give the unit as ParseHints.units[{quantity!r}]",
                line=col.unit_line,
                column=col.number,
            )
        entry = {"unit": unit, "source": col.unit_source or "header"}
        if hinted and hinted != unit:
            entry["hint_ignored"] = hinted  # the file says its unit; a hint only replaces a guess
        return entry
    if hinted:
        return {"unit": hinted, "source": "hint"}
    return {"unit": U.guess_unit(quantity, values), "source": "guessed"}


MAX_SI_DEFAULT = 1e9
"""Largest magnitude a converted value may have [SI]: a gigametre, a giganewton, a million m/s are
garbage (or a wrong unit or scale), and values near the float range would overflow later sums."""
MAX_SI = {"time": 1e12}
"""Time columns may count seconds since an epoch (1.7e9 s for 2024)."""


def convert(
    col: Column,
    values: npt.NDArray[np.float64],
    hints: ParseHints,
    entry: dict[str, str],
    lines: npt.NDArray[np.int64] | None = None,
) -> npt.NDArray[np.float64]:
    """A column's values in SI: ``(value * scale + offset)`` in the unit of ``entry``, then to SI,
    folded into one multiply-add over the array (never per cell). ``lines`` (the file line of each
    value) lets a value that overflows be named by its line."""
    quantity = unit_quantity(col.quantity or "")
    scale = (hints.scale or {}).get(quantity, 1.0)  # type: ignore[call-overload]
    offset = (hints.offset or {}).get(quantity, 0.0)  # type: ignore[call-overload]
    factor, shift = U.si_factor(quantity, entry["unit"])
    total, added = scale * factor, offset * factor + shift
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is found below, by its row
        out = values * total if total != 1.0 else values.astype(np.float64, copy=True)
        if added:
            out += added
    bound = MAX_SI.get(quantity, MAX_SI_DEFAULT)
    bad = np.flatnonzero(~(np.abs(out) <= bound))  # NaN fails the comparison too
    if bad.size:
        k = int(bad[0])
        raise DynoFormatError(
            f"{values[k]:g} {entry['unit']} in column {col.name!r} is beyond any dyno's range "
            f"(|value| <= {bound:g} {U.SI_UNITS[quantity]} after conversion): check the column's unit and "
            f"ParseHints.scale",
            line=int(lines[k]) if lines is not None and k < len(lines) else None,
            column=col.number,
        )
    return out


def calibration(hints: ParseHints) -> dict[str, dict[str, float]]:
    """The scale and offset per role the user gave, for ``detected["calibration"]``."""
    roles = set(hints.scale or {}) | set(hints.offset or {})
    return {
        role: {"scale": (hints.scale or {}).get(role, 1.0), "offset": (hints.offset or {}).get(role, 0.0)}
        for role in sorted(roles)
    }
