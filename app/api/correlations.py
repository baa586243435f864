from __future__ import annotations

from typing import Any, Literal

from fastapi import APIRouter, Response, status
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import HTMLResponse, JSONResponse

from app.api.deps import IdFilter, Limit, Offset, SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses
from app.core.config import Settings
from app.dyno.figures import FIGURES, SERIES_FIGURES, render_figure, render_series_figure
from app.dyno.report import render_report, render_series_report
from app.services.problems import NotFound

from ..jobs.kinds import KINDS
from ..schemas.dyno import CorrelationCreate, CorrelationList, CorrelationSummary
from ..schemas.jobs import JobOut
from ..schemas.results import figure, queued_response
from ..schemas.series import AnyCorrelationResultOut
from ..storage import repo
from ..storage.db import session_scope
from ..storage.models import Job
from .formats import json_response
from .job_views import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/correlations", tags=["correlations"])
MEDIA = {"png": "image/png", "svg": "image/svg+xml"}


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createCorrelation",
    responses={**queued_response(), **problem_responses(400, 401, 404, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a correlation of a dyno file with the model on the same motion (thesis 5.3)",
)
async def create_correlation(
    body: CorrelationCreate, team: TeamDep, settings: SettingsDep, writer: WriterDep
) -> Response:
    return await accepted(writer, await run_in_threadpool(KINDS["correlation"].prepare, settings, team, body))


@router.get(
    "",
    operation_id="listCorrelations",
    responses=problem_responses(401, 422),
    summary="The team's correlations (of dyno files and of test series), by damper, dyno file or test series",
)
def list_correlations(
    team: TeamDep,
    settings: SettingsDep,
    damper_id: IdFilter = None,
    dyno_file_id: IdFilter = None,
    test_series_id: IdFilter = None,
    limit: Limit = 100,
    offset: Offset = 0,
) -> CorrelationList:
    with session_scope(settings.database_url, write=False) as session:
        rows = repo.list_correlations(session, team, damper_id, dyno_file_id, limit, offset, test_series_id)
        items = [
            CorrelationSummary(
                id=job.id,
                status=job.status,
                created_at=job.created_at,
                kind="series_correlation" if job.kind == "series_correlation" else "correlation",
                dyno_file_id=job.request.get("dyno_file_id"),
                test_series_id=job.request.get("test_series_id"),
                damper_id=job.damper_id,
                damper_version=job.damper_version,
                preset=job.preset,
                rmse_n=((out.result.get("overall") or {}).get("rmse_n") if out else None),
            )
            for job, out in rows
        ]
    return CorrelationList(items=items, limit=limit, offset=offset)


def _result(
    settings: Settings, team: str, job_id: str, *, for_report: bool = False
) -> tuple[dict[str, Any], dict[str, Any]]:
    """(result, provenance) of a finished correlation. ``for_report`` names a saved damper by its
    name in the team's library (its parameters' own name may differ; a deleted damper keeps the
    parameters' name) and adds the dyno file's ``sign_convention`` and ``direction`` records, when
    the file is still there."""
    with finished_job(settings, team, job_id, ("correlation", "series_correlation")) as (session, job):
        out = repo.get_correlation_output(session, job.id)
        assert out is not None  # saved with the job's success
        request = job.request
        if job.kind == "series_correlation":
            return out.result, _series_provenance(job)
        provenance: dict[str, Any] = {
            "correlation_id": job.id,
            "dyno_file_id": request["dyno_file_id"],
            "dyno_file_name": request["filename"],
            "dyno_file_sha256": out.content_sha256,
            "team_id": job.team_id,
            "damper_name": request["damper"].get("name"),
            "damper_id": job.damper_id or job.preset or "inline",
            "damper_version": job.damper_version,
            "settings": request["settings"],
            "model_version": job.model_version,
            "created_at": repo.when(job.created_at),
            "finished_at": repo.when(job.finished_at),
        }
        if for_report:
            saved = repo.get_damper(session, team, job.damper_id) if job.damper_id else None
            if saved is not None:
                provenance["damper_name"] = saved.name
            row = repo.get_dyno_file(session, team, request["dyno_file_id"])
            found = (row.summary.get("detected") or {}) if row is not None else {}
            provenance["sign_convention"] = found.get("sign_convention")
            provenance["direction"] = found.get("direction")
        return out.result, provenance


def _series_provenance(job: Job) -> dict[str, Any]:
    request = job.request
    return {
        "correlation_id": job.id,
        "test_series_id": request["test_series_id"],
        "test_series_name": request["name"],
        "runs": request["runs"],
        "team_id": job.team_id,
        "damper_name": request["damper"].get("name"),
        "damper_id": job.damper_id or job.preset or "inline",
        "damper_version": job.damper_version,
        "settings": request["settings"],
        "model_version": job.model_version,
        "created_at": repo.when(job.created_at),
        "finished_at": repo.when(job.finished_at),
    }


@router.get(
    "/{job_id}",
    operation_id="getCorrelation",
    response_model=AnyCorrelationResultOut,
    responses=problem_responses(401, 404, 409, 422),
    summary="Metrics, series and provenance of a correlation (of a dyno file, or of a test series' points)",
)
def get_correlation(job_id: str, team: TeamDep, settings: SettingsDep) -> JSONResponse:
    result, provenance = _result(settings, team, job_id)
    return json_response({"id": job_id, "provenance": provenance, **result})


@router.get(
    "/{job_id}/report",
    operation_id="getCorrelationReport",
    responses=problem_responses(401, 404, 409, 422),
    response_class=HTMLResponse,
    summary="The correlation report: provenance, sign convention, settings, error tables and figures, as one HTML page",
)
def get_report(job_id: str, team: TeamDep, settings: SettingsDep) -> HTMLResponse:
    result, provenance = _result(settings, team, job_id, for_report=True)
    context = {
        **provenance,
        "title": f"Correlation {job_id}",
        "figure_url": f"/v1/correlations/{job_id}/figures/{{name}}.{{fmt}}",
    }
    if result.get("kind") == "points":
        return HTMLResponse(render_series_report(result, context))
    return HTMLResponse(render_report(result, context))


@router.get(
    "/{job_id}/figures/{name}.{fmt}",
    operation_id="getCorrelationFigure",
    summary="One figure of the report as PNG or SVG",
    responses={**figure(), **problem_responses(401, 404, 409, 422)},
    response_class=Response,
)
def get_figure(job_id: str, name: str, fmt: Literal["png", "svg"], team: TeamDep, settings: SettingsDep) -> Response:
    result, _ = _result(settings, team, job_id)
    if result.get("kind") == "points":  # a test series' correlation
        if name not in SERIES_FIGURES:
            raise NotFound(f"no figure {name!r}; the report of a series has {', '.join(SERIES_FIGURES)}")
        return Response(render_series_figure(result, name, fmt), media_type=MEDIA[fmt])
    if name not in FIGURES:
        raise NotFound(f"no figure {name!r}; the report has {', '.join(FIGURES)}")
    if result.get("kind") == "table":
        raise NotFound(
            f"no figure {name!r}: a force-velocity table's correlation has no time series to draw; its points are "
            f"in the result and the report"
        )
    return Response(render_figure(result, name, fmt), media_type=MEDIA[fmt])
