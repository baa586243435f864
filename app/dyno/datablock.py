"""The data rows of a table to arrays, vectorised, with every bad cell named by line and column.

Fast path (delimited text whose used columns are all plain numbers): ``numpy.loadtxt`` on the data
lines, which also checks that every row has the same number of columns. When it refuses anything
(a comment or event row, a missing or extra cell, text in a number column, a date-time) the slow
path takes over: rows are split in chunks of ``CHUNK`` lines and each used column is converted
with one numpy call per chunk; only a chunk whose conversion fails is walked cell by cell to find
the rows to blame. A row that fails is skipped, and listed, when it is an inline event or comment
row (``cells.is_event_row``); blank lines are skipped and counted; anything else raises
:class:`DynoFormatError` for the first bad cell in file order.

Trailing separators: empty cells after the last column are ignored.
"""

from __future__ import annotations

import gc
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

from . import cells as C
from .delimited import TextSource
from .layout import Source
from .model import Detected, DynoFormatError, SkippedRow

CHUNK = 100_000


class CellParser(Protocol):
    """Converts the cells of one column: ``convert`` all at once (raises ValueError if any cell is
    bad), ``problem`` one cell (None when it is fine, else what was expected and what was found)."""

    # numbers give float64, date-times datetime64 (timebase's parsers)
    def convert(self, cells: Sequence[str]) -> npt.NDArray[Any]: ...
    def problem(self, cell: str) -> str | None: ...


class FloatParser:
    """Plain numbers (decimal commas were already turned into points)."""

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.float64]:
        return np.array(cells, dtype=np.float64)

    def problem(self, cell: str) -> str | None:
        try:
            value = float(cell)
        except ValueError:
            return (
                f"expected a number, got {cell.strip()!r}" if cell.strip() else "expected a number, got an empty cell"
            )
        if not np.isfinite(value):
            return f"expected a finite number, got {cell.strip()!r}"
        return None


@dataclass
class Block:
    """Converted columns (file column index -> values), the 1-based file line of every kept row,
    the skipped event/comment rows and the number of blank lines."""

    values: dict[int, npt.NDArray[Any]]
    lines: npt.NDArray[np.int64]
    skipped: list[SkippedRow] = field(default_factory=list)
    blank_lines: int = 0

    @property
    def rows(self) -> int:
        return int(self.lines.shape[0])


def _describe(message: str, names: dict[int, str], j: int) -> str:
    return f"{message} (column {names[j]!r})" if j in names else message


def _fast(source: TextSource, start: int, ncols: int, parsers: dict[int, CellParser]) -> Block | None:
    lines = source.data_lines(start, len(source))
    if not lines:
        return None
    lengths = np.fromiter(map(len, lines), dtype=np.int64, count=len(lines))
    filled = lengths > 0
    blank = len(lines) - int(np.count_nonzero(filled))
    if blank:
        lines = [line for line, keep in zip(lines, filled.tolist(), strict=True) if keep]
    sep = source.sep
    whitespace = sep == " "
    if not whitespace and lines[0].rstrip().endswith(sep):
        lines = [line.rstrip()[:-1] if line.rstrip().endswith(sep) else line for line in lines]
    try:
        table = np.loadtxt(
            lines,
            delimiter=None if whitespace else sep,
            comments=None,
            dtype=np.float64,
            ndmin=2,
            quotechar=None if whitespace else '"',
        )
    except (ValueError, TypeError, IndexError):
        return None
    if table.shape != (len(lines), ncols):
        return None
    used = sorted(parsers)
    if not np.isfinite(table[:, used]).all():
        return None
    line_numbers = np.flatnonzero(filled) + (start + 1)
    return Block(values={j: np.ascontiguousarray(table[:, j]) for j in used}, lines=line_numbers, blank_lines=blank)


def _chunk(
    source: Source,
    a: int,
    rows: list[list[str]],
    ncols: int,
    parsers: dict[int, CellParser],
    names: dict[int, str],
    block: Block,
) -> tuple[dict[int, npt.NDArray[Any]], npt.NDArray[np.int64]]:
    m = len(rows)
    dc = source.decimal_comma
    lengths = np.fromiter(map(len, rows), dtype=np.int64, count=m)
    drop = np.zeros(m, dtype=bool)
    errors: list[tuple[int, int, str]] = []
    for k in np.flatnonzero(lengths != ncols).tolist():
        cells = rows[k]
        line = a + k + 1
        if not any(c.strip() for c in cells):
            drop[k] = True
            block.blank_lines += 1
            continue
        if C.is_event_row(cells, source.raw(a + k), dc):
            drop[k] = True
            block.skipped.append({"line": line, "text": source.raw(a + k).strip()[:120]})
            continue
        trimmed = C.strip_trailing(cells)
        if len(cells) > ncols and len(trimmed) <= ncols:
            rows[k] = cells[:ncols]  # trailing separators
            continue
        drop[k] = True
        if len(trimmed) > ncols:
            extra = trimmed[ncols].strip()
            errors.append((line, ncols + 1, f"expected {ncols} columns, got {len(trimmed)} (extra value {extra!r})"))
        else:
            errors.append((line, len(cells) + 1, f"expected {ncols} columns, got {len(cells)}"))
    index = np.flatnonzero(~drop)
    good = rows if index.size == m else [rows[k] for k in index.tolist()]
    enabled = gc.isenabled()
    gc.disable()
    try:
        columns = list(zip(*good, strict=True)) if good else [()] * ncols
    finally:
        if enabled:
            gc.enable()
    converted: dict[int, npt.NDArray[Any] | None] = {}
    events = np.zeros(len(good), dtype=bool)
    for j, parser in parsers.items():
        column = columns[j]
        try:
            values = parser.convert(column)
        except ValueError:
            values = None
        if values is not None and values.dtype.kind == "f":
            bad = np.flatnonzero(~np.isfinite(values)).tolist()
        elif values is None:
            bad = [p for p, cell in enumerate(column) if parser.problem(cell) is not None]
        else:
            bad = []
        for p in bad:
            k = int(index[p])
            if C.is_event_row(good[p], source.raw(a + k), dc):
                if not events[p]:
                    events[p] = True
                    block.skipped.append({"line": a + k + 1, "text": source.raw(a + k).strip()[:120]})
                continue
            message = parser.problem(column[p]) or "bad value"
            original = source.cells(a + k)
            if j < len(original) and original[j].strip() != column[p].strip():  # decimal commas replaced
                message = message.replace(repr(column[p].strip()), repr(original[j].strip()))
            errors.append((a + k + 1, j + 1, _describe(message, names, j)))
            break
        converted[j] = values
    if errors:
        bad_line, bad_column, message = min(errors)
        raise DynoFormatError(message, line=bad_line, column=bad_column)
    keep = ~events
    if events.any():
        index = index[keep]
    result: dict[int, npt.NDArray[Any]] = {}
    for j, parser in parsers.items():
        values = converted[j]
        if values is None:
            cells = [cell for cell, ok in zip(columns[j], keep.tolist(), strict=True) if ok]
            try:
                values = parser.convert(cells)
            except ValueError as exc:  # a parser whose convert and problem disagree
                raise DynoFormatError(
                    _describe(f"could not convert the column: {exc}", names, j), line=a + 1, column=j + 1
                ) from None
        elif events.any():
            values = values[keep]
        result[j] = values
    return result, index + (a + 1)


def extract(source: Source, start: int, ncols: int, parsers: dict[int, CellParser], names: dict[int, str]) -> Block:
    """Rows ``start..end`` of a source as arrays of the columns in ``parsers``."""
    if isinstance(source, TextSource) and all(isinstance(p, FloatParser) for p in parsers.values()):
        fast = _fast(source, start, ncols, parsers)
        if fast is not None:
            return fast
    block = Block(values={}, lines=np.zeros(0, dtype=np.int64))
    parts: dict[int, list[npt.NDArray[Any]]] = {j: [] for j in parsers}
    line_parts: list[npt.NDArray[np.int64]] = []
    n = len(source)
    for a in range(start, n, CHUNK):
        rows = source.block_rows(a, min(n, a + CHUNK))
        values, lines = _chunk(source, a, rows, ncols, parsers, names, block)
        for j in parsers:
            parts[j].append(values[j])
        line_parts.append(lines)
    block.values = {j: np.concatenate(parts[j]) if parts[j] else np.zeros(0) for j in parsers}
    block.lines = np.concatenate(line_parts).astype(np.int64) if line_parts else np.zeros(0, dtype=np.int64)
    block.skipped.sort(key=lambda r: r["line"])
    return block


def report(block: Block, detected: Detected) -> None:
    """What the data block tells ``detected``: samples, data_lines, skipped_rows, blank_lines."""
    detected["samples"] = block.rows
    detected["data_lines"] = [int(block.lines[0]), int(block.lines[-1])] if block.rows else []
    detected["skipped_rows"] = sorted(detected.get("skipped_rows", []) + block.skipped, key=lambda r: r["line"])
    detected["blank_lines"] = block.blank_lines
