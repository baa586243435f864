"""Solve one damper or a batch of configurations over a motion.

``simulate`` is the one-configuration entry point; ``solve_rows`` solves any number of packed
configurations as one compiled, parallel computation (never a Python loop around a scalar solve).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numba
import numpy as np

from . import kernel
from .errors import ConvergenceError, DamperInputError
from .motion import MotionArrays, SineMotion
from .packing import PASS_INERTANCE, pack
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions

_MAX_OPS = {
    kernel.S_PEAK_COMP: np.max,
    kernel.S_PEAK_REB: np.min,
    kernel.S_MAX_ITER: np.max,
    kernel.S_MIN_MARGIN: np.min,
    kernel.S_MAX_DP_PASSAGE: np.max,
    kernel.S_MAX_RE: np.max,
    kernel.S_MAX_LIFT_COMP: np.max,
    kernel.S_MAX_LIFT_REB: np.max,
    kernel.S_MAX_RESIDUAL_REL: np.max,
}


@dataclass(frozen=True)
class BatchSolution:
    """Raw solver output for N configurations over T steps.

    ``steps`` has shape (N, T, kernel.N_OUT) when per-step outputs were asked for, else None;
    ``summary`` has shape (N, kernel.N_SUM); ``solve_time_s`` is the wall time of the solve [s].
    """

    steps: np.ndarray | None
    summary: np.ndarray
    solve_time_s: float


def _as_batch(values: np.ndarray) -> np.ndarray:
    values = np.ascontiguousarray(values, dtype=float)
    return values[None, :] if values.ndim == 1 else values


def solve_rows(
    rows: np.ndarray,
    motion: MotionArrays,
    *,
    store_steps: bool = True,
    options: SolverOptions | None = None,
) -> BatchSolution:
    """Solve packed configurations ``rows`` (N, ROW_SIZE) over ``motion``.

    The motion's arrays are either 1-D (shared by every configuration) or (N, T), one row each.
    Raises :class:`ConvergenceError` naming the configuration, step, time, residual and tolerance
    of the first step that did not converge.
    """
    options = options or SolverOptions()
    rows = np.ascontiguousarray(np.atleast_2d(rows), dtype=float)
    t, x, v, a = (_as_batch(arr) for arr in (motion.t_s, motion.x_m, motion.v_m_s, motion.a_m_s2))
    n_cfg, n_steps = rows.shape[0], t.shape[1]
    coupled = bool(np.any(rows[:, PASS_INERTANCE] > 0.0))
    chunks = 1 if coupled else max(1, min(n_steps // 64, math.ceil(2 * numba.get_num_threads() / n_cfg)))
    items = n_cfg * chunks
    out = np.empty((n_cfg, n_steps, kernel.N_OUT) if store_steps else (1, 1, kernel.N_OUT))
    summ = np.empty((items, kernel.N_SUM))
    fail = np.empty((items, kernel.N_FAIL))
    start = time.perf_counter()
    kernel.solve_batch(
        rows, t, x, v, a, motion.periodic, chunks, options.step_tolerance, options.residual_tolerance,
        options.max_iterations, store_steps, out, summ, fail,
    )
    elapsed = time.perf_counter() - start
    failed = np.flatnonzero(fail[:, kernel.F_STEP] >= 0)
    if failed.size:
        item = int(failed[0])
        cfg, step = item // chunks, int(fail[item, kernel.F_STEP])
        raise ConvergenceError(
            configuration=cfg,
            step=step,
            time_s=float(t[0 if t.shape[0] == 1 else cfg, step]),
            residual_m3_s=float(fail[item, kernel.F_RESIDUAL]),
            tolerance_m3_s=float(fail[item, kernel.F_TOLERANCE]),
            iterations=int(fail[item, kernel.F_ITERATIONS]),
        )
    summary = _reduce_chunks(summ.reshape(n_cfg, chunks, kernel.N_SUM))
    return BatchSolution(steps=out if store_steps else None, summary=summary, solve_time_s=elapsed)


def _reduce_chunks(partial: np.ndarray) -> np.ndarray:
    """Combine per-chunk summaries (N, chunks, N_SUM) into one row per configuration."""
    if partial.shape[1] == 1:
        return partial[:, 0, :].copy()
    reduced = partial.sum(axis=1)
    for column, op in _MAX_OPS.items():
        reduced[:, column] = op(partial[:, :, column], axis=1)
    return reduced


def simulate(
    damper: DamperParameters,
    settings: AdjusterSettings | None = None,
    motion: SineMotion | MotionArrays | None = None,
    effects: Effects | None = None,
    options: SolverOptions | None = None,
):
    """Solve one damper at one setting over a motion; returns a :class:`~.results.SimulationResult`."""
    from .results import SimulationResult

    settings = settings or AdjusterSettings()
    effects = effects or Effects()
    motion = motion or SineMotion(amplitude_m=0.013, frequency_hz=3.2)
    arrays = motion if isinstance(motion, MotionArrays) else motion.sample()
    check_travel(damper, arrays)
    row = pack(damper, settings, effects)
    solution = solve_rows(row, arrays, store_steps=True, options=options)
    return SimulationResult.from_solution(damper, settings, effects, row, arrays, solution)


def check_travel(damper: DamperParameters, motion: MotionArrays) -> None:
    """The displacement must stay within half the stroke (raises :class:`DamperInputError`)."""
    check_reach(damper, float(np.max(np.abs(motion.x_m))))


def check_reach(damper: DamperParameters, reach_m: float) -> None:
    """`check_travel` for a motion known by its largest displacement from mid-stroke, reach_m [m]."""
    if reach_m > damper.stroke_m / 2 + 1e-12:
        raise DamperInputError(
            "motion.amplitude_m", reach_m, f"displacement must stay within half the stroke ({damper.stroke_m / 2:g} m)"
        )
