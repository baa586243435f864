"""A reader of the TeimOrbit property-file syntax, written for the tests from the format's
documentation and independent of the writer (`app.exports.adams`): it knows the syntax, not what
a damper file should hold.

- a line whose first non-blank character is ``$`` is a comment; blank lines are skipped;
- ``[NAME]`` opens a block (a name may repeat: blocks are kept in file order); it ends where the
  next block begins or at the end of the file;
- ``(NAME)`` opens a sub-block of the current block, until the next sub-block or block;
- ``NAME = value`` is a parameter of the current sub-block, or block: its value a quoted string
  (single or double quotes) or a number; names are case insensitive (kept upper case);
- ``{ label label ... }`` opens a table; each following line is one row of as many values (numbers
  or quoted strings) as there are labels, until a table, sub-block, block, parameter or comment.

Anything else is a :class:`TeimOrbitSyntaxError` naming the line.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass, field

_BLOCK = re.compile(r"^\[\s*([A-Za-z0-9_]+)\s*\]$")
_SUB_BLOCK = re.compile(r"^\(\s*([A-Za-z0-9_]+)\s*\)$")
_TABLE = re.compile(r"^\{(.*)\}$")
_PARAMETER = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(.+)$")


class TeimOrbitSyntaxError(ValueError):
    def __init__(self, line: int, text: str, reason: str) -> None:
        super().__init__(f"line {line}: {reason}: {text!r}")
        self.line = line


@dataclass
class Table:
    labels: list[str]
    rows: list[list[float | str]] = field(default_factory=list)

    def column(self, label: str) -> list[float | str]:
        return [row[self.labels.index(label)] for row in self.rows]


@dataclass
class Section:
    """A block or a sub-block: its parameters, tables and (a block only) sub-blocks."""

    name: str
    line: int
    parameters: dict[str, float | str] = field(default_factory=dict)
    tables: list[Table] = field(default_factory=list)
    sub_blocks: list[Section] = field(default_factory=list)

    def table(self) -> Table:
        if len(self.tables) != 1:
            raise LookupError(f"[{self.name}] (line {self.line}) has {len(self.tables)} tables, not one")
        return self.tables[0]

    def sub_block(self, name: str) -> Section:
        found = [s for s in self.sub_blocks if s.name == name.upper()]
        if len(found) != 1:
            raise LookupError(f"[{self.name}] has {len(found)} sub-blocks ({name})")
        return found[0]


@dataclass
class TeimOrbitFile:
    blocks: list[Section]

    def all(self, name: str) -> list[Section]:
        return [b for b in self.blocks if b.name == name.upper()]

    def block(self, name: str) -> Section:
        found = self.all(name)
        if len(found) != 1:
            raise LookupError(f"{len(found)} [{name}] blocks, not one")
        return found[0]


def value(token: str, line: int, text: str) -> float | str:
    if len(token) >= 2 and token[0] == token[-1] and token[0] in "'\"":
        return token[1:-1]
    try:
        return float(token)
    except ValueError:
        raise TeimOrbitSyntaxError(line, text, f"{token!r} is neither a number nor a quoted string") from None


def tokens(text: str, line: int) -> list[str]:
    lexer = shlex.shlex(text, posix=False)
    lexer.whitespace_split = True
    lexer.commenters = ""
    try:
        return list(lexer)
    except ValueError as exc:
        raise TeimOrbitSyntaxError(line, text, str(exc)) from None


def parse(text: str) -> TeimOrbitFile:
    blocks: list[Section] = []
    section: Section | None = None  # where parameters and tables go
    table: Table | None = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("$"):
            table = None
            continue
        if match := _BLOCK.match(line):
            section, table = Section(match.group(1).upper(), number), None
            blocks.append(section)
            continue
        if section is None:
            raise TeimOrbitSyntaxError(number, raw, "content before the first [BLOCK]")
        block = blocks[-1]
        if match := _SUB_BLOCK.match(line):
            section, table = Section(match.group(1).upper(), number), None
            block.sub_blocks.append(section)
            continue
        if match := _TABLE.match(line):
            table = Table(labels=match.group(1).split())
            section.tables.append(table)
            continue
        if match := _PARAMETER.match(line):
            table = None
            name, given = match.group(1).upper(), match.group(2).strip()
            parts = tokens(given, number)
            if len(parts) != 1:
                raise TeimOrbitSyntaxError(number, raw, "a parameter takes one value")
            if name in section.parameters:
                raise TeimOrbitSyntaxError(number, raw, f"{name} is given twice in {section.name}")
            section.parameters[name] = value(parts[0], number, raw)
            continue
        if table is None:
            raise TeimOrbitSyntaxError(number, raw, "a row outside a table")
        texts = tokens(line, number)
        if table.labels and len(texts) != len(table.labels):
            raise TeimOrbitSyntaxError(number, raw, f"{len(texts)} values in a table of {len(table.labels)} columns")
        table.rows.append([value(token, number, raw) for token in texts])
    return TeimOrbitFile(blocks)


# Units of the [UNITS] block, as the format's documentation names them, in SI: written here again
# (not imported from the writer) so that a wrong factor there is caught.
LENGTH_M = {"mm": 0.001, "cm": 0.01, "m": 1.0, "meter": 1.0, "inch": 0.0254, "foot": 0.3048}
FORCE_N = {"newton": 1.0, "knewton": 1000.0, "kg_force": 9.80665, "pound_force": 0.45359237 * 9.80665}
TIME_S = {"second": 1.0, "sec": 1.0, "millisecond": 0.001, "minute": 60.0}


def si_factors(units: Section) -> tuple[float, float]:
    """(m/s per file velocity unit, N per file force unit) of a [UNITS] block."""
    length, force, time = (str(units.parameters[key]).lower() for key in ("LENGTH", "FORCE", "TIME"))
    return LENGTH_M[length] / TIME_S[time], FORCE_N[force]
