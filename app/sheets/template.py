"""The empty setup-sheet template: Setups (header and one example row per corner), Options and
Instructions."""

from __future__ import annotations

import io

from openpyxl.worksheet.datavalidation import DataValidation

from app.physics import AdjusterSettings

from .instructions import EXAMPLE_PRESET
from .layout import DAMPER, NOTES, REQUIRED_COLUMNS, SETTING_COLUMNS, SETUP
from .options import SheetOptions
from .workbook import (
    add_instructions_sheet,
    add_options_sheet,
    new_book,
    style_header,
)

CORNERS = ("FL", "FR", "RL", "RR")


def template_xlsx() -> bytes:
    """The template workbook as XLSX bytes: the four corners on the Cane Creek preset at its
    default settings, the default options and the instructions."""
    book = new_book()
    sheet = book.active
    header = [*REQUIRED_COLUMNS, NOTES]
    sheet.append(header)
    style_header(sheet, 1, 1, len(header))
    defaults = AdjusterSettings()
    for corner in CORNERS:
        sheet.append([corner, EXAMPLE_PRESET, *(getattr(defaults, name) for name in SETTING_COLUMNS), ""])
    widths = {SETUP: 10, DAMPER: 34, NOTES: 30}
    for index, name in enumerate(header, start=1):
        sheet.column_dimensions[sheet.cell(row=1, column=index).column_letter].width = widths.get(name, 22)
    sheet.freeze_panes = "A2"
    clicks = DataValidation(
        type="whole",
        operator="greaterThanOrEqual",
        formula1="0",
        allow_blank=False,
        promptTitle="clicks",
        prompt="Whole clicks as the damper's adjuster counts them (the preset: from closed, 0 = full stiff).",
    )
    turns = DataValidation(
        type="decimal",
        operator="greaterThanOrEqual",
        formula1="0",
        allow_blank=False,
        promptTitle="turns",
        prompt="Turns as the damper's adjuster counts them (the preset: from soft, 0 = softest).",
    )
    sheet.add_data_validation(clicks)
    sheet.add_data_validation(turns)
    for index, name in enumerate(header, start=1):
        if name in SETTING_COLUMNS:
            letter = sheet.cell(row=1, column=index).column_letter
            (clicks if name.endswith("_clicks") else turns).add(f"{letter}2:{letter}1000")
    add_options_sheet(book, SheetOptions())
    add_instructions_sheet(book)
    stream = io.BytesIO()
    book.save(stream)
    return stream.getvalue()
