"""Design jobs in the service: the adjuster grid fans out in chunks over the workers (each keeps
its best candidates); a valving optimisation is one more task. Results are merged on reading."""

from __future__ import annotations

from app.design.search import grid_size, settings_grid
from app.physics import DamperInputError
from app.physics.packing import pack
from app.physics.fitting import bounded_start

from .config import Settings
from .errors import LimitExceeded
from .schemas.design import DesignCreate
from .storage.db import session_scope
from .storage.repo import NewJob
from .submissions import configuration, resolve_damper
from .version import MODEL_VERSION

VALVING_TASK = -1
"""``start`` of the task that runs the valving optimisation."""


def prepare_design(settings: Settings, team_id: str, body: DesignCreate) -> NewJob:
    if body.adjusters is None and not body.valving:
        raise DamperInputError("adjusters", None, "search the adjusters, optimise valving, or both")
    with session_scope(settings.database_url, write=False) as session:
        data, provenance = resolve_damper(session, team_id, body.damper)
        damper, adjusters, effects = configuration(body.damper, data, body.settings, body.effects, {})
        pack(damper, adjusters, effects)
        bounded_start(data, {p: (b.lower, b.upper) for p, b in body.valving.items()}, "valving")
        chunks: list[tuple[int, int]] = []
        grid = None
        if body.adjusters is not None:
            grid = settings_grid(data, body.adjusters.turn_step)
            count = grid_size(grid)
            if count > settings.max_sweep_configurations:
                raise LimitExceeded(f"the adjuster grid has {count} combinations; the limit MAX_SWEEP_CONFIGURATIONS "
                                    f"is {settings.max_sweep_configurations}", limit="MAX_SWEEP_CONFIGURATIONS")
            size = settings.sweep_chunk_configurations * 4  # a design point is 2 steps, not a cycle
            chunks += [(a, min(a + size, count)) for a in range(0, count, size)]
        if body.valving:
            chunks.append((VALVING_TASK, VALVING_TASK))
        request = {
            "damper": data, "target": body.target.model_dump(mode="json"),
            "settings": adjusters.model_dump(mode="json"), "effects": effects.model_dump(mode="json"),
            "grid": grid, "valving": {p: [b.lower, b.upper] for p, b in body.valving.items()},
            "top": body.top, "solver": body.solver.model_dump(mode="json"),
        }
        return NewJob(team_id=team_id, kind="design", request=request, model_version=MODEL_VERSION,
                      chunks=chunks, **provenance)
