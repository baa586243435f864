"""Design jobs in the service: the adjuster grid fans out in chunks over the workers (each keeps
its best candidates); a valving optimisation is one more task. Results are merged on reading."""

from __future__ import annotations

import math

from app.core.config import Settings
from app.core.version import MODEL_VERSION
from app.design.search import grid_size, settings_grid
from app.design.target import Target
from app.physics import DamperInputError, DamperParameters
from app.physics.fitting import bounded_start
from app.physics.packing import pack
from app.schemas.design import DesignCreate
from app.services.problems import LimitExceeded
from app.services.submissions import check_fit_bounds, configuration, resolve_damper
from app.storage.db import session_scope
from app.storage.repo import NewJob

VALVING_TASK = -1
"""``start`` of the task that runs the valving optimisation."""


def prepare_design(settings: Settings, team_id: str, body: DesignCreate) -> NewJob:
    if body.adjusters is None and not body.valving:
        raise DamperInputError("adjusters", None, "search the adjusters, optimise valving, or both")
    with session_scope(settings.database_url, write=False) as session:
        data, provenance = resolve_damper(session, team_id, body.damper)
        damper, adjusters, effects = configuration(body.damper, data, body.settings, body.effects, {})
        pack(damper, adjusters, effects)
        valving = {p: (b.lower, b.upper) for p, b in body.valving.items()}
        bounded_start(data, valving, "valving")
        check_fit_bounds(data, adjusters, effects, valving, "valving")
        _check_target(body.target)
        chunks: list[tuple[int, int]] = []
        grid = None
        if body.adjusters is not None:
            # Counted before it is built: a turn_step of 1e-9 is a list of 4e9 turns.
            count = _grid_count(damper, body.adjusters.turn_step)
            if count > settings.max_sweep_configurations:
                raise LimitExceeded(
                    f"the adjuster grid has {count} combinations; the limit MAX_SWEEP_CONFIGURATIONS "
                    f"is {settings.max_sweep_configurations}",
                    limit="MAX_SWEEP_CONFIGURATIONS",
                    value=count,
                    field="adjusters.turn_step",
                )
            grid = settings_grid(data, body.adjusters.turn_step)
            count = grid_size(grid)
            size = settings.sweep_chunk_configurations * 4  # a design point is 2 steps, not a cycle
            chunks += [(a, min(a + size, count)) for a in range(0, count, size)]
        if body.valving:
            chunks.append((VALVING_TASK, VALVING_TASK))
        request = {
            "damper": data,
            "target": body.target.model_dump(mode="json"),
            "settings": adjusters.model_dump(mode="json"),
            "effects": effects.model_dump(mode="json"),
            "grid": grid,
            "valving": {p: [b.lower, b.upper] for p, b in body.valving.items()},
            "top": body.top,
            "solver": body.solver.model_dump(mode="json"),
        }
        return NewJob(
            team_id=team_id, kind="design", request=request, model_version=MODEL_VERSION, chunks=chunks, **provenance
        )


MAX_TARGET_FORCE_N = 1e6
"""Largest target force [N]: far beyond any damper; beyond it the squared errors overflow."""
MAX_TARGET_WEIGHT = 1e6
"""Largest weight of a target point [-] (weights are relative: 1e6 already silences every other point)."""


def _check_target(target: Target) -> None:
    for direction in ("compression", "rebound"):
        for i, point in enumerate(getattr(target, direction)):
            if abs(point.force_n) > MAX_TARGET_FORCE_N:
                raise DamperInputError(
                    f"target.{direction}.{i}.force_n", point.force_n, f"must be within +-{MAX_TARGET_FORCE_N:g} N"
                )
            if point.weight > MAX_TARGET_WEIGHT:
                raise DamperInputError(
                    f"target.{direction}.{i}.weight", point.weight, f"must be at most {MAX_TARGET_WEIGHT:g}"
                )


def _grid_count(damper: DamperParameters, turn_step: float) -> int:
    """Combinations of :func:`app.design.search.settings_grid` without building it [-]."""
    count = 1
    for direction in ("compression", "rebound"):
        circuit = getattr(damper.valves, direction)
        count *= circuit.low_speed_adjuster.max_clicks + 1
        count *= math.floor(circuit.high_speed_adjuster.max_turns / turn_step) + 1
    return count
