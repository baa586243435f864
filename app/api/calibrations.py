from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Response, status
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from app.api.deps import IdFilter, Limit, Offset, SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses

from ..jobs.kinds import KINDS
from ..schemas.dyno import CalibrationCreate, CalibrationList, CalibrationSummary
from ..schemas.jobs import JobOut, JobStatus
from ..schemas.results import CalibrationResultOut, queued_response
from ..storage import repo
from ..storage.db import session_scope
from ..storage.models import CalibrationOutput, Job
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


def _rmse(metrics: list[dict[str, Any] | None]) -> list[float | None]:
    return [m.get("rmse_n") if m else None for m in metrics]


def _summary(job: Job, out: CalibrationOutput | None) -> CalibrationSummary:
    result = out.result if out is not None else {}
    return CalibrationSummary(
        id=job.id,
        status=job.status,
        created_at=job.created_at,
        finished_at=job.finished_at,
        damper_id=job.damper_id,
        damper_version=job.damper_version,
        preset=job.preset,
        dyno_file_ids=[case["dyno_file_id"] for case in job.request["cases"]],
        parameters=list(job.request["parameters"]),
        fitted_damper_id=out.fitted_damper_id if out is not None else None,
        fitted_damper_version=out.fitted_damper_version if out is not None else None,
        rmse_before_n=_rmse(result["before"]) if "before" in result else None,
        rmse_after_n=_rmse(result["after"]) if "after" in result else None,
    )


@router.get(
    "",
    operation_id="listCalibrations",
    responses=problem_responses(401, 422),
    summary="The team's calibrations, oldest first, by status or damper",
)
def list_calibrations(
    team: TeamDep,
    settings: SettingsDep,
    status: JobStatus | None = None,
    damper_id: IdFilter = None,
    limit: Limit = 100,
    offset: Offset = 0,
) -> CalibrationList:
    with session_scope(settings.database_url, write=False) as session:
        rows = repo.list_calibrations(session, team, limit, offset, status=status, damper_id=damper_id)
        items = [_summary(job, out) for job, out in rows]
    return CalibrationList(items=items, limit=limit, offset=offset)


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
