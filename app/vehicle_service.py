"""Quarter-car runs in the service: validated at submission, integrated on a worker."""

from __future__ import annotations

from app.physics import DamperInputError
from app.physics.packing import pack

from .config import Settings
from .schemas.vehicle import ModelDamperIn, VehicleSimulationCreate
from .storage import repo
from .storage.db import session_scope
from .storage.models import Job
from .submissions import configuration, enqueue_or_withdraw, resolve_damper
from .version import MODEL_VERSION


def submit_vehicle_simulation(settings: Settings, team_id: str, body: VehicleSimulationCreate) -> Job:
    with session_scope(settings.database_url) as session:
        request = body.model_dump(mode="json")
        provenance: dict = {}
        if isinstance(body.damper, ModelDamperIn):
            data, provenance = resolve_damper(session, team_id, body.damper.damper)
            damper, adjusters, effects = configuration(body.damper.damper, data, body.damper.settings,
                                                       body.damper.effects, {})
            pack(damper, adjusters, effects)
            travel = body.damper.amplitude_m
            if travel > damper.stroke_m / 2:
                raise DamperInputError("damper.amplitude_m", travel,
                                       f"must be within half the stroke ({damper.stroke_m / 2:g} m)")
            request["damper"]["parameters_used"] = damper.model_dump(mode="json")
        job = repo.create_job(session, team_id=team_id, kind="vehicle", request=request, model_version=MODEL_VERSION,
                              chunks=[(0, 1)], **provenance)
        job_id = job.id  # the row stays readable after the session: expire_on_commit is off
    enqueue_or_withdraw(settings, job_id, [repo.task_id(job_id, 0)])
    return job
