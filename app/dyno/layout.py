"""Where the table is in a file: preamble, names row, units row, first data row, column count.

The same for delimited text and XLSX sheets (both are rows of cell texts, see ``delimited`` and
``xlsx``). The rules:

- the column count is the most common cell count of data rows (rows of numbers or date/times,
  trailing empty cells not counted) in a sample from the start, the middle and the end;
- the data start at the first such row that another data row follows within three rows, or one
  row earlier when that row has more values and the rows below keep empty cells for them (a
  channel logged once, such as a sample-rate column filled only on the first row);
- walking up from there (over blank lines, comment lines, ``---`` rules and single text cells such
  as ``EVENT: start``, which are listed as skipped rows), the first row is a units row when most of its cells are units (``s;mm;N``) and a names
  row sits above it; otherwise it is the names row when it holds only text (with at least one
  recognised name, or three or more cells); otherwise the table has no names row;
- a names row with a recognised name but a different number of cells than the data is an error;
- every non-blank line above the names row is preamble: ``key<sep>value``, ``key: value``,
  ``key=value`` (the first of the file separator, ``;``, ``,``, tab, ``:``, ``=`` in the line splits
  it) goes to ``metadata[key]``; a line without one to ``metadata["line N"]``.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Protocol

from . import cells as C
from . import units as U
from .columns import classify, split_name
from .model import DynoFormatError, SkippedRow

LOOKAHEAD = 3


class Source(Protocol):
    """Rows of cell texts: ``delimited.TextSource`` or ``xlsx.SheetSource``."""

    # read-only members: each source fixes its kind and separator as class constants
    @property
    def kind(self) -> str: ...
    @property
    def sep(self) -> str | None: ...
    @property
    def decimal_comma(self) -> bool: ...

    def __len__(self) -> int: ...
    def raw(self, i: int) -> str: ...
    def cells(self, i: int) -> list[str]: ...
    def header_cells(self, i: int, ncols: int) -> list[str]: ...
    def block_rows(self, start: int, stop: int) -> list[list[str]]: ...


@dataclass
class Layout:
    """Where the table is. Indices are 0-based; ``*_line`` fields are 1-based file lines."""

    data_start: int
    ncols: int
    header_line: int | None = None
    units_line: int | None = None
    names: list[str] | None = None
    units: list[str] | None = None
    metadata: dict[str, str] = field(default_factory=dict)
    skipped: list[SkippedRow] = field(default_factory=list)
    trailing_separator: bool = False


def _sample_indices(n: int) -> list[int]:
    picks = set(range(min(n, 300)))
    picks.update(range(max(0, n // 2 - 50), min(n, n // 2 + 50)))
    picks.update(range(max(0, n - 100), n))
    return sorted(picks)


def _is_blank(source: Source, i: int) -> bool:
    return not any(c.strip() for c in source.cells(i))


def _data_row(source: Source, i: int, ncols: int) -> bool:
    row = C.strip_trailing(source.cells(i))
    return len(row) == ncols and C.is_data_row(row, source.decimal_comma)


def _recognised(cells: list[str]) -> bool:
    return any(classify(*split_name(c))[0] for c in cells if c.strip() and not U.is_unit(c))


def _is_units_row(cells: list[str], ncols: int, decimal_comma: bool) -> bool:
    filled = [c.strip() for c in cells if c.strip() and c.strip() not in ("-", "--")]
    if not filled or len(cells) > ncols or any(C.is_number(c, decimal_comma) for c in filled):
        return False
    known = sum(U.is_unit(c) for c in filled)
    return known >= 1 and 2 * known >= len(filled) and not _recognised(filled)


def _names_row(cells: list[str], ncols: int, decimal_comma: bool) -> str:
    """'yes', 'no' or 'mismatch' (looks like a names row but has the wrong number of cells)."""
    filled = [c for c in cells if c.strip()]
    if len(filled) < 2 or any(C.is_value(c, decimal_comma) for c in filled):
        return "no"
    recognised = _recognised(filled)
    if len(cells) == ncols and (ncols >= 3 or recognised):
        return "yes"
    return "mismatch" if recognised else "no"


def _is_rule(text: str) -> bool:
    stripped = text.strip().replace(";", "").replace(",", "").replace("\t", "").replace(" ", "")
    return bool(stripped) and set(stripped) <= set("-=_*")


def _is_aside(source: Source, i: int, ncols: int) -> bool:
    """A row between the names row and the data that is neither: blank, a comment, a ``---`` rule,
    or a single text cell in a wider table (an event marker such as 'EVENT: start 0.8Hz')."""
    text = source.raw(i)
    filled = [c for c in source.cells(i) if c.strip()]
    return (
        not filled
        or C.is_comment(text)
        or _is_rule(text)
        or (ncols >= 2 and len(filled) == 1 and not C.is_value(filled[0], source.decimal_comma))
    )


def _key_value(source: Source, i: int) -> tuple[str | None, str]:
    text = source.raw(i).strip()
    if C.is_comment(text):
        text = text.lstrip("#/%!").strip()
    if source.kind == "xlsx":
        filled = [c.strip() for c in source.cells(i) if c.strip()]
        if len(filled) >= 2:
            return filled[0].rstrip(":").strip(), " ".join(filled[1:])
        text = filled[0] if filled else ""
    delimiters = [d for d in (source.sep, ";", ",", "\t", ":", "=") if d and d.strip(" ")]
    found = [(text.find(d), d) for d in delimiters if text.find(d) > 0]
    if not found:
        return None, text
    pos, delimiter = min(found)
    key = text[:pos].strip().strip('"').rstrip(":").strip()
    value = text[pos + len(delimiter) :].strip().strip(";,\t").strip().strip('"')
    return (key or None), value


def _preamble(source: Source, stop: int) -> dict[str, str]:
    metadata: dict[str, str] = {}
    for i in range(stop):
        if _is_blank(source, i) or _is_rule(source.raw(i)):
            continue
        key, value = _key_value(source, i)
        if key is None:
            key = f"line {i + 1}"
        if key in metadata:
            key = f"{key} (line {i + 1})"
        metadata[key] = value
    return metadata


def locate(source: Source) -> Layout:
    """Find the table in the rows of a source (see the module docstring for the rules)."""
    n = len(source)
    dc = source.decimal_comma
    counts: Counter[int] = Counter()
    trailing = 0
    for i in _sample_indices(n):
        cells = source.cells(i)
        row = C.strip_trailing(cells)
        if C.is_data_row(row, dc):
            counts[len(row)] += 1
            trailing += len(cells) > len(row)
    if not counts:
        raise DynoFormatError("no data rows: expected rows of at least two numbers")
    ncols = counts.most_common(1)[0][0]

    start = None
    for i in range(n):
        if not _data_row(source, i, ncols):
            continue
        ahead = [j for j in range(i + 1, min(n, i + 1 + 4 * LOOKAHEAD)) if not _is_blank(source, j)][:LOOKAHEAD]
        if not ahead or any(_data_row(source, j, ncols) for j in ahead):
            start = i
            break
    if start is None:
        raise DynoFormatError(f"no data rows: expected at least two rows of {ncols} numbers")
    # A channel written once, in the first data row only (a logger's sample rate), makes that row
    # wider than the rest; the rows after it keep the empty cell (trailing separators).
    if start > 0:
        first = C.strip_trailing(source.cells(start - 1))
        wide = len(first)
        # (its extra cells need not be numbers: a bad rate is then refused naming its cell)
        if wide > ncols and C.is_data_row(first[:ncols], dc) and len(source.cells(start)) >= wide:
            start, ncols = start - 1, wide

    trailing_separator = source.kind == "delimited" and source.sep != " " and 2 * trailing > sum(counts.values())
    layout = Layout(data_start=start, ncols=ncols, trailing_separator=trailing_separator)
    head = list(range(start - 1, -1, -1))
    between: list[SkippedRow] = []
    k = 0
    while k < len(head) and _is_aside(source, head[k], ncols):
        if not _is_blank(source, head[k]):
            between.append({"line": head[k] + 1, "text": source.raw(head[k]).strip()[:120]})
        k += 1
    preamble_stop = start
    if k < len(head):
        last = head[k]
        cells = source.header_cells(last, ncols)
        above = next((j for j in head[k + 1 :] if not _is_blank(source, j)), None)
        if (
            above is not None
            and _is_units_row(cells, ncols, dc)
            and _names_row(source.header_cells(above, ncols), ncols, dc) != "no"
        ):
            layout.units, layout.units_line = cells, last + 1
            last = above
            cells = source.header_cells(above, ncols)
        verdict = _names_row(cells, ncols, dc)
        if verdict == "mismatch":
            raise DynoFormatError(
                f"the names row has {len(C.strip_trailing(cells))} names but the data rows (from line {start + 1}) "
                f"have {ncols} columns",
                line=last + 1,
            )
        if verdict == "yes":  # (a units row was only taken with a names row above it)
            layout.names, layout.header_line = cells, last + 1
            preamble_stop = last
    layout.metadata = _preamble(source, preamble_stop)
    if layout.names is not None:
        layout.skipped = sorted(between, key=lambda r: r["line"])
    else:
        # no names row: the comment lines just above the data are preamble too (already in metadata)
        layout.skipped = []
    return layout
