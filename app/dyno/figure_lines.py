"""How a correlation's series is cut into lines for the figures: one line per cycle, in time order.

Drawing the model against velocity or displacement as one line in time order joins the end of one
run to the start of the next (a jump across the plot), and sorting by velocity zigzags between the
two branches of the hysteresis loop. A line per cycle, in time order, traces the loop the damper
went round. A cycle starts where the position rises through its midstroke (as the characterisation
cuts steady cycles), with a hysteresis of :data:`HYSTERESIS_FRACTION` of the half-stroke so that a
quantised or noisy position flickering around midstroke starts no extra cycle; a pause in the time
stamps (between runs, or where cycles were left out) always ends a line.

Each line holds one cycle's samples and the next cycle's first one when the record runs on without a
pause, so the loop is closed and no line holds two cycles. A record with fewer than
:data:`SPARSE_SAMPLES_PER_CYCLE` samples a cycle is sparse: the measurement is drawn as markers
(a line through 30 noisy points reads as the damper's behaviour), the model still as lines.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

GAP_FACTOR = 1.5
"""A time step longer than this many median steps is a pause in the record [-]."""
HYSTERESIS_FRACTION = 0.05
"""The position must fall this fraction of the half-stroke below midstroke before a rise through
midstroke starts a new cycle [-]."""
SPARSE_SAMPLES_PER_CYCLE = 100
"""Below this many samples a cycle (mean) the measurement is drawn as markers [-]."""


@dataclass(frozen=True)
class CycleLines:
    """(start, stop) sample ranges of the lines, stop exclusive; samples per cycle (mean) [-]."""

    pieces: list[tuple[int, int]]
    samples_per_cycle: float

    @property
    def sparse(self) -> bool:
        return self.samples_per_cycle < SPARSE_SAMPLES_PER_CYCLE


def _runs(t_s: npt.NDArray[np.float64]) -> list[tuple[int, int]]:
    """(start, stop) of the stretches without a pause in the time stamps."""
    if t_s.size < 2:
        return [(0, int(t_s.size))]
    dt = np.diff(t_s)
    step = float(np.median(dt))
    breaks = np.flatnonzero(dt > GAP_FACTOR * step) + 1 if step > 0 else np.array([], dtype=int)
    bounds = [0, *breaks.tolist(), int(t_s.size)]
    return list(itertools.pairwise(bounds))


def _cycle_starts(x_m: npt.NDArray[np.float64]) -> list[int]:
    """Indices where the position rises through midstroke, after having been below it by the
    hysteresis."""
    if x_m.size < 3:
        return []
    top, bottom = float(np.max(x_m)), float(np.min(x_m))
    middle, half = 0.5 * (top + bottom), 0.5 * (top - bottom)
    if half <= 0:
        return []
    low = middle - HYSTERESIS_FRACTION * half
    starts, armed = [], False
    for i, x in enumerate(x_m.tolist()):
        if x < low:
            armed = True
        elif armed and x >= middle:
            starts.append(i)
            armed = False
    return starts


def cycle_lines(t_s: npt.NDArray[np.float64], x_m: npt.NDArray[np.float64]) -> CycleLines:
    """The sample ranges of one line per cycle.

    Parameters
    ----------
    t_s : ndarray
        Time of each sample [s], rising.
    x_m : ndarray
        Position at each sample [m].

    Returns
    -------
    CycleLines
        The lines' sample ranges (a cycle, closed by the next cycle's first sample when no pause
        follows) and the mean samples per line [-].

    Examples
    --------
    Two cycles of 8 samples each, then a pause and one more cycle; the position rises through
    midstroke between samples 7 and 8:

    >>> import numpy as np
    >>> t = np.concatenate([np.arange(16), 20 + np.arange(8)]) * 0.01
    >>> x = np.sin(2 * np.pi * (np.concatenate([np.arange(16), np.arange(8)]) + 0.5) / 8)
    >>> lines = cycle_lines(t, x)
    >>> lines.pieces, lines.samples_per_cycle, lines.sparse
    ([(0, 9), (8, 16), (16, 24)], 8.0, True)
    """
    t = np.asarray(t_s, dtype=float)
    x = np.asarray(x_m, dtype=float)
    pieces: list[tuple[int, int]] = []
    for start, stop in _runs(t):
        bounds = sorted({start, *(start + i for i in _cycle_starts(x[start:stop])), stop})
        for i, (a, b) in enumerate(itertools.pairwise(bounds)):
            pieces.append((a, b if i == len(bounds) - 2 else b + 1))
    # Steady cycles start at a rise through midstroke, so each piece is about one cycle; a partial
    # piece at a run's end only makes the record look sparser, which errs towards markers.
    per_cycle = t.size / len(pieces) if pieces else 0.0
    return CycleLines(pieces, float(per_cycle))


def broken(values: npt.NDArray[np.float64], pieces: list[tuple[int, int]]) -> npt.NDArray[np.float64]:
    """``values`` of every piece in turn, a NaN between pieces so that no line joins them.

    Examples
    --------
    >>> import numpy as np
    >>> broken(np.arange(5.0), [(0, 3), (2, 5)]).tolist()
    [0.0, 1.0, 2.0, nan, 2.0, 3.0, 4.0]
    """
    parts: list[npt.NDArray[np.float64]] = []
    for a, b in pieces:
        if parts:
            parts.append(np.array([np.nan]))
        parts.append(np.asarray(values[a:b], dtype=float))
    return np.concatenate(parts) if parts else np.array([], dtype=float)
