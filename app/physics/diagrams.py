"""Characteristic diagrams of a damper (thesis section 2.3).

Continuous-velocity (CVP) and work diagrams come from one solve; the peak-velocity diagram (PVP)
takes the force at peak velocity of several sine tests, solved as one batch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kernel
from .arrays import AnyArray, FloatArray
from .motion import MotionArrays, PeakVelocitySeries
from .packing import pack
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions
from .results import SimulationResult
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
    monitor : callable, optional
        Called with the fraction of the steps solved [-] in [0, 1] as the batched solve goes (see
        :func:`.solver.solve_rows`); whatever it raises propagates. The same bits with or without it.
    """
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
    last_cycle = (series.cycles - 1) * series.steps_per_cycle
    peak_c, peak_r = last_cycle, last_cycle + series.steps_per_cycle // 2
    forces = solution.stored_steps()[:, :, kernel.O_FORCE_NET]
    return PeakVelocityDiagram(
        amplitude_m=np.array(series.amplitudes_m),
        frequency_hz=np.array(series.frequencies_hz),
        peak_velocity_m_s=np.array([t.peak_velocity_m_s for t in tests]),
        compression_force_n=forces[:, peak_c],
        rebound_force_n=forces[:, peak_r],
    )
