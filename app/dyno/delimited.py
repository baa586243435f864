"""Delimited text exports: lines, separator and decimal mark.

Separator detection (``csv.Sniffer`` guesses from the first few kilobytes and is easily fooled by
a preamble or by decimal commas): every candidate (tab, semicolon, comma, pipe, runs of whitespace)
splits a sample of lines from the start, the middle and the end of the file; a line counts for a
candidate when it splits into at least two cells that are all numbers or date/times (decimal
commas allowed unless the candidate is the comma itself). The candidate whose most common cell
count is reached by the most lines wins; ties go to the order above. The decimal mark is a comma
when the separator is not a comma and the sampled numbers contain commas.

Bounds (:class:`~app.core.read_limits.ReadLimits`), checked before the work they protect: the
lines are counted in the text before it is split (``MAX_DYNO_ROWS``), and a sampled line is only
split by a candidate after counting that candidate's cells in it (``MAX_FILE_COLUMNS``), so a
line of a million cells costs a count, not a million strings per candidate.
"""

from __future__ import annotations

import csv
import gc
import re
from collections import Counter
from dataclasses import dataclass

from app.core.read_limits import DEFAULT_LIMITS, ReadLimitExceeded, ReadLimits, too_many_columns, too_many_rows

from . import cells as C
from .model import DynoFormatError

WHITESPACE = " "  # stands for "runs of spaces and tabs"
CANDIDATES = ("\t", ";", ",", "|", WHITESPACE)
NAMES = {"\t": "tab", ";": "semicolon", ",": "comma", "|": "pipe", WHITESPACE: "whitespace"}
SAMPLE_HEAD, SAMPLE_MIDDLE, SAMPLE_TAIL = 300, 100, 100


def split_lines(text: str) -> list[str]:
    """Lines of the text, with \\r\\n and \\r ends accepted (not str.splitlines, which also splits
    at characters such as \\x85 that Latin-1 text may hold)."""
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def least_lines(data: str | bytes) -> int:
    """A lower bound of the lines :func:`split_lines` gives (each line ends in a line feed, a
    carriage return or both), counted without splitting and, for bytes, before decoding:
    single-character counts run at memory speed, where counting the pair would cost a search."""
    if isinstance(data, str):
        return max(data.count("\n"), data.count("\r"))
    return max(data.count(b"\n"), data.count(b"\r"))


def _cells_within(line: str, sep: str, maximum: int) -> bool:
    """Whether ``line`` split by ``sep`` has at most ``maximum`` cells, without splitting a line
    that has more (quoted separators are counted too: a bound, never an undercount)."""
    if sep != WHITESPACE:
        return line.count(sep) < maximum
    if line.count(" ") + line.count("\t") < maximum:
        return True
    return len(line.split()) <= maximum  # runs of spaces: only a padded line of few cells gets here


def _split(line: str, sep: str) -> list[str]:
    if sep == WHITESPACE:
        return line.split()
    if '"' in line:
        try:
            return next(csv.reader([line], delimiter=sep), [])
        except csv.Error:
            pass
    return line.split(sep)


def _merge_date_time(cells: list[str]) -> list[str]:
    """'2024-05-01', '10:15:02.1' -> '2024-05-01 10:15:02.1' (whitespace tables split date-times)."""
    if len(cells) >= 2 and C.time_kind(cells[0]) == "date" and C.time_kind(cells[1]) == "time_of_day":
        return [f"{cells[0]} {cells[1]}", *cells[2:]]
    return cells


def _sample(lines: list[str]) -> list[str]:
    n = len(lines)
    picks = list(range(min(n, SAMPLE_HEAD)))
    middle = n // 2
    picks += range(max(SAMPLE_HEAD, middle - SAMPLE_MIDDLE // 2), min(n, middle + SAMPLE_MIDDLE // 2))
    picks += range(max(SAMPLE_HEAD, n - SAMPLE_TAIL), n)
    return [lines[i] for i in sorted(set(picks)) if lines[i].strip()]


def _first_too_wide(lines: list[str], sep: str, maximum: int) -> int | None:
    """Index of the first line with more than ``maximum`` cells. A line of more cells has at least
    ``maximum`` separators, so at least that many characters: the lengths (one pass in C) rule
    out every line of a usual log, and only long lines are counted."""
    if max(map(len, lines), default=0) < maximum:
        return None
    return next(
        (i for i, line in enumerate(lines) if len(line) >= maximum and not _cells_within(line, sep, maximum)), None
    )


def _widest(lines: list[str], sample: list[str], maximum: int) -> ReadLimitExceeded | None:
    """The column-bound error of a sampled line that one of the separators would split into more
    cells than the bound, else None: raised when no separator reads the file, whose rows are then
    likely all too wide (runs of whitespace are left out: prose in a preamble has many)."""
    for line in sample:
        widest = max(line.count(sep) + 1 for sep in CANDIDATES if sep != WHITESPACE)
        if widest > maximum:
            return too_many_columns(widest, maximum, lines.index(line) + 1)
    return None


@dataclass
class TextSource:
    """A delimited text file: its lines, the detected separator, decimal mark and column count.

    ``cells(i)`` splits line index i (0-based) the quote-aware way for headers and preambles;
    ``block_rows`` splits a block of data lines the fast way; line index i is file line i + 1.
    """

    lines: list[str]
    sep: str
    decimal_comma: bool
    merge_date_time: bool

    kind = "delimited"

    @classmethod
    def from_text(cls, text: str, limits: ReadLimits = DEFAULT_LIMITS) -> TextSource:
        count = least_lines(text)
        if count > limits.max_dyno_rows:
            raise too_many_rows(count, limits.max_dyno_rows, "MAX_DYNO_ROWS")
        lines = split_lines(text)
        if len(lines) > limits.max_dyno_rows:  # mixed line ends: the count above was a lower bound
            raise too_many_rows(len(lines), limits.max_dyno_rows, "MAX_DYNO_ROWS")
        if not any(line.strip() for line in lines):
            raise DynoFormatError("empty file: expected a table of dyno samples")
        sample = _sample(lines)
        wide = _widest(lines, sample, limits.max_file_columns)
        best: tuple[int, int, str] | None = None  # (score, -preference, sep)
        for preference, sep in enumerate(CANDIDATES):
            counts: Counter[int] = Counter()
            for line in sample:
                if not _cells_within(line, sep, limits.max_file_columns):
                    continue
                row = C.strip_trailing(_split(line, sep))
                if sep == WHITESPACE:
                    row = _merge_date_time(row)
                if C.is_data_row(row, decimal_comma=sep != ","):
                    counts[len(row)] += 1
            if counts:
                _, score = counts.most_common(1)[0]
                if best is None or (score, -preference) > best[:2]:
                    best = (score, -preference, sep)
        if best is None and wide is not None:
            raise wide
        if best is None:
            first = next(i for i, line in enumerate(lines) if line.strip())
            raise DynoFormatError(
                "no data rows: expected rows of at least two numbers separated by commas, semicolons, "
                "tabs or whitespace",
                line=first + 1,
            )
        sep = best[2]
        over = _first_too_wide(lines, sep, limits.max_file_columns)
        if over is not None:
            raise too_many_columns(len(_split(lines[over], sep)), limits.max_file_columns, over + 1)
        rows = [C.strip_trailing(_split(line, sep)) for line in sample]
        merge = sep == WHITESPACE and any(len(_merge_date_time(row)) < len(row) for row in rows)
        if merge:
            rows = [_merge_date_time(row) for row in rows]
        decimal_comma = sep != "," and any(
            C.is_data_row(row, decimal_comma=True) and any("," in c and C.is_number(c, decimal_comma=True) for c in row)
            for row in rows
        )
        return cls(lines=lines, sep=sep, decimal_comma=decimal_comma, merge_date_time=merge)

    @property
    def separator_name(self) -> str:
        return NAMES[self.sep]

    def __len__(self) -> int:
        return len(self.lines)

    def raw(self, i: int) -> str:
        return self.lines[i]

    def cells(self, i: int) -> list[str]:
        row = [c.strip() for c in _split(self.lines[i], self.sep)]
        return _merge_date_time(row) if self.merge_date_time else row

    def header_cells(self, i: int, ncols: int) -> list[str]:
        """Cells of a names or units row; in whitespace tables names may hold single spaces
        ('Time [s]   Position [mm]'), so columns there are also tried as runs of 2+ spaces or tabs."""
        row = C.strip_trailing(self.cells(i))
        if self.sep != WHITESPACE or len(row) == ncols:
            return row
        wide = [c for c in re.split(r"\t|\s{2,}", self.lines[i].strip()) if c]
        if len(wide) == ncols:
            return wide
        glued: list[str] = []
        for token in row:  # 'Time [s]' split as 'Time', '[s]': glue a bracketed unit to its name
            if glued and token[:1] in "[(" and token[-1:] in "])":
                glued[-1] = f"{glued[-1]} {token}"
            else:
                glued.append(token)
        return glued

    def data_lines(self, start: int, stop: int) -> list[str]:
        """Lines start..stop-1 with decimal commas turned into points (the separator is no comma then)."""
        lines = self.lines[start:stop]
        if self.decimal_comma:
            lines = [line.replace(",", ".") for line in lines]
        return lines

    def block_rows(self, start: int, stop: int) -> list[list[str]]:
        """Cells of the data lines start..stop-1, split the fast way."""
        lines = self.data_lines(start, stop)
        sep = self.sep
        enabled = gc.isenabled()
        gc.disable()  # millions of small lists: the cyclic collector would otherwise run many times
        try:
            if sep == WHITESPACE:
                rows = [line.split() for line in lines]
                if self.merge_date_time:
                    rows = [_merge_date_time(r) for r in rows]
            elif any('"' in line for line in lines):
                rows = [[c.strip() for c in _split(line, sep)] for line in lines]
            else:
                rows = [line.split(sep) for line in lines]
        finally:
            if enabled:
                gc.enable()
        return rows
