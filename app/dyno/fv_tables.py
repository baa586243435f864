"""Which columns of a force-velocity table belong together: velocity, force and direction columns,
grouped by setting.

A vendor's table gives the force at each test speed, in one of four shapes (:data:`TableShape`):

- ``compression_rebound``: one velocity column, a compression and a rebound force column per
  setting (``Velocity (in/s), Comp (lbf), Reb (lbf)``);
- ``per_direction``: a velocity column per direction (``v_comp, F_comp, v_reb, F_reb``): the two
  directions may have different speeds, and a pair may be blank on a row;
- ``direction_column``: a column of C/R (comp/reb, bump/rebound) says each row's direction;
- ``signed``: one velocity and one force column per setting, both signed, the sign telling the
  direction.

Several settings side by side are told apart by their names: a column's name less its unit, its
direction word (``comp``, ``compression``, ``bump``, ``reb``, ``rebound``, ``ext`` ...; a lone ``C``
or ``R`` only when the same setting has the other letter too) and its role word (``force``, ``F``,
``v`` ...) is the setting's label, so ``Comp 0 clicks`` and ``Reb 0 clicks`` are the setting
``0 clicks``, ``LSC5/HSC2 C`` is compression of ``LSC5/HSC2`` and ``Setting A`` a signed setting
``Setting A``. A label left empty (``Comp (lbf)``) is named after the file later (``peak_velocity``).

Columns a name rule does not recognise are taken as a setting's forces only when no column is
recognised as a force (``Velocity, Setting A, Setting B``); otherwise they are listed as ignored.
Each force column takes the nearest velocity column to its left of its own direction (or of none),
else the nearest to its right.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
import numpy.typing as npt

from .cells import DIRECTION_WORDS
from .columns import Column, Selection, split_name
from .datablock import FloatParser
from .model import DynoFormatError, TableShape

DIRECTIONS = ("compression", "rebound")
_LETTERS = frozenset({"c", "r"})
_ROLE_WORDS = frozenset({"f", "force", "forces", "load", "kraft", "v", "vel", "velocity", "speed", "peak"})
_SPLIT = re.compile(r"[\s_\-]+")
_OTHER = {
    "time": "time",
    "position": "position",
    "temperature": "temperature",
    "pressure": "pressure",
    "sample_rate": "sample rate",
    "date": "date",
}
MAPPING_HINT = (
    'or pick the columns with ParseHints.columns (e.g. {"velocity": 1, "force": 2} for a signed table of one setting)'
)


@dataclass(frozen=True)
class TableColumn:
    """A file column of a force-velocity table: its role, the direction its name says (None: both,
    or signed) and the label of the setting it belongs to."""

    column: Column
    role: Literal["velocity", "force", "direction"]
    direction: str | None
    label: str

    @property
    def quantity(self) -> str:
        """What ``detected["columns"]`` calls it: velocity, direction, compression_force,
        rebound_force, or force (signed, or one the direction column splits)."""
        if self.role != "force":
            return self.role
        return {"compression": "compression_force", "rebound": "rebound_force"}.get(self.direction or "", "force")


@dataclass(frozen=True)
class Pair:
    """One direction of one setting (or a signed setting's both): the velocity and force columns."""

    velocity: TableColumn
    force: TableColumn


@dataclass(frozen=True)
class SettingColumns:
    """The columns of one setting: a pair per direction, or one signed pair."""

    label: str
    compression: Pair | None = None
    rebound: Pair | None = None
    signed: Pair | None = None

    @property
    def pairs(self) -> list[Pair]:
        return [p for p in (self.compression, self.rebound, self.signed) if p is not None]


@dataclass(frozen=True)
class TableLayout:
    """The shape of a table, its settings in file order and the direction column (if any)."""

    shape: TableShape
    settings: tuple[SettingColumns, ...]
    direction: TableColumn | None
    ignored: dict[str, str]

    @property
    def used(self) -> list[TableColumn]:
        seen: dict[int, TableColumn] = {}
        for setting in self.settings:
            for pair in setting.pairs:
                seen.setdefault(pair.velocity.column.index, pair.velocity)
                seen.setdefault(pair.force.column.index, pair.force)
        if self.direction is not None:
            seen[self.direction.column.index] = self.direction
        return [seen[k] for k in sorted(seen)]


def _key(token: str) -> str:
    return token.strip("()[]{}.:,").lower()


def describe(name: str) -> tuple[str | None, str, bool]:
    """(direction, label, whether the direction was a lone C or R) of a column name without its unit.

    >>> describe("Comp 0 clicks")
    ('compression', '0 clicks', False)
    >>> describe("LSC5/HSC2 R")
    ('rebound', 'LSC5/HSC2', True)
    >>> describe("F_bump")
    ('compression', '', False)
    >>> describe("Setting A")
    (None, 'Setting A', False)
    """
    tokens = [t for t in _SPLIT.split(name.strip()) if t]
    direction, letter = None, False
    for pos in [0, len(tokens) - 1, *range(1, len(tokens) - 1)]:
        if not tokens or pos >= len(tokens):
            break
        key = _key(tokens[pos])
        inner = 0 < pos < len(tokens) - 1
        for d, words in DIRECTION_WORDS.items():
            if key in words and not (inner and key in _LETTERS):
                direction, letter = d, key in _LETTERS
                break
        if direction is not None:
            tokens.pop(pos)
            break
    while tokens and _key(tokens[0]) in _ROLE_WORDS:
        tokens.pop(0)
    while tokens and _key(tokens[-1]) in _ROLE_WORDS:
        tokens.pop()
    return direction, " ".join(tokens), letter


_DEDUPED = re.compile(r"\s*\(column \d+\)$")
"""The suffix ``columns.from_header`` gives a repeated name: not part of a setting's label."""


_HEADERLESS = re.compile(r"^column \d+$")
"""The name of a column of a table without a names row: it names no setting."""


def _name(col: Column) -> str:
    return "" if _HEADERLESS.match(col.name) else split_name(_DEDUPED.sub("", col.name))[0]


def _table_column(col: Column, role: Literal["velocity", "force", "direction"]) -> TableColumn:
    if role == "direction":
        return TableColumn(col, role, None, "")
    name = _name(col)
    direction, label, _ = describe(name)
    return TableColumn(col, role, direction, label)


def _resolve_letters(forces: list[TableColumn]) -> list[TableColumn]:
    """A lone C or R is a direction only when the same label has the other direction too
    (``Setting C`` of a signed table stays a label)."""
    out = []
    for tc in forces:
        direction, label, letter = describe(_name(tc.column))
        if letter:
            other = "rebound" if direction == "compression" else "compression"
            partner = any(o is not tc and o.label == label and o.direction == other for o in forces)
            if not partner:
                tc = replace(tc, direction=None, label=_name(tc.column))
        out.append(tc)
    return out


def _velocity_for(force: TableColumn, velocities: list[TableColumn], header_line: int | None) -> TableColumn:
    fits = [
        v
        for v in velocities
        if v.direction in (None, force.direction) and (not v.label or v.label == force.label or not force.label)
    ]
    left = [v for v in fits if v.column.index < force.column.index]
    if left:
        return max(left, key=lambda v: v.column.index)
    right = [v for v in fits if v.column.index > force.column.index]
    if right:
        return min(right, key=lambda v: v.column.index)
    names = ", ".join(repr(v.column.name) for v in velocities) or "none"
    raise DynoFormatError(
        f"the force column {force.column.name!r} has no velocity column of its direction "
        f"({force.direction or 'signed'}; velocity columns: {names}): name the velocity columns like "
        f"'v_comp' and 'v_reb', {MAPPING_HINT}",
        line=header_line,
        column=force.column.number,
    )


def _two(kind: str, label: str, a: TableColumn, b: TableColumn, header_line: int | None) -> DynoFormatError:
    return DynoFormatError(
        f"two {kind} columns for the setting {label or '(unnamed)'!r}: {a.column.name!r} and {b.column.name!r}: "
        f"name each setting's columns apart (e.g. 'Comp 0 clicks', 'Comp 12 clicks'), {MAPPING_HINT}",
        line=header_line,
        column=b.column.number,
    )


def lay_out(selection: Selection, header_line: int | None) -> TableLayout:
    """The shape and settings of a force-velocity table from its columns (see the module docstring)."""
    ignored: dict[str, str] = {}
    velocities: list[TableColumn] = []
    forces: list[TableColumn] = []
    unknown: list[Column] = []
    direction: TableColumn | None = None
    for col in selection.columns:
        if col.displaced is not None or col.raw:
            continue  # select() said why
        q = col.quantity
        if q == "velocity":
            velocities.append(_table_column(col, "velocity"))
        elif q == "direction":
            if direction is None:
                direction = _table_column(col, "direction")
            else:
                ignored[col.name] = f"second direction column: {direction.column.name!r} is used"
        elif q in ("compression_force", "rebound_force", "force"):
            forces.append(_table_column(replace(col, quantity="force"), "force"))
        elif q is None:
            unknown.append(col)
        else:
            ignored[col.name] = f"{_OTHER.get(q, q)} column: not used in a force-velocity table"
    if not forces:
        forces = [_table_column(replace(col, quantity="force"), "force") for col in unknown]
    else:
        for col in unknown:
            ignored[col.name] = "name not recognised" if not col.name.startswith("column ") else "not mapped"
    if not velocities:
        raise DynoFormatError(
            f"no velocity column: expected a name like Velocity, Vel, Speed or v, {MAPPING_HINT}", line=header_line
        )
    if not forces:
        raise DynoFormatError(
            f"no force column beside the velocity: expected names like Comp and Reb, Force, or one per setting, "
            f"{MAPPING_HINT}",
            line=header_line,
        )
    if direction is not None:
        return _direction_layout(direction, velocities, forces, ignored)
    forces = _resolve_letters(forces)
    groups: dict[str, dict[str, TableColumn]] = {}
    for tc in forces:
        slot = tc.direction or "signed"
        group = groups.setdefault(tc.label, {})
        if slot in group:
            raise _two(f"{slot} force", tc.label, group[slot], tc, header_line)
        if (slot == "signed" and group) or (slot != "signed" and "signed" in group):
            other = next(iter(group.values()))
            raise _two("signed and per-direction force", tc.label, other, tc, header_line)
        group[slot] = tc
    settings = []
    for label, group in groups.items():
        pairs = {slot: Pair(_velocity_for(tc, velocities, header_line), tc) for slot, tc in group.items()}
        settings.append(SettingColumns(label, pairs.get("compression"), pairs.get("rebound"), pairs.get("signed")))
    signed = [s for s in settings if s.signed is not None]
    if signed and len(signed) != len(settings):
        first = next(s for s in settings if s.signed is None)
        raise DynoFormatError(
            f"the table mixes signed settings ({signed[0].label!r}) with per-direction ones ({first.label!r}): "
            f"export one layout, {MAPPING_HINT}",
            line=header_line,
            column=first.pairs[0].force.column.number,
        )
    used_velocity = {p.velocity.column.index for s in settings for p in s.pairs}
    for v in velocities:
        if v.column.index not in used_velocity:
            ignored[v.column.name] = "velocity column no force column takes"
    shape: TableShape
    if signed:
        shape = "signed"
    elif any(
        s.compression and s.rebound and s.compression.velocity.column.index != s.rebound.velocity.column.index
        for s in settings
    ):
        shape = "per_direction"
    else:
        shape = "compression_rebound"
    return TableLayout(shape, tuple(settings), None, ignored)


def _direction_layout(
    direction: TableColumn, velocities: list[TableColumn], forces: list[TableColumn], ignored: dict[str, str]
) -> TableLayout:
    velocity = velocities[0]
    for v in velocities[1:]:
        ignored[v.column.name] = f"second velocity column: {velocity.column.name!r} is used with the direction column"
    settings = []
    seen: set[str] = set()
    for tc in forces:
        label = tc.label if tc.label not in seen else _name(tc.column)
        seen.add(label)
        settings.append(SettingColumns(label, signed=Pair(velocity, replace(tc, direction=None, label=label))))
    return TableLayout("direction_column", tuple(settings), direction, ignored)


class BlankFloatParser(FloatParser):
    """Numbers, with blank cells read as NaN (a direction not measured at that speed). Returned as an
    object array so that the block reader does not take the NaN of a blank for a bad cell."""

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.object_]:  # type: ignore[override]
        stripped = np.char.strip(np.asarray(cells, dtype=str))
        blank = np.char.str_len(stripped) == 0
        values = np.where(blank, "nan", stripped).astype(np.float64)
        if not np.isfinite(values[~blank]).all():
            raise ValueError("a cell is not a finite number")
        return values.astype(object)

    def problem(self, cell: str) -> str | None:
        return None if not cell.strip() else super().problem(cell)


DIRECTION_CELLS = {word: d for d, words in DIRECTION_WORDS.items() for word in words}


class DirectionParser:
    """Cells of a direction column: +1 compression, -1 rebound."""

    def convert(self, cells: Sequence[str]) -> npt.NDArray[np.int8]:
        try:
            return np.array(
                [1 if DIRECTION_CELLS[c.strip().lower()] == "compression" else -1 for c in cells], dtype=np.int8
            )
        except KeyError as exc:
            raise ValueError(f"not a direction: {exc}") from None

    def problem(self, cell: str) -> str | None:
        if cell.strip().lower() in DIRECTION_CELLS:
            return None
        return f"expected a direction (C or R, comp or reb, bump or rebound), got {cell.strip()!r}"
