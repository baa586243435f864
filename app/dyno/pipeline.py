"""From stored bytes to what the correlation and calibration need: parse, characterise, and the
measured motion with its force less the measured static force (thesis section 5.3)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from app.core.read_limits import DEFAULT_LIMITS, ReadLimits
from app.physics import MotionArrays

from .characterise import Characterisation, CharacteriseOptions, characterise
from .model import DynoFormatError, DynoLog, ParseHints
from .parse import parse_dyno_file


@dataclass(frozen=True)
class MeasuredRun:
    """The steady cycles of a log (or of one segment), ready to be simulated on the same samples."""

    motion: MotionArrays
    measured_net_force_n: npt.NDArray[np.float64]
    static_force_n: float
    segments: list[int]


def read(
    content: bytes, filename: str, hints: dict[str, Any] | None = None, limits: ReadLimits = DEFAULT_LIMITS
) -> tuple[DynoLog, Characterisation | None]:
    """Parse and, for a time series, characterise a file (peak-velocity tables have no motion)."""
    log = parse_dyno_file(content, filename, ParseHints(**(hints or {})), limits)
    if log.kind != "time_series":
        return log, None
    return log, characterise(log, CharacteriseOptions())


def measured_run(characterisation: Characterisation, segment: int | None = None) -> MeasuredRun:
    """Concatenate the steady series of every segment (or of one); the gaps between segments
    only lengthen one time step of the solve."""
    segments = characterisation.segments
    if not segments:
        raise DynoFormatError("the log holds no steady cycle to correlate")
    chosen = segments if segment is None else [s for s in segments if s.index == segment]
    if not chosen:
        raise DynoFormatError(f"the log has segments 0 to {len(segments) - 1}, not {segment}", column="segment")
    static = characterisation.static_friction.static_force_n if characterisation.static_friction else 0.0
    series = [s.series for s in chosen]
    t = np.concatenate([s.t_s for s in series])
    order = np.argsort(t, kind="stable")
    motion = MotionArrays(
        t_s=t[order],
        x_m=np.concatenate([s.x_m for s in series])[order],
        v_m_s=np.concatenate([s.v_m_s for s in series])[order],
        a_m_s2=np.concatenate([s.a_m_s2 for s in series])[order],
        periodic=False,
        cycles=float(sum(s.cycle_count for s in chosen)),
    )
    force = np.concatenate([s.force_n for s in series])[order] - static
    return MeasuredRun(motion, force, float(static), [s.index for s in chosen])
