"""A sheet file as grids of cells: the setups table and, in a workbook, the Options sheet.

XLSX is recognised by its ZIP signature or a ``.xlsx``/``.xlsm`` name; anything else is read as
delimited text (UTF-8 with or without BOM, UTF-16 with BOM, else Latin-1). The separator of a text
file is the one of ``,`` ``;`` and tab that the first non-comment line uses most; with ``;`` or tab,
numbers may use a decimal comma. Row i of a grid is spreadsheet row (or text line) i + 1.

Every file is read within :class:`~app.core.read_limits.ReadLimits`: a workbook's declared
decompressed sizes are checked before openpyxl opens it and its sheets are streamed read-only with
their declared dimension ignored (``app.core.xlsx_bounds``); a text file's lines are counted
before it is decoded and split, and every line's separators before the csv module reads any row.
"""

from __future__ import annotations

import codecs
import csv
import io
import warnings
import zipfile
from dataclasses import dataclass
from typing import Literal

from openpyxl.worksheet.worksheet import Worksheet

from app.core.read_limits import DEFAULT_LIMITS, ReadLimits, too_many_columns, too_many_rows
from app.core.xlsx_bounds import bounded_rows, check_archive

from .errors import SheetError
from .layout import AUXILIARY_SHEETS, COMMENT, OPTIONS_SHEET, SETUPS_SHEET

XLSX_MAGIC = b"PK\x03\x04"
XLS_MAGIC = b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"


@dataclass(frozen=True)
class Grid:
    """One table of cells; ``name`` is the worksheet name (None for a CSV file)."""

    rows: list[list[object]]
    name: str | None
    decimal_comma: bool


@dataclass(frozen=True)
class Source:
    kind: Literal["xlsx", "csv"]
    setups: Grid
    options: Grid | None


def load_source(content: bytes, filename: str, limits: ReadLimits = DEFAULT_LIMITS) -> Source:
    """Read ``content`` as XLSX or CSV (see the module docstring); raises :class:`SheetError`, or
    :class:`~app.core.read_limits.ReadLimitExceeded` naming the bound a file passes."""
    name = filename.lower()
    if content.startswith(XLS_MAGIC) or name.endswith(".xls"):
        raise SheetError("this is an Excel 97-2003 .xls workbook: save it as .xlsx or .csv")
    if content.startswith(XLSX_MAGIC) or name.endswith((".xlsx", ".xlsm")):
        return _xlsx(content, limits)
    return _csv(content, limits)


def _xlsx(content: bytes, limits: ReadLimits) -> Source:
    import openpyxl

    check_archive(content, limits)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # unsupported extensions (data validation, slicers ...)
        try:
            book = openpyxl.load_workbook(io.BytesIO(content), read_only=True, data_only=True)
        except (zipfile.BadZipFile, KeyError, OSError, ValueError, TypeError) as exc:
            raise SheetError(f"not a readable XLSX workbook ({type(exc).__name__}: {exc})") from None
    try:
        by_name = {sheet.title.lower(): sheet for sheet in book.worksheets}
        setups = by_name.get(SETUPS_SHEET.lower())
        if setups is None:
            others = [s for s in book.worksheets if s.title not in AUXILIARY_SHEETS]
            if not others:
                raise SheetError(f"the workbook has no {SETUPS_SHEET!r} sheet")
            setups = others[0]
        options = by_name.get(OPTIONS_SHEET.lower())
        return Source(
            "xlsx", _sheet_grid(setups, limits), _sheet_grid(options, limits) if options is not None else None
        )
    finally:
        book.close()  # read-only mode keeps the archive open until then


def _sheet_grid(sheet: Worksheet, limits: ReadLimits) -> Grid:
    rows: list[list[object]] = []
    for values in bounded_rows(sheet, limits, limits.max_sheet_rows, "MAX_SHEET_ROWS"):
        rows.append([value.strip() if isinstance(value, str) else value for value in values])
    texts = [v for row in rows for v in row if isinstance(v, str)]
    # Numbers typed into cells arrive as floats; only numbers stored as text can carry a comma.
    decimal_comma = any(_comma_number(t) for t in texts) and not any(_point_number(t) for t in texts)
    return Grid(_trimmed(rows), sheet.title, decimal_comma)


def _comma_number(text: str) -> bool:
    return "," in text and text.replace(",", "", 1).replace("-", "", 1).isdigit()


def _point_number(text: str) -> bool:
    return "." in text and text.replace(".", "", 1).replace("-", "", 1).isdigit()


def _csv(content: bytes, limits: ReadLimits) -> Source:
    if not content.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        # Counted before decoding and splitting; splitlines, which also splits at a few other
        # characters, is checked again below.
        count = max(content.count(b"\n"), content.count(b"\r"))  # at least this many lines
        if count > limits.max_sheet_rows:
            raise too_many_rows(count, limits.max_sheet_rows, "MAX_SHEET_ROWS")
    text = _decode(content)
    lines = text.splitlines()
    if len(lines) > limits.max_sheet_rows:
        raise too_many_rows(len(lines), limits.max_sheet_rows, "MAX_SHEET_ROWS")
    first = next((line for line in lines if line.strip() and not line.lstrip().startswith(COMMENT)), "")
    delimiter = max([",", ";", "\t"], key=first.count) if first else ","
    # Every line's separators are counted before the csv module builds any row, so a line of
    # thousands of cells is refused for the cost of a count (quoted separators count too: a bound).
    for number, line in enumerate(lines, start=1):
        if line.count(delimiter) >= limits.max_file_columns:
            raise too_many_columns(line.count(delimiter) + 1, limits.max_file_columns, number)
    # A lone carriage return ends a line too (old Mac exports), not only inside the csv module's view.
    reader = csv.reader(io.StringIO(text.replace("\r\n", "\n").replace("\r", "\n")), delimiter=delimiter)
    try:
        rows = [list(cells) for cells in reader]
    except csv.Error as exc:
        raise SheetError(f"not a readable CSV: {exc}", row=reader.line_num) from None
    stripped: list[list[object]] = [[cell.strip() for cell in row] for row in rows]
    return Source("csv", Grid(_trimmed(stripped), None, delimiter != ","), None)


def _decode(content: bytes) -> str:
    if content.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        try:
            return content.decode("utf-16")
        except UnicodeDecodeError as exc:
            raise SheetError(f"the file starts with a UTF-16 byte-order mark but is not UTF-16: {exc.reason}") from None
    if b"\x00" in content[:4096]:
        raise SheetError("binary file: expected a CSV text file or an XLSX workbook")
    content = content.removeprefix(codecs.BOM_UTF8)
    try:
        return content.decode("utf-8")
    except UnicodeDecodeError:
        return content.decode("latin-1")


def _trimmed(rows: list[list[object]]) -> list[list[object]]:
    """Trailing empty cells of each row and trailing empty rows removed."""
    out = []
    for row in rows:
        end = len(row)
        while end and (row[end - 1] is None or row[end - 1] == ""):
            end -= 1
        out.append(row[:end])
    while out and not out[-1]:
        out.pop()
    return out
