"""Errors of the setup sheets: every one names the spreadsheet cell it is about.

SheetError (ValueError)     a sheet that cannot be read or a row that cannot be configured
└── SheetSolveError         a row whose solve did not converge (wraps the physics ConvergenceError)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypedDict, Unpack


class SheetError(ValueError):
    """A setup sheet that cannot be used.

    Attributes
    ----------
    message : str
        What is wrong, without the location.
    row : int | None
        1-based spreadsheet row (the line of a CSV file); None when the whole sheet is meant.
    column : str | None
        Column letter (``"C"``); None when no one column is meant.
    header : str | None
        The column's header (``"ls_compression_clicks"``, or the option name on the Options sheet).
    sheet : str | None
        Worksheet name when it is not the setups sheet (``"Options"``).
    """

    def __init__(
        self,
        message: str,
        *,
        row: int | None = None,
        column: str | None = None,
        header: str | None = None,
        sheet: str | None = None,
    ) -> None:
        self.message, self.row, self.column, self.header, self.sheet = message, row, column, header, sheet
        super().__init__(f"{self.location}: {message}" if self.location else message)

    @property
    def location(self) -> str:
        """``sheet Options, row 4, column C (ls_compression_clicks)`` (the parts that are known)."""
        parts = []
        if self.sheet:
            parts.append(f"sheet {self.sheet}")
        if self.row is not None:
            parts.append(f"row {self.row}")
        if self.column:
            parts.append(f"column {self.column}" + (f" ({self.header})" if self.header else ""))
        elif self.header:
            parts.append(f"column {self.header}")
        return ", ".join(parts)

    def to_dict(self) -> dict[str, object]:
        """JSON-ready fields for a problem+json body."""
        return {"row": self.row, "column": self.column, "header": self.header, "sheet": self.sheet}


class Where(TypedDict, total=False):
    """The keyword arguments of :class:`SheetError` that say where the error is."""

    row: int | None
    column: str | None
    header: str | None
    sheet: str | None


class SheetSolveError(SheetError):
    """The solve of one setup row did not converge; ``velocity_m_s`` is the test's peak velocity [m/s]."""

    def __init__(self, message: str, *, velocity_m_s: float, **where: Unpack[Where]) -> None:
        self.velocity_m_s = velocity_m_s
        super().__init__(message, **where)


@dataclass(frozen=True)
class Cell:
    """Where a value came from, to build the :class:`SheetError` about it."""

    row: int | None
    column: str | None = None
    header: str | None = None
    sheet: str | None = None

    def error(self, message: str) -> SheetError:
        return SheetError(message, row=self.row, column=self.column, header=self.header, sheet=self.sheet)
