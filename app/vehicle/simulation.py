"""Time response of the quarter car (thesis eqs 2.1-2.2 with motion ratio, nonlinear damper, tyre damping).

State y = (z_s, z_us, z_s', z_us') [m, m, m/s, m/s], from rest at static equilibrium:

    v_d    = MR (z_us' - z_s')                                   damper velocity, > 0 = compression
    F_susp = MR F_damper(v_d) + k MR^2 (z_us - z_s)              on the sprung mass, up
    F_tyre = K_t (z_road - z_us) + C_t (z_road' - z_us')         tyre load variation, > 0 = more load
    m_s  z_s''  =  F_susp + F_s(t)                               (2.1)
    m_us z_us'' = -F_susp + F_tyre + F_us(t)                     (2.2)

Integration: ``scipy.integrate.solve_ivp``, LSODA by default, rtol 1e-8, with the analytic Jacobian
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

import itertools
import math
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat
from scipy.integrate import solve_ivp

from app.physics.errors import DamperInputError

from ._strict import Strict
from .dampers import CharacteristicDamper, LinearDamper
from .errors import VehicleIntegrationError
from .excitations import ExcitationSignals, Iso8608Road, RoadBump, RoadStep, SineRoad, StepForce, UnsprungStepForce
from .metrics import response_metrics
from .modes import natural_frequencies
from .quarter_car import QuarterCar
from .results import IntegrationStats, QuarterCarResult, QuarterCarSeries

MAX_OUTPUT_SAMPLES = 2_000_000
"""Largest output grid one run may ask for [-]."""
MAX_INTEGRATOR_STEPS = 2_000_000
"""Most integrator steps a max_step_s may force [-]: past it a run takes hours, not seconds."""


class SimulationOptions(Strict):
    """How to integrate and sample one quarter-car run."""

    method: Literal["LSODA", "Radau", "BDF", "DOP853", "RK45"] = Field("LSODA", description="solve_ivp method.")
    rtol: float = Field(1e-8, gt=0.0, lt=1e-2, description="Relative tolerance [-].")
    atol: float = Field(1e-12, gt=0.0, description="Absolute tolerance on every state [m and m/s].")
    max_step_s: PositiveFloat | None = Field(
        None, description="Largest integrator step [s]; default a tenth of the input's time scale (none for steps)."
    )
    output_step_s: PositiveFloat | None = Field(
        None,
        description="Output sample spacing [s]; default min(1 ms, wheel-hop period / 20, input time scale / 20).",
    )
    metrics_start_s: NonNegativeFloat = Field(
        0.0, description="RMS, peak and time-above-knee metrics use t >= this [s] (skip a start-up transient)."
    )
    settling_band: float = Field(0.05, gt=0.0, lt=1.0, description="Settling band, fraction of the step [-].")


Excitations = StepForce | UnsprungStepForce | RoadStep | RoadBump | SineRoad | Iso8608Road


def simulate_quarter_car(
    car: QuarterCar,
    damper: LinearDamper | CharacteristicDamper,
    excitation: Excitations,
    duration_s: float,
    options: SimulationOptions | None = None,
) -> QuarterCarResult:
    """Integrate eqs 2.1-2.2 over [0, duration_s] [s] from rest; series, metrics and integrator statistics."""
    options = options or SimulationOptions()
    if not (math.isfinite(duration_s) and duration_s > 0.0):
        raise DamperInputError("duration_s", duration_s, "must be a finite number > 0")
    signals = excitation.signals()
    samples, max_step = _run_size(car, signals, duration_s, options)
    grid = np.linspace(0.0, duration_s, samples)

    edges = sorted({0.0, duration_s, *(b for b in signals.breakpoints_s if 0.0 < b < duration_s)})
    states = np.empty((4, grid.size))
    y = np.zeros(4)
    steps = nfev = njev = 0
    for k, (a, b) in enumerate(itertools.pairwise(edges)):
        for at, dz in signals.road_jumps_m:
            if at == a:
                y[3] += car.tyre_damping_n_s_m * dz / car.unsprung_mass_kg
        rhs, jac = _equations(car, damper, signals, a, b)
        sol = solve_ivp(
            rhs, (a, b), y, method=options.method, rtol=options.rtol, atol=options.atol, max_step=max_step,
            dense_output=True, **({} if options.method in ("RK45", "DOP853") else {"jac": jac}),
        )
        if sol.status != 0:
            raise VehicleIntegrationError(
                time_s=float(sol.t[-1]), segment=k, steps=len(sol.t) - 1, method=options.method,
                rtol=options.rtol, atol=options.atol, reason=str(sol.message),
            )
        last = k == len(edges) - 2
        inside = (grid >= a) & ((grid <= b) if last else (grid < b))
        if np.any(inside):
            states[:, inside] = sol.sol(grid[inside])
        y = sol.y[:, -1].copy()
        steps += len(sol.t) - 1
        nfev += int(sol.nfev)
        njev += int(sol.njev)

    series = _series(car, damper, signals, grid, states)
    metrics = response_metrics(
        car, damper, series, signals.step, start_s=options.metrics_start_s, settling_band=options.settling_band
    )
    stats = IntegrationStats(
        method=options.method, rtol=options.rtol, atol=options.atol, max_step_s=max_step,
        segments=len(edges) - 1, steps=steps, rhs_evaluations=nfev, jacobian_evaluations=njev,
    )
    return QuarterCarResult(series=series, metrics=metrics, integration=stats)


def check_run_size(car: QuarterCar, excitation: Excitations, duration_s: float,
                   options: SimulationOptions | None = None) -> None:
    """Refuse (DamperInputError) a run whose output grid or forced integrator steps are beyond the
    limits, without integrating: the service checks this at submission."""
    _run_size(car, excitation.signals(), duration_s, options or SimulationOptions())


def _run_size(car: QuarterCar, signals: ExcitationSignals, duration_s: float,
              options: SimulationOptions) -> tuple[int, float]:
    """(output samples, largest integrator step [s])."""
    if options.output_step_s is not None:
        dt = options.output_step_s
    else:
        try:
            hop_hz = natural_frequencies(car).wheel_hop_hz
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):  # matrices that overflowed
            hop_hz = math.nan
        if not (math.isfinite(hop_hz) and hop_hz > 0.0):
            raise DamperInputError("car", hop_hz, "must have a positive, finite wheel-hop frequency: the masses and "
                                   "stiffnesses are out of any physical range")
        dt = min(1e-3, 1.0 / (20.0 * hop_hz))
        if signals.time_scale_s:
            dt = min(dt, signals.time_scale_s / 20.0)
    samples = duration_s / dt
    n = max(math.ceil(samples - 1e-9), 1) if samples < MAX_OUTPUT_SAMPLES else math.inf
    if n + 1 > MAX_OUTPUT_SAMPLES:
        raise DamperInputError(
            "options.output_step_s", dt,
            f"gives {samples + 1:.6g} samples over {duration_s} s; at most {MAX_OUTPUT_SAMPLES}",
        )
    max_step = options.max_step_s or (signals.time_scale_s / 10.0 if signals.time_scale_s else math.inf)
    if duration_s / max_step > MAX_INTEGRATOR_STEPS:
        raise DamperInputError("options.max_step_s", max_step, f"forces at least {duration_s / max_step:.3g} steps "
                               f"over {duration_s} s; at most {MAX_INTEGRATOR_STEPS}")
    return n + 1, max_step


def _equations(car: QuarterCar, damper, signals: ExcitationSignals, a: float, b: float):
    """RHS and Jacobian of the state equations on the segment [a, b] (input at its left limit at b)."""
    ms, mus, mr = car.sprung_mass_kg, car.unsprung_mass_kg, car.motion_ratio
    kw, kt, ct = car.wheel_rate_n_m, car.tyre_stiffness_n_m, car.tyre_damping_n_s_m
    b_left = float(np.nextafter(b, a))
    road, fs, fus, law = signals.road, signals.sprung_force_n, signals.unsprung_force_n, damper.force_and_slope

    def rhs(t, y):
        t = min(max(t, a), b_left)
        zs, zus, vs, vus = y
        zr, vr = road(t)
        fd, _ = law(mr * (vus - vs))
        f_susp = mr * fd + kw * (zus - zs)
        f_tyre = kt * (float(zr) - zus) + ct * (float(vr) - vus)
        return np.array([vs, vus, (f_susp + float(fs(t))) / ms, (-f_susp + f_tyre + float(fus(t))) / mus])

    def jac(t, y):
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


def _series(car: QuarterCar, damper, signals: ExcitationSignals, t: np.ndarray, states: np.ndarray) -> QuarterCarSeries:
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
