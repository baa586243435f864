"""Peak-velocity tests of many configurations as one batched solve.

:func:`app.physics.diagrams.peak_velocity_diagram` solves the tests of one configuration; a setup
sheet has many configurations, each over the same tests. Here every (configuration, test) pair is
one row of a single :func:`app.physics.solve_rows` call: the packed rows repeated per test, the
tests' motions stacked per pair (every test has the same step count, so they stack). The forces
are read exactly as ``peak_velocity_diagram`` reads them: force_net at peak compression velocity
(the start of the last cycle of x = A sin 2 pi f t) and at peak rebound velocity (half a period on).

Per-step outputs are kept for the reading, so very large batches are cut into blocks of at most
``max_step_bytes`` of them; a setup sheet is one block.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from app.physics import (
    ConvergenceError,
    MotionArrays,
    PeakVelocitySeries,
    SolverOptions,
    kernel,
    solve_rows,
)
from app.physics.solver import Monitor

MAX_STEP_BYTES = 64 * 2**20
"""Per-step output a block may hold [bytes]."""


@dataclass(frozen=True)
class PeakVelocityBatch:
    """N configurations x M tests.

    ``compression_force_n`` and ``rebound_force_n`` (N, M) are force_net at peak velocity [N]
    (rebound negative, thesis sign); ``summaries`` (N, M, kernel.N_SUM) the kernel summary rows;
    ``motions`` the M sampled tests; ``solve_time_s`` the wall time of the solves [s].
    """

    peak_velocity_m_s: npt.NDArray[np.float64]
    compression_force_n: npt.NDArray[np.float64]
    rebound_force_n: npt.NDArray[np.float64]
    summaries: npt.NDArray[np.float64]
    motions: list[MotionArrays]
    solve_time_s: float


def peak_velocity_batch(
    rows: npt.NDArray[np.float64],
    series: PeakVelocitySeries,
    options: SolverOptions | None = None,
    *,
    max_step_bytes: int = MAX_STEP_BYTES,
    monitor: Monitor | None = None,
) -> PeakVelocityBatch:
    """Solve every packed row of ``rows`` (N, ROW_SIZE) over every test of ``series``.

    The travel of the tests must have been checked against each damper's stroke. Raises
    :class:`~app.physics.ConvergenceError` whose ``configuration`` is the pair index
    i * M + j (configuration i, test j). ``monitor``, when given, is called with the fraction
    of the pairs solved [-] as each block's solve goes (the results are the same bits with or
    without it); whatever it raises propagates.
    """
    rows = np.atleast_2d(np.asarray(rows, dtype=float))
    tests = series.tests()
    motions = [test.sample() for test in tests]
    n, m, steps = rows.shape[0], len(tests), motions[0].steps
    stacked = {name: np.stack([getattr(s, name) for s in motions]) for name in ("t_s", "x_m", "v_m_s", "a_m_s2")}
    last_cycle = (series.cycles - 1) * series.steps_per_cycle
    peak_c, peak_r = last_cycle, last_cycle + series.steps_per_cycle // 2
    pairs = n * m
    block = max(1, max_step_bytes // (steps * kernel.N_OUT * 8))
    compression, rebound = np.empty(pairs), np.empty(pairs)
    summaries = np.empty((pairs, kernel.N_SUM))
    solve_time = 0.0
    for start in range(0, pairs, block):
        index = np.arange(start, min(start + block, pairs))
        test_of = index % m
        motion = MotionArrays(
            **{name: values[test_of] for name, values in stacked.items()},
            periodic=motions[0].periodic,
            cycles=motions[0].cycles,
        )
        try:
            solution = solve_rows(
                rows[index // m],
                motion,
                store_steps=True,
                options=options,
                monitor=_block_monitor(monitor, start, index.size, pairs),
            )
        except ConvergenceError as exc:
            raise ConvergenceError(
                configuration=int(index[exc.configuration]),
                step=exc.step,
                time_s=exc.time_s,
                residual_m3_s=exc.residual_m3_s,
                tolerance_m3_s=exc.tolerance_m3_s,
                iterations=exc.iterations,
                reason=exc.reason,
            ) from exc
        assert solution.steps is not None  # asked for with store_steps=True
        forces = solution.steps[:, :, kernel.O_FORCE_NET]
        compression[index], rebound[index] = forces[:, peak_c], forces[:, peak_r]
        summaries[index] = solution.summary
        solve_time += solution.solve_time_s
    if monitor is not None:
        monitor(1.0)
    return PeakVelocityBatch(
        peak_velocity_m_s=np.array([test.peak_velocity_m_s for test in tests]),
        compression_force_n=compression.reshape(n, m),
        rebound_force_n=rebound.reshape(n, m),
        summaries=summaries.reshape(n, m, kernel.N_SUM),
        motions=motions,
        solve_time_s=solve_time,
    )


def _block_monitor(monitor: Monitor | None, start: int, size: int, pairs: int) -> Monitor | None:
    """The monitor of one block of pairs [start, start + size) as a fraction of all the pairs."""
    if monitor is None:
        return None
    return lambda fraction: monitor((start + fraction * size) / pairs)
