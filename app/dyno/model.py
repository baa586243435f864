"""What a parsed dyno file is: SI arrays plus a report of what was detected, so a user can see
and correct every guess (separator, units, sign convention, offsets, columns used)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated, Literal, NotRequired, Required, TypedDict

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from .units import canonical, expected


class DynoFormatError(ValueError):
    """A file that cannot be read. ``line`` and ``column`` are 1-based (None when not known)."""

    def __init__(self, message: str, *, line: int | None = None, column: int | str | None = None) -> None:
        self.message, self.line, self.column = message, line, column
        where = ", ".join(
            part for part in (f"line {line}" if line else "", f"column {column}" if column else "") if part
        )
        super().__init__(f"{where}: {message}" if where else message)


SignConvention = Literal["auto", "compression_positive", "compression_negative"]
Direction = Literal["auto", "compression", "extension"]
ColumnNumber = Annotated[int, Field(ge=1, le=100_000)]
Role = Literal["time", "position", "velocity", "force", "temperature", "pressure", "sample_rate"]
"""What a mapped column holds (``ParseHints.columns``, ``units``, ``scale``, ``offset``)."""


class SkippedRow(TypedDict):
    """An event or comment row the parser stepped over: its 1-based line and its first 120 characters."""

    line: int
    text: str


class SignRecord(TypedDict, total=False):
    """How the force sign was settled: the convention, whether a hint or the data said so, the
    evidence, and what was done to the force (absent when it was kept as in the file)."""

    value: Required[str]
    source: Required[Literal["hint", "detected", "undetermined"]]
    evidence: str
    applied: str


class SignalRecord(TypedDict):
    """One physical signal of the direction detection (``direction.py``): its value in the file's
    own signs with its unit, its strength against its threshold, and what it says."""

    value: float | None
    unit: str
    strength: float | None
    threshold: float
    says: str


class AxisRecord(TypedDict, total=False):
    """The decision for one axis: which way the file's values increase (``compression`` or
    ``extension``), where that came from, why, and what was done (absent when kept as in the file)."""

    value: Required[Literal["compression", "extension"]]
    source: Required[Literal["hint", "detected", "undetermined"]]
    evidence: Required[str]
    applied: str


class DirectionRecord(TypedDict):
    """``detected["direction"]``: the signals and the decision per axis."""

    signals: dict[str, SignalRecord]
    position_increases: AxisRecord
    force_positive: AxisRecord


class VelocitySignRecord(TypedDict):
    """Whether a velocity column was negated to match dx/dt, and why."""

    flipped: bool
    evidence: str


TableShape = Literal["compression_rebound", "per_direction", "direction_column", "signed"]
"""How a force-velocity table lays out its points (``fv_tables``): one velocity column with a
compression and a rebound force column per setting; a velocity column per direction; one direction
column (C/R) splitting the rows; or signed velocity and force, the sign telling the direction."""


class TableSettingRecord(TypedDict):
    """One setting of a force-velocity table: its label, the file columns of each role, the points
    read per direction, its fastest point [m/s], how its force sign was settled and its units."""

    label: str
    columns: dict[str, str]
    points: dict[str, int]
    max_velocity_m_s: NotRequired[float]
    sign_convention: SignRecord
    units: dict[str, str]


class TableRecord(TypedDict):
    """``detected["table"]``: the table's shape and the settings found in it."""

    shape: TableShape
    settings: list[TableSettingRecord]


class Detected(TypedDict, total=False):
    """What the parser detected, shown to the user so every guess can be checked and corrected.
    Keys are set as the parse goes; which ones a log has depends on its format and kind."""

    format: Literal["xlsx", "xls", "delimited"]
    sheet: str
    encoding: str
    separator: str
    decimal: str
    header_line: int | None
    units_line: int | None
    trailing_separator: bool
    skipped_rows: list[SkippedRow]
    columns_source: str
    kind: str
    ignored_columns: dict[str, str]
    warnings: list[str]
    columns: dict[str, str]
    samples: int
    data_lines: list[int]
    blank_lines: int
    time_format: str
    time_start: float | str
    sample_rate_hz: float
    position_offset_m: float
    units: dict[str, dict[str, str]]
    sign_convention: SignRecord
    direction: DirectionRecord
    velocity_sign: VelocitySignRecord
    velocity_note: str
    rebound_force: str
    mapping: dict[str, str]
    calibration: dict[str, dict[str, float]]
    sheets: list[str]
    table: TableRecord


class ParseHints(BaseModel):
    """What the user tells the parser instead of letting it guess (upload form fields)."""

    model_config = ConfigDict(extra="forbid")

    time_unit: Literal["s", "ms"] | None = Field(None, description="Unit of the time column when the file has none.")
    position_unit: Literal["m", "mm", "cm", "in"] | None = Field(None, description="Unit of the position column.")
    force_unit: Literal["N", "kN", "lbf", "kgf"] | None = Field(None, description="Unit of the force column.")
    velocity_unit: Literal["m/s", "mm/s", "in/s"] | None = Field(None, description="Unit of the velocity column.")
    sign_convention: SignConvention = Field(
        "auto", description="Whether compression force is positive in the file; auto detects it where the data allow."
    )
    position_increases: Direction = Field(
        "auto",
        description="Which way the file's position grows: 'compression' (rod going in) or 'extension'; "
        "auto decides from the gas force where the data allow.",
    )
    force_positive: Direction = Field(
        "auto",
        description="In which direction the file's force is positive; auto decides from the static gas force "
        "where the data allow. sign_convention is the older name of this option.",
    )
    sample_rate_hz: float | None = Field(None, gt=0, description="Sampling rate [Hz] for files without a time column.")

    # Explicit column mapping, per-column units and linear calibration (issue 12, item 2): for files
    # the guesser cannot read. Checked in app.dyno.mapping (roles, units through the unit registry).
    columns: dict[Role, Annotated[str, Field(min_length=1, max_length=200)] | ColumnNumber] | None = Field(
        None,
        description="Which file column is which role: a column name as in the names row, or a column "
        "number (1 = first). Mapped columns replace the guessed ones; a table without a names row needs it.",
    )
    units: dict[Role, Annotated[str, Field(min_length=1, max_length=40)]] | None = Field(
        None,
        description="Unit per role (e.g. lbs, kgf, kp, g, in, ips, cm/s, mm/s, bar, Hz); replaces the unit "
        "the file states. With a scale, the unit of the scaled values.",
    )
    scale: dict[Role, Annotated[float, Field(allow_inf_nan=False)]] | None = Field(
        None, description="Factor per role applied to the file's numbers (raw counts or volts to the unit)."
    )
    offset: dict[Role, Annotated[float, Field(allow_inf_nan=False)]] | None = Field(
        None, description="Added per role after the scale, in the role's unit (value * scale + offset)."
    )
    sheet: Annotated[str, Field(min_length=1, max_length=200)] | ColumnNumber | None = Field(
        None, description="Workbook sheet to read: its name, or its number (1 = first). Default: the first with data."
    )

    @field_validator("units")
    @classmethod
    def _known_units(cls, value: dict[str, str] | None) -> dict[str, str] | None:
        for role, unit in (value or {}).items():
            if canonical(role, unit) is None:
                raise ValueError(
                    f"units[{role!r}]: {unit!r} is not a {role} unit: expected one such as {expected(role)}"
                )
        return value

    @field_validator("scale")
    @classmethod
    def _nonzero_scale(cls, value: dict[str, float] | None) -> dict[str, float] | None:
        for role, factor in (value or {}).items():
            if factor == 0.0:
                raise ValueError(f"scale[{role!r}]: a factor of 0 would erase the column")
        return value

    @model_validator(mode="after")
    def _one_force_sign(self) -> ParseHints:
        alias = _FORCE_OF_CONVENTION[self.sign_convention]
        if "auto" not in (alias, self.force_positive) and alias != self.force_positive:
            raise ValueError(
                f"sign_convention={self.sign_convention!r} and force_positive={self.force_positive!r} contradict "
                f"each other: set only force_positive"
            )
        return self

    @property
    def force_direction(self) -> Direction:
        """``force_positive``, or what ``sign_convention`` says when that is left at auto."""
        return self.force_positive if self.force_positive != "auto" else _FORCE_OF_CONVENTION[self.sign_convention]


_FORCE_OF_CONVENTION: dict[SignConvention, Direction] = {
    "auto": "auto",
    "compression_positive": "compression",
    "compression_negative": "extension",
}


@dataclass(frozen=True)
class FvTable:
    """The points of one setting of a force-velocity table, per direction, in SI with the thesis
    signs: velocities are peak speeds (magnitudes, >= 0) [m/s]; forces [N] compression positive,
    rebound negative, as the file gives them (with or without the static gas force). The two
    directions may have different speeds and counts. ``label`` names the setting (the names row, or
    the file name when the table holds one setting and its names say none); ``columns`` maps each
    role (``compression_velocity``, ``compression_force``, ...) to the file column read for it."""

    label: str
    compression_velocity_m_s: npt.NDArray[np.float64]
    compression_force_n: npt.NDArray[np.float64]
    rebound_velocity_m_s: npt.NDArray[np.float64]
    rebound_force_n: npt.NDArray[np.float64]
    columns: dict[str, str] = field(default_factory=dict)

    @property
    def points(self) -> dict[str, int]:
        """Points per direction [-]."""
        return {"compression": int(self.compression_velocity_m_s.size), "rebound": int(self.rebound_velocity_m_s.size)}


@dataclass(frozen=True)
class DynoLog:
    """A dyno file in SI units with the thesis sign convention (x > 0 rod inserted, v > 0 and
    F > 0 in compression). ``kind`` says which arrays are set:

    - ``time_series``: t_s [s], x_m [m] (centred on midstroke), force_n [N]; v_m_s [m/s] when the
      file has a velocity column; temperature_k [K] when it has a temperature channel;
      pressure_pa [Pa] when it has a pressure channel.
    - ``peak_velocity``: ``tables``, one :class:`FvTable` per setting of the file. A table of one
      setting whose directions share their speeds also sets pv_velocity_m_s [m/s] with
      pv_compression_force_n and pv_rebound_force_n [N] (rebound negative), row by row.
    """

    kind: Literal["time_series", "peak_velocity"]
    t_s: npt.NDArray[np.float64] | None = None
    x_m: npt.NDArray[np.float64] | None = None
    v_m_s: npt.NDArray[np.float64] | None = None
    force_n: npt.NDArray[np.float64] | None = None
    temperature_k: npt.NDArray[np.float64] | None = None
    pressure_pa: npt.NDArray[np.float64] | None = None
    pv_velocity_m_s: npt.NDArray[np.float64] | None = None
    pv_compression_force_n: npt.NDArray[np.float64] | None = None
    pv_rebound_force_n: npt.NDArray[np.float64] | None = None
    tables: tuple[FvTable, ...] = ()
    metadata: dict[str, str] = field(default_factory=dict)
    detected: Detected = field(default_factory=Detected)

    @property
    def samples(self) -> int:
        """Samples of a time series, rows of a table [-]."""
        arrays = [a for a in (self.t_s, self.pv_velocity_m_s) if a is not None]
        return int(arrays[0].shape[0]) if arrays else int(self.detected.get("samples", 0))

    def table(self, label: str | None = None) -> FvTable:
        """The setting ``label`` of a force-velocity table (the only one when None); KeyError names
        the labels there are."""
        if label is None and len(self.tables) == 1:
            return self.tables[0]
        for table in self.tables:
            if table.label == label:
                return table
        raise KeyError(f"no setting {label!r} in the table; it has {', '.join(repr(t.label) for t in self.tables)}")
