"""Bounds of the file readers (dyno logs and setup sheets), known before a file is parsed.

The readers refuse a file as soon as it is seen to pass one of these bounds, before the work
that the bound protects: rows are counted before lines are split, a row's cells before they are
converted, the declared sizes of an XLSX archive's members before any member is decompressed.
A refusal is a :class:`ReadLimitExceeded` naming the setting, so the service can answer 413 or
422 naming it. This module imports nothing of the service: ``app.dyno`` and ``app.sheets`` use it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class ReadLimits:
    """What one file may hold; the defaults are the service's (``app.core.config``)."""

    max_file_columns: int = 256
    """Cells one row (line) may have [-]: a dyno rig logs tens of channels, a setup sheet a few
    fixed columns and one per overridden parameter."""
    max_dyno_rows: int = 2_000_000
    """Lines (rows) of one dyno file [-]: twice the 1,000,000-sample log that must parse in 2 s."""
    max_sheet_rows: int = 20_000
    """Rows of one setup sheet's grid [-]; a setups table is far shorter (at most 1,000 setups)."""
    max_xlsx_uncompressed_bytes: int = 250_000_000
    """Declared decompressed size of an XLSX workbook, each member and all together [bytes]."""

    @classmethod
    def of(cls, settings: object) -> ReadLimits:
        """The limits a service's settings set (any object with the fields' names as attributes):
        the API's readers and the workers, which read a stored file again, apply the same."""
        return cls(**{name: getattr(settings, name) for name in SETTING_NAMES})


DEFAULT_LIMITS = ReadLimits()

SETTING_NAMES = {
    "max_file_columns": "MAX_FILE_COLUMNS",
    "max_dyno_rows": "MAX_DYNO_ROWS",
    "max_sheet_rows": "MAX_SHEET_ROWS",
    "max_xlsx_uncompressed_bytes": "MAX_XLSX_UNCOMPRESSED_BYTES",
}


class ReadLimitExceeded(ValueError):
    """A file beyond one of the :class:`ReadLimits`.

    limit : str
        The setting's name (``MAX_FILE_COLUMNS``), as the service's problem details name it.
    kind : ``"size"`` or ``"count"``
        A size (bytes; the service answers 413) or a count of rows or columns (422).
    line : int | None
        1-based line or row where the bound was passed, when one is meant.
    """

    def __init__(self, message: str, *, limit: str, kind: Literal["size", "count"], line: int | None = None) -> None:
        self.message, self.limit, self.kind, self.line = message, limit, kind, line
        super().__init__(f"line {line}: {message}" if line else message)

    def __reduce__(  # keyword-only fields survive the trip from the reader process
        self,
    ) -> tuple[Callable[..., ReadLimitExceeded], tuple[str, str, Literal["size", "count"], int | None]]:
        return _rebuild, (self.message, self.limit, self.kind, self.line)


def _rebuild(message: str, limit: str, kind: Literal["size", "count"], line: int | None) -> ReadLimitExceeded:
    return ReadLimitExceeded(message, limit=limit, kind=kind, line=line)


def too_many_columns(count: int, maximum: int, line: int | None) -> ReadLimitExceeded:
    return ReadLimitExceeded(
        f"{count} columns in one row; at most MAX_FILE_COLUMNS = {maximum}",
        limit="MAX_FILE_COLUMNS",
        kind="count",
        line=line,
    )


def too_many_rows(count: int | str, maximum: int, setting: str) -> ReadLimitExceeded:
    return ReadLimitExceeded(f"{count} rows; at most {setting} = {maximum}", limit=setting, kind="count")
