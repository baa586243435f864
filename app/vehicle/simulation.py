"""Time response of the quarter car (thesis eqs 2.1-2.2 with motion ratio, nonlinear damper, tyre damping).

State y = (z_s, z_us, z_s', z_us') [m, m, m/s, m/s], from rest at static equilibrium:

    v_d    = MR (z_us' - z_s')                                   damper velocity, > 0 = compression
    F_susp = MR F_damper(v_d) + k MR^2 (z_us - z_s)              on the sprung mass, up
    F_tyre = K_t (z_road - z_us) + C_t (z_road' - z_us')         tyre load variation, > 0 = more load
    m_s  z_s''  =  F_susp + F_s(t)                               (2.1)
    m_us z_us'' = -F_susp + F_tyre + F_us(t)                     (2.2)

Integration: scipy's ODE solvers stepped one step at a time (solve_ivp's own loop, with guards: see ``_Run``), LSODA by default, rtol 1e-8, with the analytic Jacobian
(the damper enters through its local slope dF/dv). Why an adaptive, stiffness-switching method and not
a fixed-step RK4:

* the system is stiff in ordinary use: the wheel-hop mode (about 17 Hz on the thesis car) and the real
  root (c MR^2 + C_t) / m_us of a damper's steep low-speed segment (a bleed slope of 6,000 N s/m on
  12 kg is about 500 1/s) sit far above the 1-3 Hz body mode, and a very stiff tyre (used to
  approximate a single-mass system) is stiffer still. An explicit fixed step would need its step set
  by hand below the stability limit of the stiffest of these; LSODA detects stiffness and switches
  between Adams and BDF, keeping the error to rtol wherever the damper is.
* the error is controlled: the accuracy of the step response is the tolerance asked for (the tests
  check it against the matrix-exponential solution), not a grid-refinement study.
* the input is discontinuous at known times (force and road steps, the ends of a bump): the run is
  split into segments at those times, so no step straddles a jump; within a segment the input is
  evaluated with its left limit at the segment's end. The damper table's kinks are handled by the
  error control. ``max_step`` is a tenth of the input's time scale (bump duration, sine period,
  shortest road wavelength over speed), so no input feature is stepped over.
* output on a uniform grid from the dense output of each segment, so metrics see equal weights.

Another method (Radau, BDF, DOP853, RK45) can be passed in :class:`SimulationOptions`.
An ideal road step with C_t > 0 makes the road velocity a Dirac impulse; it is applied exactly, as a
jump C_t dz / m_us of the unsprung velocity at the step (its infinite instantaneous tyre force is not
in the series).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, NoReturn

import numpy as np
import numpy.typing as npt
import scipy.integrate
from pydantic import Field

from app.physics.errors import DamperInputError

from ._strict import Strict
from .dampers import CharacteristicDamper, LinearDamper
from .errors import VehicleIntegrationError
from .excitations import ExcitationSignals, Iso8608Road, RoadBump, RoadStep, SineRoad, StepForce, UnsprungStepForce
from .metrics import response_metrics
from .modes import natural_frequencies
from .quarter_car import QuarterCar, linear_state_space
from .results import IntegrationStats, QuarterCarResult, QuarterCarSeries, ResponseMetrics

MAX_OUTPUT_SAMPLES = 2_000_000
"""Largest output grid one run may ask for [-]."""
MAX_INTEGRATOR_STEPS = 2_000_000
"""Most integrator steps one run may take [-]: refused at submission when forced by max_step_s or
estimated beyond it, and a run on its way past it stops with VehicleIntegrationError."""


class SimulationOptions(Strict):
    """How to integrate and sample one quarter-car run."""

    method: Literal["LSODA", "Radau", "BDF", "DOP853", "RK45"] = Field("LSODA", description="solve_ivp method.")
    rtol: float = Field(1e-8, ge=1e-12, lt=1e-2, description="Relative tolerance [-]; 1e-12 to 1e-2.")
    atol: float = Field(
        1e-12, ge=1e-15, le=1.0, description="Absolute tolerance on every state [m and m/s]; 1e-15 to 1."
    )
    max_step_s: float | None = Field(
        None,
        gt=0.0,
        le=120.0,
        description="Largest integrator step [s]; default a tenth of the input's time scale (none for steps).",
    )
    output_step_s: float | None = Field(
        None,
        gt=0.0,
        le=120.0,
        description="Output sample spacing [s]; default min(1 ms, wheel-hop period / 20, input time scale / 20).",
    )
    metrics_start_s: float = Field(
        0.0,
        ge=0.0,
        le=120.0,
        description="RMS, peak and time-above-knee metrics use t >= this [s] (skip a start-up transient).",
    )
    settling_band: float = Field(0.05, gt=0.0, lt=1.0, description="Settling band, fraction of the step [-].")


Excitations = StepForce | UnsprungStepForce | RoadStep | RoadBump | SineRoad | Iso8608Road
StateFunction = Callable[[float, npt.NDArray[np.float64]], npt.NDArray[np.float64]]
"""f(t [s], y) of the state y = (z_s, z_us, v_s, v_us): its rate, or its Jacobian."""


def simulate_quarter_car(
    car: QuarterCar,
    damper: LinearDamper | CharacteristicDamper,
    excitation: Excitations,
    duration_s: float,
    options: SimulationOptions | None = None,
    monitor: Callable[[float], None] | None = None,
) -> QuarterCarResult:
    """Integrate eqs 2.1-2.2 over [0, duration_s] [s] from rest; series, metrics and integrator statistics.

    Parameters
    ----------
    car : QuarterCar
        Masses [kg], spring and tyre rates [N/m], tyre damping [N s/m] and motion ratio [-] of
        the corner.
    damper : LinearDamper or CharacteristicDamper
        F = c v [N s/m], or a force-velocity table [m/s, N] (the damper model's peak-velocity
        diagram, thesis section 6.5).
    excitation : StepForce, UnsprungStepForce, RoadStep, RoadBump, SineRoad or Iso8608Road
        The input: a force on either mass [N, positive up] or a road profile [m, positive up].
    duration_s : float
        Length of the run [s], > 0.
    options : SimulationOptions, optional
        Integration method, tolerances, output step [s], largest step [s] and where the metrics
        start [s].
    monitor : callable, optional
        Called with the fraction of the run done [-] (0 to 1) between integrator steps: at the
        end of every segment and at least every ``MONITOR_INTERVAL_S`` of wall time. Whatever it
        raises propagates (the worker reports progress and stops a canceled run this way); it
        cannot change the result.

    Returns
    -------
    QuarterCarResult
        ``series``: the states [m, m/s], accelerations [m/s^2], road [m] and forces [N] on a
        uniform grid; ``metrics``: natural frequencies [Hz], damping ratios [-], for a step its
        final value [m], overshoot [%] and settling time [s], RMS and peak values; ``integration``:
        the integrator's method, tolerances, steps and evaluations.

    Raises
    ------
    DamperInputError
        A ``duration_s`` that is not a finite number > 0, or a run whose output samples or
        integrator steps would pass their bounds, naming the input that sets them.
    VehicleIntegrationError
        A state that turns non-finite, an integrator exception (an LU factorisation of a
        non-finite Jacobian) or a run heading past ``MAX_INTEGRATOR_STEPS``, naming the time and
        the segment.

    Examples
    --------
    The thesis car (section 2.1) with the 1530 N s/m damper (damping ratio 0.7) under a 200 N load
    transfer onto the corner: the body settles 11.67 mm lower (200 N through the spring and the
    tyre in series), overshooting by 9 %.

    >>> from app.vehicle import LinearDamper, StepForce, thesis_quarter_car
    >>> result = simulate_quarter_car(
    ...     thesis_quarter_car(), LinearDamper(coefficient_n_s_m=1530.0), StepForce(force_n=-200.0), 2.0
    ... )
    >>> m = result.metrics
    >>> round(m.final_z_sprung_m * 1000, 2), round(m.overshoot_percent, 1), round(m.settling_time_s, 2)
    (-11.67, 9.0, 0.27)
    >>> round(m.damping_ratio, 2), round(m.body_frequency_hz, 2)
    (0.7, 2.68)
    """
    options = options or SimulationOptions()
    if not (math.isfinite(duration_s) and duration_s > 0.0):
        raise DamperInputError("duration_s", duration_s, "must be a finite number > 0")
    signals = excitation.signals()
    samples, max_step = _run_size(car, signals, duration_s, options, excitation)
    grid = np.linspace(0.0, duration_s, samples)

    edges = sorted({0.0, duration_s, *(b for b in signals.breakpoints_s if 0.0 < b < duration_s)})
    states = np.empty((4, grid.size))
    y = np.zeros(4)
    run = _Run(monitor, duration_s, options)
    for k, (a, b) in enumerate(itertools.pairwise(edges)):
        for at, dz in signals.road_jumps_m:
            if at == a:
                y[3] += car.tyre_damping_n_s_m * dz / car.unsprung_mass_kg
        rhs, jac = _equations(car, damper, signals, a, b)
        last = k == len(edges) - 2
        inside = np.flatnonzero((grid >= a) & ((grid <= b) if last else (grid < b)))
        y = run.segment(k, rhs, jac, a, b, y, max_step, grid, inside, states)

    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is found below and named
        series = _series(car, damper, signals, grid, states)
        metrics = response_metrics(
            car, damper, series, signals.step, start_s=options.metrics_start_s, settling_band=options.settling_band
        )
    _check_outputs_finite(series, metrics, run, duration_s)
    stats = IntegrationStats(
        method=options.method,
        rtol=options.rtol,
        atol=options.atol,
        max_step_s=max_step,
        segments=len(edges) - 1,
        steps=run.steps,
        rhs_evaluations=run.nfev,
        jacobian_evaluations=run.njev,
    )
    return QuarterCarResult(series=series, metrics=metrics, integration=stats)


def _check_outputs_finite(series: QuarterCarSeries, metrics: ResponseMetrics, run: _Run, duration_s: float) -> None:
    """A finite state can still give forces, accelerations or RMS values that overflow (a response
    of 1e298 m/s^2 squares to infinity): the run fails naming the first such output instead of
    storing infinities (JSON nulls) as a result."""
    bad = next((name for name, column in series.columns().items() if not np.all(np.isfinite(column))), None)
    if bad is None:
        bad = next(
            (
                name
                for name, value in dataclasses.asdict(metrics).items()
                if isinstance(value, float) and not math.isfinite(value)
            ),
            None,
        )
    if bad is not None:
        run._fail(
            duration_s, f"{bad} is not finite: the response overflows (an input or a car beyond any physical range)"
        )


MONITOR_INTERVAL_S = 0.25
"""Longest wall time between two calls of a run's monitor [s] (plus one integrator step)."""
STALL_CHECK_STEPS = 10_000
"""Every this many steps of a segment, its pace is projected to the segment's end [-]."""
STALL_FACTOR = 4.0
"""A run whose projected steps exceed this times MAX_INTEGRATOR_STEPS stops at once [-]."""

_SOLVERS = {
    "LSODA": scipy.integrate.LSODA,
    "Radau": scipy.integrate.Radau,
    "BDF": scipy.integrate.BDF,
    "DOP853": scipy.integrate.DOP853,
    "RK45": scipy.integrate.RK45,
}


class _Run:
    """The integrator's step loop, with the guards ``solve_ivp`` does not have.

    The loop is solve_ivp's own (one ``OdeSolver.step`` after another), but each step's dense
    output is sampled on the output grid at once and dropped, so memory does not grow with the
    steps, and after every step: the state is checked finite, the step count against
    ``MAX_INTEGRATOR_STEPS`` (and, every ``STALL_CHECK_STEPS``, the pace projected to the segment's
    end: a step size collapsed to nothing fails in seconds, not at the job's timeout), and the
    monitor is called when due.
    """

    def __init__(self, monitor: Callable[[float], None] | None, duration_s: float, options: SimulationOptions) -> None:
        self.monitor, self.duration_s, self.options = monitor, duration_s, options
        self.steps = self.nfev = self.njev = 0
        self.segment_index = self.segment_steps = 0
        self.reported_at = time.monotonic()

    def segment(
        self,
        k: int,
        rhs: StateFunction,
        jac: StateFunction,
        a: float,
        b: float,
        y: npt.NDArray[np.float64],
        max_step: float,
        grid: npt.NDArray[np.float64],
        inside: npt.NDArray[np.int64],
        states: npt.NDArray[np.float64],
    ) -> npt.NDArray[np.float64]:
        """Integrate [a, b] from ``y``, write the state at ``grid[inside]`` into ``states``; the end state."""
        opts = self.options
        self.segment_index, self.segment_steps = k, 0
        extra = {} if opts.method in ("RK45", "DOP853") else {"jac": jac}
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # checked below, step by step
            try:
                solver = _SOLVERS[opts.method](rhs, a, y, b, rtol=opts.rtol, atol=opts.atol, max_step=max_step, **extra)
            except (ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
                self._fail(a, f"the integrator could not start: {type(exc).__name__}: {exc}")
            times, sampled = grid[inside], 0
            while solver.status == "running":
                try:
                    message = solver.step()
                except (ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
                    self._fail(solver.t, f"{type(exc).__name__}: {exc} (the state or its Jacobian is not finite)")
                if solver.status == "failed":
                    self._fail(solver.t, str(message))
                self.segment_steps += 1
                self.steps += 1
                if not np.all(np.isfinite(solver.y)):
                    self._fail(solver.t, "the state is not finite (an input or a response beyond any physical range)")
                if self.steps > MAX_INTEGRATOR_STEPS:
                    self._fail(solver.t, f"the run took more than MAX_INTEGRATOR_STEPS = {MAX_INTEGRATOR_STEPS} steps")
                if self.segment_steps % STALL_CHECK_STEPS == 0:
                    self._check_pace(solver.t, a, b)
                end = sampled + int(np.searchsorted(times[sampled:], solver.t, side="right"))
                if end > sampled:
                    states[:, inside[sampled:end]] = solver.dense_output()(times[sampled:end])
                    sampled = end
                if self.monitor is not None and time.monotonic() - self.reported_at >= MONITOR_INTERVAL_S:
                    self._report(solver.t)
            self.nfev += int(solver.nfev)
            self.njev += int(solver.njev)
        if sampled < inside.size:  # grid points a rounding beyond the last step: not expected, but never garbage
            states[:, inside[sampled:]] = solver.y[:, None]
        if self.monitor is not None:
            self._report(b)
        return np.array(solver.y, dtype=float)

    def _check_pace(self, t: float, a: float, b: float) -> None:
        done = t - a
        projected = math.inf if done <= 0.0 else self.segment_steps * (b - a) / done
        # Far past the cap, not just past it: the first steps of a segment are short, and a run
        # estimated near the cap must not fail on its start-up's pace.
        if self.steps - self.segment_steps + projected > STALL_FACTOR * MAX_INTEGRATOR_STEPS:
            self._fail(
                t,
                f"at this pace the segment needs ~{projected:.3g} steps; the run may take at most "
                f"MAX_INTEGRATOR_STEPS = {MAX_INTEGRATOR_STEPS} (the step size collapsed: an input or a "
                f"car beyond any physical range, or a tolerance too tight)",
            )

    def _report(self, t: float) -> None:
        if self.monitor is not None:  # every caller checked already; this tells the type checker
            self.monitor(min(max(t / self.duration_s, 0.0), 1.0))
        self.reported_at = time.monotonic()

    def _fail(self, t: float, reason: str) -> NoReturn:
        opts = self.options
        raise VehicleIntegrationError(
            time_s=float(t),
            segment=self.segment_index,
            steps=self.segment_steps,
            method=opts.method,
            rtol=opts.rtol,
            atol=opts.atol,
            reason=reason,
        )


@dataclass(frozen=True)
class RunEstimate:
    """What a run will ask of the integrator, estimated before integrating (see :func:`check_run_size`).

    Attributes
    ----------
    steps : float
        Estimated accepted integrator steps [-].
    seconds : float
        Estimated wall time of the integration on one core [s] (``STEP_COST_S`` per step).
    fastest_hz : float
        Fastest content the integrator must follow: the wheel-hop mode or the input [Hz].
    field : str
        The input that sets ``fastest_hz`` (or ``duration_s``), for an error that names it.
    """

    steps: float
    seconds: float
    fastest_hz: float
    field: str


STEPS_PER_PERIOD = {"LSODA": 100.0, "RK45": 65.0, "DOP853": 20.0, "Radau": 290.0, "BDF": 190.0}
"""Accepted steps per period of the fastest content, per method, at rtol 1e-8 [-]: 1.3-1.9x the
most measured over a step force, a stiff tyre (460 Hz hop), a 50 Hz sine road, ISO 8608 roads and
a bump (bench/vehicle_estimate.py; a sustained sine is the worst, a step response needs a fifth)."""
STEP_COST_S = {"LSODA": 40e-6, "RK45": 150e-6, "DOP853": 300e-6, "Radau": 450e-6, "BDF": 320e-6}
"""Wall time of one accepted step per method on one core of the reference machine [s] (measured
with a linear damper and a sine road; a characteristic damper costs about the same)."""
BROADBAND_CONTENT_FACTOR = 0.65
"""Steps per period of an ISO 8608 road's highest spatial frequency, as a fraction of a sine's
[-]: its power falls as n^-w, so the integrator follows its top less closely (measured 0.2-0.63
of the envelope per method; DOP853 the most)."""
ISO8608_COMPONENTS_PER_STEP_COST = 250.0
"""An ISO 8608 road of this many sinusoids doubles a step's cost [-] (1000 components: 5x, measured)."""
EXPLICIT_STABILITY_LIMIT = {"RK45": 3.3, "DOP853": 6.0}
"""|lambda h| an explicit method stays stable within [-]: its steps are at least duration |lambda_max| / this."""
_TIME_SCALE_FIELDS = {
    "road_step": "excitation.rise_time_s",
    "road_bump": "excitation.length_m",
    "sine_road": "excitation.frequency_hz",
    "iso8608_road": "excitation.max_spatial_frequency_cycles_m",
}
"""The input field that sets each excitation's time scale (and so its content and default max step)."""


def check_run_size(
    car: QuarterCar,
    excitation: Excitations,
    duration_s: float,
    options: SimulationOptions | None = None,
    damper: LinearDamper | CharacteristicDamper | None = None,
) -> RunEstimate:
    """Refuse (DamperInputError) a run whose output grid, forced integrator steps or estimated
    steps are beyond the limits, without integrating; else its :class:`RunEstimate`. The service
    checks this at submission (and compares ``seconds`` with its own limit).

    The estimate: steps = duration x fastest content [Hz] x ``STEPS_PER_PERIOD[method]`` x
    (1e-8 / rtol)^(1/5) for tighter tolerances (a 5th-order error per step), at least the steps
    ``max_step_s`` forces and, for an explicit method, duration x |lambda_max| / its stability
    limit (lambda_max from the linearised car with the damper's steepest slope; without a damper,
    of the undamped car).
    """
    options = options or SimulationOptions()
    signals = excitation.signals()
    _, max_step = _run_size(car, signals, duration_s, options, excitation)
    hop_hz = natural_frequencies(car).wheel_hop_hz
    fastest_hz, field = hop_hz, "car"
    if signals.time_scale_s and 1.0 / signals.time_scale_s > hop_hz:
        fastest_hz, field = 1.0 / signals.time_scale_s, _TIME_SCALE_FIELDS.get(excitation.kind, "excitation")
    method = options.method
    per_period = STEPS_PER_PERIOD[method]
    if isinstance(excitation, Iso8608Road) and field != "car":
        per_period *= BROADBAND_CONTENT_FACTOR
    steps = duration_s * fastest_hz * per_period * max(1.0, (1e-8 / options.rtol) ** 0.2)
    steps = max(steps, duration_s / max_step)
    if method in EXPLICIT_STABILITY_LIMIT:
        slope = 0.0 if damper is None else damper.steepest_slope_n_s_m()
        rate = float(np.max(np.abs(np.linalg.eigvals(linear_state_space(car, slope).a))))
        if duration_s * rate / EXPLICIT_STABILITY_LIMIT[method] > steps:
            steps, field = duration_s * rate / EXPLICIT_STABILITY_LIMIT[method], "options.method"
    cost = STEP_COST_S[method]
    if isinstance(excitation, Iso8608Road):
        cost *= 1.0 + excitation.components / ISO8608_COMPONENTS_PER_STEP_COST
    if steps > MAX_INTEGRATOR_STEPS:
        raise DamperInputError(
            field,
            _field_value(field, car, excitation, options),
            f"the run needs ~{steps:.3g} integrator steps ({duration_s:g} s of content up to {fastest_hz:.4g} Hz "
            f"with {method}); at most MAX_INTEGRATOR_STEPS = {MAX_INTEGRATOR_STEPS}: shorten duration_s or "
            f"slow the input",
        )
    return RunEstimate(steps=steps, seconds=steps * cost, fastest_hz=fastest_hz, field=field)


def _field_value(field: str, car: QuarterCar, excitation: Excitations | None, options: SimulationOptions) -> object:
    """The value of the input ``field`` names, for an error's ``value``."""
    if field == "car":
        return natural_frequencies(car).wheel_hop_hz
    if field == "options.method":
        return options.method
    return getattr(excitation, field.removeprefix("excitation."), None)


def _run_size(
    car: QuarterCar,
    signals: ExcitationSignals,
    duration_s: float,
    options: SimulationOptions,
    excitation: Excitations | None = None,
) -> tuple[int, float]:
    """(output samples, largest integrator step [s])."""
    # The field that sets the output step, for an error that names what the user can change.
    field = "options.output_step_s"
    if options.output_step_s is not None:
        dt = options.output_step_s
    else:
        try:
            hop_hz = natural_frequencies(car).wheel_hop_hz
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):  # matrices that overflowed
            hop_hz = math.nan
        if not (math.isfinite(hop_hz) and hop_hz > 0.0):
            raise DamperInputError(
                "car",
                hop_hz,
                "must have a positive, finite wheel-hop frequency: the masses and "
                "stiffnesses are out of any physical range",
            )
        dt, field = min((1e-3, "duration_s"), (1.0 / (20.0 * hop_hz), "car"))
        if signals.time_scale_s and signals.time_scale_s / 20.0 < dt:
            dt = signals.time_scale_s / 20.0
            field = _TIME_SCALE_FIELDS.get(excitation.kind, "excitation") if excitation is not None else "excitation"
    samples = duration_s / dt
    # past the bound (or infinite), n stands at the bound: the check below raises either way
    n = max(math.ceil(samples - 1e-9), 1) if samples < MAX_OUTPUT_SAMPLES else MAX_OUTPUT_SAMPLES
    if n + 1 > MAX_OUTPUT_SAMPLES:
        default = "" if field == "options.output_step_s" else " (the default output step; set options.output_step_s)"
        raise DamperInputError(
            field,
            dt if field == "options.output_step_s" else _field_value(field, car, excitation, options),
            f"gives an output step of {dt:.3g} s{default}: {samples + 1:.6g} samples over {duration_s} s; at most "
            f"{MAX_OUTPUT_SAMPLES}",
        )
    max_step = options.max_step_s or (signals.time_scale_s / 10.0 if signals.time_scale_s else math.inf)
    if duration_s / max_step > MAX_INTEGRATOR_STEPS:
        # The default max step is a tenth of the input's time scale: name that input, not the option.
        field = "options.max_step_s"
        if options.max_step_s is None and excitation is not None:
            field = _TIME_SCALE_FIELDS.get(excitation.kind, "excitation")
        raise DamperInputError(
            field,
            max_step if field == "options.max_step_s" else getattr(excitation, field.removeprefix("excitation."), None),
            f"forces at least {duration_s / max_step:.3g} "
            f"steps over {duration_s} s (max step {max_step:.3g} s); at most {MAX_INTEGRATOR_STEPS}",
        )
    return n + 1, max_step


def _equations(
    car: QuarterCar, damper: LinearDamper | CharacteristicDamper, signals: ExcitationSignals, a: float, b: float
) -> tuple[StateFunction, StateFunction]:
    """RHS and Jacobian of the state equations on the segment [a, b] (input at its left limit at b)."""
    ms, mus, mr = car.sprung_mass_kg, car.unsprung_mass_kg, car.motion_ratio
    kw, kt, ct = car.wheel_rate_n_m, car.tyre_stiffness_n_m, car.tyre_damping_n_s_m
    b_left = float(np.nextafter(b, a))
    road, fs, fus, law = signals.road, signals.sprung_force_n, signals.unsprung_force_n, damper.force_and_slope

    def rhs(t: float, y: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        t = min(max(t, a), b_left)
        zs, zus, vs, vus = y
        zr, vr = road(t)
        fd, _ = law(mr * (vus - vs))
        f_susp = mr * fd + kw * (zus - zs)
        f_tyre = kt * (float(zr) - zus) + ct * (float(vr) - vus)
        return np.array([vs, vus, (f_susp + float(fs(t))) / ms, (-f_susp + f_tyre + float(fus(t))) / mus])

    def jac(t: float, y: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        _, slope = law(mr * (y[3] - y[2]))
        c = mr * mr * slope
        return np.array(
            [
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
                [-kw / ms, kw / ms, -c / ms, c / ms],
                [kw / mus, -(kw + kt) / mus, c / mus, -(c + ct) / mus],
            ]
        )

    return rhs, jac


def _series(
    car: QuarterCar,
    damper: LinearDamper | CharacteristicDamper,
    signals: ExcitationSignals,
    t: npt.NDArray[np.float64],
    states: npt.NDArray[np.float64],
) -> QuarterCarSeries:
    zs, zus, vs, vus = states
    mr = car.motion_ratio
    zr, vr = (np.asarray(x, dtype=float) * np.ones_like(t) for x in signals.road(t))
    fs = np.asarray(signals.sprung_force_n(t), dtype=float) * np.ones_like(t)
    fus = np.asarray(signals.unsprung_force_n(t), dtype=float) * np.ones_like(t)
    vd = mr * (vus - vs)
    fd = damper.force_n(vd)
    f_susp = mr * fd + car.wheel_rate_n_m * (zus - zs)
    f_tyre = car.tyre_stiffness_n_m * (zr - zus) + car.tyre_damping_n_s_m * (vr - vus)
    return QuarterCarSeries(
        t_s=t,
        z_sprung_m=zs,
        z_unsprung_m=zus,
        v_sprung_m_s=vs,
        v_unsprung_m_s=vus,
        a_sprung_m_s2=(f_susp + fs) / car.sprung_mass_kg,
        a_unsprung_m_s2=(-f_susp + f_tyre + fus) / car.unsprung_mass_kg,
        z_road_m=zr,
        v_road_m_s=vr,
        damper_travel_m=mr * (zus - zs),
        damper_velocity_m_s=vd,
        damper_force_n=fd,
        suspension_force_n=f_susp,
        tyre_load_variation_n=f_tyre,
        sprung_force_n=fs,
        unsprung_force_n=fus,
    )
