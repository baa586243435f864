"""Characteristic diagrams of a damper (thesis section 2.3).

Continuous-velocity (CVP) and work diagrams come from one solve; the peak-velocity diagram (PVP)
takes the force at peak velocity of several sine tests, solved as one batch.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import kernel
from .arrays import AnyArray, FloatArray
from .budget import budget_point, step_budget
from .motion import MotionArrays, PeakVelocitySeries
from .packing import pack
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions
from .results import MOTION_COLUMNS, STEP_COLUMNS, SimulationResult, layout_columns
from .solver import Monitor, check_travel, solve_rows


def continuous_velocity_diagram(result: SimulationResult) -> dict[str, AnyArray]:
    """CVP: force without the static gas force against velocity, every step [m/s, N]."""
    return {"velocity_m_s": result.v_m_s, "force_n": result.force_net_n}


def work_diagram(result: SimulationResult) -> dict[str, AnyArray]:
    """Work diagram: force without the static gas force against displacement [m, N]."""
    return {"displacement_m": result.x_m, "force_n": result.force_net_n}


@dataclass(frozen=True)
class PeakVelocityDiagram:
    """Force at the peak velocity of each sine test; rebound forces are negative (thesis sign)."""

    amplitude_m: FloatArray
    frequency_hz: FloatArray
    peak_velocity_m_s: FloatArray
    compression_force_n: FloatArray
    rebound_force_n: FloatArray

    def arrays(self) -> dict[str, np.ndarray]:
        """One value per test, in the order of the series [m, Hz, m/s, N, N]."""
        return {
            "amplitude_m": self.amplitude_m,
            "frequency_hz": self.frequency_hz,
            "peak_velocity_m_s": self.peak_velocity_m_s,
            "compression_force_n": self.compression_force_n,
            "rebound_force_n": self.rebound_force_n,
        }

    def summary(self) -> dict[str, float | int]:
        """Tests [-] and the largest force of each direction [N] (rebound negative)."""
        return {
            "tests": int(self.peak_velocity_m_s.shape[0]),
            "peak_compression_force_n": float(np.max(self.compression_force_n)),
            "peak_rebound_force_n": float(np.min(self.rebound_force_n)),
        }


def peak_velocity_diagram(
    damper: DamperParameters,
    settings: AdjusterSettings,
    series: PeakVelocitySeries,
    effects: Effects | None = None,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
) -> PeakVelocityDiagram:
    """Solve every test of ``series`` at once and read force_net at peak compression velocity
    (t = 0 of x = A sin 2 pi f t) and peak rebound velocity (half a period later) of the last cycle.

    Parameters
    ----------
    damper : DamperParameters
        The damper, every field in SI units.
    settings : AdjusterSettings
        The four adjusters [clicks out, turns in].
    series : PeakVelocitySeries
        The sine tests: amplitude [m] and frequency [Hz] of each, cycles and steps a cycle [-].
    effects : Effects, optional
        Passage effects (twin tube); default both on.
    options : SolverOptions, optional
        Tolerances [-] and iteration limit [-] of every step (eqs 4.50-4.51).
    monitor : callable, optional
        Called with the fraction of the steps solved [-] in [0, 1] as the batched solve goes (see
        :func:`.solver.solve_rows`); whatever it raises propagates. The same bits with or without it.

    Returns
    -------
    PeakVelocityDiagram
        Per test its amplitude [m], frequency [Hz] and peak velocity 2 pi f A [m/s], and the force
        without the static gas force at peak compression and peak rebound velocity [N] (rebound
        negative).

    Raises
    ------
    DamperInputError
        A test whose amplitude passes half the stroke, or a setting beyond its adjuster's range.
    ConvergenceError
        A step of one test that did not converge (``configuration`` is the test's index).

    Examples
    --------
    Three 13 mm tests at 1, 3.2 and 6 Hz of the thesis damper at its mid settings:

    >>> from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset
    >>> series = PeakVelocitySeries(amplitudes_m=[0.013] * 3, frequencies_hz=[1.0, 3.2, 6.0])
    >>> diagram = peak_velocity_diagram(load_preset("cane-creek-double-barrel"), AdjusterSettings(), series)
    >>> for v, c, r in zip(diagram.peak_velocity_m_s, diagram.compression_force_n, diagram.rebound_force_n, strict=True):
    ...     print(f"{v:.3f} m/s: {c:.1f} N, {r:.1f} N")
    0.082 m/s: 289.9 N, -219.8 N
    0.261 m/s: 370.2 N, -283.2 N
    0.490 m/s: 510.7 N, -391.4 N
    """
    return _diagram(series, *_solve_series(damper, settings, series, effects, options, monitor))


def peak_velocity_diagram_with_budget(
    damper: DamperParameters,
    settings: AdjusterSettings,
    series: PeakVelocitySeries,
    effects: Effects | None = None,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
) -> tuple[PeakVelocityDiagram, dict[str, list[dict[str, Any]]]]:
    """:func:`peak_velocity_diagram` (the same solve, the same bits) and its pressure-drop budget:
    per direction one :func:`.budget.budget_point` per test, at the steps whose force the diagram
    reads, in the order of the series (docs/physics.md 15): which element sets the force at each
    peak velocity. Arguments, errors and the diagram as :func:`peak_velocity_diagram`'s."""
    row, motion, steps = _solve_series(damper, settings, series, effects, options, monitor)
    peak_c, peak_r = _peak_steps(series)
    points: dict[str, list[dict[str, Any]]] = {"compression": [], "rebound": []}
    for i in range(steps.shape[0]):
        picked = [peak_c, peak_r]
        arrays: dict[str, AnyArray] = {name: getattr(motion, name)[i, picked] for name in MOTION_COLUMNS}
        arrays.update({name: steps[i, picked, column] for name, column in STEP_COLUMNS.items()})
        # A base valve's outputs and a compressible twin tube's other circuit, which the budget reads.
        arrays.update({name: steps[i, picked, column] for name, column in layout_columns(row).items()})
        budget = step_budget(arrays, row)
        test = {"amplitude_m": float(series.amplitudes_m[i]), "frequency_hz": float(series.frequencies_hz[i])}
        points["compression"].append({**test, **budget_point(budget, arrays, 0, peak_c)})
        points["rebound"].append({**test, **budget_point(budget, arrays, 1, peak_r)})
    return _diagram(series, row, motion, steps), points


def _peak_steps(series: PeakVelocitySeries) -> tuple[int, int]:
    """Steps of peak compression (t = 0) and peak rebound velocity of each test's last cycle."""
    last_cycle = (series.cycles - 1) * series.steps_per_cycle
    return last_cycle, last_cycle + series.steps_per_cycle // 2


def _solve_series(
    damper: DamperParameters,
    settings: AdjusterSettings,
    series: PeakVelocitySeries,
    effects: Effects | None,
    options: SolverOptions | None,
    monitor: Monitor | None,
) -> tuple[FloatArray, MotionArrays, FloatArray]:
    """(packed row, stacked motion, per-step outputs (tests, steps, kernel.N_OUT)) of the series."""
    tests = series.tests()
    samples = [test.sample() for test in tests]
    for sample in samples:
        check_travel(damper, sample)
    stacked = MotionArrays(
        t_s=np.stack([s.t_s for s in samples]),
        x_m=np.stack([s.x_m for s in samples]),
        v_m_s=np.stack([s.v_m_s for s in samples]),
        a_m_s2=np.stack([s.a_m_s2 for s in samples]),
        periodic=True,
        cycles=float(series.cycles),
    )
    row = pack(damper, settings, effects or Effects())
    rows = np.repeat(row[None, :], len(tests), axis=0)
    solution = solve_rows(rows, stacked, store_steps=True, options=options, monitor=monitor)
    return row, stacked, solution.stored_steps()


def _diagram(
    series: PeakVelocitySeries, row: FloatArray, motion: MotionArrays, steps: FloatArray
) -> PeakVelocityDiagram:
    peak_c, peak_r = _peak_steps(series)
    forces = steps[:, :, kernel.O_FORCE_NET]
    return PeakVelocityDiagram(
        amplitude_m=np.array(series.amplitudes_m),
        frequency_hz=np.array(series.frequencies_hz),
        peak_velocity_m_s=np.array([t.peak_velocity_m_s for t in series.tests()]),
        compression_force_n=forces[:, peak_c],
        rebound_force_n=forces[:, peak_r],
    )
