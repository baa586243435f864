"""A finished simulation's peak-velocity characteristic as a vehicle-dynamics file (`app.exports`).

Read from the stored result of a simulation whose motion is a ``peak_velocity_series``: the
request path solves nothing. Another team's job answers 404, a job of another motion 422 (its
result holds no force at peak velocity, whatever its state), one not succeeded 409.
"""

from __future__ import annotations

import io
import json
from typing import Annotated

from fastapi import APIRouter, Query, Response

from app.api.deps import SettingsDep, TeamDep
from app.api.errors import problem_responses
from app.core.config import Settings
from app.exports import Characteristic, ExportError, characteristic_from_diagrams
from app.exports.adams import ForceUnit, LengthUnit, PositiveVelocity, write_dpr
from app.exports.tables import write_characteristic_csv
from app.jobs.inputs import SimulationInputs
from app.jobs.kinds import KINDS
from app.physics.diagrams import PeakVelocityDiagram
from app.physics.motion import PeakVelocitySeries
from app.services.problems import Conflict, NotFound
from app.storage import repo
from app.storage.db import session_scope

from .downloads import content_disposition

router = APIRouter(prefix="/v1/simulations", tags=["simulations"])

LengthQuery = Annotated[
    LengthUnit, Query(description="LENGTH of the file's [UNITS]: velocities are written in LENGTH per second.")
]
ForceQuery = Annotated[ForceUnit, Query(description="FORCE of the file's [UNITS].")]
_TEXT = {"schema": {"type": "string"}}
_ERRORS = problem_responses(401, 404, 409, 422)


def stored_characteristic(settings: Settings, team_id: str, job_id: str) -> Characteristic:
    """The characteristic in a succeeded peak-velocity simulation's stored result."""
    with session_scope(settings.database_url, write=False) as session:
        job = repo.get_job(session, team_id, job_id)
        if job is None or job.kind != "simulation":
            raise NotFound(f"no simulation {job_id}")
        kind = (job.request.get("motion") or {}).get("kind")
        if kind != "peak_velocity_series":
            raise ExportError(
                "motion.kind",
                kind,
                "a characteristic comes from a simulation whose motion is a peak_velocity_series "
                "(one sine test per velocity, thesis section 2.3); this one's result holds no force "
                "at peak velocity",
            )
        if job.status != repo.SUCCEEDED:
            raise Conflict(
                f"simulation {job_id} is {job.status}; its characteristic exists once it has succeeded",
                job_status=job.status,
            )
        output = repo.get_simulation_output(session, job.id)
        assert output is not None, "a succeeded simulation has its output"  # saved in the task's commit
        arrays = repo.unpack_arrays(output.arrays_npz)
        request, model_version, finished_at = job.request, job.model_version, repo.when(job.finished_at)
        saved = f"saved damper {job.damper_id} version {job.damper_version}"
        source = f"preset {job.preset}" if job.preset else saved if job.damper_id else "inline parameters"
    inputs = KINDS["simulation"].load(request)
    assert isinstance(inputs, SimulationInputs)  # the kind's own model
    assert isinstance(inputs.motion, PeakVelocitySeries)  # its kind was checked above
    diagram = PeakVelocityDiagram(**{name: arrays[name] for name in PeakVelocityDiagram.__dataclass_fields__})
    notes = [("job", job_id), ("finished_at", finished_at or "")]
    if inputs.overrides:
        notes.append(("overrides", json.dumps(inputs.overrides, sort_keys=True)))
    return characteristic_from_diagrams(
        [(inputs.settings, diagram)],
        inputs.motion,
        damper_name=inputs.damper.name,
        damper_source=source,
        model_version=model_version,
        effects=inputs.effects,
        notes=notes,
    )


def _download(text: str, media_type: str, filename: str) -> Response:
    return Response(text, media_type=media_type, headers={"Content-Disposition": content_disposition(filename)})


@router.get(
    "/{job_id}/characteristic.dpr",
    operation_id="getSimulationCharacteristicDpr",
    response_class=Response,
    responses={
        200: {
            "description": "MSC Adams/Car damper property file (TeimOrbit): [MDI_HEADER], [UNITS], "
            "[MODEL], [TESTS], [SETTINGS], [CURVE] { vel force }; rebound (extension) positive as "
            "Adams/Car reads it, unless positive_velocity=compression",
            "content": {"text/plain": _TEXT},
        },
        **_ERRORS,
    },
    summary="The peak-velocity characteristic of a finished simulation as an Adams/Car damper file (.dpr)",
)
def get_characteristic_dpr(
    job_id: str,
    team: TeamDep,
    settings: SettingsDep,
    length_unit: LengthQuery = "mm",
    force_unit: ForceQuery = "newton",
    positive_velocity: Annotated[
        PositiveVelocity,
        Query(
            description="Which direction the file's velocity and force are positive in: extension "
            "(rebound, the rate of change of the damper's length, as Adams/Car reads it) or compression "
            "(the thesis's sign)."
        ),
    ] = "extension",
) -> Response:
    buffer = io.StringIO()
    write_dpr(
        stored_characteristic(settings, team, job_id),
        buffer,
        length_unit=length_unit,
        force_unit=force_unit,
        positive_velocity=positive_velocity,
    )
    return _download(buffer.getvalue(), "text/plain", f"{job_id}.dpr")


@router.get(
    "/{job_id}/characteristic.csv",
    operation_id="getSimulationCharacteristicCsv",
    response_class=Response,
    responses={
        200: {
            "description": "One CSV table in SI units: setting, the adjuster settings, direction, "
            "velocity_m_s, force_n, amplitude_m, frequency_hz; '# key=value' lines "
            "first",
            "content": {"text/csv": _TEXT},
        },
        **_ERRORS,
    },
    summary="The peak-velocity characteristic of a finished simulation as a CSV table",
)
def get_characteristic_csv(job_id: str, team: TeamDep, settings: SettingsDep) -> Response:
    buffer = io.StringIO()
    write_characteristic_csv(stored_characteristic(settings, team, job_id), buffer)
    return _download(buffer.getvalue(), "text/csv", f"{job_id}.csv")
