"""Quarter-car runs in the service: validated at submission, integrated on a worker."""

from __future__ import annotations

from app.physics import DamperInputError
from app.physics.packing import pack
from app.vehicle import check_run_size

from .config import Settings
from .schemas.vehicle import ModelDamperIn, VehicleSimulationCreate
from .storage.db import session_scope
from .storage.repo import NewJob
from .submissions import configuration, resolve_damper
from .version import MODEL_VERSION


def prepare_vehicle_simulation(settings: Settings, team_id: str, body: VehicleSimulationCreate) -> NewJob:
    check_run_size(body.car, body.excitation, body.duration_s, body.options)
    with session_scope(settings.database_url, write=False) as session:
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
        return NewJob(team_id=team_id, kind="vehicle", request=request, model_version=MODEL_VERSION,
                      chunks=[(0, 1)], **provenance)
