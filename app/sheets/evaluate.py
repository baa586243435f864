"""Evaluate a setup sheet: every setup's peak-velocity diagram at the sheet's velocities, in one
batched solve, reported in the sheet's units.

For each setup row and each velocity v of the options, a sine test x = A sin(2 pi f t) with
f = v / (2 pi A) gives force_net (force without the static gas force, thesis section 2.3) at peak
compression and at peak rebound velocity. Knee velocities (where each valve cracks open,
quasi-static) and the energy per cycle at the middle velocity come from the solve's summary
(:func:`app.physics.results.summary_from_row`). Units are converted here and nowhere else.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from app.physics import ConvergenceError, SolverOptions
from app.physics.packing import pack
from app.physics.results import summary_from_row
from app.physics.solver import Monitor

from .batch import peak_velocity_batch
from .configure import DamperLookup, configure_row
from .errors import SheetSolveError
from .layout import DAMPER, WARNINGS, energy_header, force_header, knee_header
from .model import Resolver, SetupSheet
from .options import SheetOptions
from .units import FORCE_UNITS, VELOCITY_UNITS

DIRECTIONS = ("compression", "rebound")


@dataclass(frozen=True)
class SetupResult:
    """One setup's results. SI fields carry their unit in the name; ``cells`` holds the result
    columns (header -> value) in the sheet's units, as the writers put them in the sheet.

    ``compression_force_n`` / ``rebound_force_n``: force_net at each report velocity [N]
    (rebound negative); ``knee_velocity_*_m_s`` [m/s]; ``energy_per_cycle_j``: work of one cycle
    of the middle-velocity test [J]; ``warnings``: the solver's notes over all tests of the row.
    """

    row: int
    setup: str
    compression_force_n: npt.NDArray[np.float64]
    rebound_force_n: npt.NDArray[np.float64]
    knee_velocity_compression_m_s: float
    knee_velocity_rebound_m_s: float
    energy_per_cycle_j: float
    warnings: tuple[str, ...]
    cells: dict[str, float | str]


@dataclass(frozen=True)
class SheetResult:
    """Results of every setup, in sheet order; ``headers`` the result columns; ``solve_time_s``
    the wall time of the batched solve [s]."""

    options: SheetOptions
    headers: tuple[str, ...]
    setups: tuple[SetupResult, ...]
    solve_time_s: float


def result_headers(options: SheetOptions) -> tuple[str, ...]:
    """The result columns: force per direction and velocity, knee velocities, energy, warnings."""
    v_unit, f_unit = options.velocity_unit, options.force_unit
    forces = [force_header(d, v, v_unit, f_unit) for d in DIRECTIONS for v in options.velocities]
    knees = [knee_header(d, v_unit) for d in DIRECTIONS]
    energy = energy_header(options.velocities[options.energy_index], v_unit)
    return (*forces, *knees, energy, WARNINGS)


def evaluate(
    sheet: SetupSheet,
    resolve: Resolver | None = None,
    *,
    solver_options: SolverOptions | None = None,
    monitor: Monitor | None = None,
) -> SheetResult:
    """Solve every setup of ``sheet`` at every report velocity as one batch.

    ``monitor``, when given, is called with the fraction of the batch solved [-] (0 to 1) as it
    goes; whatever it raises propagates, and the results are the same with or without it.

    ``resolve`` looks up saved dampers as in :func:`.read.read_setup_sheet`; each row is
    validated again on the way. Raises :class:`.errors.SheetError` for a row that no longer
    validates and :class:`.errors.SheetSolveError` naming the row and velocity of a solve that
    did not converge.
    """
    options = sheet.options
    lookup = DamperLookup(resolve)
    configurations = [configure_row(sheet, row, lookup) for row in sheet.rows]
    rows = np.stack([pack(c.damper, c.settings, c.effects) for c in configurations])
    m = len(options.velocities)
    try:
        batch = peak_velocity_batch(rows, options.series(), solver_options, monitor=monitor)
    except ConvergenceError as exc:
        index, test = divmod(exc.configuration, m)
        row = sheet.rows[index]
        velocity = options.velocities[test]
        where = sheet.cell(row.row, DAMPER)
        raise SheetSolveError(
            f"setup {row.setup!r} at {velocity:g} {options.velocity_unit}: the solve did not converge at step "
            f"{exc.step} (t = {exc.time_s:.6g} s): volume-balance residual {exc.residual_m3_s:.3e} m^3/s > "
            f"tolerance {exc.tolerance_m3_s:.3e} m^3/s after {exc.iterations} iterations"
            + (f": {exc.reason}" if exc.reason else ""),
            velocity_m_s=float(options.velocities_m_s[test]),
            row=where.row,
            column=where.column,
            header=where.header,
        ) from exc

    to_force = 1.0 / FORCE_UNITS[options.force_unit]
    to_velocity = 1.0 / VELOCITY_UNITS[options.velocity_unit]
    headers = result_headers(options)
    middle = options.energy_index
    results = []
    for i, row in enumerate(sheet.rows):
        summaries = [
            summary_from_row(batch.summaries[i, j], rows[i], batch.motions[j], batch.solve_time_s) for j in range(m)
        ]
        summary = summaries[middle]
        warnings = tuple(dict.fromkeys(note for s in summaries for note in s["warnings"]))
        compression, rebound = batch.compression_force_n[i].copy(), batch.rebound_force_n[i].copy()
        knee_c = float(summary["knee_velocity_compression_m_s"])
        knee_r = float(summary["knee_velocity_rebound_m_s"])
        energy = float(summary["energy_per_cycle_j"])
        values: list[float | str] = [
            *(float(f) * to_force for f in compression),
            *(float(f) * to_force for f in rebound),
            knee_c * to_velocity,
            knee_r * to_velocity,
            energy,
            "; ".join(warnings),
        ]
        results.append(
            SetupResult(
                row.row,
                row.setup,
                compression,
                rebound,
                knee_c,
                knee_r,
                energy,
                warnings,
                dict(zip(headers, values, strict=True)),
            )
        )
    return SheetResult(options, headers, tuple(results), batch.solve_time_s)
