from __future__ import annotations

from fastapi import APIRouter, Response, status
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from app.api.deps import SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses

from ..jobs.kinds import KINDS
from ..schemas.dyno import CalibrationCreate
from ..schemas.jobs import JobOut
from ..schemas.results import CalibrationResultOut, queued_response
from ..storage import repo
from .formats import json_response
from .job_views import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/calibrations", tags=["calibrations"])


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createCalibration",
    responses={**queued_response(), **problem_responses(400, 401, 404, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a fit of damper parameters to several dyno files at once (least squares)",
)
async def create_calibration(
    body: CalibrationCreate, team: TeamDep, settings: SettingsDep, writer: WriterDep
) -> Response:
    return await accepted(writer, await run_in_threadpool(KINDS["calibration"].prepare, settings, team, body))


@router.get(
    "/{job_id}",
    operation_id="getCalibration",
    response_model=CalibrationResultOut,
    responses=problem_responses(401, 404, 409, 422),
    summary="Fitted values with standard errors, metrics before and after, and the saved damper version",
)
def get_calibration(job_id: str, team: TeamDep, settings: SettingsDep) -> JSONResponse:
    with finished_job(settings, team, job_id, "calibration") as (session, job):
        out = repo.get_calibration_output(session, job.id)
        assert out is not None  # saved with the job's success
        body = {
            "id": job.id,
            "model_version": job.model_version,
            "damper": {"id": job.damper_id, "version": job.damper_version, "preset": job.preset},
            "fitted_damper": {"id": out.fitted_damper_id, "version": out.fitted_damper_version},
            "cases": job.request["cases"],
            **out.result,
        }
    return json_response(body)
