"""What a read setup sheet is: its columns, its setup rows and its options, as plain data.

A :class:`SetupSheet` holds what the file says, not the dampers it names: :func:`.evaluate.evaluate`
resolves them again (through the same :mod:`.configure` as the reader), so a job can read the
stored file later and get the same checks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

from .errors import Cell
from .options import SheetOptions

Resolver = Callable[[str], "dict[str, Any] | None"]
"""``resolve(name_or_id)``: the JSON form of a saved damper (``DamperParameters.model_dump(mode="json")``),
or None when there is none of that name or id."""

ColumnKind = Literal["setup", "damper", "setting", "notes", "override", "result"]


@dataclass(frozen=True)
class Column:
    """One headed column: 1-based ``index``, ``letter``, the ``header`` as written, the lower-cased
    ``key`` it is matched by and its ``kind`` (``result`` columns are ignored on reading)."""

    index: int
    letter: str
    header: str
    key: str
    kind: ColumnKind


@dataclass(frozen=True)
class SetupRow:
    """One setup.

    ``row`` is the 1-based spreadsheet row (CSV line); ``settings`` the four adjuster settings by
    field name [clicks, turns]; ``overrides`` dotted path -> value for the non-empty override cells.
    """

    row: int
    setup: str
    damper: str
    settings: dict[str, int | float]
    overrides: dict[str, object] = field(default_factory=dict)
    notes: str = ""


@dataclass(frozen=True)
class SetupSheet:
    """A validated setup sheet.

    ``content`` is the file itself, so that :func:`.write.write_result_xlsx` can fill in the same
    workbook (keeping its formatting and other sheets); ``sheet_name`` the setups worksheet's name
    (None for CSV); ``header_row`` the 1-based row of the header; ``inline_options`` whether options
    were given as ``# name=value`` rows above the header.
    """

    filename: str
    kind: Literal["xlsx", "csv"]
    sheet_name: str | None
    header_row: int
    columns: tuple[Column, ...]
    rows: tuple[SetupRow, ...]
    options: SheetOptions
    content: bytes = field(repr=False)
    inline_options: bool = False

    def column(self, key: str) -> Column | None:
        """The column whose key (lower-cased header) is ``key``."""
        return next((column for column in self.columns if column.key == key), None)

    @property
    def data_columns(self) -> tuple[Column, ...]:
        """Every column but the ignored result columns, in sheet order."""
        return tuple(column for column in self.columns if column.kind != "result")

    def cell(self, row: int, key: str) -> Cell:
        """Where the value of column ``key`` in spreadsheet row ``row`` stands."""
        column = self.column(key)
        return Cell(row, column.letter if column else None, column.header if column else key)
