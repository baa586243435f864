"""Results written back: the same sheet with the result columns filled in (XLSX, with a Charts
sheet, or CSV).

A workbook that came in is filled in place (its formatting, formulas and other sheets kept; result
columns of an earlier run replaced); a CSV that came in becomes a workbook with the Setups,
Options, Instructions and Charts sheets. The CSV result carries the options as ``# name=value``
lines above the header, so it reads back as a setup sheet.
"""

from __future__ import annotations

import csv
import io

import openpyxl
from openpyxl.worksheet.worksheet import Worksheet

from app.physics.tables import csv_cell

from .charts import add_charts_sheet
from .evaluate import SheetResult
from .layout import INSTRUCTIONS_SHEET, OPTIONS_SHEET
from .model import SetupRow, SetupSheet
from .workbook import (
    RESULT_FILL,
    add_instructions_sheet,
    add_options_sheet,
    new_book,
    style_header,
)

_FORMATS = {"m/s": "0.0000", "mm/s": "0.0", "in/s": "0.000"}


def row_values(sheet: SetupSheet, row: SetupRow) -> list[object]:
    """The row's values in the order of ``sheet.data_columns`` (an override not given is None)."""
    values: list[object] = []
    for column in sheet.data_columns:
        if column.kind == "setup":
            values.append(row.setup)
        elif column.kind == "damper":
            values.append(row.damper)
        elif column.kind == "setting":
            values.append(row.settings[column.key])
        elif column.kind == "notes":
            values.append(row.notes)
        else:
            values.append(row.overrides.get(column.key))
    return values


def write_result_xlsx(sheet: SetupSheet, result: SheetResult) -> bytes:
    """The sheet with its result columns filled in, plus the Charts sheet, as XLSX bytes."""
    if sheet.kind == "xlsx":
        book = openpyxl.load_workbook(io.BytesIO(sheet.content))
        setups = book[sheet.sheet_name] if sheet.sheet_name in book.sheetnames else book.worksheets[0]
        header_row = sheet.header_row
        for column in sorted((c for c in sheet.columns if c.kind == "result"), key=lambda c: -c.index):
            setups.delete_cols(column.index)
        rows = {setup.row: setup.row for setup in result.setups}  # filled in place
    else:
        book = new_book()
        setups = book.active
        header_row = 1
        setups.append([column.header for column in sheet.data_columns])
        style_header(setups, 1, 1, len(sheet.data_columns))
        rows = {}  # the setup's row in the source -> its row here
        for index, row in enumerate(sheet.rows, start=2):
            setups.append(row_values(sheet, row))
            rows[row.row] = index
        setups.freeze_panes = "A2"
    first = _last_header_column(setups, header_row) + 1
    velocity_format = _FORMATS[result.options.velocity_unit]
    for offset, header in enumerate(result.headers):
        column_number = first + offset
        setups.cell(row=header_row, column=column_number, value=header)
        setups.column_dimensions[setups.cell(row=header_row, column=column_number).column_letter].width = 20
        for setup in result.setups:
            value = setup.cells[header]
            cell = setups.cell(row=rows[setup.row], column=column_number, value=value if value != "" else None)
            cell.number_format = _format(header, velocity_format)
    style_header(setups, header_row, first, first + len(result.headers) - 1, RESULT_FILL)
    if OPTIONS_SHEET not in book.sheetnames and not (sheet.kind == "xlsx" and sheet.inline_options):
        add_options_sheet(book, result.options)  # the options used, unless the sheet states them itself
    if INSTRUCTIONS_SHEET not in book.sheetnames:
        add_instructions_sheet(book)
    add_charts_sheet(book, result)
    stream = io.BytesIO()
    book.save(stream)
    return stream.getvalue()


def _format(header: str, velocity_format: str) -> str:
    if header.startswith(("F_comp@", "F_reb@")):
        return "0.0"
    if header.startswith("knee_v_"):
        return velocity_format
    if header.startswith("energy@"):
        return "0.000"
    return "General"


def _last_header_column(setups: Worksheet, header_row: int) -> int:
    last = 0
    for index, cell in enumerate(next(setups.iter_rows(min_row=header_row, max_row=header_row)), start=1):
        if cell.value is not None and str(cell.value).strip():
            last = index
    return last


def write_result_csv(sheet: SetupSheet, result: SheetResult) -> str:
    """The sheet with the result columns, as CSV text: the options as ``# name=value`` lines, the
    header, one line per setup (numbers by repr, so exact)."""
    stream = io.StringIO()
    for name, value in result.options.items():
        stream.write(f"# {name}={value}\n")
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow([*(column.header for column in sheet.data_columns), *result.headers])
    by_row = {setup.row: setup for setup in result.setups}
    for row in sheet.rows:
        cells = by_row[row.row].cells
        writer.writerow([csv_cell(value) for value in (*row_values(sheet, row), *(cells[h] for h in result.headers))])
    return stream.getvalue()
