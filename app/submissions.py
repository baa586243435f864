"""From a validated request to a stored, queued job: resolve the damper, check the physics inputs
and the limits, write the job and its tasks, then put the tasks on the queue."""

from __future__ import annotations

from sqlalchemy.orm import Session

from app.physics import DamperInputError, load_preset, preset_data
from app.physics.packing import pack
from app.physics.paths import apply_damper_overrides, apply_overrides, apply_setting_overrides, split_overrides
from app.physics.solver import check_travel
from app.physics.sweep import SweepSpec, configuration_count, expand, parse_sweep_spec

from . import queue
from .config import Settings
from .errors import LimitExceeded, NotFound
from .schemas.jobs import DamperRef, SimulationCreate, SweepCreate
from .storage import repo
from .storage.db import session_scope
from .storage.models import Job
from .version import MODEL_VERSION


def resolve_damper(session: Session, team_id: str, ref: DamperRef) -> tuple[dict, dict]:
    """(parameters as JSON data, provenance fields for the job: damper id + version or preset)."""
    if ref.preset is not None:
        return preset_data(ref.preset), {"preset": ref.preset}
    if ref.parameters is not None:
        return ref.parameters.model_dump(mode="json"), {}
    damper = repo.get_damper(session, team_id, ref.id)
    if damper is None:
        raise NotFound(f"no damper {ref.id}")
    version = ref.version or damper.latest_version
    stored = repo.get_damper_version(session, damper.id, version)
    if stored is None:
        raise NotFound(f"damper {ref.id} has no version {version}")
    return stored.parameters, {"damper_id": damper.id, "damper_version": version}


def _check_steps(settings: Settings, steps: int) -> None:
    if steps > settings.max_steps_per_solve:
        raise LimitExceeded(
            f"the motion has {steps} time steps; the limit MAX_STEPS_PER_SOLVE is {settings.max_steps_per_solve}",
            limit="MAX_STEPS_PER_SOLVE", value=steps,
        )


def submit_simulation(settings: Settings, team_id: str, body: SimulationCreate) -> Job:
    with session_scope(settings.database_url) as session:
        data, provenance = resolve_damper(session, team_id, body.damper)
        damper, adjusters, effects = configuration(body.damper, data, body.settings, body.effects, body.overrides)
        arrays = body.motion.sample()
        _check_steps(settings, arrays.steps)
        check_travel(damper, arrays)
        pack(damper, adjusters, effects)  # checks the settings against the adjusters
        request = _inputs(damper, adjusters, effects, body, overrides=body.overrides)
        job = repo.create_job(session, team_id=team_id, kind="simulation", request=request,
                              model_version=MODEL_VERSION, chunks=[(0, 1)], **provenance)
        job_id = job.id  # the row stays readable after the session: expire_on_commit is off
    enqueue_or_withdraw(settings, job_id, [repo.task_id(job_id, 0)])
    return job


def submit_sweep(settings: Settings, team_id: str, body: SweepCreate) -> Job:
    spec = parse_sweep_spec({"vary": body.vary, "mode": body.mode})
    count = configuration_count(spec)
    if count > settings.max_sweep_configurations:
        raise LimitExceeded(
            f"the sweep has {count} configurations; the limit MAX_SWEEP_CONFIGURATIONS is "
            f"{settings.max_sweep_configurations}", limit="MAX_SWEEP_CONFIGURATIONS", value=count,
        )
    steps = body.motion.cycles * body.motion.steps_per_cycle
    _check_steps(settings, steps)
    if count * steps > settings.max_sweep_step_solves:
        raise LimitExceeded(
            f"the sweep needs {count * steps} step-solves; the limit MAX_SWEEP_STEP_SOLVES is "
            f"{settings.max_sweep_step_solves}", limit="MAX_SWEEP_STEP_SOLVES", value=count * steps,
        )
    with session_scope(settings.database_url) as session:
        data, provenance = resolve_damper(session, team_id, body.damper)
        damper, adjusters, effects = configuration(body.damper, data, body.settings, body.effects, {})
        check_travel(damper, body.motion.sample())
        _check_first_configuration(data, adjusters, effects, spec)
        request = _inputs(damper, adjusters, effects, body, vary=body.vary, mode=body.mode)
        size = settings.sweep_chunk_configurations
        chunks = [(a, min(a + size, count)) for a in range(0, count, size)]
        job = repo.create_job(session, team_id=team_id, kind="sweep", request=request,
                              model_version=MODEL_VERSION, chunks=chunks, **provenance)
        job_id = job.id  # the row stays readable after the session: expire_on_commit is off
    enqueue_or_withdraw(settings, job_id, [repo.task_id(job_id, i) for i in range(len(chunks))])
    return job


def configuration(ref: DamperRef, data: dict, settings, effects, overrides: dict):
    """(damper, settings, effects) with overrides applied; a preset or inline damper without
    damper overrides is already validated, so it is not validated again."""
    damper_overrides, settings_overrides, effects_overrides = split_overrides(overrides)
    if not damper_overrides and ref.preset is not None:
        damper = load_preset(ref.preset)
    elif not damper_overrides and ref.parameters is not None:
        damper = ref.parameters
    else:
        damper = apply_damper_overrides(data, damper_overrides)
    settings, effects = apply_setting_overrides(settings, effects, settings_overrides, effects_overrides)
    return damper, settings, effects


def _inputs(damper, adjusters, effects, body, **extra) -> dict:
    """The fully resolved inputs a job stores: enough to solve it again exactly."""
    return {
        "damper": damper.model_dump(mode="json"),
        "settings": adjusters.model_dump(mode="json"),
        "motion": body.motion.model_dump(mode="json"),
        "effects": effects.model_dump(mode="json"),
        "solver": body.solver.model_dump(mode="json"),
        **extra,
    }


def _check_first_configuration(data, adjusters, effects, spec: SweepSpec) -> None:
    """Unknown paths and bad values of the first configuration answer at once (422), not later
    as a failed job; the worker validates every configuration again."""
    first = expand(SweepSpec(vary={p: v[:1] for p, v in spec.vary.items()}, mode="grid"))[0]
    try:
        damper, adj, eff = apply_overrides(data, adjusters, effects, first)
        pack(damper, adj, eff)
    except DamperInputError as exc:
        raise DamperInputError(f"vary: {exc.field}", exc.value, exc.constraint) from exc


def enqueue_or_withdraw(settings: Settings, job_id: str, task_ids: list[str]) -> None:
    """A job whose tasks cannot be queued was never accepted: remove it, then answer 503."""
    try:
        queue.enqueue_tasks(settings, task_ids)
    except Exception:
        with session_scope(settings.database_url) as session:
            repo.delete_job(session, job_id)
        raise
