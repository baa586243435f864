"""The parts of a setup-sheet workbook shared by the template and the result: styles, the
Options sheet and the Instructions sheet (its text is in :mod:`.instructions`)."""

from __future__ import annotations

from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from .instructions import instruction_rows
from .layout import (
    INSTRUCTIONS_SHEET,
    OPTIONS_SHEET,
    SETUPS_SHEET,
)
from .options import OPTION_DOCS, SheetOptions

HEADER_FONT = Font(bold=True)
HEADER_FILL = PatternFill("solid", fgColor="DDEBF7")
RESULT_FILL = PatternFill("solid", fgColor="E2EFDA")


def style_header(sheet: Worksheet, row: int, first: int, last: int, fill: PatternFill = HEADER_FILL) -> None:
    for column in range(first, last + 1):
        cell = sheet.cell(row=row, column=column)
        cell.font, cell.fill = HEADER_FONT, fill


def add_options_sheet(book: Workbook, options: SheetOptions) -> Worksheet:
    """An Options sheet: option | value | unit | description, one row per option."""
    sheet = book.create_sheet(OPTIONS_SHEET)
    sheet.append(["option", "value", "unit", "description"])
    style_header(sheet, 1, 1, 4)
    for name, value in options.items():
        unit, description = OPTION_DOCS[name]
        unit = options.velocity_unit if unit == "velocity_unit" else unit
        number = _number_or_text(value)
        sheet.append([name, number, unit, description])
    for letter, width in zip("ABCD", (18, 28, 8, 110), strict=True):
        sheet.column_dimensions[letter].width = width
    return sheet


def _number_or_text(value: str) -> float | int | str:
    try:
        as_float = float(value)
    except ValueError:
        return value
    return int(as_float) if as_float.is_integer() and "." not in value else as_float


def add_instructions_sheet(book: Workbook) -> Worksheet:
    """The Instructions sheet: columns, units, options, results, errors and the override paths."""
    sheet = book.create_sheet(INSTRUCTIONS_SHEET)
    sheet.column_dimensions["A"].width = 52
    sheet.column_dimensions["B"].width = 120
    for item, meaning in instruction_rows():
        sheet.append([item, meaning])
        if meaning is None:
            sheet.cell(row=sheet.max_row, column=1).font = Font(bold=True, size=12)
        else:
            sheet.cell(row=sheet.max_row, column=2).alignment = Alignment(wrap_text=True, vertical="top")
    return sheet


def new_book() -> Workbook:
    """An empty workbook whose only sheet is an empty 'Setups'."""
    book = Workbook()
    book.active.title = SETUPS_SHEET
    return book
