"""Read a setup sheet (CSV or XLSX) into a validated :class:`.model.SetupSheet`.

Layout (see :mod:`.layout` and :mod:`.options`): optional ``# name=value`` option lines and blank
rows, then one header row, then one row per setup. Blank rows and rows whose first cell starts
with ``#`` are skipped. Every error is a :class:`.errors.SheetError` naming the row and column.
"""

from __future__ import annotations

import difflib

from app.core.read_limits import DEFAULT_LIMITS, ReadLimits

from .cells import boolean, column_letter, is_blank, number, shown, text, whole_number
from .configure import DamperLookup, configure_row, override_leaves
from .errors import Cell, SheetError
from .layout import (
    CLICK_COLUMNS,
    COMMENT,
    DAMPER,
    FIXED_COLUMNS,
    NOTES,
    OPTIONS_SHEET,
    REQUIRED_COLUMNS,
    SETTING_COLUMNS,
    SETUP,
    is_result_header,
)
from .model import Column, ColumnKind, Resolver, SetupRow, SetupSheet
from .options import (
    OptionEntry,
    option_entries_from_grid,
    option_entry_from_comment,
    parse_options,
)
from .source import Grid, load_source

MAX_SETUPS = 1000
"""Setup rows a sheet may hold by default."""


def read_setup_sheet(
    content: bytes,
    filename: str,
    resolve: Resolver | None = None,
    *,
    max_setups: int = MAX_SETUPS,
    limits: ReadLimits = DEFAULT_LIMITS,
) -> SetupSheet:
    """Read and validate a setup sheet.

    ``filename`` tells CSV from XLSX when the content does not (an XLSX file is a ZIP archive).
    ``resolve(name_or_id)`` returns the JSON form of a saved damper or None; without it only
    preset names resolve. Every row is validated through :mod:`app.physics` (adjuster ranges of
    its damper, override values, the amplitude against the stroke). Raises :class:`SheetError`,
    or :class:`~app.core.read_limits.ReadLimitExceeded` for a file beyond ``limits``.
    """
    source = load_source(content, filename, limits)
    grid = source.setups
    entries, header_index = _leading_options(grid)
    inline_options = bool(entries)
    if source.options is not None:
        entries += option_entries_from_grid(source.options.rows, source.options.name or OPTIONS_SHEET)
    decimal_comma = grid.decimal_comma or (source.options is not None and source.options.decimal_comma)
    options = parse_options(entries, decimal_comma=decimal_comma)

    header_row = header_index + 1
    body = [
        (index + 1, cells)
        for index, cells in enumerate(grid.rows[header_index + 1 :], start=header_index + 1)
        if not _skipped(cells)
    ]
    columns = _columns(grid.rows[header_index], header_row, body)
    by_key = {column.key: column for column in columns}
    _require(columns, by_key, header_row)
    if not body:
        raise SheetError("the sheet has a header but no setup rows below it", row=header_row + 1)
    if len(body) > max_setups:
        raise SheetError(f"at most {max_setups} setups per sheet, got {len(body)}", row=body[max_setups][0])

    lookup = DamperLookup(resolve)
    damper_column = by_key[DAMPER]
    leaves_of: dict[str, dict[str, object]] = {}
    for number_row, cells in body:
        name = text(_value(cells, damper_column))
        if name not in leaves_of:
            data = lookup.data(name, Cell(number_row, damper_column.letter, damper_column.header))
            leaves_of[name] = override_leaves(data)
    known = {path for leaves in leaves_of.values() for path in leaves}
    classified = tuple(_classified(column, known, header_row) for column in columns)

    draft = SetupSheet(filename, source.kind, grid.name, header_row, classified, (), options, content)
    rows = []
    seen: dict[str, int] = {}
    for number_row, cells in body:
        row = _setup_row(draft, number_row, cells, leaves_of, grid.decimal_comma)
        if row.setup in seen:
            raise draft.cell(number_row, SETUP).error(f"setup {row.setup!r} is already named in row {seen[row.setup]}")
        seen[row.setup] = number_row
        configure_row(draft, row, lookup)
        rows.append(row)
    return SetupSheet(
        filename, source.kind, grid.name, header_row, classified, tuple(rows), options, content, inline_options
    )


def _skipped(cells: list[object]) -> bool:
    return all(is_blank(cell) for cell in cells) or text(cells[0]).startswith(COMMENT)


def _leading_options(grid: Grid) -> tuple[list[OptionEntry], int]:
    """Option entries of the ``#`` lines above the header, and the header's row index."""
    entries = []
    joiner = "; " if grid.decimal_comma else ", "
    for index, cells in enumerate(grid.rows):
        if all(is_blank(cell) for cell in cells):
            continue
        if text(cells[0]).startswith(COMMENT):
            entry = option_entry_from_comment(cells, index + 1, grid.name if grid.name else None, joiner=joiner)
            if entry is not None:
                entries.append(entry)
            continue
        return entries, index
    columns = ", ".join(REQUIRED_COLUMNS)
    raise SheetError(f"the sheet is empty: expected a header row ({columns}) and one row per setup", row=1)


def _columns(header: list[object], header_row: int, body: list[tuple[int, list[object]]]) -> list[Column]:
    columns: list[Column] = []
    seen: dict[str, Column] = {}
    for index, raw in enumerate(header, start=1):
        letter = column_letter(index)
        written = text(raw)
        if not written:
            holder = next((number_row for number_row, cells in body if not is_blank(_at(cells, index))), None)
            if holder is not None:
                raise SheetError("this column has values but no header", row=header_row, column=letter)
            continue
        key = written.lower()
        if key in seen:
            raise SheetError(
                f"duplicate column; also column {seen[key].letter}", row=header_row, column=letter, header=written
            )
        kind = _fixed_kind(key)
        column = Column(index, letter, written, key, kind or "override")
        seen[key] = column
        columns.append(column)
    return columns


def _fixed_kind(key: str) -> ColumnKind | None:
    if key == SETUP:
        return "setup"
    if key == DAMPER:
        return "damper"
    if key in SETTING_COLUMNS:
        return "setting"
    if key == NOTES:
        return "notes"
    if is_result_header(key):
        return "result"
    return None


def _require(columns: list[Column], by_key: dict[str, Column], header_row: int) -> None:
    """Every required column present; a missing one that an unknown header resembles is reported
    at that header (a typo), else as missing."""
    for name in REQUIRED_COLUMNS:
        if name in by_key:
            continue
        for column in columns:
            if column.kind == "override" and difflib.get_close_matches(column.key, [name], n=1, cutoff=0.8):
                raise SheetError(
                    f"unknown column; did you mean {name!r}?",
                    row=header_row,
                    column=column.letter,
                    header=column.header,
                )
        raise SheetError(
            f"missing required column {name!r} (the header must name {', '.join(REQUIRED_COLUMNS)})", row=header_row
        )


def _classified(column: Column, known: set[str], header_row: int) -> Column:
    if column.kind != "override" or column.key in known:
        return column
    close = difflib.get_close_matches(column.key, [*FIXED_COLUMNS, *sorted(known)], n=1)
    hint = f"; did you mean {close[0]!r}?" if close else "; override columns name a damper parameter by dotted path"
    raise SheetError(f"unknown column{hint}", row=header_row, column=column.letter, header=column.header)


def _at(cells: list[object], index: int) -> object:
    return cells[index - 1] if index <= len(cells) else None


def _value(cells: list[object], column: Column) -> object:
    return _at(cells, column.index)


def _setup_row(
    sheet: SetupSheet, number_row: int, cells: list[object], leaves_of: dict[str, dict[str, object]], comma: bool
) -> SetupRow:
    def cell(column: Column) -> Cell:
        return Cell(number_row, column.letter, column.header)

    setup = damper = notes = ""
    settings: dict[str, int | float] = {}
    overrides: dict[str, object] = {}
    for column in sheet.columns:
        value = _value(cells, column)
        if column.kind == "setup":
            setup = text(value)
            if not setup:
                raise cell(column).error("empty cell: name the setup (FL, FR, RL, RR ...)")
        elif column.kind == "damper":
            damper = text(value)
        elif column.kind == "notes":
            notes = text(value)
        elif column.kind == "setting":
            settings[column.key] = _setting(value, column, cell(column), comma)
    leaves = leaves_of[damper]
    for column in sheet.columns:
        value = _value(cells, column)
        if column.kind == "override" and not is_blank(value):
            overrides[column.key] = _override(value, leaves.get(column.key), cell(column), comma)
    return SetupRow(number_row, setup, damper, settings, overrides, notes)


def _setting(value: object, column: Column, where: Cell, comma: bool) -> int | float:
    clicks = column.key in CLICK_COLUMNS
    what = "a whole number of clicks" if clicks else "a number of turns"
    if is_blank(value):
        raise where.error(f"empty cell: give {what}")
    result = whole_number(value, decimal_comma=comma) if clicks else number(value, decimal_comma=comma)
    if result is None:
        raise where.error(f"expected {what}, got {shown(value)}")
    return result


def _override(value: object, current: object, where: Cell, comma: bool) -> object:
    """The override value in the type of the damper's current value at that path."""
    if isinstance(current, bool):
        flag = boolean(value)
        if flag is None:
            raise where.error(f"expected true or false, got {shown(value)}")
        return flag
    if isinstance(current, (int, float)):
        result = number(value, decimal_comma=comma)
        if result is None:
            raise where.error(f"expected a number (SI, unit as in the column name), got {shown(value)}")
        return int(result) if isinstance(current, int) and result.is_integer() else result
    if current is None:  # an unset optional parameter (gas.length_m when the volume is given)
        result = number(value, decimal_comma=comma)
        return result if result is not None else text(value)
    return text(value)
