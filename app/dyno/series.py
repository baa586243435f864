"""A test series: several constant-frequency runs of one damper at one setting, and its true
peak-velocity diagram (PVP, thesis section 2.3).

The thesis builds a PVP by running tests at different frequencies or amplitudes and keeping, of
each test, only the force at its peak velocity: one point per test and direction, joined into one
line without hysteresis. A run here is one segment of an uploaded log (a file of one test has one
segment, a multi-speed file several), so a series of runs is exactly the tests of such a diagram:

- each run's point is the mean over its steady cycles of the peak velocity and of the force at it
  (the segment's ``peak_*_velocity_m_s`` and ``force_at_peak_*_velocity_n``), per direction;
- the amplitude of its test is half its stroke, its frequency the segment's;
- its forces are taken net of its own file's static (gas) force: files of one series may be
  recorded on different days, at different gas pressures or temperatures, and the gas force is
  not damping. A file whose characterisation found no static force takes the median of the other
  runs' (with a warning); when no run has one the series is refused.

This is not the per-bin envelope a single continuous record gives (the report's figure of one
correlation, :func:`app.dyno.figures.peak_velocity_points`): a bin's largest force mixes samples
of every cycle and both sides of the hysteresis, whereas a PVP point is one test's force at one
known speed.

Checks: a series needs at least :data:`MIN_RUNS` runs (a single point per direction is no diagram,
and its correlation is the run's own); at most :data:`MAX_RUNS`; the same run twice is refused;
runs whose peak speeds are within :data:`NEAR_SPEED_FRACTION` of each other are kept but flagged
(repeats of a test show its scatter, yet weigh that speed twice in a fit); a run whose file's
static force is away from the series' median by more than :data:`STATIC_FORCE_TOLERANCE_N` or
:data:`STATIC_FORCE_TOLERANCE_FRACTION` of it is warned (a different gas charge between files).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .characterise import Characterisation
from .pvp_points import DIRECTIONS, MeasuredPoints

MIN_RUNS = 2
"""Runs of a series [-]: one point per direction is no diagram."""
MAX_RUNS = 100
"""Runs of a series [-]: the points of its correlation stay below ``pvp_points.MAX_POINTS``."""
NEAR_SPEED_FRACTION = 0.02
"""Relative difference of two runs' peak speeds [-] below which they are flagged as one speed."""
STATIC_FORCE_TOLERANCE_N = 15.0
"""Static force difference from the series' median [N] a run may have without a warning (the
static-force estimate of a log scatters by a few newtons: noise, friction split)."""
STATIC_FORCE_TOLERANCE_FRACTION = 0.1
"""The same as a fraction of the median's magnitude [-]; the larger of the two bounds applies."""


class SeriesError(ValueError):
    """A series that cannot be built; ``field`` names the offending part of the request
    (``runs``, ``runs[3]``)."""

    def __init__(self, message: str, field: str) -> None:
        super().__init__(f"{field}: {message}")
        self.message, self.field = message, field


@dataclass(frozen=True)
class Run:
    """One run of a series: a file's characterisation (the object, or its stored ``to_dict()``
    form) and the index of its segment; ``label`` names it in tables and figures
    ("ccdb_2hz.csv#segment 0"); ``file_id`` is the stored file's id, when there is one."""

    label: str
    characterisation: Characterisation | Mapping[str, Any]
    segment: int
    file_id: str | None = None


@dataclass(frozen=True)
class _RunValues:
    frequency_hz: float
    stroke_m: float
    cycle_count: int
    compression_speed_m_s: float
    rebound_speed_m_s: float
    compression_force_n: float  # as measured, static force included
    rebound_force_n: float
    static_force_n: float | None


@dataclass(frozen=True)
class SeriesPVP:
    """The PVP of a series: ``points`` for :func:`app.dyno.pvp_points.correlate_points` (forces
    as measured relative to the series' static force ``static_force_n``, i.e. each run's net force
    plus that median [N]); ``table`` one row per run (the API's view, forces net [N]);
    ``warnings`` in words."""

    points: MeasuredPoints
    table: list[dict[str, Any]]
    static_force_n: float
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": "test_series_pvp",
            "static_force_n": self.static_force_n,
            "runs": self.table,
            "warnings": list(self.warnings),
        }


def _number(value: object, what: str, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise SeriesError(f"the stored characterisation has no finite {what}", where)
    return float(value)


_SEGMENT_FIGURES = (
    "frequency_hz",
    "stroke_m",
    "cycle_count",
    "peak_compression_velocity_m_s",
    "peak_rebound_velocity_m_s",
    "force_at_peak_compression_velocity_n",
    "force_at_peak_rebound_velocity_n",
)


def _values(run: Run, where: str) -> _RunValues:
    """The run's segment figures, from the object or its dict form."""
    source = run.characterisation
    if isinstance(source, Characterisation):
        segments: Sequence[Any] = [
            {name: getattr(segment, name) for name in _SEGMENT_FIGURES} for segment in source.segments
        ]
        kind = source.kind
        static = source.static_friction.static_force_n if source.static_friction is not None else None
    else:
        segments = source.get("segments") or []
        kind = source.get("kind", "periodic")
        friction = source.get("static_friction")
        static = friction.get("static_force_n") if isinstance(friction, Mapping) else None
    if not segments:
        what = "a random (non-periodic) log" if kind == "random" else "a log without steady cycles"
        raise SeriesError(f"{run.label} is {what}; a run needs a constant-frequency segment", where)
    if not 0 <= run.segment < len(segments):
        raise SeriesError(
            f"{run.label}: the file has segments 0 to {len(segments) - 1}, not {run.segment}", f"{where}.segment"
        )
    segment = segments[run.segment]
    if not isinstance(segment, Mapping):
        raise SeriesError(f"{run.label}: the stored segment is not a table of figures", where)
    stroke = _number(segment.get("stroke_m"), "stroke", where)
    if stroke <= 0:
        raise SeriesError(f"{run.label}: a segment of stroke {stroke} m has no motion", where)
    return _RunValues(
        frequency_hz=_number(segment.get("frequency_hz"), "frequency", where),
        stroke_m=stroke,
        cycle_count=int(_number(segment.get("cycle_count"), "cycle count", where)),
        compression_speed_m_s=abs(_number(segment.get("peak_compression_velocity_m_s"), "peak velocity", where)),
        rebound_speed_m_s=abs(_number(segment.get("peak_rebound_velocity_m_s"), "peak velocity", where)),
        compression_force_n=_number(segment.get("force_at_peak_compression_velocity_n"), "force", where),
        rebound_force_n=_number(segment.get("force_at_peak_rebound_velocity_n"), "force", where),
        static_force_n=None if static is None else _number(static, "static force", where),
    )


def _near_speeds(speeds: np.ndarray) -> list[tuple[int, int]]:
    """Pairs (i, j), i < j, of runs whose speeds differ by less than NEAR_SPEED_FRACTION."""
    pairs = []
    for i in range(speeds.size):
        for j in range(i + 1, speeds.size):
            if abs(speeds[i] - speeds[j]) < NEAR_SPEED_FRACTION * max(speeds[i], speeds[j]):
                pairs.append((i, j))
    return pairs


def series_pvp(runs: Sequence[Run], name: str = "series") -> SeriesPVP:
    """The PVP of a test series: one point per run and direction (module docstring).

    Parameters
    ----------
    runs : sequence of Run
        The runs, in the order the user gave them; errors name them ``runs[i]``.
    name : str
        The series' name, the label of the measured points.

    Returns
    -------
    SeriesPVP
        The points (peak speeds [m/s], forces [N], amplitudes = stroke / 2 [m]), the per-run table
        and the warnings.

    Raises
    ------
    SeriesError
        Fewer than :data:`MIN_RUNS` or more than :data:`MAX_RUNS` runs (``runs``); a run twice, a
        run of a log without segments or of a segment the file does not have (``runs[i]``); no run
        with a static force (``runs``).

    Examples
    --------
    Two runs of stored characterisations (only the figures a run reads are shown); each run's
    force is taken net of its own file's static force, 150 N and 160 N:

    >>> def stored(f_hz, v, fc, fr, static):
    ...     return {"kind": "periodic", "static_friction": {"static_force_n": static}, "segments": [{
    ...         "frequency_hz": f_hz, "stroke_m": 0.026, "cycle_count": 8,
    ...         "peak_compression_velocity_m_s": v, "peak_rebound_velocity_m_s": -v,
    ...         "force_at_peak_compression_velocity_n": fc, "force_at_peak_rebound_velocity_n": fr}]}
    >>> pvp = series_pvp([Run("a.csv#segment 0", stored(1.0, 0.082, 450.0, -150.0, 150.0), 0),
    ...                   Run("b.csv#segment 0", stored(4.0, 0.327, 960.0, -1040.0, 160.0), 0)])
    >>> [row["compression_force_net_n"] for row in pvp.table], pvp.static_force_n
    ([300.0, 800.0], 155.0)
    >>> pvp.points.compression_force_n.tolist(), pvp.points.compression_amplitude_m.tolist()
    ([455.0, 955.0], [0.013, 0.013])
    """
    if len(runs) < MIN_RUNS:
        raise SeriesError(
            f"a series needs at least {MIN_RUNS} runs (one point per direction is no diagram); got {len(runs)}", "runs"
        )
    if len(runs) > MAX_RUNS:
        raise SeriesError(f"a series has at most {MAX_RUNS} runs; got {len(runs)}", "runs")
    seen: dict[tuple[str | int, int], int] = {}
    for i, run in enumerate(runs):
        key = (id(run.characterisation) if run.file_id is None else run.file_id, run.segment)
        if key in seen:
            raise SeriesError(f"{run.label} is runs[{seen[key]}] again; each run may appear once", f"runs[{i}]")
        seen[key] = i
    values = [_values(run, f"runs[{i}]") for i, run in enumerate(runs)]
    known = [v.static_force_n for v in values if v.static_force_n is not None]
    if not known:
        raise SeriesError("no run's file has a static force, so no force can be taken net of it", "runs")
    median = float(np.median(known))
    warnings: list[str] = []
    statics: list[float] = []
    sources: list[str] = []
    for run, v in zip(runs, values, strict=True):
        if v.static_force_n is None:
            warnings.append(
                f"{run.label}: its file has no static force; the series' median {median:.1f} N is taken off instead"
            )
            statics.append(median)
            sources.append("series_median")
            continue
        statics.append(v.static_force_n)
        sources.append("file")
        tolerance = max(STATIC_FORCE_TOLERANCE_N, STATIC_FORCE_TOLERANCE_FRACTION * abs(median))
        if abs(v.static_force_n - median) > tolerance:
            warnings.append(
                f"{run.label}: static force {v.static_force_n:.1f} N differs from the series' median {median:.1f} N "
                f"by more than {tolerance:.1f} N (another gas charge or temperature?); its forces are taken net "
                "of its own"
            )
    flags: list[list[str]] = [[] for _ in runs]
    for direction, speeds in (
        ("compression", np.array([v.compression_speed_m_s for v in values])),
        ("rebound", np.array([v.rebound_speed_m_s for v in values])),
    ):
        for i, j in _near_speeds(speeds):
            flags[i].append(f"near_speed_{direction}:runs[{j}]")
            flags[j].append(f"near_speed_{direction}:runs[{i}]")
            warnings.append(
                f"{runs[i].label} and {runs[j].label} have nearly the same {direction} peak speed "
                f"({speeds[i]:.4g} and {speeds[j]:.4g} m/s): both kept"
            )
    net_c = np.array([v.compression_force_n - s for v, s in zip(values, statics, strict=True)])
    net_r = np.array([v.rebound_force_n - s for v, s in zip(values, statics, strict=True)])
    amplitude = np.array([v.stroke_m / 2.0 for v in values])
    labels = [run.label for run in runs]
    points = MeasuredPoints(
        label=name,
        compression_velocity_m_s=np.array([v.compression_speed_m_s for v in values]),
        compression_force_n=net_c + median,
        rebound_velocity_m_s=np.array([v.rebound_speed_m_s for v in values]),
        rebound_force_n=net_r + median,
        static_force_n=median,
        compression_amplitude_m=amplitude,
        rebound_amplitude_m=amplitude.copy(),
        run_labels={d: list(labels) for d in DIRECTIONS},
    )
    table = [
        {
            "run": run.label,
            "dyno_file_id": run.file_id,
            "segment": run.segment,
            "frequency_hz": v.frequency_hz,
            "stroke_m": v.stroke_m,
            "amplitude_m": v.stroke_m / 2.0,
            "cycle_count": v.cycle_count,
            "static_force_n": s,
            "static_force_from": source,
            "compression_peak_speed_m_s": v.compression_speed_m_s,
            "compression_force_net_n": float(c),
            "rebound_peak_speed_m_s": v.rebound_speed_m_s,
            "rebound_force_net_n": float(r),
            "flags": f,
        }
        for run, v, s, source, c, r, f in zip(runs, values, statics, sources, net_c, net_r, flags, strict=True)
    ]
    return SeriesPVP(points=points, table=table, static_force_n=median, warnings=warnings)


def points_from_dict(stored: Mapping[str, Any], name: str) -> MeasuredPoints:
    """The measured points of a stored :meth:`SeriesPVP.to_dict` (the worker's input): the same
    points :func:`series_pvp` gave, without reading the files again."""
    rows = stored["runs"]
    static = float(stored["static_force_n"])
    labels = [str(row["run"]) for row in rows]
    amplitude = np.array([float(row["amplitude_m"]) for row in rows])

    def column(key: str) -> np.ndarray:
        return np.array([float(row[key]) for row in rows])

    return MeasuredPoints(
        label=name,
        compression_velocity_m_s=column("compression_peak_speed_m_s"),
        compression_force_n=column("compression_force_net_n") + static,
        rebound_velocity_m_s=column("rebound_peak_speed_m_s"),
        rebound_force_n=column("rebound_force_net_n") + static,
        static_force_n=static,
        compression_amplitude_m=amplitude,
        rebound_amplitude_m=amplitude.copy(),
        run_labels={d: list(labels) for d in DIRECTIONS},
    )
