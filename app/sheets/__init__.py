"""Setup sheets: a spreadsheet of setups in (CSV or XLSX), their damper forces out.

One row per setup (for instance one per corner) names a damper (preset or saved damper), its four
adjuster settings and optional parameter overrides by dotted path; the options (report velocities,
units, test amplitude) come from the Options sheet or ``# name=value`` lines. Every row is solved
as a peak-velocity diagram at those velocities, all rows in one batched solve, and the result is
the same sheet with result columns filled in, plus a Charts sheet.

    template_xlsx() -> bytes                              the empty template with instructions
    read_setup_sheet(content, filename, resolve) -> SetupSheet
    evaluate(sheet, resolve) -> SheetResult
    write_result_xlsx(sheet, result) -> bytes
    write_result_csv(sheet, result) -> str

Errors (every one names the 1-based row and the column letter and header):

    SheetError (ValueError)     a sheet that cannot be read or a row that cannot be configured
    └── SheetSolveError         a row whose solve did not converge

Modules, one concept each: ``layout`` (sheet and column names), ``options``, ``units``, ``cells``
(cell values), ``source`` (bytes to grids), ``read``, ``configure`` (row -> validated physics
inputs), ``batch`` (many peak-velocity diagrams in one solve), ``evaluate``, ``workbook`` (shared
sheets), ``instructions`` (their text), ``template``, ``charts``, ``write``. Physics stays in :mod:`app.physics`; the only unit
conversions are in ``evaluate`` (through ``units``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from app.core.lazy import lazy_attributes

if TYPE_CHECKING:
    from .errors import SheetError, SheetSolveError
    from .evaluate import SetupResult, SheetResult, evaluate, result_headers
    from .model import Column, Resolver, SetupRow, SetupSheet
    from .options import SheetOptions
    from .read import read_setup_sheet
    from .template import template_xlsx
    from .write import write_result_csv, write_result_xlsx

# Loaded on first use: reading a sheet in a reader process needs neither the solver nor the writer.
__getattr__, __dir__ = lazy_attributes(
    __name__,
    globals(),
    {
        ".errors": ("SheetError", "SheetSolveError"),
        ".evaluate": ("SetupResult", "SheetResult", "evaluate", "result_headers"),
        ".model": ("Column", "Resolver", "SetupRow", "SetupSheet"),
        ".options": ("SheetOptions",),
        ".read": ("read_setup_sheet",),
        ".template": ("template_xlsx",),
        ".write": ("write_result_csv", "write_result_xlsx"),
    },
)

__all__ = [
    "Column",
    "Resolver",
    "SetupResult",
    "SetupRow",
    "SetupSheet",
    "SheetError",
    "SheetOptions",
    "SheetResult",
    "SheetSolveError",
    "evaluate",
    "read_setup_sheet",
    "result_headers",
    "template_xlsx",
    "write_result_csv",
    "write_result_xlsx",
]
