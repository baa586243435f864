"""Solve one damper or a batch of configurations over a motion.

``simulate`` is the one-configuration entry point; ``solve_rows`` solves any number of packed
configurations as one compiled, parallel computation (never a Python loop around a scalar solve).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np

from . import kernel, temperature_series
from .arrays import FloatArray, IntArray
from .errors import ConvergenceError
from .motion import DisplacementHistory, MotionArrays, SineMotion
from .packing import COMPLIANT, PASS_INERTANCE, VALVE_DYNAMICS, pack
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions
from .temperature import oil_data
from .travel import check_reach as check_reach
from .travel import check_travel as check_travel

if TYPE_CHECKING:
    from .results import SimulationResult

TIME_BLOCK_STEPS = 4096
"""Steps of one block of a configuration without fluid inertia [-]: its steps do not couple, so a
long one is cut into blocks marched in parallel. Fixed, so a configuration's results depend on its
motion alone, never on the thread count or on what shares its batch."""

MONITOR_STEP_SOLVES = 100_000
"""Step-solves between two calls of a solve's monitor [-]: ~20 ms of one core (bench/physics.py e),
so even MAX_STEPS_PER_SOLVE reports more than once, while each window costs a launch and, on two
threads, a wait for the slower one."""

MIN_WINDOW_STEPS = 256
"""Fewest steps of a monitored window [-]: re-entering a block costs about one step's time."""

Monitor = Callable[[float], None]


@dataclass(frozen=True)
class BatchSolution:
    """Raw solver output for N configurations over T steps.

    ``steps`` has shape (N, T, kernel.N_OUT) when per-step outputs were asked for, else None;
    ``summary`` has shape (N, kernel.N_SUM); ``solve_time_s`` is the wall time of the solve [s].
    """

    steps: FloatArray | None
    summary: FloatArray
    solve_time_s: float

    def stored_steps(self) -> FloatArray:
        """``steps``, which a solve with ``store_steps=False`` did not keep (then ValueError)."""
        if self.steps is None:
            raise ValueError("the solve kept no per-step outputs (store_steps=False)")
        return self.steps


@dataclass(frozen=True)
class RowSchedule:
    """Coefficient rows that change during the motion: window j's rows ``rows[j]`` (N, ROW_SIZE)
    hold for steps [starts[j], starts[j + 1]) (the last to the end); ``starts[0]`` is 0.

    The kernel reads one row per call, so a run whose coefficients change (a temperature series,
    :mod:`.temperature_series`) marches its windows in order, each continuing the block state of
    the one before; one window is exactly :func:`solve_rows`.
    """

    starts: IntArray
    rows: FloatArray

    @classmethod
    def constant(cls, rows: FloatArray) -> RowSchedule:
        rows = np.ascontiguousarray(np.atleast_2d(rows), dtype=float)
        return cls(starts=np.zeros(1, dtype=np.int64), rows=rows[None, :, :])

    def __post_init__(self) -> None:
        if self.rows.ndim != 3 or self.rows.shape[0] != self.starts.size or self.starts.size == 0:
            raise ValueError(f"{self.starts.size} window starts for rows of shape {self.rows.shape}")
        if self.starts[0] != 0 or np.any(np.diff(self.starts) <= 0):
            raise ValueError("window starts must begin at step 0 and increase")


def _as_batch(values: FloatArray) -> FloatArray:
    values = np.ascontiguousarray(values, dtype=float)
    return values[None, :] if values.ndim == 1 else values


def _work_items(rows: FloatArray, n_steps: int) -> tuple[IntArray, IntArray, IntArray, IntArray]:
    """(configuration, first step, end step) of every work item and each configuration's first item.

    A configuration with fluid inertia, a chamber-pressure state or valve dynamics is one item (each
    step needs the previous step's passage flow, pressure or valve lifts); one without is cut into
    blocks of TIME_BLOCK_STEPS steps.
    """
    # Fluid inertia, a chamber pressure that is a state (docs/physics.md 12.8) and the valve's
    # motion (12.10) couple the steps.
    coupled = (rows[:, PASS_INERTANCE] > 0.0) | (rows[:, COMPLIANT] > 0.5) | (rows[:, VALVE_DYNAMICS] > 0.5)
    blocks = np.where(coupled, 1, max(1, -(-n_steps // TIME_BLOCK_STEPS)))
    first_item = np.zeros(rows.shape[0] + 1, dtype=np.int64)
    np.cumsum(blocks, out=first_item[1:])
    item_cfg = np.repeat(np.arange(rows.shape[0], dtype=np.int64), blocks)
    block = np.arange(item_cfg.size, dtype=np.int64) - first_item[item_cfg]
    lo = np.where(coupled[item_cfg], 0, block * TIME_BLOCK_STEPS)
    hi = np.where(coupled[item_cfg], n_steps, np.minimum(lo + TIME_BLOCK_STEPS, n_steps))
    return item_cfg, lo.astype(np.int64), hi.astype(np.int64), first_item


def solve_rows(
    rows: FloatArray,
    motion: MotionArrays,
    *,
    store_steps: bool = True,
    options: SolverOptions | None = None,
    monitor: Monitor | None = None,
    parallel: bool = True,
) -> BatchSolution:
    """Solve packed configurations ``rows`` (N, ROW_SIZE) over ``motion``, as one batch.

    Parameters
    ----------
    rows : ndarray of float64
        Packed configurations, shape (N, ROW_SIZE) or (ROW_SIZE,): SI coefficients as
        :func:`.packing.pack` makes them (areas [m^2], conductances [m^3/s per sqrt(Pa)], preloads
        [N], lifts [m] ...).
    motion : MotionArrays
        Time [s], displacement [m], velocity [m/s] and acceleration [m/s^2], either 1-D (shared by
        every configuration) or (N, T), one row each.
    store_steps : bool, default True
        Keep the per-step outputs (else only the summaries).
    options : SolverOptions, optional
        Tolerances [-] and iteration limit [-] of every step (eqs 4.50-4.51); default
        ``SolverOptions()``.
    monitor : callable, optional
        Called with the fraction done [-] in [0, 1] after every window of about
        MONITOR_STEP_SOLVES step-solves, and with 1.0 at the end; whatever it raises stops the solve
        and propagates. The results are the same bits with or without it.
    parallel : bool, default True
        Spread the work over numba's threads (``numba.set_num_threads``); False solves on the
        calling thread alone, safe from many threads at once. The same bits either way.

    Returns
    -------
    BatchSolution
        ``steps`` (N, T, kernel.N_OUT) per-step outputs in the units of their columns (force [N],
        pressures [Pa gauge], flows [m^3/s], lift [m] ...; see ``kernel.O_*``), None unless
        ``store_steps``; ``summary`` (N, kernel.N_SUM), per configuration the peak forces without
        the static gas force [N], the work over the motion [J] and the solver's counts (see
        ``kernel.S_*``); ``solve_time_s``, the wall time of the compiled solve [s].

    Raises
    ------
    ConvergenceError
        Naming the configuration, step, time [s], residual and tolerance [m^3/s] of the first step
        that did not converge.

    Notes
    -----
    The results do not depend on the number of solver threads or on the other rows of the batch.

    Examples
    --------
    The compression bleed at 0, 12 and 24 clicks out, in one batch over a slow 13 mm sine
    (0.041 m/s peak, below the valves' knee), and each row's peak compression force [N]:

    >>> import numpy as np
    >>> from app.physics import AdjusterSettings, Effects, SineMotion, kernel, load_preset
    >>> from app.physics.packing import pack
    >>> damper = load_preset("cane-creek-double-barrel")
    >>> rows = np.stack([pack(damper, AdjusterSettings(ls_compression_clicks=c), Effects()) for c in (0, 12, 24)])
    >>> slow = SineMotion(amplitude_m=0.013, frequency_hz=0.5).sample()
    >>> solution = solve_rows(rows, slow, store_steps=False)
    >>> print(", ".join(f"{force:.1f}" for force in solution.summary[:, kernel.S_PEAK_COMP]))
    276.5, 264.4, 173.9
    """
    return solve_schedule(
        RowSchedule.constant(rows), motion, store_steps=store_steps, options=options, monitor=monitor, parallel=parallel
    )


def solve_schedule(
    schedule: RowSchedule,
    motion: MotionArrays,
    *,
    store_steps: bool = True,
    options: SolverOptions | None = None,
    monitor: Monitor | None = None,
    parallel: bool = True,
) -> BatchSolution:
    """:func:`solve_rows` over rows that change at the schedule's window starts [step index].

    Every step is solved with the rows of the window it falls in; the kernel's block state
    (previous passage flow, regime, unknown, direction) and its summary run on across a window's
    edge, so a schedule whose windows all hold the same rows gives the bits of :func:`solve_rows`.
    The blocks a configuration without fluid inertia is cut into are the same as there (they
    depend on the motion alone). Parameters, returns and errors as :func:`solve_rows`, whose
    ``rows`` is here ``schedule.rows[j]`` for window j.
    """
    options = options or SolverOptions()
    window_rows = [np.ascontiguousarray(rows, dtype=float) for rows in schedule.rows]
    t, x, v, a = (_as_batch(arr) for arr in (motion.t_s, motion.x_m, motion.v_m_s, motion.a_m_s2))
    n_cfg, n_steps = window_rows[0].shape[0], t.shape[1]
    window_ends = [*(int(start) for start in schedule.starts[1:]), n_steps]
    if schedule.starts.size > 1 and int(schedule.starts[-1]) >= n_steps:
        raise ValueError(f"the last window starts at step {int(schedule.starts[-1])} of {n_steps}")
    # Which items couple their steps is the first window's: inertance rho L / A stays > 0 whatever
    # the temperature, so every window agrees.
    item_cfg, item_lo, item_hi, first_item = _work_items(window_rows[0], n_steps)
    items = item_cfg.size
    out = np.empty((n_cfg, n_steps, kernel.N_OUT) if store_steps else (1, 1, kernel.N_OUT))
    summ = np.empty((items, kernel.N_SUM))
    fail = np.full((items, kernel.N_FAIL), -1.0)  # an item no window has reached yet has not failed
    state = np.empty((items, kernel.N_STATE))
    window = max(n_steps, 1) if monitor is None else max(MIN_WINDOW_STEPS, MONITOR_STEP_SOLVES // n_cfg)
    if monitor is not None and item_cfg.size > n_cfg:
        # Windows of whole time blocks, as many as the threads share evenly: a block cut by a
        # window, or a window a thread waits in, costs time (never bits).
        unit = TIME_BLOCK_STEPS * (numba.get_num_threads() if parallel else 1)
        window = -(-window // unit) * unit
    elapsed = 0.0
    # One work item has nothing to share, and waking the thread pool for it costs more than the
    # solve on a loaded machine (measured: a 1000-step cycle 12 ms instead of 0.9 ms at load 5 on
    # 2 cores); both kernels march the same items, so the bits are the same.
    solve = kernel.solve_batch if parallel and items > 1 else kernel.solve_batch_serial

    def march(w0: int, w1: int) -> None:
        if len(window_rows) == 1:  # solve_rows: one call a window of the monitor, as always
            march_rows(window_rows[0], w0, w1)
            return
        for rows, lo, hi in zip(window_rows, schedule.starts.tolist(), window_ends, strict=True):
            if max(w0, lo) < min(w1, hi):
                march_rows(rows, max(w0, lo), min(w1, hi))

    def march_rows(rows: FloatArray, w0: int, w1: int) -> None:
        nonlocal elapsed
        start = time.perf_counter()
        solve(
            rows,
            t,
            x,
            v,
            a,
            motion.periodic,
            item_cfg,
            item_lo,
            item_hi,
            w0,
            w1,
            options.step_tolerance,
            options.residual_tolerance,
            options.max_iterations,
            store_steps,
            out,
            summ,
            fail,
            state,
        )
        elapsed += time.perf_counter() - start

    for w0 in range(0, max(n_steps, 1), window):
        w1 = min(w0 + window, n_steps)
        march(w0, w1)
        if np.any(fail[:, kernel.F_STEP] >= 0):
            # A later row may fail earlier in time: the rest is marched so that the failure named
            # is the first row's, as without a monitor.
            if w1 < n_steps:
                march(w1, n_steps)
            _raise_first_failure(fail, item_cfg, t)
        if monitor is not None:
            monitor(w1 / n_steps if n_steps else 1.0)
    summary = np.empty((n_cfg, kernel.N_SUM))
    kernel.combine_blocks(summ, first_item, summary)
    return BatchSolution(steps=out if store_steps else None, summary=summary, solve_time_s=elapsed)


def _raise_first_failure(fail: FloatArray, item_cfg: IntArray, t: FloatArray) -> None:
    failed = np.flatnonzero(fail[:, kernel.F_STEP] >= 0)
    if failed.size:
        item = int(failed[0])
        cfg, step = int(item_cfg[item]), int(fail[item, kernel.F_STEP])
        raise ConvergenceError(
            configuration=cfg,
            step=step,
            time_s=float(t[0 if t.shape[0] == 1 else cfg, step]),
            residual_m3_s=float(fail[item, kernel.F_RESIDUAL]),
            tolerance_m3_s=float(fail[item, kernel.F_TOLERANCE]),
            iterations=int(fail[item, kernel.F_ITERATIONS]),
            reason=FAILURE_REASONS.get(int(fail[item, kernel.F_CAUSE]), ""),
        )


FAILURE_REASONS = {
    kernel.FAIL_COUPLING_JUMP: (
        "the two chambers have no coupled state here: the pressure one chamber's solve gives jumps across the "
        "other's, so the piston leak between them cannot balance (as where a valve's drop falls as it opens, its "
        "flow force outgrowing its spring, eq 4.21; docs/physics.md 12.8)"
    ),
}
"""What a kernel failure cause (kernel.FAIL_*) means, for the ConvergenceError's message."""


def simulate(
    damper: DamperParameters,
    settings: AdjusterSettings | None = None,
    motion: SineMotion | DisplacementHistory | MotionArrays | None = None,
    effects: Effects | None = None,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
    parallel: bool = True,
) -> SimulationResult:
    """Solve one damper at one setting over a motion.

    Parameters
    ----------
    damper : DamperParameters
        The damper, every field in SI units (lengths [m], areas [m^2], pressures [Pa], spring
        rates [N/m], masses [kg], forces [N]).
    settings : AdjusterSettings, optional
        The four adjusters [clicks out, turns in]; default 12 clicks and 2 turns each way.
    motion : SineMotion, DisplacementHistory or MotionArrays, optional
        The rod's motion: time [s], displacement [m] (+ = rod inserted), velocity [m/s]
        (+ = compression), acceleration [m/s^2]; default the 3.2 Hz, 13 mm sine of thesis section
        6.2 (0.26 m/s peak) in 1000 steps.
    effects : Effects, optional
        Viscous drop and fluid inertia of the external passage (twin tube); default both on. With
        ``temperature`` on, the oil and gas at ``temperature_k`` [K] (docs/physics.md 12.5).
    options : SolverOptions, optional
        Tolerances [-] and iteration limit [-] of every step (eqs 4.50-4.51).
    monitor : callable, optional
        Called with the fraction done [-] in [0, 1] after every window of about MONITOR_STEP_SOLVES
        time steps of the solve (~20 ms; whole time blocks without inertia), and with 1.0 at its
        end; whatever it raises (a cancel, say) stops the solve and propagates unchanged. The
        result is the same bits with or without it.
    parallel : bool, default True
        False solves on the calling thread alone (see :func:`solve_rows`); the same bits.

    Returns
    -------
    SimulationResult
        Per-step arrays, units in their names (``force_n`` [N], ``p_compression_pa`` [Pa gauge],
        ``q_valve_m3_s`` [m^3/s], ``lift_m`` [m] ...), and the summary (peak forces without the
        static gas force [N], knee velocities [m/s], energy per cycle [J], damping slopes
        [N s/m] ...).

    Raises
    ------
    DamperInputError
        A setting beyond its adjuster's range, or a displacement beyond half the stroke
        (``motion.amplitude_m``).
    ConvergenceError
        A time step whose solve did not converge, naming the step, its time [s], the residual and
        the tolerance [m^3/s].

    Examples
    --------
    The thesis damper at its mid settings over the test of section 6.2 (3.2 Hz, 13 mm):

    >>> from app.physics import SineMotion, load_preset
    >>> sine = SineMotion(amplitude_m=0.013, frequency_hz=3.2)
    >>> result = simulate(load_preset("cane-creek-double-barrel"), motion=sine)
    >>> summary = result.summary
    >>> print(f"{summary['peak_compression_force_n']:.1f} N, {summary['peak_rebound_force_n']:.1f} N")
    370.2 N, -283.2 N
    >>> print(f"{summary['energy_per_cycle_j']:.2f} J a cycle, {result.force_n.size} steps")
    15.69 J a cycle, 1000 steps
    """
    from .results import SimulationResult

    settings = settings or AdjusterSettings()
    effects = effects or Effects()
    motion = motion or SineMotion(amplitude_m=0.013, frequency_hz=3.2)
    arrays = motion if isinstance(motion, MotionArrays) else motion.sample()
    check_travel(damper, arrays)
    run = solve_run(damper, settings, arrays, effects, options, monitor=monitor, parallel=parallel)
    return SimulationResult.from_solution(damper, settings, effects, run.row, arrays, run.solution, run.temperature_k)


@dataclass(frozen=True)
class RunSolution:
    """One configuration solved over one motion: the packed row of its summary figures that belong
    to no one step (knee velocities, static force; a series' mean temperature's), the solution and,
    with ``effects.temperature``, the temperature each step was solved at [K] (else None)."""

    row: FloatArray
    solution: BatchSolution
    temperature_k: FloatArray | None


def solve_run(
    damper: DamperParameters,
    settings: AdjusterSettings,
    arrays: MotionArrays,
    effects: Effects,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
    parallel: bool = True,
) -> RunSolution:
    """Pack and solve one configuration over sampled motion, keeping the per-step outputs.

    A run at one temperature is one row (:func:`solve_rows`); a temperature series
    (``effects.temperature_k`` a tuple, one entry a step) is cut into windows of nearly constant
    viscosity, one row each, marched in order (:func:`solve_schedule`, :mod:`.temperature_series`).

    Raises
    ------
    DamperInputError
        A setting beyond its adjuster, a series not one entry a step, or one that needs more
        windows than the budget (``effects.temperature_k``).
    ConvergenceError
        A step that did not converge.
    """
    series = temperature_series.series_k(effects, arrays.steps)
    if series is None:
        row = pack(damper, settings, effects)
        solution = solve_rows(row, arrays, store_steps=True, options=options, monitor=monitor, parallel=parallel)
        return RunSolution(row, solution, run_temperature_k(damper, effects, arrays.steps))
    windows = temperature_series.temperature_windows(damper, series)
    schedule = RowSchedule(windows.starts, temperature_series.pack_windows(damper, settings, effects, windows)[:, None])
    mean = temperature_series.at_temperature(effects, temperature_series.mean_temperature_k(series))
    solution = solve_schedule(schedule, arrays, store_steps=True, options=options, monitor=monitor, parallel=parallel)
    return RunSolution(pack(damper, settings, mean), solution, windows.per_step_k(arrays.steps))


def run_temperature_k(damper: DamperParameters, effects: Effects, steps: int) -> FloatArray | None:
    """The temperature of each of ``steps`` steps of a run at one temperature [K] (the fluid's
    reference when ``effects.temperature_k`` is None), or None with ``effects.temperature`` off."""
    if not effects.temperature:
        return None
    if isinstance(effects.temperature_k, tuple):
        raise ValueError("a series has its own per-step temperatures (temperature_series.TemperatureWindows)")
    temperature_k = effects.temperature_k
    if temperature_k is None:
        temperature_k = oil_data(damper.fluid).reference_temperature_k
    return np.full(steps, float(temperature_k))
