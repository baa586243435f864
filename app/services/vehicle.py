"""Quarter-car runs in the service: validated at submission, integrated on a worker."""

from __future__ import annotations

from app.core.config import Settings
from app.core.version import MODEL_VERSION
from app.physics import DamperInputError
from app.physics.packing import pack
from app.schemas.vehicle import LinearDamperIn, ModelDamperIn, PointsDamperIn, VehicleSimulationCreate
from app.services.problems import LimitExceeded
from app.services.submissions import Provenance, configuration, resolve_damper
from app.storage.db import session_scope
from app.storage.repo import NewJob
from app.vehicle import CharacteristicDamper, LinearDamper, check_run_size


def prepare_vehicle_simulation(settings: Settings, team_id: str, body: VehicleSimulationCreate) -> NewJob:
    check_run_time(settings, body)
    with session_scope(settings.database_url, write=False) as session:
        request = body.model_dump(mode="json")
        provenance: Provenance = {}
        if isinstance(body.damper, ModelDamperIn):
            data, provenance = resolve_damper(session, team_id, body.damper.damper)
            damper, adjusters, effects = configuration(
                body.damper.damper, data, body.damper.settings, body.damper.effects, {}
            )
            pack(damper, adjusters, effects)
            travel = body.damper.amplitude_m
            if travel > damper.stroke_m / 2:
                raise DamperInputError(
                    "damper.amplitude_m", travel, f"must be within half the stroke ({damper.stroke_m / 2:g} m)"
                )
            request["damper"]["parameters_used"] = damper.model_dump(mode="json")
        return NewJob(
            team_id=team_id, kind="vehicle", request=request, model_version=MODEL_VERSION, chunks=[(0, 1)], **provenance
        )


def check_run_time(settings: Settings, body: VehicleSimulationCreate) -> None:
    """Refuse a run whose estimated integration would hold a worker past MAX_VEHICLE_RUN_ESTIMATE_S
    (and anything ``check_run_size`` refuses), naming the input that sets the pace. A model damper's
    table is built on the worker, so its steepest slope is not known here: the estimate takes the
    undamped car's for it (only the explicit methods' stability term uses it)."""
    damper: LinearDamper | CharacteristicDamper | None = None
    if isinstance(body.damper, LinearDamperIn):
        damper = LinearDamper(coefficient_n_s_m=body.damper.coefficient_n_s_m)
    elif isinstance(body.damper, PointsDamperIn):
        damper = CharacteristicDamper.from_points(
            body.damper.velocities_m_s, body.damper.compression_forces_n, body.damper.rebound_forces_n
        )
    estimate = check_run_size(body.car, body.excitation, body.duration_s, body.options, damper)
    if estimate.seconds > settings.max_vehicle_run_estimate_s:
        raise LimitExceeded(
            f"the run needs ~{estimate.steps:.3g} integrator steps ({body.duration_s:g} s of content up to "
            f"{estimate.fastest_hz:.4g} Hz with {body.options.method}), ~{estimate.seconds:.3g} s of a worker; the "
            f"limit MAX_VEHICLE_RUN_ESTIMATE_S is {settings.max_vehicle_run_estimate_s:g} s: shorten duration_s"
            f" or slow the input ({estimate.field}){'' if body.options.method == 'LSODA' else ', or use LSODA'}",
            limit="MAX_VEHICLE_RUN_ESTIMATE_S",
            value=round(estimate.seconds, 3),
            field=estimate.field,
        )
