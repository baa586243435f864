from __future__ import annotations

from typing import Any, Literal

import numpy as np
import numpy.typing as npt
from fastapi import APIRouter, Request, Response, status
from fastapi.concurrency import run_in_threadpool

from app.api.deps import SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses
from app.core.config import Settings
from app.services.problems import NotFound
from app.vehicle.figures import PLOTS, render_vehicle_figure

from ..jobs.kinds import KINDS
from ..schemas.jobs import JobOut
from ..schemas.results import VehicleResultOut, csv_too, figure, queued_response
from ..schemas.vehicle import VehicleSimulationCreate
from ..storage import repo
from .formats import FormatQuery, arrays_csv, json_response, wants_csv
from .job_views import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/vehicle-simulations", tags=["vehicle"])
MEDIA = {"png": "image/png", "svg": "image/svg+xml"}


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createVehicleSimulation",
    responses={**queued_response(), **problem_responses(400, 401, 404, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a quarter-car run (eqs 2.1-2.2) with a linear or the model's characteristic damper",
)
async def create_vehicle_simulation(
    body: VehicleSimulationCreate, team: TeamDep, settings: SettingsDep, writer: WriterDep
) -> Response:
    return await accepted(writer, await run_in_threadpool(KINDS["vehicle"].prepare, settings, team, body))


def _output(settings: Settings, team: str, job_id: str) -> tuple[dict[str, npt.NDArray[np.float64]], dict[str, Any]]:
    with finished_job(settings, team, job_id, "vehicle") as (session, job):
        out = repo.get_simulation_output(session, job.id)
        assert out is not None  # saved with the job's success
        return repo.unpack_arrays(out.arrays_npz), out.summary


@router.get(
    "/{job_id}/result",
    operation_id="getVehicleSimulationResult",
    response_model=VehicleResultOut,
    responses={**csv_too(), **problem_responses(401, 404, 409, 422)},
    summary="Time series and metrics of a quarter-car run (JSON or CSV)",
)
def get_result(
    job_id: str, team: TeamDep, settings: SettingsDep, request: Request, format: FormatQuery = None
) -> Response:
    series, summary = _output(settings, team, job_id)
    if wants_csv(request, format):
        return arrays_csv(series, summary["metrics"])
    return json_response({"job_id": job_id, **summary, "series": series})


@router.get(
    "/{job_id}/figures/{name}.{fmt}",
    operation_id="getVehicleSimulationFigure",
    responses={**figure(), **problem_responses(401, 404, 409, 422)},
    response_class=Response,
    summary="Sprung displacement, acceleration, damper force or tyre load against time, PNG or SVG",
)
def get_figure(job_id: str, name: str, fmt: Literal["png", "svg"], team: TeamDep, settings: SettingsDep) -> Response:
    if name not in PLOTS:
        raise NotFound(f"no figure {name!r}; there are {', '.join(PLOTS)}")
    series, _ = _output(settings, team, job_id)
    return Response(render_vehicle_figure(series, name, fmt), media_type=MEDIA[fmt])
