"""What a parsed dyno file is: SI arrays plus a report of what was detected, so a user can see
and correct every guess (separator, units, sign convention, offsets, columns used)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field


class DynoFormatError(ValueError):
    """A file that cannot be read. ``line`` and ``column`` are 1-based (None when not known)."""

    def __init__(self, message: str, *, line: int | None = None, column: int | str | None = None) -> None:
        self.message, self.line, self.column = message, line, column
        where = ", ".join(
            part for part in (f"line {line}" if line else "", f"column {column}" if column else "") if part
        )
        super().__init__(f"{where}: {message}" if where else message)


SignConvention = Literal["auto", "compression_positive", "compression_negative"]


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
    sample_rate_hz: float | None = Field(None, gt=0, description="Sampling rate [Hz] for files without a time column.")


@dataclass(frozen=True)
class DynoLog:
    """A dyno file in SI units with the thesis sign convention (x > 0 rod inserted, v > 0 and
    F > 0 in compression). ``kind`` says which arrays are set:

    - ``time_series``: t_s [s], x_m [m] (centred on midstroke), force_n [N]; v_m_s [m/s] when the
      file has a velocity column; temperature_k [K] when it has a temperature channel.
    - ``peak_velocity``: pv_velocity_m_s [m/s] with pv_compression_force_n and pv_rebound_force_n [N]
      (rebound negative).
    """

    kind: Literal["time_series", "peak_velocity"]
    t_s: np.ndarray | None = None
    x_m: np.ndarray | None = None
    v_m_s: np.ndarray | None = None
    force_n: np.ndarray | None = None
    temperature_k: np.ndarray | None = None
    pv_velocity_m_s: np.ndarray | None = None
    pv_compression_force_n: np.ndarray | None = None
    pv_rebound_force_n: np.ndarray | None = None
    metadata: dict[str, str] = field(default_factory=dict)
    detected: dict[str, object] = field(default_factory=dict)

    @property
    def samples(self) -> int:
        arrays = (self.t_s, self.pv_velocity_m_s)
        return int(next(a for a in arrays if a is not None).shape[0])
