"""From stored bytes to what the correlation and calibration need: parse, characterise, and the
measured motion with its force less the measured static force (thesis section 5.3)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from app.core.read_limits import DEFAULT_LIMITS, ReadLimits
from app.physics import MotionArrays

from .characterise import Characterisation, CharacteriseOptions, characterise
from .model import DynoFormatError, DynoLog, ParseHints
from .parse import parse_dyno_file


@dataclass(frozen=True)
class MeasuredRun:
    """The steady cycles of a log (or of one segment), every sample of a random log, or the
    plateaus of a constant-velocity log, ready to be simulated on the same samples.
    ``plateaus`` are (plateau index, first, end) sample ranges into the run's arrays, end
    exclusive (constant-velocity logs only)."""

    motion: MotionArrays
    measured_net_force_n: npt.NDArray[np.float64]
    static_force_n: float
    segments: list[int]
    segment_of_sample: npt.NDArray[np.int64] | None = None
    """The segment index of each sample of ``motion`` (for one peak-velocity point per run)."""
    test_kind: Literal["periodic", "random", "constant_velocity"] = "periodic"
    static_force_method: str | None = None
    plateaus: list[tuple[int, int, int]] = field(default_factory=list)


def read(
    content: bytes, filename: str, hints: dict[str, Any] | None = None, limits: ReadLimits = DEFAULT_LIMITS
) -> tuple[DynoLog, Characterisation | None]:
    """Parse and, for a time series, characterise a file (peak-velocity tables have no motion).

    Parameters
    ----------
    content : bytes
        The file as uploaded: delimited text or XLSX.
    filename : str
        Its name; only the extension is used (``.xlsx``/``.xlsm`` read as a workbook).
    hints : dict, optional
        Fields of :class:`~app.dyno.model.ParseHints` the user states instead of letting the
        parser guess: units of time, position [m, mm, cm, in], force and velocity, the sign
        convention, the sampling rate [Hz] of a file without a time column.
    limits : ReadLimits, optional
        Rows, columns and (XLSX) decompressed bytes the file may have.

    Returns
    -------
    log : DynoLog
        The file in SI units [s, m, m/s, N, K] with the thesis signs (x > 0 rod inserted, v and F
        > 0 in compression), and in ``detected`` what the parser found and assumed.
    characterisation : Characterisation or None
        Segments, steady cycles, diagrams, energy, static force and friction of a time series;
        None for a peak-velocity table.

    Raises
    ------
    DynoFormatError
        A file that cannot be read, with the 1-based ``line`` and ``column`` of the first problem.
    CharacterisationError
        A time series without a complete steady cycle.
    ReadLimitExceeded
        A file beyond one of ``limits``, naming the setting.
    pydantic.ValidationError
        ``hints`` that are not ParseHints.

    Examples
    --------
    Three seconds of a 2 Hz sine of 25 mm stroke on a linear 2000 N s/m damper over a 300 N gas
    force, logged at 1 kHz:

    >>> import numpy as np
    >>> t_s = np.arange(0.0, 3.0, 0.001)
    >>> x_mm = 12.5 * np.sin(2 * np.pi * 2.0 * t_s)
    >>> force_n = 300.0 + 2000.0 * np.gradient(x_mm / 1000.0, t_s)
    >>> rows = "\\n".join(f"{t:.3f},{x:.5f},{f:.3f}" for t, x, f in zip(t_s, x_mm, force_n, strict=True))
    >>> log, characterisation = read(("Time [s],Position [mm],Force [N]\\n" + rows).encode(), "sine.csv")
    >>> log.kind, log.samples
    ('time_series', 3000)
    >>> segment = characterisation.segments[0]
    >>> segment.cycle_count, round(segment.frequency_hz, 3), round(segment.peak_compression_velocity_m_s, 4)
    (4, 2.0, 0.1571)
    >>> round(characterisation.static_friction.static_force_n, 1)
    300.0
    """
    log = parse_dyno_file(content, filename, ParseHints(**(hints or {})), limits)
    if log.kind != "time_series":
        return log, None
    return log, characterise(log, CharacteriseOptions())


def measured_run(characterisation: Characterisation, segment: int | None = None) -> MeasuredRun:
    """Concatenate the steady series of every segment (or of one); the gaps between segments
    only lengthen one time step of the solve.

    A random log (``kind: "random"``) gives every sample of its scatter: position, the scatter's
    velocity and acceleration (the same Savitzky-Golay filter), and force less the static force of
    the scatter's low-speed fit (symmetric friction; zero, with the method None, when the fit
    lacks samples). A constant-velocity log gives its plateaus one after another, force less the
    log's static force (a rest reading or the equal-speed pairs, :mod:`app.dyno.ramps`).

    Parameters
    ----------
    characterisation : Characterisation
        What :func:`read` made of a time series.
    segment : int, optional
        Index of the one segment to take [-]; all of them when None.

    Returns
    -------
    MeasuredRun
        The motion [s, m, m/s, m/s^2] in time order, the measured force less the measured static
        force [N], that static force [N], the indices of the segments taken and the segment of
        each sample.

    Raises
    ------
    DynoFormatError
        A periodic log without a steady cycle, or a ``segment`` it does not have (a random or
        constant-velocity log has none; ``column="segment"``).

    Examples
    --------
    The log of :func:`read`'s example: 2 Hz at 1 kHz, over a 300 N gas force.

    >>> import numpy as np
    >>> t_s = np.arange(0.0, 3.0, 0.001)
    >>> x_mm = 12.5 * np.sin(2 * np.pi * 2.0 * t_s)
    >>> force_n = 300.0 + 2000.0 * np.gradient(x_mm / 1000.0, t_s)
    >>> rows = "\\n".join(f"{t:.3f},{x:.5f},{f:.3f}" for t, x, f in zip(t_s, x_mm, force_n, strict=True))
    >>> _, characterisation = read(("Time [s],Position [mm],Force [N]\\n" + rows).encode(), "sine.csv")
    >>> run = measured_run(characterisation)
    >>> run.segments, run.motion.steps, round(run.static_force_n, 1)
    ([0], 2001, 300.0)
    >>> round(float(run.measured_net_force_n.max()), 1)
    314.2
    """
    if characterisation.kind != "periodic":
        if segment is not None:
            raise DynoFormatError(
                f"a {characterisation.kind.replace('_', '-')} log has no segments; leave segment out", column="segment"
            )
        if characterisation.kind == "random":
            return _random_run(characterisation)
        return _plateau_run(characterisation)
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
    segment_of_sample = np.concatenate(
        [np.full(s.t_s.size, c.index, dtype=np.int64) for s, c in zip(series, chosen, strict=True)]
    )
    method = characterisation.static_friction.method if characterisation.static_friction else None
    return MeasuredRun(
        motion,
        force,
        float(static),
        [s.index for s in chosen],
        segment_of_sample=segment_of_sample[order],
        test_kind="periodic",
        static_force_method=method,
    )


def _random_run(characterisation: Characterisation) -> MeasuredRun:
    scatter = characterisation.scatter
    if scatter is None or scatter.a_m_s2 is None:
        raise DynoFormatError("the random log holds no force-velocity scatter to correlate")
    fit = scatter.static_friction
    static = fit.static_force_n if fit is not None else 0.0
    motion = MotionArrays(scatter.t_s, scatter.x_m, scatter.v_m_s, scatter.a_m_s2, periodic=False, cycles=1.0)
    return MeasuredRun(
        motion,
        scatter.force_n - static,
        float(static),
        [],
        test_kind="random",
        static_force_method=None if fit is None else fit.method,
    )


def _plateau_run(characterisation: Characterisation) -> MeasuredRun:
    runs = characterisation.constant_velocity
    if runs is None or not runs.plateaus:
        raise DynoFormatError("the constant-velocity log holds no plateau to correlate")
    static = runs.static_force.static_force_n if runs.static_force is not None else 0.0
    series = [pl.series for pl in runs.plateaus]
    bounds: list[tuple[int, int, int]] = []
    first = 0
    for pl in runs.plateaus:
        bounds.append((pl.index, first, first + pl.series.t_s.size))
        first += pl.series.t_s.size
    motion = MotionArrays(
        t_s=np.concatenate([s.t_s for s in series]),
        x_m=np.concatenate([s.x_m for s in series]),
        v_m_s=np.concatenate([s.v_m_s for s in series]),
        a_m_s2=np.concatenate([s.a_m_s2 for s in series]),
        periodic=False,
        cycles=1.0,
    )
    force = np.concatenate([s.force_n for s in series]) - static
    method = runs.static_force.method if runs.static_force is not None else None
    return MeasuredRun(
        motion, force, float(static), [], test_kind="constant_velocity", static_force_method=method, plateaus=bounds
    )
