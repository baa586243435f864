"""XLSX workbooks (openpyxl): the sheet ``ParseHints.sheet`` names (by name, or number with 1 the
first), else the first sheet that holds data, as rows of cell texts, so that the same layout logic
as for delimited text applies. Row r of the sheet is "line" r in error messages.

Cells become text the way a CSV export would write them: numbers by ``repr`` (exact round trip),
date-times as ISO 8601 with microseconds, times of day as ``HH:MM:SS.ffffff``, durations as seconds,
text stripped. Text cells holding numbers with decimal commas are accepted when no text number in
the sheet uses a decimal point.

The workbook is read within :class:`~app.core.read_limits.ReadLimits` (``app.core.xlsx_bounds``):
the archive's declared sizes are checked before openpyxl opens it, and sheets are streamed in
read-only mode with their declared dimension ignored, rows and columns capped.
"""

from __future__ import annotations

import datetime as dt
import io
import warnings
from dataclasses import dataclass, field

from app.core.read_limits import DEFAULT_LIMITS, ReadLimitExceeded, ReadLimits
from app.core.xlsx_bounds import bounded_rows, check_archive

from . import cells as C
from .model import DynoFormatError

XLSX_MAGIC = b"PK\x03\x04"
XLS_MAGIC = b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"


def looks_like_xlsx(content: bytes, filename: str) -> bool:
    """A workbook: XLSX (zip signature or name) or legacy .xls (its OLE2 signature only: DAQ
    software often saves tab-separated text under a .xls name, which the text reader takes)."""
    name = filename.lower()
    return content.startswith((XLSX_MAGIC, XLS_MAGIC)) or name.endswith((".xlsx", ".xlsm"))


def pick_sheet(titles: list[str], wanted: str | int) -> int:
    """The 0-based index of the sheet ``ParseHints.sheet`` names: a title (case-insensitive), or a
    number with 1 the first."""
    if isinstance(wanted, int):
        if 1 <= wanted <= len(titles):
            return wanted - 1
        raise DynoFormatError(
            f"ParseHints.sheet is sheet {wanted} but the workbook has {len(titles)} "
            f"({', '.join(map(repr, titles))}): give a number from 1 to {len(titles)} or a name"
        )
    folded = [t.strip().lower() for t in titles]
    if wanted.strip().lower() in folded:
        return folded.index(wanted.strip().lower())
    raise DynoFormatError(
        f"ParseHints.sheet names the sheet {wanted!r}, which the workbook does not have: its sheets are "
        f"{', '.join(map(repr, titles))}"
    )


def _text(value: object) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, dt.datetime):
        return value.isoformat(sep=" ")
    if isinstance(value, dt.date):
        return value.isoformat()
    if isinstance(value, dt.time):
        return value.isoformat()
    if isinstance(value, dt.timedelta):
        return repr(value.total_seconds())
    return str(value).strip()


def _has_values(rows: list[list[str]]) -> bool:
    return any(C.is_data_row(row, decimal_comma=True) for row in rows)


@dataclass
class SheetSource:
    """One worksheet as rows of cell texts (row index i is sheet row i + 1)."""

    rows: list[list[str]]
    sheet: str
    decimal_comma: bool
    warnings: list[str] = field(default_factory=list)
    sheets: list[str] = field(default_factory=list)
    format: str = "xlsx"

    kind = "xlsx"
    sep = None
    merge_date_time = False

    @classmethod
    def from_bytes(
        cls, content: bytes, limits: ReadLimits = DEFAULT_LIMITS, sheet: str | int | None = None
    ) -> SheetSource:
        if content.startswith(XLS_MAGIC):
            from .xls import read_xls  # xls builds this class: imported here, not at the top

            return read_xls(content, limits, sheet)
        try:
            import openpyxl
        except ImportError as exc:  # pragma: no cover - openpyxl is a dependency
            raise DynoFormatError("XLSX support needs the openpyxl package") from exc
        check_archive(content, limits)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                book = openpyxl.load_workbook(io.BytesIO(content), read_only=True, data_only=True)
            except (ReadLimitExceeded, DynoFormatError):
                raise
            except Exception as exc:  # a damaged archive fails deep in zlib, XML or openpyxl, in any type
                raise DynoFormatError(f"not a readable XLSX workbook ({type(exc).__name__}: {exc})") from None
            try:
                chosen: tuple[str, list[list[str]], list[str]] | None = None
                titles = [ws.title for ws in book.worksheets]
                candidates = book.worksheets if sheet is None else [book.worksheets[pick_sheet(titles, sheet)]]
                for worksheet in candidates:
                    raw_rows = list(bounded_rows(worksheet, limits, limits.max_dyno_rows, "MAX_DYNO_ROWS"))
                    rows = [[_text(v) for v in row] for row in raw_rows]
                    # Streamed rows end at their last filled cell; padded to the widest, a missing
                    # value reads as the empty cell it is, as when openpyxl padded to the dimension.
                    width = max(map(len, rows), default=0)
                    rows = [row + [""] * (width - len(row)) if len(row) < width else row for row in rows]
                    if _has_values(rows):
                        texts = [v.strip() for row in raw_rows for v in row if isinstance(v, str)]
                        chosen = (worksheet.title, rows, [t for t in texts if C.is_number(t, decimal_comma=True)])
                        break
            except (ReadLimitExceeded, DynoFormatError):
                raise
            except Exception as exc:  # read-only sheets are parsed as they stream: damage shows here too
                raise DynoFormatError(f"not a readable XLSX workbook ({type(exc).__name__}: {exc})") from None
            finally:
                book.close()
        if chosen is None:
            where = "no sheet of the workbook holds" if sheet is None else f"the sheet {sheet!r} holds no"
            raise DynoFormatError(
                f"{where} data rows (at least two numbers in a row); its sheets: {', '.join(map(repr, titles))}: "
                f"choose one with ParseHints.sheet"
            )
        title, rows, text_numbers = chosen
        # numbers stored as floats are written with a point by repr; only text cells tell the mark
        decimal_comma = any("," in t for t in text_numbers) and not any("." in t for t in text_numbers)
        return cls(
            rows=rows,
            sheet=title,
            decimal_comma=decimal_comma,
            warnings=[str(w.message) for w in caught],
            sheets=titles,
        )

    def __len__(self) -> int:
        return len(self.rows)

    def raw(self, i: int) -> str:
        return ";".join(C.strip_trailing(self.rows[i]))

    def cells(self, i: int) -> list[str]:
        return list(self.rows[i])

    def header_cells(self, i: int, ncols: int) -> list[str]:
        return C.strip_trailing(self.cells(i))

    def block_rows(self, start: int, stop: int) -> list[list[str]]:
        rows = self.rows[start:stop]
        if self.decimal_comma:
            rows = [[c.replace(",", ".") for c in row] for row in rows]
        return rows
