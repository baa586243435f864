"""Find what gives a target curve: every adjuster combination (ranked), or valving parameters
within bounds (continuous least squares), with the error at each target point and the curves."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.optimize import least_squares

from app.physics import AdjusterSettings, Effects, SolverOptions, parse_damper
from app.physics.fitting import bounded_start, standard_errors
from app.physics.paths import set_paths
from app.physics.sweep import pack_configurations

from .evaluate import peak_forces_n, point_motion, weighted_rms_n
from .target import Target

SETTING_NAMES = ("ls_compression_clicks", "hs_compression_turns", "ls_rebound_clicks", "hs_rebound_turns")
CURVE_SPEEDS_M_S = np.linspace(0.01, 0.5, 25)


def settings_grid(damper_data: dict[str, Any], turn_step: float = 1.0) -> dict[str, list[float]]:
    """Every click of each low-speed adjuster and every ``turn_step`` of each high-speed one."""
    damper = parse_damper(damper_data)
    grid: dict[str, list[float]] = {}
    for direction in ("compression", "rebound"):
        circuit = getattr(damper.valves, direction)
        grid[f"ls_{direction}_clicks"] = list(range(circuit.low_speed_adjuster.max_clicks + 1))
        turns = circuit.high_speed_adjuster.max_turns
        grid[f"hs_{direction}_turns"] = [round(i * turn_step, 9) for i in range(math.floor(turns / turn_step) + 1)]
    return {name: grid[name] for name in SETTING_NAMES}


def grid_size(grid: Mapping[str, Sequence[float]]) -> int:
    return math.prod(len(v) for v in grid.values())


def grid_slice(grid: Mapping[str, Sequence[float]], start: int, stop: int) -> list[dict[str, object]]:
    """Settings overrides (``settings.*`` paths) of combinations [start, stop) of the grid."""
    names = list(grid)
    combos = itertools.islice(itertools.product(*grid.values()), start, stop)
    return [{f"settings.{n}": v for n, v in zip(names, combo, strict=True)} for combo in combos]


@dataclass(frozen=True)
class Scored:
    index: int
    overrides: Mapping[str, object]
    rms_error_n: float
    forces_n: list[float]


DESIGN_CHUNK_CONFIGURATIONS = 2000
"""Configurations packed and solved between two calls of score_configurations' monitor [-]
(~40 ms: packing dominates, ~20 us a configuration)."""


def score_configurations(
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    target: Target,
    configurations: Sequence[Mapping[str, object]],
    first_index: int = 0,
    options: SolverOptions | None = None,
    *,
    monitor: Callable[[float], None] | None = None,
) -> list[Scored]:
    """Force at every target point for each configuration, solved as batches of
    DESIGN_CHUNK_CONFIGURATIONS (a configuration's forces do not depend on the batch).

    Parameters
    ----------
    monitor : callable, optional
        Called with the fraction of the configurations scored [-] in [0, 1] after every batch;
        whatever it raises stops the search and propagates unchanged.
    """
    speeds = target.velocities_m_s()
    quasi_static = effects.model_copy(update={"inertia": False})
    wanted, weights = target.forces_n(), target.weights()
    scored: list[Scored] = []
    for a in range(0, len(configurations), DESIGN_CHUNK_CONFIGURATIONS):
        chunk = configurations[a : a + DESIGN_CHUNK_CONFIGURATIONS]
        rows = pack_configurations(
            damper_data, settings, quasi_static, chunk, point_motion(speeds), first_index=first_index + a
        )
        forces = peak_forces_n(rows, speeds, options)
        rms = weighted_rms_n(forces, wanted, weights)
        scored.extend(
            Scored(first_index + a + i, chunk[i], float(rms[i]), forces[i].tolist()) for i in range(len(chunk))
        )
        if monitor is not None:
            monitor((a + len(chunk)) / len(configurations))
    return scored


def best(scored: list[Scored], top: int) -> list[Scored]:
    return sorted(scored, key=lambda s: (s.rms_error_n, s.index))[:top]


def curve(
    damper_data: dict[str, Any], settings: AdjusterSettings, effects: Effects, overrides: Mapping[str, object]
) -> dict[str, list[float]]:
    """Peak-velocity curve of one candidate per direction [m/s, N] for plotting."""
    speeds = np.concatenate([CURVE_SPEEDS_M_S, -CURVE_SPEEDS_M_S])
    quasi_static = effects.model_copy(update={"inertia": False})
    rows = pack_configurations(damper_data, settings, quasi_static, [overrides], point_motion(speeds))
    forces = peak_forces_n(rows, speeds)[0]
    n = CURVE_SPEEDS_M_S.size
    return {
        "velocity_m_s": CURVE_SPEEDS_M_S.tolist(),
        "compression_force_n": forces[:n].tolist(),
        "rebound_force_n": forces[n:].tolist(),
    }


@dataclass(frozen=True)
class ValvingFit:
    values: dict[str, float]
    standard_errors: dict[str, float | None]
    rms_error_n: float
    forces_n: list[float]
    evaluations: int
    message: str


VALVING_MAX_EVALUATIONS = 300
"""Most evaluations of the valving fit's residual [-], not counting its Jacobian's (scipy max_nfev)."""


def optimise_valving(
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    target: Target,
    bounds: dict[str, tuple[float, float]],
    options: SolverOptions | None = None,
    *,
    monitor: Callable[[float], None] | None = None,
) -> ValvingFit:
    """Valving parameters (dotted paths, SI) within bounds that best give the target (least squares
    on the weighted errors, started from the damper's own values clipped into the bounds).

    Parameters
    ----------
    monitor : callable, optional
        Called with the fraction done [-] in [0, 1] after every evaluation of the target forces:
        evaluations / the most the fit may make, VALVING_MAX_EVALUATIONS x (parameters + 1) with
        the finite-difference Jacobian's, then 1.0 at the end (a fit that converges early jumps
        to it). Whatever it raises stops the fit and propagates unchanged.
    """
    paths, lower, upper, _, start = bounded_start(damper_data, bounds, "valving")
    speeds, wanted, weights = target.velocities_m_s(), target.forces_n(), np.sqrt(target.weights())
    quasi_static = effects.model_copy(update={"inertia": False})
    motion = point_motion(speeds)
    most_evaluations = VALVING_MAX_EVALUATIONS * (len(paths) + 1)
    evaluations = 0

    def forces(values: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        nonlocal evaluations
        data = set_paths(damper_data, dict(zip(paths, map(float, values), strict=True)))
        rows = pack_configurations(data, settings, quasi_static, [{}], motion)
        result: npt.NDArray[np.float64] = peak_forces_n(rows, speeds, options)[0]
        evaluations += 1
        if monitor is not None:
            monitor(min(evaluations / most_evaluations, 1.0))
        return result

    def residual(values: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        return weights * (forces(values) - wanted)

    fit = least_squares(
        residual,
        start,
        bounds=(lower, upper),
        x_scale="jac",
        # scipy documents diff_step as array_like, which a scalar is (one relative step for every
        # parameter); scipy-stubs admits only sequences and arrays
        diff_step=1e-4,  # type: ignore[arg-type]
        max_nfev=VALVING_MAX_EVALUATIONS,
    )
    errors = standard_errors(fit)
    final = forces(fit.x)
    if monitor is not None:
        monitor(1.0)
    rms = float(weighted_rms_n(final[None, :], wanted, target.weights())[0])
    return ValvingFit(
        dict(zip(paths, map(float, fit.x), strict=True)),
        dict(zip(paths, errors, strict=True)),
        rms,
        final.tolist(),
        int(fit.nfev),
        str(fit.message),
    )
