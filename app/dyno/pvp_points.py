"""Measured peak-velocity points against the model's exact ones (thesis section 2.3).

A peak-velocity diagram (PVP) is one point per test and direction: the force at the test's peak
velocity. A vendor's force-velocity table, a series of constant-frequency runs and a series of
constant-velocity runs all come down to such points, so all of them correlate here: for every point
the model runs the sine test that has that peak velocity (amplitude ``A`` given per point or for the
whole request, frequency ``v / (2 pi A)``) through :func:`app.physics.diagrams.peak_velocity_diagram`
and reads its force at peak velocity. Forces are compared without the static (gas) force, as the
thesis plots them: the measured points' ``static_force_n`` is taken off first.

The percentage error is relative to the measured force's magnitude: an engineer reads "the model is
8 % soft at 0.3 m/s in rebound" against what the dyno showed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from app.physics import AdjusterSettings, DamperInputError, DamperParameters, Effects, PeakVelocitySeries, SolverOptions
from app.physics.diagrams import peak_velocity_diagram
from app.physics.solver import Monitor

DIRECTIONS = ("compression", "rebound")
MAX_POINTS = 400
"""Points of one correlation [-]: each is one batched sine test of the model."""
MODEL_CYCLES = 2
"""Cycles of each model test [-]; the force is read on the last, so a start-up transient of a model
with states (valve dynamics, compressibility) is not read."""
MODEL_STEPS_PER_CYCLE = 400
"""Steps of each model cycle [-]: the peak of a sine is sampled exactly at t = 0 and T/2."""


@dataclass(frozen=True)
class MeasuredPoints:
    """Measured PVP points of one setting, per direction.

    Velocities are peak speeds (magnitudes) [m/s]; forces signed as the thesis (compression positive,
    rebound negative) and as measured, i.e. including ``static_force_n`` [N]. ``*_amplitude_m`` is the
    amplitude of the test behind each point [m] when it is known (a run of a series), None to use
    the request's amplitude (a table). ``label`` names the setting (a table's names row, a series'
    name).
    """

    label: str
    compression_velocity_m_s: npt.NDArray[np.float64]
    compression_force_n: npt.NDArray[np.float64]
    rebound_velocity_m_s: npt.NDArray[np.float64]
    rebound_force_n: npt.NDArray[np.float64]
    static_force_n: float = 0.0
    compression_amplitude_m: npt.NDArray[np.float64] | None = None
    rebound_amplitude_m: npt.NDArray[np.float64] | None = None
    run_labels: dict[str, list[str]] = field(default_factory=dict)

    @property
    def count(self) -> int:
        return int(self.compression_velocity_m_s.size + self.rebound_velocity_m_s.size)


@dataclass(frozen=True)
class PointsCorrelation:
    """Per point and direction: velocity [m/s], amplitude of the model test [m], measured and model
    force without the static force [N], error measured - model [N] and in % of the measured force;
    per direction and overall: RMSE [N], mean and largest |error| [%]."""

    label: str
    static_force_n: float
    points: dict[str, list[dict[str, Any]]]
    summary: dict[str, dict[str, float | int | None]]

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": "points",
            "label": self.label,
            "static_force_n": self.static_force_n,
            "points": self.points,
            "by_direction": {d: self.summary[d] for d in DIRECTIONS},
            "overall": self.summary["overall"],
        }


def _summary(errors_n: npt.NDArray[np.float64], percent: npt.NDArray[np.float64]) -> dict[str, float | int | None]:
    n = int(errors_n.size)
    finite = percent[np.isfinite(percent)]
    return {
        "n": n,
        "rmse_n": float(np.sqrt(np.mean(errors_n**2))) if n else None,
        "bias_n": float(np.mean(errors_n)) if n else None,
        "max_error_n": float(np.max(np.abs(errors_n))) if n else None,
        "mean_abs_error_percent": float(np.mean(np.abs(finite))) if finite.size else None,
        "max_abs_error_percent": float(np.max(np.abs(finite))) if finite.size else None,
    }


def _amplitudes(given: npt.NDArray[np.float64] | None, size: int, default_m: float, name: str) -> np.ndarray:
    if given is None:
        return np.full(size, default_m)
    if given.shape != (size,):
        raise DamperInputError(name, int(given.size), f"one amplitude per point ({size})")
    return np.asarray(given, dtype=float)


def correlate_points(
    damper: DamperParameters,
    settings: AdjusterSettings,
    measured: MeasuredPoints,
    amplitude_m: float = 0.0125,
    effects: Effects | None = None,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
) -> PointsCorrelation:
    """The model's force at each measured point's peak velocity, and the error.

    Parameters
    ----------
    damper, settings : DamperParameters, AdjusterSettings
        The damper and the adjuster settings the points were measured at.
    measured : MeasuredPoints
        The measured points, forces including ``measured.static_force_n`` [N].
    amplitude_m : float
        Amplitude of the model's sine test for points without their own [m] (half the stroke of a
        crank dyno's test; 12.5 mm by default, a 25 mm stroke).
    effects, options : Effects, SolverOptions, optional
        The model's effects and the solver's tolerances.
    monitor : callable, optional
        Handed to the batched solve: called with the fraction solved [-].

    Returns
    -------
    PointsCorrelation
        The points with model force and error [N, %], and the figures per direction and overall.

    Raises
    ------
    DamperInputError
        No points, more than :data:`MAX_POINTS`, a speed that is not positive and finite
        (``points.<direction>_velocity_m_s``), or an amplitude beyond the damper's travel
        (``motion.amplitude_m``).
    ConvergenceError
        A model test that did not converge.

    Examples
    --------
    Points made by the model itself correlate with no error; 20 N more in compression shows as such.

    >>> import numpy as np
    >>> from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset
    >>> from app.physics.diagrams import peak_velocity_diagram
    >>> damper = load_preset("cane-creek-double-barrel")
    >>> v = np.array([0.05, 0.2, 0.5])
    >>> model = peak_velocity_diagram(damper, AdjusterSettings(), PeakVelocitySeries(
    ...     amplitudes_m=[0.0125] * 3, frequencies_hz=list(v / (2 * np.pi * 0.0125)), cycles=2))
    >>> points = MeasuredPoints("mid", v, model.compression_force_n + 20.0, v, model.rebound_force_n)
    >>> c = correlate_points(damper, AdjusterSettings(), points)
    >>> round(c.summary["compression"]["rmse_n"], 6), round(c.summary["rebound"]["rmse_n"], 6)
    (20.0, 0.0)
    """
    if measured.count == 0:
        raise DamperInputError("points", 0, "at least one measured point")
    if measured.count > MAX_POINTS:
        raise DamperInputError("points", measured.count, f"at most {MAX_POINTS} points in one correlation")
    speeds = {"compression": measured.compression_velocity_m_s, "rebound": measured.rebound_velocity_m_s}
    given = {"compression": measured.compression_amplitude_m, "rebound": measured.rebound_amplitude_m}
    forces = {"compression": measured.compression_force_n, "rebound": measured.rebound_force_n}
    amplitudes: dict[str, np.ndarray] = {}
    for direction in DIRECTIONS:
        v = speeds[direction]
        if not np.all(np.isfinite(v) & (v > 0)):
            bad = float(v[~(np.isfinite(v) & (v > 0))][0])
            raise DamperInputError(f"points.{direction}_velocity_m_s", bad, "peak speeds must be positive and finite")
        amplitudes[direction] = _amplitudes(given[direction], v.size, amplitude_m, f"points.{direction}_amplitude_m")
    v_all = np.concatenate([speeds[d] for d in DIRECTIONS])
    a_all = np.concatenate([amplitudes[d] for d in DIRECTIONS])
    tests = sorted(set(zip(v_all.tolist(), a_all.tolist(), strict=True)))
    series = PeakVelocitySeries(
        amplitudes_m=[a for _, a in tests],
        frequencies_hz=[v / (2.0 * math.pi * a) for v, a in tests],
        cycles=MODEL_CYCLES,
        steps_per_cycle=MODEL_STEPS_PER_CYCLE,
    )
    model = peak_velocity_diagram(damper, settings, series, effects, options, monitor=monitor)
    row_of = {test: k for k, test in enumerate(tests)}
    model_by_direction = {"compression": model.compression_force_n, "rebound": model.rebound_force_n}
    points: dict[str, list[dict[str, Any]]] = {}
    summary: dict[str, dict[str, float | int | None]] = {}
    all_errors, all_percent = [], []
    for direction in DIRECTIONS:
        rows = [row_of[(v, a)] for v, a in zip(speeds[direction].tolist(), amplitudes[direction].tolist(), strict=True)]
        model_n = model_by_direction[direction][rows]
        measured_n = forces[direction] - measured.static_force_n
        error_n = measured_n - model_n
        with np.errstate(divide="ignore", invalid="ignore"):
            percent = np.where(measured_n != 0, 100.0 * error_n / np.abs(measured_n), np.nan)
        labels = measured.run_labels.get(direction, [])
        points[direction] = [
            {
                "velocity_m_s": float(speeds[direction][k]),
                "amplitude_m": float(amplitudes[direction][k]),
                "measured_force_n": float(measured_n[k]),
                "model_force_n": float(model_n[k]),
                "error_n": float(error_n[k]),
                "error_percent": None if not np.isfinite(percent[k]) else float(percent[k]),
                **({"run": labels[k]} if k < len(labels) else {}),
            }
            for k in range(speeds[direction].size)
        ]
        summary[direction] = _summary(error_n, percent)
        all_errors.append(error_n)
        all_percent.append(percent)
    summary["overall"] = _summary(np.concatenate(all_errors), np.concatenate(all_percent))
    return PointsCorrelation(measured.label, float(measured.static_force_n), points, summary)
