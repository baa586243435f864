"""Legacy Excel 97-2003 ``.xls`` workbooks (BIFF, read with xlrd, the maintained reader of the
format) as the same rows of cell texts as an XLSX sheet (:class:`~app.dyno.xlsx.SheetSource`).

Cells become text as in ``xlsx``: numbers by ``repr``, dates (cells with a date format) as ISO
8601, text stripped, booleans ``TRUE``/``FALSE``, error cells empty. The budget is checked on the
sheet's size (xlrd knows it once the sheet is loaded) before any cell is converted: rows past
``MAX_DYNO_ROWS`` or columns past ``MAX_FILE_COLUMNS`` are refused. Old rigs' software wrote these
files; a BIFF sheet holds at most 65,536 rows and 256 columns, so the whole of it is a small read.
"""

from __future__ import annotations

import datetime as dt

import xlrd

from app.core.read_limits import ReadLimits, too_many_columns, too_many_rows

from . import cells as C
from .model import DynoFormatError
from .xlsx import SheetSource, pick_sheet


def _cell_text(value: object, ctype: int, datemode: int) -> str:
    if ctype in (xlrd.XL_CELL_EMPTY, xlrd.XL_CELL_BLANK, xlrd.XL_CELL_ERROR):
        return ""
    if ctype == xlrd.XL_CELL_BOOLEAN:
        return "TRUE" if value else "FALSE"
    if ctype == xlrd.XL_CELL_DATE:
        serial = float(str(value))
        try:
            stamp: dt.datetime = xlrd.xldate_as_datetime(serial, datemode)
        except (ValueError, OverflowError, xlrd.xldate.XLDateError):
            return repr(serial)
        # a serial below one day is a time of day (a cell formatted hh:mm:ss)
        return stamp.time().isoformat() if serial < 1.0 else stamp.isoformat(sep=" ")
    if ctype == xlrd.XL_CELL_NUMBER:
        number = float(str(value))
        return str(int(number)) if number.is_integer() and abs(number) < 1e15 else repr(number)
    return str(value).strip()


def read_xls(content: bytes, limits: ReadLimits, sheet: str | int | None) -> SheetSource:
    """The chosen (else the first with data) sheet of a ``.xls`` workbook as rows of cell texts."""
    try:
        book = xlrd.open_workbook(file_contents=content, on_demand=True, logfile=_Silent())
    except Exception as exc:  # xlrd raises bare errors of many kinds on a damaged file
        raise DynoFormatError(f"not a readable Excel 97-2003 .xls workbook ({type(exc).__name__}: {exc})") from None
    try:
        titles = list(book.sheet_names())
        indices = range(len(titles)) if sheet is None else [pick_sheet(titles, sheet)]
        for k in indices:
            try:
                ws = book.sheet_by_index(k)
            except Exception as exc:
                raise DynoFormatError(f"the sheet {titles[k]!r} cannot be read ({type(exc).__name__}: {exc})") from None
            if ws.nrows > limits.max_dyno_rows:
                raise too_many_rows(ws.nrows, limits.max_dyno_rows, "MAX_DYNO_ROWS")
            if ws.ncols > limits.max_file_columns:
                raise too_many_columns(ws.ncols, limits.max_file_columns, 1)
            rows = [
                [_cell_text(v, t, book.datemode) for v, t in zip(ws.row_values(r), ws.row_types(r), strict=True)]
                for r in range(ws.nrows)
            ]
            width = max(map(len, rows), default=0)
            rows = [row + [""] * (width - len(row)) for row in rows]
            if any(C.is_data_row(row) for row in rows):
                return SheetSource(rows=rows, sheet=titles[k], decimal_comma=False, sheets=titles, format="xls")
            book.unload_sheet(k)
    finally:
        book.release_resources()
    where = "no sheet of the workbook holds" if sheet is None else f"the sheet {sheet!r} holds no"
    raise DynoFormatError(
        f"{where} data rows (at least two numbers in a row); its sheets: {', '.join(map(repr, titles))}: "
        f"choose one with ParseHints.sheet"
    )


class _Silent:
    """xlrd's log sink: its warnings about odd records are no concern of the upload."""

    def write(self, text: str) -> int:
        return len(text)
