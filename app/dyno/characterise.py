"""Characterisation of a measured dyno log (issue 4, item 2; thesis sections 2.3, 5.3 and 6.1.1).

``characterise(log, options)`` takes a time-series :class:`~app.dyno.model.DynoLog` (SI units,
thesis signs: x > 0 rod inserted, v > 0 and F > 0 in compression) and returns a
:class:`Characterisation`:

Kinds of test, decided in this order (``kind``):

- ``constant_velocity``: a materials test machine pushing the rod at fixed rates. The plateaus of
  constant speed (:mod:`app.dyno.ramps`: per stroke, velocity within ``plateau_speed_tolerance`` of
  its median for ``plateau_min_duration_s`` and ``plateau_min_stroke_m``, accelerations trimmed,
  no trend or curve left in it) cover at least ``constant_velocity_min_coverage`` of the samples in
  which the rod moves. A sine or crank run is near one speed for a short stretch of each half
  cycle only and random motion for less (their coverage is at most 0.07 on the test logs, a ramp
  log's at least 0.79), so neither passes. Each plateau is one force-velocity point in
  ``constant_velocity`` (speed, force and their spreads, position, stroke, the gas-spring slope
  within it and the force at midstroke along it); ``peak_velocity_diagram`` holds one row per
  run (a compression and a rebound plateau at equal speed; frequency None). Static force: as
  given, else from a rest reading (each resting sample moved to midstroke along the gas
  stiffness pooled over the plateaus), else from the two slowest equal-speed pairs extrapolated
  to v -> 0 with the ``symmetric_friction`` assumption below, else none, with a warning; the
  pairs' frictions are checked like a segment's (below). The position is differentiated even
  when the log has a velocity column.
- ``periodic``: segments of steady cycles (steps 2 to 5 below).
- ``random``: no steady cycle and no periodic motion (step 3): the force-velocity scatter of every
  sample, its acceleration from the same filter, and a static force from the low-speed fit below
  over the whole scatter (its band of the 99th percentile of the speed in each direction, as a
  random motion has no peak; ``symmetric_friction`` or as given).

1. Time base. Uniform stamps are used as they are; stamps that jitter by at most
   ``time_jitter_tolerance`` of the median step keep their samples and use the median step as the
   derivative step; anything more irregular (gaps, mixed rates) is linearly resampled onto a uniform
   grid of the median step, unless that grid would hold more than ``MAX_GRID_GROWTH`` (4) samples
   a row (a long pause: the error names the gap). ``time_base.method`` says which; all sample
   indices in the result are indices of the log as given (mapped back from the grid when resampled).
2. Cycles. A cycle runs from one upward crossing of midstroke to the next (Schmitt trigger,
   hysteresis ``crossing_hysteresis_fraction`` of the half range, at least 4 noise sigmas and two
   position steps), so a crank or slider-crank motion, which is periodic but no sine, is cut the
   same way. The position's resolution (its quantisation step, ``cycles.quantisation_step``) and
   noise are measured first: they set the hysteresis, the tolerances below and the velocity window.
3. Segments and transients. Consecutive cycles whose period and stroke stay within
   ``steady_tolerance`` of their run's median form a segment of constant frequency and amplitude
   (a file with 0.8, 1.6 and 3.2 Hz tests gives three); on a coarse reading the tolerance of each
   cycle widens by what the reading blurs (a crossing is placed to within one position step over
   the slope there, a stroke end to within one step; times 1.5, at most 5 %), so a 100 Hz log with
   0.1 mm steps keeps its steady cycles. A run of at least ``min_cycles_per_segment`` is a segment
   when it does not drift (its least-squares change of period and stroke over the run within the
   same tolerance: a sweep's cycles each match their neighbours, but not the run) and repeats itself
   (``cycles.self_similarity`` one period apart at least ``periodicity_threshold``). Start-up and
   stop ramps, pauses and changes of speed fall outside every segment and are reported in
   ``trimmed``. ``detection`` records the step, noise, hysteresis and tolerances used.
   Without a segment the whole log's autocorrelation decides: a periodic motion too short for a
   segment (above ``periodicity_threshold``) keeps its longest steady run, with a warning; anything
   else (white noise, a random road, a sweep) is ``kind="random"``: no cycles, no segments, its
   force-velocity scatter in ``scatter`` and a note in ``warnings``, never "1 cycle"; the log-level
   ``static_friction`` stays None, the scatter's own low-speed fit is ``scatter.static_friction``.
4. Velocity. The log's velocity when it has one, else a Savitzky-Golay derivative
   (``scipy.signal.savgol_filter`` with deriv=1, delta=dt; order ``savgol_polyorder``, default 3)
   over each segment with a window of about 1/20 of the segment's period (odd, at least
   polyorder + 2; or as set in seconds or samples), widened up to 1/5 of a period where the
   position's resolution or noise would pass more than 0.5 % of the peak velocity into it
   (``window_from="position_resolution"``); acceleration the same way with deriv=2 (deriv=1
   of the logged velocity when there is one). ``Segment.velocity`` records the window. On a sine,
   order 3 over 1/20 of a period is within 1.3e-6 of the peak velocity and 0.18 % of the peak
   acceleration (1/50: 3e-8 and 0.03 %), but passes 4x less displacement noise into the velocity
   and 10x less into the acceleration; the low-speed fit below needs that quiet velocity (in a
   1.6 Hz, 2 kHz test with 5 um of noise its static force is off by 0.25 N at 1/50, 0.09 N at 1/20).
5. Per cycle: frequency [Hz], stroke (peak-to-peak) [m], peak compression and rebound velocity
   [m/s], force at those peaks [N] (peaks refined by a local parabola), energy [J] and hysteresis
   areas [N m/s]. Per segment: their means, the CVP and work diagram samples of the steady cycles,
   static force and friction, temperature drift. Per log: the peak-velocity diagram (one point per
   segment), the static force and friction of the slowest segment, temperature drift.

Static force and friction (thesis 5.3, 6.1.1). The thesis reads the static force off the load cell
with the damper at rest at midstroke and the friction from a 0.016 Hz test at zero displacement. A
sine test never has zero velocity at midstroke, so the low-speed part of each segment's CVP is
extrapolated instead: over the samples with ``low_speed_band_fraction`` (default 2 % to 10 %) of the
peak speed, one least-squares fit of F = a_c + b_c v + k x (compression) and F = a_r + b_r v + k x
(rebound), x measured from midstroke, gives the intercepts F0c = F(v -> 0+) and F0r = F(v -> 0-) at
midstroke and k, the slope of force with displacement at low speed (the gas stiffness, plus
c * tau * w^2 when the force lags the velocity by tau). Then, with ``static_force_method``:

- ``symmetric_friction`` (default): static = (F0c + F0r) / 2, friction_compression = F0c - static,
  friction_rebound = static - F0r. One test cannot tell a static offset from unequal frictions, so
  this assumes equal frictions: with the thesis's 38 N / 30 N it returns static + 4 N and 34 N each.
- ``rest``: static = median force while the rod rests near midstroke for ``rest_min_duration_s``
  (outside the moving segments; the thesis's load-cell reading), frictions as above from it.
- ``given``: static = ``static_force_n`` (measured separately), frictions as above.

A force that lags the velocity (fluid compressibility, thesis 6.1.2) shifts the intercepts as well:
on a sine the shift is odd in x and goes into k, but a slider-crank motion decelerates harder at
the inserted end than it accelerates at the extended one (w^2 r (1 + r/l) against w^2 r (1 - r/l)),
which leaves about c0 tau w^2 r^2 / l in the static force (c0 the low-speed slope; +0.8 N at 0.8 Hz
for tau = 4 ms, l = 4 r in bench/dyno_characterise.py, growing with f^2). So the log-level value is
the slowest segment's (lowest peak velocity, where lag and inertia matter least); every segment
carries its own.

Energy per cycle E = closed-loop integral of F dx over the cycle [J], positive when dissipated; for a
linear damper E = 2 pi^2 A^2 c f (eq 5.4) and the mean power P = E f (eq 5.5). Coulomb friction adds
stroke * (F_fc + F_fr); the static gas force integrates to zero.

Hysteresis area [N m/s], per cycle and direction: A_dir = -integral of F dv over the samples of the
cycle moving in that direction (v > 0 compression, v <= 0 rebound), the interval through v = 0 cut
at the zero. Over a steady cycle each is the area enclosed by that direction's loop in the (v, F)
plane, positive when the force lags the velocity (the accelerating branch below the decelerating
one in magnitude), zero for a force that is a function of velocity alone, whatever the function;
their sum is -closed-loop integral of F dv. For F = c v(t - tau) on a sine of peak velocity V:
A_compression = A_rebound = pi c V^2 sin(w tau) / 2.

Sanity checks (issue 12, item 7; :mod:`app.dyno.sanity`): friction < 0 (beyond
``friction_tolerance_n``: the low-speed extrapolation of a clean model log at 4 Hz scatters by a
few newtons around a small friction), energy per cycle <= 0, the
static force against the force read at rest in the log's first or last quiet part (more than
``static_rest_tolerance_n`` or ``static_rest_tolerance_fraction`` of the reading apart), a velocity
column against dx/dt (``velocity_column_tolerance``, naming the unit mix-up the ratio matches) and a
sampling rate the file states against its time stamps (``sample_rate_tolerance``); each failure is a
warning with its numbers, nothing is changed.

Results are frozen dataclasses with the unit in every field name; ``to_dict()`` gives plain JSON
types (lists, floats, None for NaN), with diagram arrays decimated to ``max_diagram_points``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, model_validator
from scipy.signal import savgol_coeffs

from app.physics.tables import json_ready

from . import cycles as cyc
from . import diagrams as dia
from . import ramps, sanity, signals
from .diagrams import LowSpeedFit
from .model import DynoLog
from .signals import TimeBase

StaticForceMethod = Literal["symmetric_friction", "rest", "given"]


class CharacterisationError(ValueError):
    """A log that cannot be characterised (wrong kind, bad time stamps, no complete cycle)."""


class CharacteriseOptions(BaseModel):
    """Settings of :func:`characterise`; every default is the documented one."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    savgol_window_samples: int | None = Field(
        None, ge=3, description="Savitzky-Golay window [samples] (made odd); default from the period."
    )
    savgol_window_s: PositiveFloat | None = Field(
        None, description="Savitzky-Golay window [s]; default from the period."
    )
    savgol_window_fraction_of_period: float = Field(
        1 / 20, gt=0, le=0.5, description="Default window as a fraction of each segment's period [-]."
    )
    savgol_polyorder: int = Field(3, ge=2, le=6, description="Savitzky-Golay polynomial order [-].")
    time_jitter_tolerance: float = Field(
        0.01, gt=0, lt=1, description="Largest relative step deviation kept without resampling [-]."
    )
    crossing_hysteresis_fraction: float = Field(
        0.05, gt=0, lt=0.9, description="Midstroke crossing hysteresis as a fraction of the log's half range [-]."
    )
    steady_tolerance: float = Field(
        0.01, gt=0, lt=1, description="Largest relative deviation of a steady cycle's period and stroke [-]."
    )
    min_cycles_per_segment: int = Field(3, ge=1, description="Fewest steady cycles that make a segment [-].")
    peak_band_fraction: float = Field(
        0.025, gt=0, le=0.1, description="Half-width of the peak-fit band, fraction of a period [-]."
    )
    low_speed_band_fraction: tuple[float, float] = Field(
        (0.02, 0.10), description="|v| band of the static/friction fit, fractions of the peak velocity [-]."
    )
    fit_gas_stiffness: bool = Field(True, description="Fit the low-speed force slope with displacement.")
    static_force_method: StaticForceMethod = Field("symmetric_friction", description="See the module docstring.")
    static_force_n: float | None = Field(None, description="Static gas force measured separately [N] (method 'given').")
    rest_min_duration_s: PositiveFloat = Field(0.5, description="Shortest rest that gives a static force [s].")
    max_diagram_points: int | None = Field(
        4000, ge=2, description="Most diagram points per segment in to_dict (None keeps all) [-]."
    )
    periodicity_threshold: float = Field(
        0.9, gt=0, lt=1, description="Least self-similarity one period apart of a segment's motion [-]."
    )
    friction_tolerance_n: float = Field(
        5.0, ge=0, description="Warn when a friction is below minus this [N] (the fit's scatter around 0)."
    )
    static_rest_tolerance_n: float = Field(
        15.0, ge=0, description="Static force fit vs rest reading: warn beyond this or the fraction [N]."
    )
    static_rest_tolerance_fraction: float = Field(
        0.3, ge=0, description="Static force fit vs rest reading: warn beyond this fraction of the reading [-]."
    )
    velocity_column_tolerance: float = Field(
        0.1, gt=0, lt=1, description="Velocity column vs dx/dt: warn beyond this relative difference [-]."
    )
    sample_rate_tolerance: float = Field(
        0.01, gt=0, lt=1, description="Stated sampling rate vs the time stamps: warn beyond this [-]."
    )
    plateau_speed_tolerance: float = Field(
        0.03, gt=0, lt=0.5, description="Constant-velocity plateau: largest relative deviation from its speed [-]."
    )
    plateau_min_duration_s: PositiveFloat = Field(0.02, description="Shortest constant-velocity plateau [s].")
    plateau_min_stroke_m: PositiveFloat = Field(5e-4, description="Least travel of a constant-velocity plateau [m].")
    constant_velocity_min_coverage: float = Field(
        0.5, gt=0, le=1, description="Least fraction of the moving samples on plateaus of a constant-velocity log [-]."
    )

    @model_validator(mode="after")
    def _consistent(self) -> CharacteriseOptions:
        if self.savgol_window_samples is not None and self.savgol_window_s is not None:
            raise ValueError("give savgol_window_samples or savgol_window_s, not both")
        if (self.static_force_method == "given") != (self.static_force_n is not None):
            raise ValueError("static_force_n is given exactly when static_force_method is 'given'")
        low, high = self.low_speed_band_fraction
        if not 0 <= low < high <= 1:
            raise ValueError("low_speed_band_fraction must be (low, high) with 0 <= low < high <= 1")
        return self


WindowFrom = Literal["savgol_window_samples", "savgol_window_s", "fraction_of_period", "position_resolution"]
"""Which option set the Savitzky-Golay window (``position_resolution``: widened from the fraction of
the period so that the quantisation and noise of the position pass little into the velocity)."""

LogKind = Literal["periodic", "random", "constant_velocity"]


@dataclass(frozen=True)
class VelocityEstimate:
    """Where a segment's velocity came from and the Savitzky-Golay window used (for velocity when
    ``source`` is savitzky_golay, and for acceleration always)."""

    source: Literal["log", "savitzky_golay"]
    savgol_window_samples: int
    savgol_window_s: float
    savgol_polyorder: int
    window_from: WindowFrom
    column_to_dx_dt: float | None = None  # velocity column / dx/dt, least squares (log velocity only) [-]


@dataclass(frozen=True)
class CycleTable:
    """One entry per steady cycle of a segment. A cycle starts at an upward midstroke crossing;
    its compression peak is the one around that start, its rebound peak the one inside it.
    Rebound velocities (and usually forces) are negative."""

    start_index: npt.NDArray[np.int64]  # first sample of the cycle, index into the log as given [-]
    start_s: npt.NDArray[np.float64]  # time of the upward midstroke crossing [s]
    frequency_hz: npt.NDArray[np.float64]
    stroke_m: npt.NDArray[np.float64]  # peak-to-peak displacement
    peak_compression_velocity_m_s: npt.NDArray[np.float64]
    peak_rebound_velocity_m_s: npt.NDArray[np.float64]
    force_at_peak_compression_velocity_n: npt.NDArray[np.float64]
    force_at_peak_rebound_velocity_n: npt.NDArray[np.float64]
    energy_j: npt.NDArray[np.float64]  # closed-loop integral of F dx
    hysteresis_area_compression_n_m_s: npt.NDArray[np.float64]
    hysteresis_area_rebound_n_m_s: npt.NDArray[np.float64]

    @property
    def count(self) -> int:
        return int(self.frequency_hz.size)


@dataclass(frozen=True)
class StaticFriction:
    """Static gas force at midstroke and friction per direction [N] (module docstring), the gas
    stiffness [N/m] (None when not fitted) and the low-speed fit they come from."""

    method: StaticForceMethod
    static_force_n: float
    friction_compression_n: float
    friction_rebound_n: float
    gas_stiffness_n_m: float | None
    low_speed_fit: LowSpeedFit


@dataclass(frozen=True)
class TemperatureDrift:
    """Temperature [K] at the start and end (median of the first / last 1 % of samples), mean,
    end - start [K], least-squares slope [K/s] and the duration covered [s]."""

    start_k: float
    end_k: float
    mean_k: float
    change_k: float
    slope_k_s: float
    duration_s: float


@dataclass(frozen=True)
class SteadySeries:
    """Every sample of a segment's steady cycles: the CVP is (v_m_s, force_n), the work diagram
    (x_m, force_n). Force as measured (static force included)."""

    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    v_m_s: npt.NDArray[np.float64]
    a_m_s2: npt.NDArray[np.float64]
    force_n: npt.NDArray[np.float64]
    temperature_k: npt.NDArray[np.float64] | None


@dataclass(frozen=True)
class Segment:
    """A run of steady cycles at one frequency and stroke. Indices are into the log as given,
    ``end_index`` exclusive; averages are over the steady cycles."""

    index: int
    start_index: int
    end_index: int
    start_s: float
    end_s: float
    cycle_count: int
    frequency_hz: float
    frequency_std_hz: float
    stroke_m: float
    stroke_std_m: float
    centre_m: float  # midrange of the stroke ends
    peak_compression_velocity_m_s: float
    peak_rebound_velocity_m_s: float
    force_at_peak_compression_velocity_n: float
    force_at_peak_rebound_velocity_n: float
    energy_per_cycle_j: float
    energy_per_cycle_std_j: float
    mean_power_w: float  # E f (eq 5.5)
    hysteresis_area_compression_n_m_s: float
    hysteresis_area_rebound_n_m_s: float
    static_friction: StaticFriction | None
    temperature: TemperatureDrift | None
    velocity: VelocityEstimate
    cycles: CycleTable
    series: SteadySeries

    def continuous_velocity_diagram(self) -> dict[str, npt.NDArray[np.float64]]:
        """CVP of the steady cycles: velocity [m/s] and force as measured [N]."""
        return {"velocity_m_s": self.series.v_m_s, "force_n": self.series.force_n}

    def work_diagram(self) -> dict[str, npt.NDArray[np.float64]]:
        """Work diagram of the steady cycles: displacement [m] and force as measured [N]."""
        return {"displacement_m": self.series.x_m, "force_n": self.series.force_n}


@dataclass(frozen=True)
class TrimmedRange:
    """Samples outside every segment: ``start-up`` before the first, ``stop`` after the last,
    ``transition`` between two (speed change, pause). ``cycles`` counts the complete cycles
    detected inside (ramp cycles); indices are into the log as given, ``end_index`` exclusive."""

    start_index: int
    end_index: int
    start_s: float
    end_s: float
    reason: Literal["start-up", "transition", "stop"]
    cycles: int


@dataclass(frozen=True)
class MeasuredPeakVelocityDiagram:
    """PVP (thesis section 2.3): one point per segment, the mean over its steady cycles of the peak
    velocity and the force at it, per direction [m/s, N]; ``*_net_n`` with the log's static force
    removed, as the thesis plots them (section 5.3)."""

    segment_index: npt.NDArray[np.int64]
    frequency_hz: npt.NDArray[np.float64]
    stroke_m: npt.NDArray[np.float64]
    compression_velocity_m_s: npt.NDArray[np.float64]
    compression_force_n: npt.NDArray[np.float64]
    rebound_velocity_m_s: npt.NDArray[np.float64]
    rebound_force_n: npt.NDArray[np.float64]
    compression_force_net_n: npt.NDArray[np.float64]
    rebound_force_net_n: npt.NDArray[np.float64]
    static_force_n: float


@dataclass(frozen=True)
class CycleDetection:
    """How the cycles were cut, with the tolerances used (module docstring, "Cycles").

    ``position_step_m`` is the position's resolution (0 when continuous); ``hysteresis_m`` the
    midstroke trigger's; ``period_tolerance`` the largest relative period deviation any cycle was
    allowed (the option, widened per cycle by the crossing-time uncertainty of a coarse reading),
    ``stroke_tolerance`` the same for the stroke; ``self_similarity`` of each segment [-];
    ``autocorrelation_peak`` [-] and its lag ``autocorrelation_period_s`` [s] of the whole log,
    computed only when no segment was found (None otherwise)."""

    crossings: int
    position_step_m: float
    noise_m: float
    hysteresis_m: float
    period_tolerance: float
    stroke_tolerance: float
    self_similarity: tuple[float, ...]
    autocorrelation_peak: float | None
    autocorrelation_period_s: float | None


@dataclass(frozen=True)
class ForceVelocityScatter:
    """The motion and force of a log without steady cycles (``kind: "random"``): every sample, the
    force-velocity scatter (v_m_s, force_n) is what such a log holds. The velocity is the log's or
    a Savitzky-Golay derivative (window in ``velocity``)."""

    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    v_m_s: npt.NDArray[np.float64]
    force_n: npt.NDArray[np.float64]
    velocity: VelocityEstimate
    zero_crossing_frequency_hz: float  # upward midstroke crossings per second [Hz]
    a_m_s2: npt.NDArray[np.float64] | None = None  # the same filter's second derivative [m/s^2]
    static_friction: StaticFriction | None = None  # low-speed fit over the scatter (module docstring)


@dataclass(frozen=True)
class Characterisation:
    """Everything :func:`characterise` measured in one log (see the module docstring):
    ``segments`` for a periodic log, ``scatter`` for a random one, ``constant_velocity`` (its
    plateaus and static force) for constant-velocity runs."""

    samples: int
    duration_s: float
    time_base: TimeBase
    velocity_source: Literal["log", "savitzky_golay"]
    segments: tuple[Segment, ...]
    trimmed: tuple[TrimmedRange, ...]
    peak_velocity_diagram: MeasuredPeakVelocityDiagram
    static_friction: StaticFriction | None
    static_friction_segment: int | None  # which segment the log-level value comes from
    temperature: TemperatureDrift | None
    warnings: tuple[str, ...]
    options: CharacteriseOptions
    kind: LogKind = "periodic"
    detection: CycleDetection | None = None
    scatter: ForceVelocityScatter | None = None
    constant_velocity: ramps.ConstantVelocity | None = None

    def to_dict(self, max_diagram_points: int | Literal["default"] | None = "default") -> dict[str, Any]:
        """Plain JSON types. Each segment's ``continuous_velocity_diagram`` and ``work_diagram``
        keep every ``diagram_stride``-th steady sample, at most ``max_diagram_points`` (the
        options' value by default, None keeps all); the per-sample series itself is left out."""
        limit = self.options.max_diagram_points if max_diagram_points == "default" else max_diagram_points
        skip = ("segments", "options", "scatter", "constant_velocity")
        out = {f.name: json_ready(getattr(self, f.name)) for f in fields(self) if f.name not in skip}
        out["options"] = self.options.model_dump(mode="json")
        out["segments"] = [_segment_dict(segment, limit) for segment in self.segments]
        out["scatter"] = None if self.scatter is None else _scatter_dict(self.scatter, limit)
        out["constant_velocity"] = None if self.constant_velocity is None else self.constant_velocity.to_dict()
        return out


def _scatter_dict(scatter: ForceVelocityScatter, max_points: int | None) -> dict[str, Any]:
    stride = dia.decimation_stride(scatter.t_s.size, max_points)
    pick = slice(None, None, stride)
    return {
        "samples": int(scatter.t_s.size),
        "diagram_stride": stride,
        "velocity": json_ready(scatter.velocity),
        "zero_crossing_frequency_hz": scatter.zero_crossing_frequency_hz,
        "static_friction": json_ready(scatter.static_friction),
        "velocity_m_s": json_ready(scatter.v_m_s[pick]),
        "force_n": json_ready(scatter.force_n[pick]),
    }


def _segment_dict(segment: Segment, max_points: int | None) -> dict[str, Any]:
    out = {f.name: json_ready(getattr(segment, f.name)) for f in fields(segment) if f.name != "series"}
    series = segment.series
    stride = dia.decimation_stride(series.t_s.size, max_points)
    pick = slice(None, None, stride)
    out["diagram_stride"] = stride
    out["continuous_velocity_diagram"] = {
        "velocity_m_s": json_ready(series.v_m_s[pick]),
        "force_n": json_ready(series.force_n[pick]),
    }
    out["work_diagram"] = {"displacement_m": json_ready(series.x_m[pick]), "force_n": json_ready(series.force_n[pick])}
    return out


# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Channels:
    """The log's channels on the working grid, and how to map grid indices back to the log."""

    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    force_n: npt.NDArray[np.float64]
    v_m_s: npt.NDArray[np.float64] | None
    temperature_k: npt.NDArray[np.float64] | None
    base: TimeBase
    original_t_s: npt.NDArray[np.float64]

    def original_index(self, index: int, end: bool = False) -> int:
        """Index into the log as given of grid sample ``index`` (``end``: an exclusive end index)."""
        if self.base.method != "resampled":
            return int(index)
        if end:
            if index <= 0:
                return 0
            return int(np.searchsorted(self.original_t_s, self.t_s[index - 1], side="right"))
        index = min(int(index), self.t_s.size - 1)
        return int(np.searchsorted(self.original_t_s, self.t_s[index], side="left"))


def _array(name: str, value: npt.NDArray[np.float64] | None, size: int | None) -> npt.NDArray[np.float64]:
    if value is None:
        raise CharacterisationError(f"the log has no {name}")
    array = np.asarray(value, dtype=float)
    if array.ndim != 1:
        raise CharacterisationError(f"{name} must be one-dimensional, got shape {array.shape}")
    if size is not None and array.size != size:
        raise CharacterisationError(f"{name} has {array.size} samples, t_s has {size}")
    bad = np.flatnonzero(~np.isfinite(array))
    if bad.size:
        raise CharacterisationError(f"{name} has {bad.size} non-finite values, the first at sample {int(bad[0])}")
    return array


MAX_GRID_GROWTH = 4
"""Most samples a resampled uniform grid may have per row of the log [-]."""


def _channels(log: DynoLog, options: CharacteriseOptions) -> _Channels:
    if log.kind != "time_series":
        raise CharacterisationError(
            f"a {log.kind!r} log has no time series to characterise (its table is already a peak-velocity diagram)"
        )
    t = _array("t_s", log.t_s, None)
    n = t.size
    x = _array("x_m", log.x_m, n)
    force = _array("force_n", log.force_n, n)
    v = _array("v_m_s", log.v_m_s, n) if log.v_m_s is not None else None
    temperature = _array("temperature_k", log.temperature_k, n) if log.temperature_k is not None else None
    if n < 8:
        raise CharacterisationError(f"{n} samples are fewer than one cycle can have")
    steps = np.diff(t)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        raise CharacterisationError(
            f"time stamps must increase: t_s[{int(bad[0]) + 1}] = {t[bad[0] + 1]!r} s after {t[bad[0]]!r} s"
        )
    base = signals.time_base(t, jitter_tolerance=options.time_jitter_tolerance)
    if base.samples_used > MAX_GRID_GROWTH * n:
        # The uniform grid of a log with a long pause would hold far more samples than its rows,
        # and every later step (a random log's correlation simulates each one) would pay for them.
        gap = int(np.argmax(steps))
        raise CharacterisationError(
            f"resampling onto the median step {base.dt_s:.6g} s would make {base.samples_used} samples of "
            f"{n} rows (more than {MAX_GRID_GROWTH}x): the largest gap is {steps[gap]:.6g} s after "
            f"t_s[{gap}] = {t[gap]!r} s; split the log there"
        )
    if base.method != "resampled":
        return _Channels(t, x, force, v, temperature, base, t)
    grid = t[0] + base.dt_s * np.arange(base.samples_used, dtype=float)
    return _Channels(
        grid,
        signals.resample(t, base, x),
        signals.resample(t, base, force),
        signals.resample(t, base, v) if v is not None else None,
        signals.resample(t, base, temperature) if temperature is not None else None,
        base,
        t,
    )


def _window(options: CharacteriseOptions, period_s: float, dt_s: float) -> tuple[int, WindowFrom]:
    p = options.savgol_polyorder
    if options.savgol_window_samples is not None:
        return signals.odd_window(options.savgol_window_samples, p), "savgol_window_samples"
    if options.savgol_window_s is not None:
        return signals.odd_window(round(options.savgol_window_s / dt_s), p), "savgol_window_s"
    return signals.savgol_window_samples(
        period_s, dt_s, options.savgol_window_fraction_of_period, p
    ), "fraction_of_period"


def _velocity_window(
    options: CharacteriseOptions, period_s: float, dt_s: float, noise_m: float, stroke_m: float
) -> tuple[int, WindowFrom]:
    """The window of :func:`_window`, widened when a coarse or noisy position would pass more than
    0.5 % of the peak velocity (pi f stroke for a sine) into the velocity as noise (a quarter of the
    low-speed band's default lower edge, so the static-force fit sees the damper, not the
    quantisation), up to 1/5 of a period (where an order-3 fit is still within 4e-4 of a sine's
    peak velocity). An explicit window is kept as set."""
    window, window_from = _window(options, period_s, dt_s)
    if window_from != "fraction_of_period" or not noise_m > 0:
        return window, window_from
    p = options.savgol_polyorder
    target = 0.005 * math.pi * stroke_m / period_s
    widest = signals.odd_window(math.floor(0.2 * period_s / dt_s), p)
    candidate = window
    while candidate < widest:
        gain = float(np.linalg.norm(savgol_coeffs(candidate, p, deriv=1, delta=dt_s)))
        if noise_m * gain <= target:
            break
        candidate = signals.odd_window(max(candidate + 2, round(1.25 * candidate)), p)
    candidate = min(candidate, widest)
    return (candidate, "position_resolution") if candidate > window else (window, window_from)


def _drift(t_s: npt.NDArray[np.float64], temperature_k: npt.NDArray[np.float64] | None) -> TemperatureDrift | None:
    if temperature_k is None or temperature_k.size < 2:
        return None
    d = signals.channel_drift(t_s, temperature_k)
    return TemperatureDrift(d.start, d.end, d.mean, d.change, d.slope_per_s, d.duration_s)


def _static_friction(
    fit: LowSpeedFit | None, method: StaticForceMethod, static_force_n: float | None
) -> StaticFriction | None:
    if fit is None:
        return None
    f0c, f0r = fit.intercept_compression_n, fit.intercept_rebound_n
    static = 0.5 * (f0c + f0r) if static_force_n is None else static_force_n
    return StaticFriction(method, float(static), float(f0c - static), float(static - f0r), fit.stiffness_n_m, fit)


def _segment(
    index: int,
    ch: _Channels,
    crossings: npt.NDArray[np.float64],
    options: CharacteriseOptions,
    static_method: StaticForceMethod,
    static_force_n: float | None,
    noise_m: float,
) -> Segment:
    """Characterise the steady cycles between fractional grid indices crossings[0] .. crossings[-1]."""
    dt = ch.base.dt_s
    n = ch.t_s.size
    period_samples = np.diff(crossings)
    period_median = float(np.median(period_samples))
    x_span = ch.x_m[max(0, math.floor(crossings[0])) : math.ceil(crossings[-1]) + 1]
    window, window_from = _velocity_window(options, period_median * dt, dt, noise_m, float(np.ptp(x_span)))
    half_band = cyc.half_band_samples(period_median, options.peak_band_fraction)
    pad = max(window, math.ceil(0.25 * float(period_samples.max())) + half_band + 2)
    lo = max(0, math.floor(crossings[0]) - pad)
    hi = min(n, math.ceil(crossings[-1]) + pad + 1)
    x, force = ch.x_m[lo:hi], ch.force_n[lo:hi]
    p = options.savgol_polyorder
    column_ratio: float | None = None
    if ch.v_m_s is not None:
        v = ch.v_m_s[lo:hi]
        a = signals.savgol(v, window, p, 1, dt)
        source: Literal["log", "savitzky_golay"] = "log"
        inner = slice(math.ceil(crossings[0]) - lo, math.floor(crossings[-1]) - lo + 1)
        column_ratio = sanity.velocity_ratio(v[inner], signals.savgol(x, window, p, 1, dt)[inner])
    else:
        v = signals.savgol(x, window, p, 1, dt)
        a = signals.savgol(x, window, p, 2, dt)
        source = "savitzky_golay"
    s = crossings - lo  # local fractional indices of the cycle boundaries
    start, quarter = s[:-1], 0.25 * period_samples

    # Peaks: compression around the cycle's start, rebound around its middle, stroke ends inside.
    i_vc = cyc.window_extrema(v, np.floor(start - quarter), np.ceil(start + quarter) + 1, maximum=True)
    i_vr = cyc.window_extrema(v, np.floor(start + quarter), np.ceil(start + 3 * quarter) + 1, maximum=False)
    i_xh = cyc.window_extrema(x, np.floor(start), np.ceil(s[1:]) + 1, maximum=True)
    i_xl = cyc.window_extrema(x, np.floor(start), np.ceil(s[1:]) + 1, maximum=False)
    vc, du_c = cyc.quadratic_peaks(v, i_vc, half_band)
    vr, du_r = cyc.quadratic_peaks(v, i_vr, half_band)
    x_high, _ = cyc.quadratic_peaks(x, i_xh, half_band)
    x_low, _ = cyc.quadratic_peaks(x, i_xl, half_band)
    fc = cyc.quadratic_values(force, i_vc, half_band, du_c)
    fr = cyc.quadratic_values(force, i_vr, half_band, du_r)

    t_local = ch.t_s[lo:hi]
    t_cross = cyc.at_fraction(t_local, s)
    frequency = 1.0 / np.diff(t_cross)
    energy = dia.between(dia.cumulative_work(x, force), s)
    c_comp, c_reb = dia.cumulative_direction_integrals(v, force)
    area_c = -dia.between(c_comp, s)
    area_r = -dia.between(c_reb, s)
    stroke = x_high - x_low
    centre = float(np.mean(0.5 * (x_high + x_low)))

    i0, i1 = math.ceil(s[0]), math.floor(s[-1]) + 1
    temperature = ch.temperature_k[lo:hi][i0:i1].copy() if ch.temperature_k is not None else None
    series = SteadySeries(
        t_local[i0:i1].copy(), x[i0:i1].copy(), np.array(v[i0:i1]), np.array(a[i0:i1]), force[i0:i1].copy(), temperature
    )

    v_comp, v_reb = float(np.mean(vc)), float(np.mean(vr))
    band = options.low_speed_band_fraction
    fit = dia.low_speed_fit(
        series.v_m_s,
        series.force_n,
        series.x_m - centre,
        (band[0] * v_comp, band[1] * v_comp),
        (band[0] * -v_reb, band[1] * -v_reb),
        options.fit_gas_stiffness,
    )
    cycle_starts = np.ceil(crossings[:-1]).astype(np.int64)
    table = CycleTable(
        start_index=np.array([ch.original_index(int(i)) for i in cycle_starts], dtype=np.int64),
        start_s=t_cross[:-1],
        frequency_hz=frequency,
        stroke_m=stroke,
        peak_compression_velocity_m_s=vc,
        peak_rebound_velocity_m_s=vr,
        force_at_peak_compression_velocity_n=fc,
        force_at_peak_rebound_velocity_n=fr,
        energy_j=energy,
        hysteresis_area_compression_n_m_s=area_c,
        hysteresis_area_rebound_n_m_s=area_r,
    )
    energy_mean = float(np.mean(energy))
    return Segment(
        index=index,
        start_index=ch.original_index(lo + i0),
        end_index=ch.original_index(lo + i1, end=True),
        start_s=float(t_cross[0]),
        end_s=float(t_cross[-1]),
        cycle_count=table.count,
        frequency_hz=float(np.mean(frequency)),
        frequency_std_hz=float(np.std(frequency)),
        stroke_m=float(np.mean(stroke)),
        stroke_std_m=float(np.std(stroke)),
        centre_m=centre,
        peak_compression_velocity_m_s=v_comp,
        peak_rebound_velocity_m_s=v_reb,
        force_at_peak_compression_velocity_n=float(np.mean(fc)),
        force_at_peak_rebound_velocity_n=float(np.mean(fr)),
        energy_per_cycle_j=energy_mean,
        energy_per_cycle_std_j=float(np.std(energy)),
        mean_power_w=energy_mean * float(np.mean(frequency)),
        hysteresis_area_compression_n_m_s=float(np.mean(area_c)),
        hysteresis_area_rebound_n_m_s=float(np.mean(area_r)),
        static_friction=_static_friction(fit, static_method, static_force_n),
        temperature=_drift(series.t_s, series.temperature_k),
        velocity=VelocityEstimate(source, window, window * dt, p, window_from, column_ratio),
        cycles=table,
        series=series,
    )


def characterise(log: DynoLog, options: CharacteriseOptions | None = None) -> Characterisation:
    """Characterise a time-series dyno log: segments, steady cycles, diagrams, energy, hysteresis,
    static force and friction, temperature drift, physics sanity checks (module docstring). A log
    of constant-velocity runs comes back as ``kind="constant_velocity"`` with its plateaus, a log
    without steady cycles as ``kind="random"`` with its force-velocity scatter. Raises
    :class:`CharacterisationError` for a log without motion or with bad time stamps."""
    options = options or CharacteriseOptions()
    ch = _channels(log, options)
    warnings: list[str] = []
    if ch.base.method == "resampled":
        warnings.append(
            f"time steps vary by up to {100 * ch.base.max_step_deviation:.3g} % of the median "
            f"{ch.base.dt_s:.6g} s; channels were linearly resampled onto a uniform grid"
        )
    elif ch.base.method == "median_dt":
        warnings.append(
            f"time steps jitter by up to {100 * ch.base.max_step_deviation:.3g} %; "
            f"derivatives use the median step {ch.base.dt_s:.6g} s"
        )
    warnings += sanity.sample_rate(
        sanity.stated_sample_rates(log.metadata, log.detected), ch.base.sample_rate_hz, options.sample_rate_tolerance
    )

    plateau_settings = _plateau_settings(options)
    search = ramps.find_plateaus(ch.t_s, ch.x_m, ch.force_n, ch.base.dt_s, plateau_settings)
    if search.is_constant_velocity(plateau_settings):
        return _constant_velocity(log, ch, options, search, warnings)

    # Midstroke crossings of the whole log (the midrange of the 0.5 / 99.5 percentiles).
    x = ch.x_m
    low, high = np.percentile(x, [0.5, 99.5])
    centre, half_range = 0.5 * (low + high), 0.5 * (high - low)
    step = cyc.quantisation_step(x)
    sigma = max(signals.noise_std(x), step / math.sqrt(12.0))
    hysteresis = max(options.crossing_hysteresis_fraction * half_range, 4.0 * sigma, 2.0 * step)
    if not half_range > 0 or hysteresis >= 0.8 * half_range:
        raise CharacterisationError(
            f"no cyclic motion: displacement half range {half_range:.3g} m against noise {sigma:.3g} m"
        )
    crossings = cyc.upward_crossings(x, centre, hysteresis)
    if crossings.size < 2:
        raise CharacterisationError("the log is shorter than one complete cycle (fewer than two midstroke crossings)")
    t_cross = cyc.at_fraction(ch.t_s, crossings)
    period = np.diff(t_cross)
    half_band = cyc.half_band_samples(float(np.median(np.diff(crossings))), options.peak_band_fraction)
    strokes = cyc.cycle_strokes(x, crossings, half_band)
    tol_period, tol_stroke = _cycle_tolerances(x, crossings, period, strokes, ch.base.dt_s, sigma, step, options)

    runs = cyc.steady_runs(period, strokes, tol_period, stroke_tolerance=tol_stroke)
    # A run is steady when it neither drifts (a sweep) nor fails to repeat itself (random motion).
    similarity = {
        r: _similarity(x, crossings, r)
        for r in runs
        if r[1] - r[0] >= options.min_cycles_per_segment
        and cyc.relative_drift(period[r[0] : r[1]]) <= float(np.max(tol_period[r[0] : r[1]]))
        and cyc.relative_drift(strokes[r[0] : r[1]]) <= float(np.max(tol_stroke[r[0] : r[1]]))
    }
    accepted = [r for r, value in similarity.items() if value >= options.periodicity_threshold]
    peak: tuple[float, int] | None = None
    if not accepted:
        # Fewer steady cycles than a segment needs: a short periodic log keeps its longest run, but
        # only when the whole motion repeats itself; anything else is no cycle at all.
        mean_period = float(np.median(np.diff(crossings)))
        peak = cyc.autocorrelation_peak(x, max(2, round(0.25 * mean_period)), round(4.0 * mean_period))
        longest = max(runs, key=lambda r: r[1] - r[0]) if runs else None
        if longest is not None and peak[0] >= options.periodicity_threshold:
            accepted = [longest]
            similarity[longest] = _similarity(x, crossings, longest)
            warnings.append(
                f"no {options.min_cycles_per_segment} consecutive steady cycles; "
                f"using the longest steady run ({longest[1] - longest[0]} cycles)"
            )
    detection = CycleDetection(
        crossings=int(crossings.size),
        position_step_m=step,
        noise_m=sigma,
        hysteresis_m=float(hysteresis),
        period_tolerance=float(np.max(tol_period)),
        stroke_tolerance=float(np.max(tol_stroke)),
        self_similarity=tuple(float(similarity[r]) for r in accepted),
        autocorrelation_peak=None if peak is None else peak[0],
        autocorrelation_period_s=None if peak is None else peak[1] * ch.base.dt_s,
    )
    if not accepted:
        return _random(log, ch, options, crossings, detection, warnings)

    # Static force from a rest near midstroke, or as given.
    static_method = options.static_force_method
    static_force_n: float | None = options.static_force_n
    if static_method == "rest":
        window = max(1, round(options.rest_min_duration_s / ch.base.dt_s))
        resting = signals.rest_mask(x, window, max(10.0 * sigma, 0.01 * half_range))
        resting &= np.abs(x - centre) <= 0.1 * half_range
        if int(resting.sum()) >= window:
            static_force_n = float(np.median(ch.force_n[resting]))
        else:
            warnings.append(
                f"no rest of {options.rest_min_duration_s} s near midstroke; static force from the "
                "symmetric-friction assumption instead"
            )
            static_method = "symmetric_friction"

    segments = tuple(
        _segment(k, ch, crossings[a : b + 1], options, static_method, static_force_n, sigma)
        for k, (a, b) in enumerate(accepted)
    )
    for segment in segments:
        if segment.static_friction is None:
            warnings.append(f"segment {segment.index}: too few low-speed samples for the static force and friction")

    with_fit = [sg for sg in segments if sg.static_friction is not None]
    slowest = (
        min(with_fit, key=lambda sg: sg.peak_compression_velocity_m_s - sg.peak_rebound_velocity_m_s)
        if with_fit
        else None
    )
    static_friction = slowest.static_friction if slowest is not None else None
    static_for_net = static_friction.static_force_n if static_friction is not None else 0.0
    if static_friction is None:
        warnings.append("no static force estimated; net PVP forces equal the measured ones")
    warnings += _sanity(ch, options, segments, static_friction, centre, half_range, sigma)

    return Characterisation(
        samples=int(log.samples),
        duration_s=float(ch.original_t_s[-1] - ch.original_t_s[0]),
        time_base=ch.base,
        velocity_source="log" if ch.v_m_s is not None else "savitzky_golay",
        segments=segments,
        trimmed=_trimmed(ch, crossings.size - 1, accepted, segments),
        peak_velocity_diagram=_pvp(segments, static_for_net),
        static_friction=static_friction,
        static_friction_segment=slowest.index if slowest is not None else None,
        temperature=_drift(
            ch.original_t_s, None if log.temperature_k is None else np.asarray(log.temperature_k, float)
        ),
        warnings=tuple(warnings),
        options=options,
        kind="periodic",
        detection=detection,
    )


def _cycle_tolerances(
    x: npt.NDArray[np.float64],
    crossings: npt.NDArray[np.float64],
    period_s: npt.NDArray[np.float64],
    stroke_m: npt.NDArray[np.float64],
    dt_s: float,
    sigma_m: float,
    step_m: float,
    options: CharacteriseOptions,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Per-cycle relative tolerances of period and stroke: ``steady_tolerance``, or what the
    position reading itself blurs, whichever is larger, the blur capped at 5 %.

    A crossing is placed to within (resolution / slope) [s], the resolution being one position step
    (or sqrt(12) noise sigmas); a cycle's period carries two crossings. A stroke end is placed to
    within one step. Margins of 1.5 cover the fit's own error; the 5 % cap keeps a slow random
    crossing from admitting anything (the self-similarity test stands behind it)."""
    resolution = max(step_m, math.sqrt(12.0) * sigma_m)
    j = np.clip(np.floor(crossings).astype(np.int64), 0, x.size - 2)
    slope = np.maximum(np.abs(x[j + 1] - x[j]), resolution) / dt_s
    blur_s = resolution / slope
    period_blur = 1.5 * (blur_s[:-1] + blur_s[1:]) / period_s
    stroke_blur = 1.5 * resolution / np.maximum(stroke_m, resolution)
    cap = 0.05
    tol = options.steady_tolerance
    return np.maximum(tol, np.minimum(period_blur, cap)), np.maximum(tol, np.minimum(stroke_blur, cap))


def _similarity(x: npt.NDArray[np.float64], crossings: npt.NDArray[np.float64], run: tuple[int, int]) -> float:
    a, b = run
    bounds = crossings[a : b + 1]
    return cyc.self_similarity(x, float(bounds[0]), float(bounds[-1]), float(np.median(np.diff(bounds))))


def _random(
    log: DynoLog,
    ch: _Channels,
    options: CharacteriseOptions,
    crossings: npt.NDArray[np.float64],
    detection: CycleDetection,
    warnings: list[str],
) -> Characterisation:
    """A log without steady cycles: its force-velocity scatter (with the scatter's own low-speed
    static fit), no segment, no log-level static force."""
    dt = ch.base.dt_s
    duration = float(ch.t_s[-1] - ch.t_s[0])
    crossing_hz = (crossings.size - 1) / float(ch.t_s[round(crossings[-1])] - ch.t_s[round(crossings[0])])
    low, high = np.percentile(ch.x_m, [0.5, 99.5])
    window, window_from = _velocity_window(options, 1.0 / crossing_hz, dt, detection.noise_m, float(high - low))
    p = options.savgol_polyorder
    source: Literal["log", "savitzky_golay"] = "log" if ch.v_m_s is not None else "savitzky_golay"
    v = ch.v_m_s if ch.v_m_s is not None else signals.savgol(ch.x_m, window, p, 1, dt)
    a = signals.savgol(ch.v_m_s, window, p, 1, dt) if ch.v_m_s is not None else signals.savgol(ch.x_m, window, p, 2, dt)
    scatter = ForceVelocityScatter(
        ch.t_s.copy(),
        ch.x_m.copy(),
        np.array(v),
        ch.force_n.copy(),
        VelocityEstimate(source, window, window * dt, p, window_from),
        float(crossing_hz),
        np.array(a),
        _scatter_static(np.asarray(v), ch.force_n, ch.x_m - 0.5 * float(low + high), options),
    )
    peak = detection.autocorrelation_peak
    if scatter.static_friction is None:
        warnings.append(
            "too few low-speed samples in one direction of the scatter for its static force: a correlation "
            "compares the measured force as it is"
        )
    warnings.append(
        f"no steady cycles: the motion does not repeat itself (autocorrelation peak "
        f"{0.0 if peak is None else peak:.2f}, a periodic run is above {options.periodicity_threshold:g}; "
        f"{crossings.size} midstroke crossings over {duration:.4g} s at varying period or stroke); "
        "characterised as random excitation: the force-velocity scatter, no cycles; a static force only from "
        "the scatter's low-speed fit (scatter.static_friction)"
    )
    return Characterisation(
        samples=int(log.samples),
        duration_s=float(ch.original_t_s[-1] - ch.original_t_s[0]),
        time_base=ch.base,
        velocity_source=source,
        segments=(),
        trimmed=(),
        peak_velocity_diagram=_pvp((), 0.0),
        static_friction=None,
        static_friction_segment=None,
        temperature=_drift(
            ch.original_t_s, None if log.temperature_k is None else np.asarray(log.temperature_k, float)
        ),
        warnings=tuple(warnings),
        options=options,
        kind="random",
        detection=detection,
        scatter=scatter,
    )


def _scatter_static(
    v_m_s: npt.NDArray[np.float64],
    force_n: npt.NDArray[np.float64],
    x_rel_m: npt.NDArray[np.float64],
    options: CharacteriseOptions,
) -> StaticFriction | None:
    """Static force and friction of a random log: the low-speed fit of a segment's CVP over the
    whole scatter, its band ``low_speed_band_fraction`` of the 99th percentile of the speed in
    each direction (a random motion has no peak velocity; the percentile ignores a stray spike).
    ``symmetric_friction`` unless the static force is given; a rest reading is not looked for."""
    band = options.low_speed_band_fraction
    comp, reb = v_m_s[v_m_s > 0], -v_m_s[v_m_s < 0]
    if comp.size == 0 or reb.size == 0:
        return None
    top_c, top_r = float(np.percentile(comp, 99.0)), float(np.percentile(reb, 99.0))
    fit = dia.low_speed_fit(
        v_m_s,
        force_n,
        x_rel_m,
        (band[0] * top_c, band[1] * top_c),
        (band[0] * top_r, band[1] * top_r),
        options.fit_gas_stiffness,
    )
    method: StaticForceMethod = "given" if options.static_force_method == "given" else "symmetric_friction"
    return _static_friction(fit, method, options.static_force_n)


def _plateau_settings(options: CharacteriseOptions) -> ramps.PlateauSettings:
    return ramps.PlateauSettings(
        polyorder=options.savgol_polyorder,
        speed_tolerance=options.plateau_speed_tolerance,
        min_duration_s=options.plateau_min_duration_s,
        min_stroke_m=options.plateau_min_stroke_m,
        min_coverage=options.constant_velocity_min_coverage,
    )


def _constant_velocity(
    log: DynoLog, ch: _Channels, options: CharacteriseOptions, search: ramps.PlateauSearch, warnings: list[str]
) -> Characterisation:
    """A log of constant-velocity runs: one force-velocity point per plateau (:mod:`app.dyno.ramps`)."""
    plateaus = tuple(
        dataclasses.replace(
            pl, start_index=ch.original_index(pl.start_index), end_index=ch.original_index(pl.end_index, end=True)
        )
        for pl in search.plateaus
    )
    search = dataclasses.replace(search, plateaus=plateaus)
    runs = ramps.pair_runs(plateaus, 2.0 * options.plateau_speed_tolerance)
    stiffness = ramps.pooled_gas_stiffness(plateaus)
    rest: tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | None = None
    if options.static_force_method != "given":
        low, high = np.percentile(ch.x_m, [0.5, 99.5])
        sigma = max(signals.noise_std(ch.x_m), search.position_step_m / math.sqrt(12.0))
        window = max(1, round(options.rest_min_duration_s / ch.base.dt_s))
        resting = signals.rest_mask(ch.x_m, window, max(10.0 * sigma, 0.005 * float(high - low)))
        if int(resting.sum()) >= window:
            rest = (ch.x_m[resting], ch.force_n[resting])
    static, static_warnings = ramps.static_force(search, runs, stiffness, rest, options.static_force_n)
    warnings.append(
        f"constant-velocity runs: {len(plateaus)} plateaus of constant speed cover "
        f"{100 * search.coverage:.0f} % of the moving samples; one force-velocity point each, no cycles"
    )
    warnings += static_warnings
    if static is not None and static.friction_compression_n is not None and static.friction_rebound_n is not None:
        warnings += sanity.friction(
            None, static.friction_compression_n, static.friction_rebound_n, options.friction_tolerance_n
        )
    by = {pl.index: pl for pl in plateaus}
    static_n = 0.0 if static is None else static.static_force_n

    def column(side: int, name: str, sign: float = 1.0) -> npt.NDArray[np.float64]:
        picked = [r[side] for r in runs]
        return np.array([math.nan if i is None else sign * getattr(by[i], name) for i in picked])

    fc, fr = column(0, "force_at_midstroke_n"), column(1, "force_at_midstroke_n")
    stroke = np.array([float(np.mean([by[i].stroke_m for i in r if i is not None])) for r in runs])
    pvp = MeasuredPeakVelocityDiagram(
        segment_index=np.arange(len(runs), dtype=np.int64),
        frequency_hz=np.full(len(runs), math.nan),
        stroke_m=stroke,
        compression_velocity_m_s=column(0, "speed_m_s"),
        compression_force_n=fc,
        rebound_velocity_m_s=column(1, "speed_m_s", -1.0),
        rebound_force_n=fr,
        compression_force_net_n=fc - static_n,
        rebound_force_net_n=fr - static_n,
        static_force_n=static_n,
    )
    return Characterisation(
        samples=int(log.samples),
        duration_s=float(ch.original_t_s[-1] - ch.original_t_s[0]),
        time_base=ch.base,
        velocity_source="savitzky_golay",
        segments=(),
        trimmed=(),
        peak_velocity_diagram=pvp,
        static_friction=None,
        static_friction_segment=None,
        temperature=_drift(
            ch.original_t_s, None if log.temperature_k is None else np.asarray(log.temperature_k, float)
        ),
        warnings=tuple(warnings),
        options=options,
        kind="constant_velocity",
        constant_velocity=ramps.ConstantVelocity(search, runs, stiffness, static),
    )


def _sanity(
    ch: _Channels,
    options: CharacteriseOptions,
    segments: tuple[Segment, ...],
    static_friction: StaticFriction | None,
    centre_m: float,
    half_range_m: float,
    sigma_m: float,
) -> list[str]:
    """The physics sanity checks of :mod:`app.dyno.sanity` on a periodic characterisation."""
    out: list[str] = []
    for sg in segments:
        if sg.static_friction is not None:
            out += sanity.friction(
                sg.index,
                sg.static_friction.friction_compression_n,
                sg.static_friction.friction_rebound_n,
                options.friction_tolerance_n,
            )
        out += sanity.energy(sg.index, sg.energy_per_cycle_j)
        out += sanity.velocity_column(sg.index, sg.velocity.column_to_dx_dt, options.velocity_column_tolerance)
    if static_friction is not None and static_friction.method != "rest":
        window = max(1, round(options.rest_min_duration_s / ch.base.dt_s))
        first = min(sg.start_index for sg in segments)
        last = max(sg.end_index for sg in segments)
        if ch.base.method == "resampled":  # segment indices are of the log as given
            first = int(np.searchsorted(ch.t_s, ch.original_t_s[min(first, ch.original_t_s.size - 1)]))
            last = int(np.searchsorted(ch.t_s, ch.original_t_s[min(last, ch.original_t_s.size - 1)]))
        rest = sanity.rest_reading(ch.x_m, ch.force_n, window, max(10.0 * sigma_m, 0.01 * half_range_m), first, last)
        if rest is not None:
            force_at_rest, x_rest, where = rest
            # The gas force at the rest position differs from midstroke's by the gas stiffness.
            stiffness = static_friction.gas_stiffness_n_m or 0.0
            at_midstroke = force_at_rest - stiffness * (x_rest - centre_m)
            out += sanity.static_against_rest(
                static_friction.static_force_n,
                at_midstroke,
                where,
                options.static_rest_tolerance_n,
                options.static_rest_tolerance_fraction,
                static_friction.low_speed_fit.samples_compression + static_friction.low_speed_fit.samples_rebound,
            )
    return out


def _pvp(segments: tuple[Segment, ...], static_force_n: float) -> MeasuredPeakVelocityDiagram:
    def column(name: str) -> npt.NDArray[np.float64]:
        return np.array([getattr(sg, name) for sg in segments], dtype=float)

    fc, fr = column("force_at_peak_compression_velocity_n"), column("force_at_peak_rebound_velocity_n")
    return MeasuredPeakVelocityDiagram(
        segment_index=np.array([sg.index for sg in segments], dtype=np.int64),
        frequency_hz=column("frequency_hz"),
        stroke_m=column("stroke_m"),
        compression_velocity_m_s=column("peak_compression_velocity_m_s"),
        compression_force_n=fc,
        rebound_velocity_m_s=column("peak_rebound_velocity_m_s"),
        rebound_force_n=fr,
        compression_force_net_n=fc - static_force_n,
        rebound_force_net_n=fr - static_force_n,
        static_force_n=float(static_force_n),
    )


def _trimmed(
    ch: _Channels, cycle_count: int, runs: list[tuple[int, int]], segments: tuple[Segment, ...]
) -> tuple[TrimmedRange, ...]:
    """The complement of the segments in the log, with the detected cycles that are in no segment
    (``runs`` are the segments' half-open ranges of cycle indices, of ``cycle_count`` cycles)."""
    n_log = ch.original_t_s.size
    bounds = [(sg.start_index, sg.end_index, a, b) for sg, (a, b) in zip(segments, runs, strict=True)]
    bounds.append((n_log, n_log, cycle_count, cycle_count))
    out: list[TrimmedRange] = []
    cursor, cycle_cursor = 0, 0
    for k, (start, end, first_cycle, end_cycle) in enumerate(bounds):
        if start > cursor:
            reason: Literal["start-up", "transition", "stop"] = (
                "start-up" if k == 0 else ("stop" if k == len(bounds) - 1 else "transition")
            )
            out.append(
                TrimmedRange(
                    cursor,
                    start,
                    float(ch.original_t_s[cursor]),
                    float(ch.original_t_s[start - 1]),
                    reason,
                    max(0, first_cycle - cycle_cursor),
                )
            )
        cursor, cycle_cursor = max(cursor, end), max(cycle_cursor, end_cycle)
    return tuple(out)
