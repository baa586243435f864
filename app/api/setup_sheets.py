from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Request, Response, UploadFile, status
from fastapi.concurrency import run_in_threadpool

from app.api.deps import SettingsDep, TeamDep, WriterDep
from app.api.errors import busy_response, problem_responses
from app.services.uploads import ReadersBusy, staged
from app.sheets import template_xlsx

from ..jobs.kinds import KINDS
from ..schemas.jobs import JobOut
from ..schemas.results import BINARY, CSV, Responses, SetupSheetResultOut, binary, queued_response
from ..storage import repo
from .downloads import content_disposition
from .formats import FormatQuery, json_response
from .job_views import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/setup-sheets", tags=["setup sheets"])
XLSX = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"
SHEET_RESPONSES: Responses = {
    200: {
        "description": "XLSX by default; CSV or JSON by `Accept` or `?format=`",
        "content": {XLSX: {"schema": BINARY}, "text/csv": CSV},
    }
}


@router.get(
    "/template.xlsx",
    operation_id="getSetupSheetTemplate",
    responses={**binary(XLSX, "The template workbook"), **problem_responses(401)},
    response_class=Response,
    summary="An empty setup sheet with instructions",
)
def template(_team: TeamDep) -> Response:
    return Response(
        template_xlsx(),
        media_type=XLSX,
        headers={"Content-Disposition": content_disposition("setup-sheet-template.xlsx")},
    )


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createSetupSheet",
    responses={**queued_response(), **problem_responses(400, 401, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a setup sheet (CSV or XLSX): one row per setup, forces back in the same sheet",
)
async def create_setup_sheet(
    team: TeamDep,
    settings: SettingsDep,
    writer: WriterDep,
    request: Request,
    file: Annotated[UploadFile, File(description="The filled setup sheet, CSV or XLSX.")],
) -> Response:
    # The event loop only hands the file on: a reader process reads and validates it (app.services.uploads).
    async with staged(file, settings.max_body_bytes) as upload:
        try:
            job = await run_in_threadpool(
                KINDS["setup_sheet"].prepare,
                settings,
                request.app.state.parse_pool,
                team,
                file.filename or "sheet.csv",
                upload,
            )
        except ReadersBusy as exc:
            return busy_response(exc, request.url.path)
    return await accepted(writer, job)


@router.get(
    "/{job_id}/result",
    operation_id="getSetupSheetResult",
    response_model=SetupSheetResultOut,
    responses={**SHEET_RESPONSES, **problem_responses(401, 404, 409, 422)},
    summary="The filled sheet: XLSX (default), CSV (Accept: text/csv or ?format=csv) or JSON",
)
def get_result(
    job_id: str, team: TeamDep, settings: SettingsDep, request: Request, format: FormatQuery = None
) -> Response:
    with finished_job(settings, team, job_id, "setup_sheet") as (session, job):
        out = repo.get_sheet_output(session, job.id)
        assert out is not None  # saved with the job's success
        xlsx, csv_text, rows, dampers = out.xlsx, out.csv, out.rows, job.request["dampers"]
    accept = request.headers.get("accept", "")
    if format == "csv" or (format is None and "text/csv" in accept):
        return Response(csv_text, media_type="text/csv")
    if format == "json" or (format is None and "application/json" in accept):
        used = {name: {k: v for k, v in d.items() if k != "parameters"} for name, d in dampers.items()}
        return json_response({"job_id": job_id, "dampers": used, "setups": rows})
    return Response(xlsx, media_type=XLSX, headers={"Content-Disposition": content_disposition("setup-sheet.xlsx")})
