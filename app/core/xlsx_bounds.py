"""XLSX workbooks read within :class:`~app.core.read_limits.ReadLimits`.

An XLSX file is a ZIP archive of XML members; a few kilobytes can declare a sheet of
``A1:XFD1048576`` (17 billion cells that openpyxl would pad every row to) or hold a member that
inflates to gigabytes. So:

- :func:`check_archive` reads the archive's directory and refuses it when a member, or all of
  them together, would unpack beyond ``MAX_XLSX_UNCOMPRESSED_BYTES``, before anything is
  decompressed. The declared sizes can be trusted as bounds: ``zipfile`` stops a member's output
  at its declared size (and fails its CRC check if there was more).
- :func:`bounded_rows` streams a read-only worksheet with its declared dimension dropped
  (``reset_dimensions``), so rows are only as wide as their last cell, and refuses a row wider
  than ``MAX_FILE_COLUMNS`` or a filled row past the row bound as soon as it is reached.
"""

from __future__ import annotations

import io
import zipfile
from collections.abc import Iterator
from typing import Any, Protocol

from .read_limits import ReadLimitExceeded, ReadLimits, too_many_columns, too_many_rows


def check_archive(content: bytes, limits: ReadLimits) -> None:
    """Refuse an archive whose members would unpack beyond the budget; an archive that is no ZIP
    is left to openpyxl, whose error says so."""
    budget = limits.max_xlsx_uncompressed_bytes
    try:
        with zipfile.ZipFile(io.BytesIO(content)) as archive:
            members = archive.infolist()
    except (zipfile.BadZipFile, OSError, ValueError):
        return
    total = 0
    for info in members:
        if info.file_size > budget:
            raise ReadLimitExceeded(
                f"the workbook's member {info.filename!r} unpacks to {info.file_size} bytes; "
                f"at most MAX_XLSX_UNCOMPRESSED_BYTES = {budget}",
                limit="MAX_XLSX_UNCOMPRESSED_BYTES",
                kind="size",
            )
        total += info.file_size
    if total > budget:
        raise ReadLimitExceeded(
            f"the workbook unpacks to {total} bytes in {len(members)} members; "
            f"at most MAX_XLSX_UNCOMPRESSED_BYTES = {budget}",
            limit="MAX_XLSX_UNCOMPRESSED_BYTES",
            kind="size",
        )


class ReadOnlySheet(Protocol):
    """What :func:`bounded_rows` uses of an openpyxl read-only worksheet."""

    def reset_dimensions(self) -> None: ...

    def iter_rows(self, *, values_only: bool) -> Iterator[tuple[Any, ...]]: ...


def bounded_rows(
    sheet: ReadOnlySheet, limits: ReadLimits, max_rows: int, rows_setting: str
) -> Iterator[tuple[Any, ...]]:
    """Rows of values of a read-only worksheet (row i of the iteration is sheet row i + 1), each
    without its trailing empty cells. Empty rows past ``max_rows`` are skipped without limit
    (spreadsheet programs write formatted empty rows); a filled one is refused."""
    sheet.reset_dimensions()
    for index, values in enumerate(sheet.iter_rows(values_only=True), start=1):
        end = len(values)
        while end and (values[end - 1] is None or values[end - 1] == ""):
            end -= 1
        if end > limits.max_file_columns:
            raise too_many_columns(end, limits.max_file_columns, index)
        if index > max_rows:
            if end:
                raise too_many_rows(f"a filled row at row {index}: more than {max_rows}", max_rows, rows_setting)
            continue
        yield values[:end]
