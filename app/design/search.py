"""Find what gives a target curve: every adjuster combination (ranked), or valving parameters
within bounds (continuous least squares), with the error at each target point and the curves."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from app.physics import AdjusterSettings, Effects, SolverOptions, parse_damper
from app.physics.fitting import bounded_start, standard_errors
from app.physics.paths import set_paths
from app.physics.sweep import pack_configurations

from .evaluate import peak_forces_n, point_motion, weighted_rms_n
from .target import Target

SETTING_NAMES = ("ls_compression_clicks", "hs_compression_turns", "ls_rebound_clicks", "hs_rebound_turns")
CURVE_SPEEDS_M_S = np.linspace(0.01, 0.5, 25)


def settings_grid(damper_data: dict, turn_step: float = 1.0) -> dict[str, list]:
    """Every click of each low-speed adjuster and every ``turn_step`` of each high-speed one."""
    damper = parse_damper(damper_data)
    grid: dict[str, list] = {}
    for direction in ("compression", "rebound"):
        circuit = getattr(damper.valves, direction)
        grid[f"ls_{direction}_clicks"] = list(range(circuit.low_speed_adjuster.max_clicks + 1))
        turns = circuit.high_speed_adjuster.max_turns
        grid[f"hs_{direction}_turns"] = [round(i * turn_step, 9) for i in range(int(math.floor(turns / turn_step)) + 1)]
    return {name: grid[name] for name in SETTING_NAMES}


def grid_size(grid: dict[str, list]) -> int:
    return math.prod(len(v) for v in grid.values())


def grid_slice(grid: dict[str, list], start: int, stop: int) -> list[dict[str, object]]:
    """Settings overrides (``settings.*`` paths) of combinations [start, stop) of the grid."""
    names = list(grid)
    combos = itertools.islice(itertools.product(*grid.values()), start, stop)
    return [{f"settings.{n}": v for n, v in zip(names, combo)} for combo in combos]


@dataclass(frozen=True)
class Scored:
    index: int
    overrides: dict
    rms_error_n: float
    forces_n: list[float]


def score_configurations(damper_data: dict, settings: AdjusterSettings, effects: Effects, target: Target,
                         configurations: list[dict], first_index: int = 0,
                         options: SolverOptions | None = None) -> list[Scored]:
    """Force at every target point for each configuration, solved as one batch."""
    speeds = target.velocities_m_s()
    quasi_static = effects.model_copy(update={"inertia": False})
    rows = pack_configurations(damper_data, settings, quasi_static, configurations, point_motion(speeds),
                               first_index=first_index)
    forces = peak_forces_n(rows, speeds, options)
    rms = weighted_rms_n(forces, target.forces_n(), target.weights())
    return [Scored(first_index + i, configurations[i], float(rms[i]), forces[i].tolist())
            for i in range(len(configurations))]


def best(scored: list[Scored], top: int) -> list[Scored]:
    return sorted(scored, key=lambda s: (s.rms_error_n, s.index))[:top]


def curve(damper_data: dict, settings: AdjusterSettings, effects: Effects, overrides: dict) -> dict[str, list]:
    """Peak-velocity curve of one candidate per direction [m/s, N] for plotting."""
    speeds = np.concatenate([CURVE_SPEEDS_M_S, -CURVE_SPEEDS_M_S])
    quasi_static = effects.model_copy(update={"inertia": False})
    rows = pack_configurations(damper_data, settings, quasi_static, [overrides], point_motion(speeds))
    forces = peak_forces_n(rows, speeds)[0]
    n = CURVE_SPEEDS_M_S.size
    return {"velocity_m_s": CURVE_SPEEDS_M_S.tolist(), "compression_force_n": forces[:n].tolist(),
            "rebound_force_n": forces[n:].tolist()}


@dataclass(frozen=True)
class ValvingFit:
    values: dict[str, float]
    standard_errors: dict[str, float | None]
    rms_error_n: float
    forces_n: list[float]
    evaluations: int
    message: str


def optimise_valving(damper_data: dict, settings: AdjusterSettings, effects: Effects, target: Target,
                     bounds: dict[str, tuple[float, float]], options: SolverOptions | None = None) -> ValvingFit:
    """Valving parameters (dotted paths, SI) within bounds that best give the target (least squares
    on the weighted errors, started from the damper's own values clipped into the bounds)."""
    paths, lower, upper, _, start = bounded_start(damper_data, bounds, "valving")
    speeds, wanted, weights = target.velocities_m_s(), target.forces_n(), np.sqrt(target.weights())
    quasi_static = effects.model_copy(update={"inertia": False})
    motion = point_motion(speeds)

    def forces(values: np.ndarray) -> np.ndarray:
        data = set_paths(damper_data, dict(zip(paths, map(float, values))))
        rows = pack_configurations(data, settings, quasi_static, [{}], motion)
        return peak_forces_n(rows, speeds, options)[0]

    fit = least_squares(lambda v: weights * (forces(v) - wanted), start, bounds=(lower, upper), x_scale="jac",
                        diff_step=1e-4, max_nfev=300)
    errors = standard_errors(fit)
    final = forces(fit.x)
    rms = float(weighted_rms_n(final[None, :], wanted, target.weights())[0])
    return ValvingFit(dict(zip(paths, map(float, fit.x))), dict(zip(paths, errors)), rms, final.tolist(),
                      int(fit.nfev), str(fit.message))
